# FEM x DEM (seed Ch. 2): DEM-driven RVEs at the quadrature points, a quasi-static one-point-hex
# box for the examples, and the `fem dem` scene.
add_library(fracas_femdem SHARED
  dem_cell_source.cc
  dem_rve.cc
  quasi_static_box.cc
  fem_dem_scene.cc
  explicit_box.cc
  fem_dem_simple_shear.cc
  fem_dem_rod.cc
  fem_dem_biaxial.cc
  adaptive_switch.cc)
target_include_directories(fracas_femdem PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_femdem fracas_core fracas_rve fracas_dem fracas_dem_engine Eigen3::Eigen)
target_compile_options(fracas_femdem PRIVATE $<$<CONFIG:Release>:-O3>)
deal_ii_setup_target(fracas_femdem)
set_property(GLOBAL APPEND PROPERTY FRACAS_PLUGIN_LIBS fracas_femdem)

# A stand-alone runner of the fem dem scene (used by scripts/fem_dem*.sh).
add_executable(fracas-fem-dem fem_dem_main.cc)
target_link_libraries(fracas-fem-dem fracas_core fracas_femdem)
deal_ii_setup_target(fracas-fem-dem)

# The fracas driver (source/app/main.cc, the same code path as `fracas FILE.prm`) with only the
# FEM x DEM plugins linked: runs the "fem dem rod" scene without building every other subsystem.
add_executable(fracas-femdem ${CMAKE_SOURCE_DIR}/source/app/main.cc)
target_link_libraries(fracas-femdem fracas_core -Wl,--no-as-needed fracas_femdem fracas_rve fracas_dem -Wl,--as-needed)
deal_ii_setup_target(fracas-femdem)
