fracas_add_unit_test(dafalias_manzari_model model.cc LIBS fracas_dafalias_manzari)
fracas_add_unit_test(dafalias_manzari_plugin plugin.cc LIBS fracas_dafalias_manzari)
if(FRACAS_DM_HAVE_CERES)
  fracas_add_unit_test(dafalias_manzari_calibration calibration.cc LIBS fracas_dafalias_manzari_calibration)
  target_compile_definitions(dafalias_manzari_calibration PRIVATE FRACAS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # The critical-state line in the variables e_c(p1), e_c(p2): map round trip, noise-free recovery.
  fracas_add_unit_test(dafalias_manzari_csl_parametrization csl_parametrization.cc LIBS fracas_dafalias_manzari_calibration)
endif()
