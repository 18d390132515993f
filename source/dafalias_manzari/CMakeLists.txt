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

# Calibration (seed §3.2.4) on Ceres Solver's bounded Levenberg-Marquardt (Debian libceres-dev,
# listed in scripts/install-deps). Without Ceres the model, plugin and lab tests still build.
find_package(Ceres QUIET)
if(Ceres_FOUND)
  add_library(fracas_dafalias_manzari_calibration SHARED database.cc calibration.cc)
  target_include_directories(fracas_dafalias_manzari_calibration PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(fracas_dafalias_manzari_calibration fracas_dafalias_manzari Ceres::ceres)
  deal_ii_setup_target(fracas_dafalias_manzari_calibration)
  add_executable(dm_identifiability dm_identifiability.cc)
  target_link_libraries(dm_identifiability fracas_dafalias_manzari_calibration)
  deal_ii_setup_target(dm_identifiability)
  # Calibration on an EDD directory (the DEM virtual tests of scripts/dm_dem_edd.sh).
  add_executable(dm_calibrate_edd dm_calibrate_edd.cc)
  target_link_libraries(dm_calibrate_edd fracas_dafalias_manzari_calibration)
  deal_ii_setup_target(dm_calibrate_edd)
  set(FRACAS_DM_HAVE_CERES ON CACHE INTERNAL "")
else()
  message(STATUS "dafalias_manzari: Ceres Solver not found, calibration not built (apt-get install libceres-dev)")
  set(FRACAS_DM_HAVE_CERES OFF CACHE INTERNAL "")
endif()

# A runner for this subsystem's scenes until the top-level driver reads a .prm.
add_executable(dm_run dm_run.cc)
target_link_libraries(dm_run fracas_core -Wl,--no-as-needed fracas_dafalias_manzari -Wl,--as-needed)
deal_ii_setup_target(dm_run)

# The integrator's speed-accuracy table (results/dafalias_manzari_convergence.csv).
add_executable(dm_convergence dm_convergence.cc)
target_link_libraries(dm_convergence fracas_dafalias_manzari)
deal_ii_setup_target(dm_convergence)
