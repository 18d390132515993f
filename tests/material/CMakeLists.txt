# Point-level tests of options of the material plugins (the orthotropic damage plugin lives in
# fracas_core): the over-nonlocal mixture of the staggered nonlocal operator (issue 5).
fracas_add_unit_test(material_over_nonlocal over_nonlocal.cc)
