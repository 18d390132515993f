fracas_add_unit_test(dem_contact contact.cc LIBS fracas_dem_engine)
fracas_add_unit_test(dem_cell cell.cc LIBS fracas_dem_engine)
fracas_add_unit_test(dem_laboratory laboratory.cc LIBS fracas_dem)
fracas_add_unit_test(dem_hdf5_io hdf5_io.cc LIBS fracas_dem_engine)
