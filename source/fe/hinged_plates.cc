// Hinged rigid plates of SolidProblem (Boundary conditions/Hinged plate, issue 5), in the
// quasi-static Newton path: set-up of the multi-point constraints, their application to the
// iterate, the condensation of the slaves' residual onto the master, and the plate outputs
// (force, moment, rotation). Moved out of tangent_assembly.cc, which keeps the element tangent.
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fracas
{
  using namespace dealii;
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
