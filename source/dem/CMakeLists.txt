# The DEM engine (plain C++17 + Eigen, no deal.II) and its virtual-laboratory scene.
find_package(OpenMP)

add_library(fracas_dem_engine SHARED unit_cell.cc laboratory.cc)
target_include_directories(fracas_dem_engine PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_dem_engine Eigen3::Eigen)
if(OpenMP_CXX_FOUND)
  target_link_libraries(fracas_dem_engine OpenMP::OpenMP_CXX)
endif()
target_compile_options(fracas_dem_engine PRIVATE $<$<CONFIG:Release>:-O3>)

add_library(fracas_dem SHARED dem_laboratory_scene.cc)
target_include_directories(fracas_dem PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_dem fracas_core fracas_dem_engine Eigen3::Eigen)
deal_ii_setup_target(fracas_dem)
set_property(GLOBAL APPEND PROPERTY FRACAS_PLUGIN_LIBS fracas_dem)

# Throughput benchmark: engine only.
add_executable(dem_throughput ${CMAKE_SOURCE_DIR}/benchmarks/dem_throughput.cc)
target_link_libraries(dem_throughput fracas_dem_engine)

# Runs a .prm's "dem laboratory" scene directly (used by scripts/dem_*.sh).
add_executable(fracas-dem-lab dem_lab_main.cc)
target_link_libraries(fracas-dem-lab fracas_core fracas_dem)
deal_ii_setup_target(fracas-dem-lab)

# HDF5 state save/restore of a unit cell (hdf5_io.cc), beside the binary one. deal.II links the
# OpenMPI build of HDF5, so the parallel build is preferred: one process must load one libhdf5.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS C) # the parallel hdf5.h includes mpi.h
target_sources(fracas_dem_engine PRIVATE hdf5_io.cc)
target_link_libraries(fracas_dem_engine HDF5::HDF5 MPI::MPI_C)
