fracas_add_unit_test(nonlocal_operator operator.cc)
# The same checks with the points distributed over 2 ranks (ghost quadrature points).
add_test(NAME mpi_nonlocal_operator COMMAND ${FRACAS_MPIEXEC} -np 2 $<TARGET_FILE:nonlocal_operator>)
set_tests_properties(mpi_nonlocal_operator PROPERTIES LABELS "mpi;fast")
fracas_add_script_test(regression_crack_band ${CMAKE_CURRENT_SOURCE_DIR}/crack_band.py "regression;fast")
fracas_add_script_test(mpi_crack_band_nonlocal ${CMAKE_CURRENT_SOURCE_DIR}/crack_band_mpi.py "mpi;fast")
fracas_add_unit_test(nonlocal_increment_point increment_point.cc)
fracas_add_script_test(nonlocal_increment_wave_bar ${CMAKE_CURRENT_SOURCE_DIR}/increment_wave_bar.py "regression;mpi;fast")
