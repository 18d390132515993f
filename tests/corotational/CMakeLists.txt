fracas_add_unit_test(corotational_point point.cc)
fracas_add_script_test(corotational_fracas_runs ${CMAKE_CURRENT_SOURCE_DIR}/fracas_runs.py "regression;fast")
# The same driver (source/app/main.cc) linked to fracas_core only (box scene, core materials,
# corotational): lets scripts/corotational_cantilever.py and the runs above be tried before the
# plugin libraries are built. The ctest above uses the full fracas executable.
add_executable(corotational_fracas_core ${CMAKE_SOURCE_DIR}/source/app/main.cc)
target_link_libraries(corotational_fracas_core fracas_core)
deal_ii_setup_target(corotational_fracas_core)
# Newton with corotational kinematics (issue 6): the finite-strain residual of assemble_implicit
# is the explicit force; its tangent matches central differences of it on a stressed mesh.
fracas_add_unit_test(corotational_tangent tangent.cc)
fracas_add_script_test(corotational_newton_runs ${CMAKE_CURRENT_SOURCE_DIR}/newton_runs.py "regression;fast")
