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
    // Hinged plates: du_j = s_j du_m (the increment of a slave follows its master; the mean is
    // set into u by the integrator). One rank: every index is owned and relevant.
    for (const auto &plate : hinged_plates)
      for (const auto &[j, s] : plate.slaves)
        {
          const auto dof = owned_dofs.nth_index_in_set(j);
          implicit_constraints.add_line(dof);
          implicit_constraints.add_entry(dof, owned_dofs.nth_index_in_set(plate.master), s);
        }
    implicit_constraints.close();

    TrilinosWrappers::SparsityPattern sp(owned_dofs, owned_dofs, relevant_dofs, comm);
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

  // ---- hinged plates (Boundary conditions/Hinged plate, issue 5) -----------------------------
  // A rigid plate on a hinge: the nodes of one connected piece of the boundary keep the plate's
  // component affine along the other axis, u(x) = a + b (x - x_c), a prescribed, b free. With
  // the master m (the node of the largest x - x_c) the constraint is u_j = s_j u_m + (1 - s_j) a,
  // s_j = (x_j - x_c) / (x_m - x_c): linear, so the Newton increment obeys du_j = s_j du_m
  // (implicit_constraints, setup_tangent) and the residual of the master is r_m + sum_j s_j r_j
  // (condense_hinged_plates), i.e. sum_j f_j (x_j - x_c) = 0 at equilibrium: no moment.
  template <int dim>
  void SolidProblem<dim>::setup_hinged_plates(
    std::vector<Constraint>                                     &table,
    std::map<std::string, std::map<unsigned int, unsigned int>> &reaction_dofs)
  {
    hinged_plates.clear();
    const std::string p = "Boundary conditions/Hinged plate";
    bool              any = false;
    for (const auto &bc : boundary_conditions)
      any = any || bc.type == BoundaryCondition::Type::hinged;
    if (!any)
      return;
    require(Utilities::MPI::n_mpi_processes(comm) == 1, p,
            "hinged plates run on one MPI rank only (the master node of a plate would have to be "
            "in the locally relevant set of every rank holding one of its nodes; not "
            "implemented): run without mpirun, or use Fixed / Prescribed displacement");
    require(dim == 2, p, "hinged plates are implemented in 2D only");
    std::map<unsigned int, int> used; // local dof -> plate (a node in two plates is refused)
    for (unsigned int b = 0; b < boundary_conditions.size(); ++b)
      {
        const BoundaryCondition &bc = boundary_conditions[b];
        if (bc.type != BoundaryCondition::Type::hinged)
          continue;
        unsigned int k = 0;
        while (!bc.components[k])
          ++k;
        const unsigned int axis = 1 - k;
        // Vertices of the boundary's faces, and union-find over the faces' vertex pairs.
        std::map<unsigned int, std::pair<Point<dim>, std::array<types::global_dof_index, dim>>> vtx;
        std::map<unsigned int, unsigned int> parent;
        const auto find = [&](unsigned int v) {
          while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
          return v;
        };
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == boundary_ids.at(bc.boundary))
                {
                  const auto face = cell->face(f);
                  for (unsigned int v = 0; v < face->n_vertices(); ++v)
                    {
                      const unsigned int id = face->vertex_index(v);
                      std::array<types::global_dof_index, dim> dofs;
                      for (unsigned int d = 0; d < dim; ++d)
                        dofs[d] = face->vertex_dof_index(v, d);
                      vtx[id] = {face->vertex(v), dofs};
                      if (parent.count(id) == 0)
                        parent[id] = id;
                    }
                  for (unsigned int v = 1; v < face->n_vertices(); ++v)
                    parent[find(face->vertex_index(v))] = find(face->vertex_index(0));
                }
        std::map<unsigned int, std::vector<unsigned int>> pieces;
        for (const auto &iv : vtx)
          pieces[find(iv.first)].push_back(iv.first);
        std::vector<HingedPlate> mine;
        for (const auto &piece : pieces)
          {
            HingedPlate plate;
            plate.bc        = int(b);
            plate.component = k;
            plate.axis      = axis;
            double lo = 1e300, hi = -1e300;
            for (const unsigned int id : piece.second)
              {
                lo = std::min(lo, vtx[id].first[axis]);
                hi = std::max(hi, vtx[id].first[axis]);
              }
            plate.x_c = 0.5 * (lo + hi);
            require(hi - lo > 0., p, "a piece of boundary '" + bc.boundary + "' has no extent along the plate");
            unsigned int m = piece.second[0], pin = piece.second[0];
            for (const unsigned int id : piece.second)
              {
                if (vtx[id].first[axis] > vtx[m].first[axis])
                  m = id;
                const double dp = std::abs(vtx[pin].first[axis] - plate.x_c),
                             di = std::abs(vtx[id].first[axis] - plate.x_c);
                if (di < dp - 1e-12 * (hi - lo) ||
                    (di < dp + 1e-12 * (hi - lo) && vtx[id].first[axis] < vtx[pin].first[axis]))
                  pin = id;
              }
            plate.x_master = vtx[m].first[axis];
            plate.master   = owned_dofs.index_within_set(vtx[m].second[k]);
            for (const unsigned int id : piece.second)
              {
                const unsigned int j = owned_dofs.index_within_set(vtx[id].second[k]);
                if (table[j].kind != DofKind::free)
                  throw InputError(p, "boundary '" + bc.boundary + "' shares a node with boundary '" +
                                        boundary_conditions[table[j].bc].boundary +
                                        "', which constrains the same component");
                require(used.count(j) == 0, p,
                        "boundary '" + bc.boundary + "' shares a node with another hinged plate");
                used[j] = int(hinged_plates.size() + mine.size());
                const double d = vtx[id].first[axis] - plate.x_c;
                plate.nodes.emplace_back(j, d);
                if (id != m)
                  plate.slaves.emplace_back(j, d / (plate.x_master - plate.x_c));
                reaction_dofs[bc.boundary][j] = k;
              }
            if (bc.pin_component >= 0)
              {
                const unsigned int j = owned_dofs.index_within_set(vtx[pin].second[bc.pin_component]);
                if (table[j].kind != DofKind::free && table[j].kind != DofKind::zero)
                  throw InputError(p, "the pin of boundary '" + bc.boundary +
                                        "' is at a node where boundary '" +
                                        boundary_conditions[table[j].bc].boundary +
                                        "' prescribes a value");
                if (table[j].kind == DofKind::free)
                  table[j] = Constraint{j, DofKind::zero, 0., int(b)};
                reaction_dofs[bc.boundary][j] = bc.pin_component;
              }
            mine.push_back(std::move(plate));
          }
        std::sort(mine.begin(), mine.end(),
                  [](const HingedPlate &a, const HingedPlate &c) { return a.x_c < c.x_c; });
        std::string name = bc.boundary;
        for (auto &ch : name)
          if (ch == ' ')
            ch = '_';
        for (unsigned int i = 0; i < mine.size(); ++i)
          {
            mine[i].name = mine.size() == 1 ? name : name + "_" + std::to_string(i + 1);
            hinged_plates.push_back(std::move(mine[i]));
          }
      }
  }

  template <int dim>
  void SolidProblem<dim>::apply_hinged_plates(
    VectorType &u, const std::function<double(const BoundaryCondition &)> &factor) const
  {
    double *x = u.begin();
    for (const auto &plate : hinged_plates)
      {
        const BoundaryCondition &bc = boundary_conditions[plate.bc];
        const double             a  = bc.value[plate.component] * factor(bc);
        const double             um = x[plate.master];
        for (const auto &[j, s] : plate.slaves)
          x[j] = s * um + (1. - s) * a;
      }
  }

  template <int dim>
  void SolidProblem<dim>::condense_hinged_plates(VectorType &r) const
  {
    double *x = r.begin();
    for (const auto &plate : hinged_plates)
      for (const auto &[j, s] : plate.slaves)
        {
          x[plate.master] += s * x[j];
          x[j] = 0.;
        }
  }

  template <int dim>
  double SolidProblem<dim>::hinged_plate_force_squares(const VectorType &f) const
  {
    double       sum = 0.;
    const double *x  = f.begin();
    for (const auto &plate : hinged_plates)
      for (const auto &jd : plate.nodes)
        sum += x[jd.first] * x[jd.first];
    return Utilities::MPI::sum(sum, comm);
  }

  template <int dim>
  std::vector<std::string> SolidProblem<dim>::hinged_plate_columns() const
  {
    std::vector<std::string> c;
    for (const auto &plate : hinged_plates)
      {
        c.push_back("hinge_" + plate.name + "_rotation");
        c.push_back("hinge_" + plate.name + "_moment");
      }
    return c;
  }

  template <int dim>
  std::vector<double> SolidProblem<dim>::hinged_plate_values(const VectorType &u,
                                                             const VectorType &r) const
  {
    std::vector<double> v;
    const double       *pu = u.begin(), *pr = r.begin();
    for (const auto &plate : hinged_plates)
      {
        // Rotation: least-squares slope of u_j over x_j - x_c (exact: u is affine on the plate).
        double n = 0, sd = 0, su = 0, sdd = 0, sdu = 0, moment = 0;
        for (const auto &[j, d] : plate.nodes)
          {
            n += 1;
            sd += d;
            su += pu[j];
            sdd += d * d;
            sdu += d * pu[j];
            moment += pr[j] * d;
          }
        v.push_back((n * sdu - sd * su) / (n * sdd - sd * sd));
        v.push_back(moment);
      }
    return v;
  }

  template void SolidProblem<2>::setup_tangent(TrilinosWrappers::SparseMatrix &);
  template void SolidProblem<3>::setup_tangent(TrilinosWrappers::SparseMatrix &);
  template ForceTotals SolidProblem<2>::assemble_implicit(const VectorType &, const VectorType &, VectorType &,
                                                          TrilinosWrappers::SparseMatrix *, double, double, double);
  template ForceTotals SolidProblem<3>::assemble_implicit(const VectorType &, const VectorType &, VectorType &,
                                                          TrilinosWrappers::SparseMatrix *, double, double, double);
#define FRACAS_HINGED_INSTANTIATE(D)                                                           \
  template void SolidProblem<D>::setup_hinged_plates(                                          \
    std::vector<Constraint> &, std::map<std::string, std::map<unsigned int, unsigned int>> &); \
  template void SolidProblem<D>::apply_hinged_plates(                                          \
    VectorType &, const std::function<double(const BoundaryCondition &)> &) const;            \
  template void   SolidProblem<D>::condense_hinged_plates(VectorType &) const;                \
  template double SolidProblem<D>::hinged_plate_force_squares(const VectorType &) const;      \
  template std::vector<std::string> SolidProblem<D>::hinged_plate_columns() const;            \
  template std::vector<double>      SolidProblem<D>::hinged_plate_values(const VectorType &,  \
                                                                    const VectorType &) const;
  FRACAS_HINGED_INSTANTIATE(2)
  FRACAS_HINGED_INSTANTIATE(3)
#undef FRACAS_HINGED_INSTANTIATE
} // namespace fracas
