fracas_add_script_test(regression_wave_bar ${CMAKE_CURRENT_SOURCE_DIR}/wave_bar.py "regression;fast")
fracas_add_script_test(regression_stability ${CMAKE_CURRENT_SOURCE_DIR}/stability.py "regression;fast")
fracas_add_script_test(regression_gmsh_plate ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_plate.py "regression;fast")
