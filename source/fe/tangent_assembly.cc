// Tangent stiffness of SolidProblem for implicit integrators (issue 5): the element loop of
// SolidProblem::internal_force() (small strain, source/fe/solid_problem.cc), extended by the
// element stiffness
//   K^e_{Ia,Jc} = sum_q  g_I,b  C_abcd  g_J,d  JxW_q        (C = d sigma / d eps of the material)
// plus the hourglass stiffness of one-point quadrature, assembled into a distributed Trilinos
// matrix with the kinematic constraints eliminated (homogeneous: the unknown is the Newton
// increment, the prescribed values are set into u by the integrator).
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <fracas/fe/solid_problem.h>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  void SolidProblem<dim>::setup_tangent(TrilinosWrappers::SparseMatrix &K)
  {
    // Every constrained dof of the owned list, made known to the ranks that see it as a ghost:
    // a flag vector, ghosted.
    VectorType flag(owned_dofs, comm);
    for (const auto &c : kinematic)
      flag[owned_dofs.nth_index_in_set(c.local)] = 1.;
    flag.compress(VectorOperation::insert);
    VectorType flag_g(owned_dofs, relevant_dofs, comm);
    flag_g = flag;
    implicit_constraints.clear();
    implicit_constraints.reinit(relevant_dofs);
    for (const auto dof : relevant_dofs)
      if (flag_g(dof) != 0.)
        implicit_constraints.add_line(dof);
    implicit_constraints.close();

    TrilinosWrappers::SparsityPattern sp(owned_dofs, owned_dofs, relevant_dofs, comm);
    DoFTools::make_sparsity_pattern(dof_handler, sp, implicit_constraints, false,
                                    Utilities::MPI::this_mpi_process(comm));
    sp.compress();
    K.reinit(sp);
  }

  template <int dim>
  ForceTotals SolidProblem<dim>::assemble_implicit(const VectorType &u, const VectorType &u_old,
                                                   VectorType &f, TrilinosWrappers::SparseMatrix *K,
                                                   const double time, const double time_step,
                                                   const double eroded_stiffness)
  {
    ForceTotals                totals;
    const unsigned int         nd = fe.n_dofs_per_cell();
    MaterialInputs<dim>        in(n_q);
    MaterialOutputs<dim>       out(n_q);
    in.time         = time;
    in.time_step    = time_step;
    in.need_tangent = (K != nullptr);
    std::vector<double> ul(nd), uo(nd), fl(nd);
    FullMatrix<double>  ke(nd, nd);
    const auto          C0 = material->elastic_stiffness();
    f                      = 0.;
    if (K)
      *K = 0.;

    // K^e += sum_q g_I,b C_abcd g_J,d JxW_q for one point's tangent C.
    const auto add_material_stiffness = [&](const CellCache &c, const unsigned int q,
                                            const SymmetricTensor<4, dim> &C, const double factor) {
      const double *g = &c.grad[q * n_v * dim];
      for (unsigned int i = 0; i < nd; ++i)
        {
          const unsigned int vi = dof_vertex[i], a = dof_component[i];
          for (unsigned int j = 0; j < nd; ++j)
            {
              const unsigned int vj = dof_vertex[j], cc = dof_component[j];
              double             s  = 0;
              for (unsigned int b = 0; b < dim; ++b)
                for (unsigned int d = 0; d < dim; ++d)
                  s += g[vi * dim + b] * C[a][b][cc][d] * g[vj * dim + d];
              ke(i, j) += factor * s * c.JxW[q];
            }
        }
    };
    // One-point quadrature: the hourglass springs k gamma_aI gamma_aJ per component.
    const auto add_hourglass_stiffness = [&](const CellCache &c, const double factor) {
      const unsigned int nm = c.gamma.size() / n_v;
      for (unsigned int al = 0; al < nm; ++al)
        for (unsigned int i = 0; i < nd; ++i)
          for (unsigned int j = 0; j < nd; ++j)
            if (dof_component[i] == dof_component[j])
              ke(i, j) += factor * c.hourglass_stiffness * c.gamma[al * n_v + dof_vertex[i]] *
                          c.gamma[al * n_v + dof_vertex[j]];
    };

    for (CellCache &c : cells)
      {
        if (c.eroded) // eroded: no force; a tiny elastic stiffness keeps K regular
          {
            totals.dissipated_energy += c.eroded_energy;
            if (K && eroded_stiffness > 0.)
              {
                ke = 0.;
                for (unsigned int q = 0; q < n_q; ++q)
                  add_material_stiffness(c, q, C0, eroded_stiffness);
                if (one_point)
                  add_hourglass_stiffness(c, eroded_stiffness);
                implicit_constraints.distribute_local_to_global(ke, c.dofs, *K);
              }
            continue;
          }
        for (unsigned int i = 0; i < nd; ++i)
          {
            ul[i] = u(c.dofs[i]);
            uo[i] = u_old(c.dofs[i]);
          }
        in.element_size = c.element_size;
        small_strain_inputs(c, ul, uo, in); // small strain, exactly as internal_force()
        material->evaluate(in, out);
        std::fill(fl.begin(), fl.end(), 0.);
        if (K)
          ke = 0.;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            store_point_results(c, q, in, out, totals);
            const double *g = &c.grad[q * n_v * dim];
            for (unsigned int i = 0; i < nd; ++i)
              {
                const unsigned int v = dof_vertex[i], a = dof_component[i];
                double             s = 0;
                for (unsigned int b = 0; b < dim; ++b)
                  s += out.stress[q][a][b] * g[v * dim + b];
                fl[i] += s * c.JxW[q];
              }
            if (K)
              add_material_stiffness(c, q, out.tangent[q], 1.);
            // GEOMETRIC STIFFNESS (finite-strain / corotational kinematics, lead): when
            // internal_force() gains its finite-strain path, add here the initial-stress term
            //   K_geo(Ia,Jc) = delta_ac sum_q g_I,b sigma_bd g_J,d JxW_q
            // and build eps from the same kinematics as internal_force().
          }
        totals.qp_updates += n_q;
        if (one_point)
          {
            add_hourglass_force(c, ul, fl, totals);
            if (K)
              add_hourglass_stiffness(c, 1.);
          }
        f.add(c.dofs, fl);
        if (K)
          implicit_constraints.distribute_local_to_global(ke, c.dofs, *K);
      }
    f.compress(VectorOperation::add);
    if (K)
      K->compress(VectorOperation::add);
    totals.stored_energy += totals.hourglass_energy;
    return totals;
  }

  template void SolidProblem<2>::setup_tangent(TrilinosWrappers::SparseMatrix &);
  template void SolidProblem<3>::setup_tangent(TrilinosWrappers::SparseMatrix &);
  template ForceTotals SolidProblem<2>::assemble_implicit(const VectorType &, const VectorType &, VectorType &,
                                                          TrilinosWrappers::SparseMatrix *, double, double, double);
  template ForceTotals SolidProblem<3>::assemble_implicit(const VectorType &, const VectorType &, VectorType &,
                                                          TrilinosWrappers::SparseMatrix *, double, double, double);
} // namespace fracas
