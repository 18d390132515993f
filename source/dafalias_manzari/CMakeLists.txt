# Dafalias-Manzari sand model (seed Ch. 3): model core, material plugin, laboratory-test scene,
# calibration (Ceres Solver, bounded Levenberg-Marquardt).
find_package(Ceres REQUIRED)
add_library(fracas_dafalias_manzari SHARED
  parameters.cc
  model.cc
  integrator.cc
  lab_test.cc)
target_include_directories(fracas_dafalias_manzari PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_dafalias_manzari fracas_core Eigen3::Eigen)
deal_ii_setup_target(fracas_dafalias_manzari)
set_property(GLOBAL APPEND PROPERTY FRACAS_PLUGIN_LIBS fracas_dafalias_manzari)
