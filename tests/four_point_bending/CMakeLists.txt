# Four-point bending (issue 5): coarse-mesh regression against reference values, and the two
# robustness checks (too large an element for the rescaled law; a run to full damage).
fracas_add_script_test(regression_four_point_bending ${CMAKE_CURRENT_SOURCE_DIR}/coarse.py "regression;fast")
fracas_add_script_test(input_four_point_bending_robustness ${CMAKE_CURRENT_SOURCE_DIR}/robustness.py "input;fast")
# IMPL-EX (the prm's default): coarse mesh to 0.5 mm without exit 3, and the brittle beam through
# its snap-back to the failure of the section.
fracas_add_script_test(regression_four_point_bending_implex ${CMAKE_CURRENT_SOURCE_DIR}/implex.py "regression;fast")
# Indirect displacement control (Quasi-static newton/Control = opening): the brittle beam's
# snap-back is followed (the plate displacement falls after the peak); refusals.
fracas_add_script_test(regression_four_point_bending_opening ${CMAKE_CURRENT_SOURCE_DIR}/opening.py "regression;fast")
# Hinged rigid plates (Boundary conditions/Hinged plate): no moment on any plate, the reactions
# balance, the elastic stiffness converges with the mesh far better than with bonded rigid
# plates; the explicit integrator and a conflicting boundary are refused; 1, 2 and 3 ranks agree.
fracas_add_script_test(regression_four_point_bending_hinged ${CMAKE_CURRENT_SOURCE_DIR}/hinged.py "regression;fast")
# Spreader-beam loading (Hinged plate 'spreader [b]'): equal plate forces (or (1 - b) / b), the
# pivot's displacement prescribed; one crack localizes where equal plate displacements keep two;
# refusals; 2 ranks = 1 rank.
fracas_add_script_test(regression_four_point_bending_spreader ${CMAKE_CURRENT_SOURCE_DIR}/spreader.py "regression;fast")
# Nonlocal iterations (Quasi-static newton/Nonlocal iterations): the share from the step's own
# values until it converges; every step converged, the step error of the staggered share removed
# (coarse beam, m = 2, two steps), 2 ranks = 1 rank, a negative count refused.
fracas_add_script_test(regression_four_point_bending_nonlocal_iterations ${CMAKE_CURRENT_SOURCE_DIR}/nonlocal_iterations.py "regression;fast")
# Opening control with the IMPL-EX error control (session 11): the nonlocal beam's snap-back is
# followed (no 100 N one-step load drop, no falling dissipation) where displacement control
# crosses it in a few overshooting steps; the peak is the same.
fracas_add_script_test(regression_four_point_bending_error_control ${CMAKE_CURRENT_SOURCE_DIR}/error_control.py "regression;fast")
# Geometric imperfection (Scene/Four point bending/Imperfection depth fraction, session 12): the
# crack localizes at the bump on the coarse rescaled beam, away from it without; refusals.
fracas_add_script_test(regression_four_point_bending_imperfection ${CMAKE_CURRENT_SOURCE_DIR}/imperfection.py "regression;fast")
# Reuse factorization (Quasi-static newton/Reuse factorization, session 22): GMRES preconditioned
# by an earlier tangent's factors gives the direct answers with a fraction of the factorizations;
# 2 ranks = 1 rank; refused without the direct solver. Direct solver package = cholmod gives KLU's
# answers (also with the reuse on 2 ranks) and stops at once on a nonsymmetric tangent.
fracas_add_script_test(regression_four_point_bending_reuse_factorization ${CMAKE_CURRENT_SOURCE_DIR}/reuse_factorization.py "regression;fast")
# Regularization = staggered nonlocal strain (session 24, not in the seed): the medium beam to 0.5 mm
# reproduces the study's run (peak, dissipation), above the seed operator's peak, crack between the plates.
fracas_add_script_test(regression_four_point_bending_nonlocal_strain ${CMAKE_CURRENT_SOURCE_DIR}/nonlocal_strain.py "regression;fast")
