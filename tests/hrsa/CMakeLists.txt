fracas_add_unit_test(hrsa_overlap_levels overlap_levels.cc LIBS fracas_hrsa)
fracas_add_unit_test(hrsa_random_pairs random_pairs.cc LIBS fracas_hrsa)
fracas_add_unit_test(hrsa_packing packing.cc LIBS fracas_hrsa)
fracas_add_unit_test(hrsa_scene scene.cc LIBS fracas_hrsa)
# The scene registers itself when fracas_hrsa is loaded; the test names no symbol of it.
target_link_libraries(hrsa_scene -Wl,--no-as-needed fracas_hrsa -Wl,--as-needed)
target_compile_definitions(hrsa_scene PRIVATE FRACAS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
fracas_add_unit_test(hrsa_hdf5_output hdf5_output.cc LIBS fracas_hrsa)
