fracas_add_unit_test(femdem_dem_rve dem_rve.cc LIBS fracas_femdem)
fracas_add_unit_test(femdem_one_element one_element.cc LIBS fracas_femdem)
fracas_add_unit_test(femdem_quasi_static_box quasi_static_box.cc LIBS fracas_femdem)
# End to end: a missing packing file makes fracas-fem-dem exit with status 2 naming the parameter.
add_test(NAME femdem_bad_packing_exit_2
  COMMAND sh -c "mkdir -p ${CMAKE_CURRENT_BINARY_DIR}/bad_out; out=$($<TARGET_FILE:fracas-fem-dem> ${CMAKE_SOURCE_DIR}/prm/fem_dem_bad_packing.prm ${CMAKE_CURRENT_BINARY_DIR}/bad_out 2>&1); rc=$?; echo \"$out\"; echo rc=$rc; test $rc -eq 2 && echo \"$out\" | grep -q 'Material model/Rve-driven/RVE 1/DEM/Packing file'")
set_tests_properties(femdem_bad_packing_exit_2 PROPERTIES LABELS "input;fast")
# Packing variants are generated from consecutive seeds: with a packing file they are refused by name, exit 2.
add_test(NAME femdem_packing_variants_with_a_file_exit_2
  COMMAND sh -c "out=$($<TARGET_FILE:fracas-femdem> ${CMAKE_SOURCE_DIR}/prm/fem_dem_bad_packing.prm --output-dir ${CMAKE_CURRENT_BINARY_DIR}/bad_out --set 'Material model/Rve-driven/RVE 1/DEM/Packing variants=4' 2>&1); rc=$?; echo \"$out\"; echo rc=$rc; test $rc -eq 2 && echo \"$out\" | grep -q 'Material model/Rve-driven/RVE 1/DEM/Packing variants'")
set_tests_properties(femdem_packing_variants_with_a_file_exit_2 PROPERTIES LABELS "input;fast")
# The granular rod (seed §2.3.3) on short rods: elastic wave front, and DEM cells at the points.
fracas_add_unit_test(femdem_rod rod.cc LIBS fracas_femdem)
# Issue #11 item 3: the DEM rod on 1 and 2 ranks, bit-identical, with the DEM steps per rank.
add_test(NAME femdem_rod_ranks
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rod_ranks.sh $<TARGET_FILE:fracas-femdem>
          ${CMAKE_SOURCE_DIR}/prm/fem_dem_rod.prm ${CMAKE_CURRENT_BINARY_DIR}/rod_ranks ${FRACAS_MPIEXEC})
set_tests_properties(femdem_rod_ranks PROPERTIES LABELS "mpi;fast")
# The simple-shear shear band (seed §2.3.4) on a tiny block: periodic ties, p0 held, reactions, imperfect cell.
fracas_add_unit_test(femdem_simple_shear simple_shear.cc LIBS fracas_femdem)
# Adaptive fidelity in the simple-shear scene on 1 and 2 ranks: the same points switch at the same steps, the same curve.
add_test(NAME femdem_simple_shear_adaptive_ranks
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/simple_shear_ranks.sh $<TARGET_FILE:fracas-femdem>
          ${CMAKE_SOURCE_DIR}/prm/fem_dem_simple_shear_adaptive.prm ${CMAKE_CURRENT_BINARY_DIR}/simple_shear_ranks ${FRACAS_MPIEXEC})
set_tests_properties(femdem_simple_shear_adaptive_ranks PROPERTIES LABELS "mpi;fast")
# The nonlocal strain-increment decorator around rve-driven in an explicit FEM x DEM box (seed eq. 2.58).
fracas_add_unit_test(femdem_nonlocal_box nonlocal_box.cc LIBS fracas_femdem)
# The plane-strain biaxial scene (seed §2.3.5) on tiny blocks: plane strain, confinement held, reactions, bad input.
fracas_add_unit_test(femdem_biaxial biaxial.cc LIBS fracas_femdem)
# The biaxial scene with the nonlocal strain increment on 1 and 2 ranks: the same curve, DEM steps per rank.
add_test(NAME femdem_biaxial_ranks
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_ranks.sh $<TARGET_FILE:fracas-femdem>
          ${CMAKE_SOURCE_DIR}/prm/fem_dem_biaxial.prm ${CMAKE_CURRENT_BINARY_DIR}/biaxial_ranks ${FRACAS_MPIEXEC})
set_tests_properties(femdem_biaxial_ranks PROPERTIES LABELS "mpi;fast")
# The corotational frame around a DEM-driven point (seed eqs. 2.60-2.62): a rigid rotation is no strain for its cell.
fracas_add_unit_test(femdem_corotational_point corotational_point.cc LIBS fracas_femdem)
# The fem dem scene's quasi-static box is small-strain: the corotational frame is refused there (exit 2, nothing written).
add_test(NAME femdem_box_corotational_exit_2
  COMMAND sh -c "rm -rf ${CMAKE_CURRENT_BINARY_DIR}/corot_out; out=$($<TARGET_FILE:fracas> ${CMAKE_SOURCE_DIR}/prm/fem_dem_one_element_biaxial.prm --output-dir ${CMAKE_CURRENT_BINARY_DIR}/corot_out --set 'Finite elements/Kinematics=corotational' 2>&1); rc=$?; echo \"$out\"; echo rc=$rc; test $rc -eq 2 && echo \"$out\" | grep -q 'Finite elements/Kinematics' && test ! -e ${CMAKE_CURRENT_BINARY_DIR}/corot_out")
set_tests_properties(femdem_box_corotational_exit_2 PROPERTIES LABELS "input;fast")
# Example (d)'s scene with Dafalias-Manzari points: completes and softens; the hardening floor; the nonlocal weights' eigenvalue warning.
fracas_add_script_test(regression_femdem_biaxial_dm ${CMAKE_CURRENT_SOURCE_DIR}/biaxial_dm.py "regression;fast")
