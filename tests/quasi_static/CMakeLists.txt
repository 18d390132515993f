# Quasi-static Newton integrator (issue 5): linear patch, softening bar against the crack-band
# energy, 1 vs 2 ranks, and the four-point bending regression and robustness checks.
fracas_add_script_test(regression_quasi_static_patch ${CMAKE_CURRENT_SOURCE_DIR}/patch.py "regression;fast")
fracas_add_script_test(regression_quasi_static_softening_bar ${CMAKE_CURRENT_SOURCE_DIR}/softening_bar.py "regression;fast")
# IMPL-EX stress integration: one linear solve per step, converging to the implicit dissipation.
fracas_add_script_test(regression_quasi_static_implex_bar ${CMAKE_CURRENT_SOURCE_DIR}/implex_bar.py "regression;fast")
fracas_add_script_test(mpi_quasi_static ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equality.py "mpi;fast")
# Newton has no finite-strain residual or geometric stiffness yet: a corotational run is refused
# before any output, naming the parameter, with exit status 2.
add_test(NAME input_quasi_static_refuses_corotational
  COMMAND sh -c "rm -rf ${CMAKE_CURRENT_BINARY_DIR}/corot_out; out=$($<TARGET_FILE:fracas> ${CMAKE_CURRENT_SOURCE_DIR}/patch.prm --output-dir ${CMAKE_CURRENT_BINARY_DIR}/corot_out --set 'Finite elements/Kinematics=corotational' 2>&1); rc=$?; echo \"$out\"; echo rc=$rc; test $rc -eq 2 && echo \"$out\" | grep -q 'Finite elements/Kinematics' && test ! -e ${CMAKE_CURRENT_BINARY_DIR}/corot_out/history.csv")
set_tests_properties(input_quasi_static_refuses_corotational PROPERTIES LABELS "input;fast")
