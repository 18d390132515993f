fracas_add_script_test(input_bad_prm ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py "input;fast")
fracas_add_script_test(input_plugins_reachable ${CMAKE_CURRENT_SOURCE_DIR}/plugins.py "input;fast")
