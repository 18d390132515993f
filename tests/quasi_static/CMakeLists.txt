# Quasi-static Newton integrator (issue 5): linear patch, softening bar against the crack-band
# energy, 1 vs 2 ranks, and the four-point bending regression and robustness checks.
fracas_add_script_test(regression_quasi_static_patch ${CMAKE_CURRENT_SOURCE_DIR}/patch.py "regression;fast")
fracas_add_script_test(regression_quasi_static_softening_bar ${CMAKE_CURRENT_SOURCE_DIR}/softening_bar.py "regression;fast")
# IMPL-EX stress integration: one linear solve per step, converging to the implicit dissipation.
fracas_add_script_test(regression_quasi_static_implex_bar ${CMAKE_CURRENT_SOURCE_DIR}/implex_bar.py "regression;fast")
fracas_add_script_test(mpi_quasi_static ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equality.py "mpi;fast")
# Newton with corotational kinematics (issue 6; it used to be refused): the patch test runs
# to the end with exit 0 (the Newton checks proper are in tests/corotational/newton_runs.py).
add_test(NAME quasi_static_accepts_corotational
  COMMAND sh -c "rm -rf ${CMAKE_CURRENT_BINARY_DIR}/corot_out; out=$($<TARGET_FILE:fracas> ${CMAKE_CURRENT_SOURCE_DIR}/patch.prm --output-dir ${CMAKE_CURRENT_BINARY_DIR}/corot_out --set 'Finite elements/Kinematics=corotational' 2>&1); rc=$?; echo \"$out\" | tail -5; echo rc=$rc; test $rc -eq 0 && grep -q '\"status\": *\"ok\"' ${CMAKE_CURRENT_BINARY_DIR}/corot_out/summary.json")
set_tests_properties(quasi_static_accepts_corotational PROPERTIES LABELS "input;fast")
# Adaptive load steps on the IMPL-EX error (Quasi-static newton/IMPL-EX error tolerance): the bar
# converges to the implicit dissipation and the strength as the tolerance shrinks.
fracas_add_script_test(regression_quasi_static_implex_adaptive ${CMAKE_CURRENT_SOURCE_DIR}/implex_adaptive.py "regression;fast")
