# Dafalias-Manzari sand model (seed Ch. 3): model core, material plugin, laboratory-test scene,
# calibration (Ceres Solver, bounded Levenberg-Marquardt).
add_library(fracas_dafalias_manzari SHARED
  parameters.cc
  model.cc
  integrator.cc
  lab_test.cc
  material.cc
  prm_io.cc
  lab_test_scene.cc)
target_include_directories(fracas_dafalias_manzari PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_dafalias_manzari fracas_core Eigen3::Eigen)
deal_ii_setup_target(fracas_dafalias_manzari)
set_property(GLOBAL APPEND PROPERTY FRACAS_PLUGIN_LIBS fracas_dafalias_manzari)

# A runner for this subsystem's scenes until the top-level driver reads a .prm.
add_executable(dm_run dm_run.cc)
target_link_libraries(dm_run fracas_core -Wl,--no-as-needed fracas_dafalias_manzari -Wl,--as-needed)
deal_ii_setup_target(dm_run)
