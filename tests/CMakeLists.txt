# Test labels: every test in the fast suite carries "fast" plus one of unit, regression, mpi,
# input. Long replays are scripts under scripts/ and examples/, not ctests.

# fracas_add_unit_test(name source [LIBS lib...]): a Boost.Test executable labelled unit;fast.
function(fracas_add_unit_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${source})
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  target_link_libraries(${name} fracas_core ${ARG_LIBS} Boost::unit_test_framework)
  deal_ii_setup_target(${name})
  add_test(NAME ${name} COMMAND ${name})
  set(labels unit fast ${ARG_LABELS})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

# fracas_add_script_test(name script labels): a Python test that runs build/fracas
# (see tests/fracas_test.py).
function(fracas_add_script_test name script labels)
  add_test(NAME ${name}
    COMMAND ${FRACAS_PYTHON} ${script} $<TARGET_FILE:fracas> ${CMAKE_CURRENT_BINARY_DIR}/${name}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT 900)
endfunction()

set(FRACAS_MPIEXEC ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)

file(GLOB FRACAS_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${FRACAS_TEST_AREAS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
