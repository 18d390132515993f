# HRSA: automated unit-cell generation (seed Ch. 5). The engine is plain C++17 + Eigen; only
# hrsa_scene.cc (the fracas scene plugin) uses deal.II's ParameterHandler. The inclusion list is
# also written in HDF5 (C API). deal.II links the OpenMPI build of HDF5, so the parallel build is
# preferred here: one process must never load two different libhdf5.
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS C) # the parallel hdf5.h includes mpi.h
add_library(fracas_hrsa SHARED
  polyhedron.cc inclusion.cc overlap.cc exact_overlap.cc packing.cc size_distribution.cc
  fiberform.cc output.cc hdf5_output.cc generator.cc hrsa_scene.cc)
target_include_directories(fracas_hrsa PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fracas_hrsa fracas_core Eigen3::Eigen HDF5::HDF5 MPI::MPI_C)
deal_ii_setup_target(fracas_hrsa)
set_property(GLOBAL APPEND PROPERTY FRACAS_PLUGIN_LIBS fracas_hrsa)

# The study that fills results/hrsa.csv (run by scripts/hrsa_study.sh, not a test).
add_executable(hrsa_study ${CMAKE_SOURCE_DIR}/benchmarks/hrsa_study.cc)
target_link_libraries(hrsa_study fracas_hrsa)
deal_ii_setup_target(hrsa_study)

# Cells of the unit-cell size study (run by scripts/hrsa_cell_size.py, not a test).
add_executable(hrsa_cell_size ${CMAKE_SOURCE_DIR}/benchmarks/hrsa_cell_size.cc)
target_link_libraries(hrsa_cell_size fracas_hrsa)
deal_ii_setup_target(hrsa_cell_size)
