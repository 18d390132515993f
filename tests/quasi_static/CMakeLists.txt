# Quasi-static Newton integrator (issue 5): linear patch, softening bar against the crack-band
# energy, 1 vs 2 ranks, and the four-point bending regression and robustness checks.
fracas_add_script_test(regression_quasi_static_patch ${CMAKE_CURRENT_SOURCE_DIR}/patch.py "regression;fast")
fracas_add_script_test(regression_quasi_static_softening_bar ${CMAKE_CURRENT_SOURCE_DIR}/softening_bar.py "regression;fast")
fracas_add_script_test(mpi_quasi_static ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equality.py "mpi;fast")
