# The RVE family (seed Ch. 4 §4.2 direct homogenization; Ch. 2 unit cells at quadrature points).
add_library(fracas_rve SHARED
  voigt.cc
  unit_cell.cc
  periodic_homogenization.cc
  homogenized_elastic.cc
  rve_driven.cc
  homogenize_scene.cc
  unit_cell_constants.cc)
target_include_directories(fracas_rve PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_rve fracas_core Eigen3::Eigen)
deal_ii_setup_target(fracas_rve)
set_property(GLOBAL APPEND PROPERTY FRACAS_PLUGIN_LIBS fracas_rve)

# A stand-alone runner of the homogenize scene (for scripts/homogenization_study.py).
add_executable(fracas-homogenize homogenize_main.cc)
target_link_libraries(fracas-homogenize fracas_core fracas_rve)
deal_ii_setup_target(fracas-homogenize)
