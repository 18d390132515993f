fracas_add_script_test(mpi_equality ${CMAKE_CURRENT_SOURCE_DIR}/equality.py "mpi;fast")
