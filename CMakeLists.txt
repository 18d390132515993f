cmake_minimum_required(VERSION 3.13)

# fracas: FRActure And Scale coupling, on deal.II.
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(fracas CXX C)

if(NOT DEAL_II_WITH_P4EST OR NOT DEAL_II_WITH_TRILINOS OR NOT DEAL_II_WITH_MPI)
  message(FATAL_ERROR "fracas needs deal.II built with p4est, Trilinos and MPI (Debian libdeal.ii-dev has them)")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
find_program(NUMDIFF_EXECUTABLE numdiff)
set(FRACAS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and matplotlib (Debian's)")

# The finite-element core: materials, scenes, integrators, output (one shared library so that
# plugins self-register when it is loaded).
file(GLOB FRACAS_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/core/*.cc
  ${CMAKE_SOURCE_DIR}/source/mesh/*.cc
  ${CMAKE_SOURCE_DIR}/source/fe/*.cc
  ${CMAKE_SOURCE_DIR}/source/material/*.cc
  ${CMAKE_SOURCE_DIR}/source/scene/*.cc
  ${CMAKE_SOURCE_DIR}/source/integrator/*.cc
  ${CMAKE_SOURCE_DIR}/source/output/*.cc)
add_library(fracas_core SHARED ${FRACAS_CORE_SOURCES})
target_include_directories(fracas_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
# SuiteSparse CHOLMOD (libsuitesparse-dev, which libdeal.ii-dev pulls in): the sparse Cholesky
# of Quasi-static newton/Direct solver package = cholmod.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(NOT CHOLMOD_INCLUDE_DIR OR NOT CHOLMOD_LIBRARY)
  message(FATAL_ERROR "fracas needs SuiteSparse CHOLMOD (Debian libsuitesparse-dev; scripts/install-deps)")
endif()
target_include_directories(fracas_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(fracas_core Eigen3::Eigen ${CHOLMOD_LIBRARY})
deal_ii_setup_target(fracas_core)

# Subsystems (DEM, HRSA, Dafalias-Manzari, ...) live in source/<name>/ with their own
# CMakeLists.txt; each adds a library to the global property FRACAS_PLUGIN_LIBS.
set_property(GLOBAL PROPERTY FRACAS_PLUGIN_LIBS "")
file(GLOB FRACAS_SUBSYSTEMS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/source/*)
foreach(dir ${FRACAS_SUBSYSTEMS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
get_property(FRACAS_PLUGIN_LIBS GLOBAL PROPERTY FRACAS_PLUGIN_LIBS)

add_executable(fracas ${CMAKE_SOURCE_DIR}/source/app/main.cc)
# --no-as-needed for the whole link: plugin libraries are loaded (and register themselves)
# although main never names one of their symbols. (Bracketing only the plugin list between
# --no-as-needed and --as-needed lost fracas_dem: CMake moved it behind the bracket, as a
# dependency of fracas_femdem, and the 'dem laboratory' scene was missing from fracas.)
target_link_libraries(fracas fracas_core ${FRACAS_PLUGIN_LIBS})
target_link_options(fracas PRIVATE "LINKER:--no-as-needed")
deal_ii_setup_target(fracas)

enable_testing()
add_subdirectory(tests)
