# Material-point tests of the orthotropic damage model (seed Ch. 4); the plugin lives in fracas_core.
fracas_add_unit_test(damage_law damage_law.cc)
fracas_add_unit_test(damage_orthotropic_point orthotropic_point.cc)
