// SolidProblem::internal_force_finite_strain: the corotational (finite-strain) internal force
// of seed Box 2.1, in its own file beside the small-strain internal_force() of solid_problem.cc
// and the implicit assembly of tangent_assembly.cc; the three share the cell-loop pieces
// declared in solid_problem.h (small_strain_inputs, store_point_results, add_hourglass_force).
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/fe/staggered_nonlocal.h>

#include <cmath>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  // ---- finite strain (issue 6, seed Box 2.1) ------------------------------------------------
  // Same cell loop as internal_force(), but: F_{n+1} = I + grad_X u_{n+1} and F_{n+1/2} =
  // I + grad_X (u_n + u_{n+1}) / 2 at each point (step 1); the strain increment from the B
  // matrix of the mid-step configuration, sym(grad_X (u_{n+1} - u_n) F_{n+1/2}^-1) (step 3);
  // and the internal force on the current configuration, f_I = int sigma grad_x N_I dv
  // = int J sigma F^-T grad_X N_I dV (first Piola-Kirchhoff stress on the reference cell).
  // Hourglass forces as in small strain: the Flanagan-Belytschko vectors are orthogonal to
  // every linear field, rigid rotations included, so a rotating cell gets none.
  // An inverted or nearly singular point (polar_decomposition) stops the run on every rank
  // with NumericalFailure naming the cell.
  template <int dim>
  ForceTotals SolidProblem<dim>::internal_force_finite_strain(const VectorType &u,
                                                              const VectorType &u_old, VectorType &f,
                                                              const double time,
                                                              const double time_step)
  {
    if (nonlocal) // staggered nonlocal pre-pass, timed as in internal_force()
      {
        dealii::TimerOutput::Scope t(timer, "nonlocal pre-pass");
        nonlocal->update();
      }
    ForceTotals                              totals;
    const unsigned int                       nd = fe.n_dofs_per_cell();
    static thread_local MaterialInputs<dim>  in;
    static thread_local MaterialOutputs<dim> out;
    in.resize(n_q);
    out.resize(n_q);
    in.time         = time;
    in.time_step    = time_step;
    in.need_tangent = false;
    std::vector<double> ul(nd), uo(nd), fl(nd);
    std::string         failure;
    f = 0.;
    for (CellCache &c : cells)
      {
        if (c.eroded)
          {
            totals.dissipated_energy += c.eroded_energy;
            continue;
          }
        for (unsigned int i = 0; i < nd; ++i)
          {
            ul[i] = u(c.dofs[i]);
            uo[i] = u_old(c.dofs[i]);
          }
        in.element_size = c.element_size;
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
        for (unsigned int q = 0; q < n_q; ++q)
          {
            store_point_results(c, q, in, out, totals);
            add_finite_strain_force(c, q, in, out, fl);
          }
        totals.qp_updates += n_q;
        if (one_point)
          add_hourglass_force(c, ul, fl, totals);
        f.add(c.dofs, fl);
      }
    throw_collective_failure(failure, time, time_step);
    f.compress(VectorOperation::add);
    totals.stored_energy += totals.hourglass_energy;
    return totals;
  }

  // ---- pieces shared with assemble_implicit() (source/fe/tangent_assembly.cc) ---------------
  template <int dim>
  void SolidProblem<dim>::finite_strain_inputs(const CellCache &c, const std::vector<double> &ul,
                                               const std::vector<double> &uo,
                                               MaterialInputs<dim> &in) const
  {
    const unsigned int nd = fe.n_dofs_per_cell();
    for (unsigned int q = 0; q < n_q; ++q)
      {
        Tensor<2, dim> H1, H0; // grad_X u at n+1 and n
        const double  *g = &c.grad[q * n_v * dim];
        for (unsigned int i = 0; i < nd; ++i)
          for (unsigned int b = 0; b < dim; ++b)
            {
              H1[dof_component[i]][b] += ul[i] * g[dof_vertex[i] * dim + b];
              H0[dof_component[i]][b] += uo[i] * g[dof_vertex[i] * dim + b];
            }
        const Tensor<2, dim> I     = unit_symmetric_tensor<dim>();
        in.F[q]                    = I + H1;
        in.F_mid[q]                = I + 0.5 * (H0 + H1);
        const double J_mid         = determinant(in.F_mid[q]);
        in.strain_increment[q]     = symmetrize(Tensor<2, dim>(
          (H1 - H0) * (std::abs(J_mid) > 0 ? invert(in.F_mid[q]) : I))); // J_mid = 0 fails later
        in.strain[q]               = symmetrize(H1); // small-strain measure (output only)
        in.position[q]             = c.center;
        QuadraturePointState<dim> *p = c.points[q];
        in.committed[q] = make_array_view(std::as_const(p->committed));
        in.state[q]     = make_array_view(p->state);
      }
  }

  template <int dim>
  void SolidProblem<dim>::add_finite_strain_force(const CellCache &c, const unsigned int q,
                                                  const MaterialInputs<dim>  &in,
                                                  const MaterialOutputs<dim> &out,
                                                  std::vector<double>        &fl) const
  {
    const unsigned int   nd = fe.n_dofs_per_cell();
    const Tensor<2, dim> P =
      determinant(in.F[q]) * Tensor<2, dim>(out.stress[q]) * transpose(invert(in.F[q]));
    const double *g = &c.grad[q * n_v * dim];
    for (unsigned int i = 0; i < nd; ++i)
      {
        const unsigned int v = dof_vertex[i], a = dof_component[i];
        double             s = 0;
        for (unsigned int b = 0; b < dim; ++b)
          s += P[a][b] * g[v * dim + b];
        fl[i] += s * c.JxW[q];
      }
  }

  template <int dim>
  void SolidProblem<dim>::throw_collective_failure(std::string failure, const double time,
                                                   const double time_step) const
  {
    // Collective: every rank stops, with the message of the lowest failing rank.
    const int rank  = Utilities::MPI::this_mpi_process(comm);
    const int first = Utilities::MPI::min(failure.empty() ? 1 << 30 : rank, comm);
    if (first != 1 << 30)
      {
        unsigned int length = failure.size();
        MPI_Bcast(&length, 1, MPI_UNSIGNED, first, comm);
        failure.resize(length);
        MPI_Bcast(failure.data(), length, MPI_CHAR, first, comm);
        const unsigned long step = time_step > 0. ? std::lround(time / time_step) : 0;
        throw NumericalFailure(failure, step, time);
      }
  }


  template ForceTotals SolidProblem<2>::internal_force_finite_strain(const VectorType &, const VectorType &,
                                                                     VectorType &, double, double);
  template ForceTotals SolidProblem<3>::internal_force_finite_strain(const VectorType &, const VectorType &,
                                                                     VectorType &, double, double);
  template void SolidProblem<2>::finite_strain_inputs(const CellCache &, const std::vector<double> &,
                                                      const std::vector<double> &, MaterialInputs<2> &) const;
  template void SolidProblem<3>::finite_strain_inputs(const CellCache &, const std::vector<double> &,
                                                      const std::vector<double> &, MaterialInputs<3> &) const;
  template void SolidProblem<2>::add_finite_strain_force(const CellCache &, unsigned int, const MaterialInputs<2> &,
                                                         const MaterialOutputs<2> &, std::vector<double> &) const;
  template void SolidProblem<3>::add_finite_strain_force(const CellCache &, unsigned int, const MaterialInputs<3> &,
                                                         const MaterialOutputs<3> &, std::vector<double> &) const;
  template void SolidProblem<2>::throw_collective_failure(std::string, double, double) const;
  template void SolidProblem<3>::throw_collective_failure(std::string, double, double) const;
} // namespace fracas
