// Tangent stiffness of SolidProblem for implicit integrators (issue 5): the element loop of
// SolidProblem::internal_force() (small strain, source/fe/solid_problem.cc), extended by the
// element stiffness
//   K^e_{Ia,Jc} = sum_q  g_I,b  C_abcd  g_J,d  JxW_q        (C = d sigma / d eps of the material)
// plus the hourglass stiffness of one-point quadrature, assembled into a distributed Trilinos
// matrix with the kinematic constraints eliminated (homogeneous: the unknown is the Newton
// increment, the prescribed values are set into u by the integrator).
//
// Finite strain (issue 6, material->finite_strain(), the corotational decorator): the residual
// is the force of internal_force_finite_strain() (same per-cell pieces, finite_strain_inputs and
// add_finite_strain_force: f_I = int P grad_X N_I dV, P = J sigma F^-T), re-evaluated at every
// iterate from the committed state of the last converged step (u_old = u_n), and the tangent is
// its exact linearization in u_{n+1}. With dL = dF F^-1 = grad_x du,
//   dP F^T / J = d sigma + tr(dL) sigma - sigma dL^T
//              = [d sigma + tr(dL) sigma - sigma dL^T - dL sigma]  +  dL sigma,
// the first bracket is the material part (the Truesdell rate of the Kirchhoff stress over J,
// assembled on the current gradients, int grad_x N_I . A . grad_x N_J dv), the last term the
// geometric (initial-stress) stiffness delta_ac int grad_x N_I . sigma . grad_x N_J dv of
// include/fracas/fe/geometric_stiffness.h. d sigma / dF is corotational_stress_derivative()
// (include/fracas/material/corotational.h): the rotated base tangent plus the derivatives of
// the two polar rotations and of the mid-step B matrix, i.e. consistent with Box 2.1.
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/geometric_stiffness.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/material/corotational.h>

#include <algorithm>
#include <sstream>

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
    // Hinged plates: du_j = sum_k c_jk du_{M_k} (the increment of a slave follows its masters;
    // the mean is set into u by the integrator). A rank writes the rows of the masters of its
    // slaves.
    IndexSet writable(relevant_dofs);
    for (const auto &plate : hinged_plates)
      for (const auto &sl : plate.slaves)
        if (relevant_dofs.is_element(sl.global))
          {
            implicit_constraints.add_line(sl.global);
            for (const auto &[k, c] : sl.terms)
              {
                implicit_constraints.add_entry(sl.global, hinged_masters[k].first, c);
                writable.add_index(hinged_masters[k].first);
              }
          }
    implicit_constraints.close();

    TrilinosWrappers::SparsityPattern sp(owned_dofs, owned_dofs, writable, comm);
    DoFTools::make_sparsity_pattern(dof_handler, sp, implicit_constraints, false,
                                    Utilities::MPI::this_mpi_process(comm));
    sp.compress();
    K.reinit(sp);
  }

  template <int dim>
  void SolidProblem<dim>::add_finite_strain_stiffness(const CellCache &c, const unsigned int q,
                                                      const MaterialInputs<dim>  &in,
                                                      const MaterialOutputs<dim> &out,
                                                      FullMatrix<double>         &ke) const
  {
    const unsigned int   nd    = fe.n_dofs_per_cell();
    const Tensor<2, dim> F     = in.F[q];
    const Tensor<2, dim> Fi    = invert(F);
    const double         J     = determinant(F);
    const Tensor<2, dim> sigma = out.stress[q];
    // d sigma_ab / d F_cd of the corotational update (Box 2.1, consistent).
    const Tensor<4, dim> D = corotational_stress_derivative<dim>(
      in.F[q], in.F_mid[q], in.strain_increment[q], out.stress[q], out.tangent[q]);
    // Material part A_ab,cd = d tau_ab / dL_cd / J - (dL sigma + sigma dL^T)_ab on the current
    // configuration: dsigma / dL = dsigma / dF . F (dF = dL F).
    Tensor<4, dim> A;
    for (unsigned int a = 0; a < dim; ++a)
      for (unsigned int b = 0; b < dim; ++b)
        for (unsigned int cc = 0; cc < dim; ++cc)
          for (unsigned int d = 0; d < dim; ++d)
            {
              double s = 0;
              for (unsigned int e = 0; e < dim; ++e)
                s += D[a][b][cc][e] * F[d][e];
              s += (cc == d ? sigma[a][b] : 0.) - sigma[a][d] * (b == cc ? 1. : 0.) -
                   (a == cc ? sigma[d][b] : 0.);
              A[a][b][cc][d] = s;
            }
    // Current gradients grad_x N = F^-T grad_X N and volume dv = J dV.
    const double *g = &c.grad[q * n_v * dim];
    std::vector<Tensor<1, dim>> gX(n_v), gx(n_v);
    for (unsigned int v = 0; v < n_v; ++v)
      {
        for (unsigned int b = 0; b < dim; ++b)
          gX[v][b] = g[v * dim + b];
        gx[v] = transpose(Fi) * gX[v];
      }
    const double dv = J * c.JxW[q];
    for (unsigned int i = 0; i < nd; ++i)
      {
        const unsigned int vi = dof_vertex[i], a = dof_component[i];
        for (unsigned int j = 0; j < nd; ++j)
          {
            const unsigned int vj = dof_vertex[j], cc = dof_component[j];
            double             s  = 0;
            for (unsigned int b = 0; b < dim; ++b)
              for (unsigned int d = 0; d < dim; ++d)
                s += gx[vi][b] * A[a][b][cc][d] * gx[vj][d];
            ke(i, j) += s * dv;
          }
      }
    // Geometric (initial-stress) part, the dL sigma term.
    add_geometric_stiffness<dim>(gX, F, out.stress[q], c.JxW[q], dof_vertex, dof_component, ke);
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
    const bool  finite = material->finite_strain();
    std::string failure;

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
        if (finite)
          {
            // Finite strain: exactly the kinematics and force of internal_force_finite_strain().
            finite_strain_inputs(c, ul, uo, in);
            try
              {
                material->evaluate(in, out);
              }
            catch (const NumericalFailure &e)
              {
                std::ostringstream where;
                where << e.what() << " [cell centred at (" << c.center << ")]";
                failure = where.str();
                break;
              }
            std::fill(fl.begin(), fl.end(), 0.);
            if (K)
              ke = 0.;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                store_point_results(c, q, in, out, totals);
                add_finite_strain_force(c, q, in, out, fl);
                if (K)
                  add_finite_strain_stiffness(c, q, in, out, ke);
              }
          }
        else
          {
            small_strain_inputs(c, ul, uo, in); // small strain, exactly as internal_force()
            material->evaluate(in, out);
            std::fill(fl.begin(), fl.end(), 0.);
            if (K)
              ke = 0.;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                store_point_results(c, q, in, out, totals);
                add_small_strain_force(c, q, out, fl);
                if (K)
                  add_material_stiffness(c, q, out.tangent[q], 1.);
              }
          } // small strain; the geometric stiffness is in the finite-strain branch above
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
    throw_collective_failure(failure, time, time_step); // finite strain: an inverted point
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
