fracas_add_unit_test(corotational_point point.cc)
fracas_add_script_test(corotational_fracas_runs ${CMAKE_CURRENT_SOURCE_DIR}/fracas_runs.py "regression;fast")
