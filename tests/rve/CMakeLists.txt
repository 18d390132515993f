fracas_add_unit_test(rve_homogenization homogenization.cc LIBS fracas_rve)
fracas_add_unit_test(rve_bounds_and_input bounds_and_input.cc LIBS fracas_rve)
target_compile_definitions(rve_bounds_and_input PRIVATE FRACAS_RVE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
fracas_add_unit_test(rve_interface rve_interface.cc LIBS fracas_rve)
# End to end: a .prm with overlapping phases makes fracas-homogenize exit with status 2 and a
# message naming the parameter.
add_test(NAME rve_homogenize_bad_input_exit_2
  COMMAND sh -c "out=$($<TARGET_FILE:fracas-homogenize> ${CMAKE_SOURCE_DIR}/prm/homogenize_bad_overlap.prm ${CMAKE_CURRENT_BINARY_DIR}/bad_out 2>&1); rc=$?; echo \"$out\"; echo rc=$rc; test $rc -eq 2 && echo \"$out\" | grep -q 'Scene/Homogenize/Inclusions: overlapping phases'")
set_tests_properties(rve_homogenize_bad_input_exit_2 PROPERTIES LABELS "input;fast")
# Issue 8 item 4: orthotropic damage with its elastic constants from a homogenized unit cell.
fracas_add_unit_test(rve_damage_from_unit_cell damage_from_unit_cell.cc LIBS fracas_rve)
# The test references nothing in fracas_rve by name (the source registers itself at load time).
target_link_options(rve_damage_from_unit_cell PRIVATE -Wl,--no-as-needed)
# summary.json names the source of the elastic constants (typed, or the homogenized unit cell).
fracas_add_script_test(rve_summary_provenance ${CMAKE_CURRENT_SOURCE_DIR}/summary_provenance.py "regression;fast")
