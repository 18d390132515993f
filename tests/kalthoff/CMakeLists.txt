# Element erosion (SolidProblem) and the Kalthoff crack measurement; the replay regression.
fracas_add_unit_test(kalthoff_erosion erosion.cc)
fracas_add_script_test(regression_kalthoff ${CMAKE_CURRENT_SOURCE_DIR}/kalthoff_50.py "regression;fast")
