# Material-point tests of the orthotropic damage model (seed Ch. 4); the plugin lives in fracas_core.
fracas_add_unit_test(damage_law damage_law.cc)
fracas_add_unit_test(damage_orthotropic_point orthotropic_point.cc)
# The growth of the damage surface: eq. 4.30 against the minimal-volume expansion.
fracas_add_unit_test(damage_surface_expansion surface_expansion.cc)

# Not a test: writes the point-level rescaling study (scripts/damage_point_rescaling.py).
add_executable(damage_point_curves damage_point_curves.cc)
target_link_libraries(damage_point_curves fracas_core)
deal_ii_setup_target(damage_point_curves)
target_compile_definitions(damage_orthotropic_point PRIVATE FRACAS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Not a test: point-level cost of the update (results/damage_point_cost.md).
add_executable(damage_point_cost damage_point_cost.cc)
target_link_libraries(damage_point_cost fracas_core)
deal_ii_setup_target(damage_point_cost)
# 'Regularization = staggered nonlocal strain' (session 24, not in the seed) at one point.
fracas_add_unit_test(damage_nonlocal_strain_point nonlocal_strain_point.cc)
