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
#include <set>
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
  // Several MPI ranks: every rank gathers the faces of the hinged boundaries from all ranks
  // (global dof indices, node coordinates and the kinematic kind of each component), so every
  // rank builds the same plates; the master is chosen by geometry, so the plates do not depend
  // on the dof numbering (one rank and two give the same constraints). The operations on the
  // vectors below reduce each plate's master value and slave sums over the ranks.
  template <int dim>
  void SolidProblem<dim>::setup_hinged_plates(
    std::vector<Constraint>                                     &table,
    std::map<std::string, std::map<unsigned int, unsigned int>> &reaction_dofs)
  {
    hinged_plates.clear();
    hinged_masters.clear();
    const std::string p = "Boundary conditions/Hinged plate";
    bool              any = false;
    for (const auto &bc : boundary_conditions)
      any = any || bc.type == BoundaryCondition::Type::hinged;
    if (!any)
      return;
    require(dim == 2, p, "hinged plates are implemented in 2D only");

    // The kind and boundary condition of every relevant dof (ghosted from the owners' tables).
    VectorType kind(owned_dofs, comm), which(owned_dofs, comm);
    for (unsigned int j = 0; j < table.size(); ++j)
      {
        kind[owned_dofs.nth_index_in_set(j)]  = double(static_cast<int>(table[j].kind));
        which[owned_dofs.nth_index_in_set(j)] = double(table[j].bc);
      }
    kind.compress(VectorOperation::insert);
    which.compress(VectorOperation::insert);
    VectorType kind_g(owned_dofs, relevant_dofs, comm), which_g(owned_dofs, relevant_dofs, comm);
    kind_g  = kind;
    which_g = which;

    struct Node
    {
      Point<dim>                               x;
      std::array<types::global_dof_index, dim> dofs;
      std::array<int, dim>                     kind, bc;
    };
    // A node's key: its component-0 dof (global, unique per node).
    std::map<types::global_dof_index, DofKind> kind_now; // kinds changed here (pins)
    std::map<types::global_dof_index, int>     bc_now;
    std::set<types::global_dof_index>          used;     // dofs of the plates made so far
    for (unsigned int b = 0; b < boundary_conditions.size(); ++b)
      {
        const BoundaryCondition &bc = boundary_conditions[b];
        if (bc.type != BoundaryCondition::Type::hinged)
          continue;
        unsigned int k = 0;
        while (!bc.components[k])
          ++k;
        const unsigned int axis = 1 - k;
        // This rank's boundary faces: per face, n_vertices, then per vertex its dofs, its
        // coordinates, the kinds and the boundary conditions of its components.
        std::vector<double> mine_faces;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == boundary_ids.at(bc.boundary))
                {
                  const auto face = cell->face(f);
                  mine_faces.push_back(face->n_vertices());
                  for (unsigned int v = 0; v < face->n_vertices(); ++v)
                    {
                      for (unsigned int d = 0; d < dim; ++d)
                        mine_faces.push_back(double(face->vertex_dof_index(v, d)));
                      for (unsigned int d = 0; d < dim; ++d)
                        mine_faces.push_back(face->vertex(v)[d]);
                      for (unsigned int d = 0; d < dim; ++d)
                        mine_faces.push_back(kind_g(face->vertex_dof_index(v, d)));
                      for (unsigned int d = 0; d < dim; ++d)
                        mine_faces.push_back(which_g(face->vertex_dof_index(v, d)));
                    }
                }
        const auto all_faces = Utilities::MPI::all_gather(comm, mine_faces);

        // Nodes and union-find over the faces' vertex pairs, the same on every rank.
        std::map<types::global_dof_index, Node>                    vtx;
        std::map<types::global_dof_index, types::global_dof_index> parent;
        const auto find = [&](types::global_dof_index v) {
          while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
          return v;
        };
        for (const auto &faces : all_faces)
          for (std::size_t i = 0; i < faces.size();)
            {
              const unsigned int              nv = static_cast<unsigned int>(faces[i++]);
              std::vector<types::global_dof_index> keys;
              for (unsigned int v = 0; v < nv; ++v)
                {
                  Node n;
                  for (unsigned int d = 0; d < dim; ++d)
                    n.dofs[d] = static_cast<types::global_dof_index>(faces[i++]);
                  for (unsigned int d = 0; d < dim; ++d)
                    n.x[d] = faces[i++];
                  for (unsigned int d = 0; d < dim; ++d)
                    n.kind[d] = static_cast<int>(faces[i++]);
                  for (unsigned int d = 0; d < dim; ++d)
                    n.bc[d] = static_cast<int>(faces[i++]);
                  vtx[n.dofs[0]] = n;
                  if (parent.count(n.dofs[0]) == 0)
                    parent[n.dofs[0]] = n.dofs[0];
                  keys.push_back(n.dofs[0]);
                }
              for (unsigned int v = 1; v < nv; ++v)
                parent[find(keys[v])] = find(keys[0]);
            }
        const auto kind_of = [&](const types::global_dof_index g, const DofKind k0, const int b0) {
          const auto it = kind_now.find(g);
          return it != kind_now.end() ? std::make_pair(it->second, bc_now.at(g)) :
                                        std::make_pair(k0, b0);
        };
        std::map<types::global_dof_index, std::vector<types::global_dof_index>> pieces;
        for (const auto &iv : vtx)
          pieces[find(iv.first)].push_back(iv.first);
        // Per plate: its +x and -x nodes, its extent, and (dof, position) of all its nodes.
        struct PlateNodes
        {
          types::global_dof_index                                    m = 0, l = 0;
          double                                                     lo = 0., hi = 0.;
          std::vector<std::pair<types::global_dof_index, double>>    all;
        };
        std::vector<HingedPlate> mine;
        std::vector<PlateNodes>  geometry;
        for (const auto &piece : pieces)
          {
            HingedPlate plate;
            plate.bc        = int(b);
            plate.component = k;
            plate.axis      = axis;
            double lo = 1e300, hi = -1e300;
            for (const auto id : piece.second)
              {
                lo = std::min(lo, vtx[id].x[axis]);
                hi = std::max(hi, vtx[id].x[axis]);
              }
            plate.x_c = 0.5 * (lo + hi);
            require(hi - lo > 0., p, "a piece of boundary '" + bc.boundary + "' has no extent along the plate");
            auto m = piece.second[0], pin = piece.second[0];
            for (const auto id : piece.second)
              {
                if (vtx[id].x[axis] > vtx[m].x[axis])
                  m = id;
                const double dp = std::abs(vtx[pin].x[axis] - plate.x_c),
                             di = std::abs(vtx[id].x[axis] - plate.x_c);
                if (di < dp - 1e-12 * (hi - lo) ||
                    (di < dp + 1e-12 * (hi - lo) && vtx[id].x[axis] < vtx[pin].x[axis]))
                  pin = id;
              }
            // The plate's nodes (every rank), its +x node m and its -x node l; the slaves are
            // made below, once it is known whether the plate hangs from a spreader.
            auto l = piece.second[0];
            for (const auto id : piece.second)
              if (vtx[id].x[axis] < vtx[l].x[axis])
                l = id;
            PlateNodes pn;
            pn.m = vtx[m].dofs[k];
            pn.l = vtx[l].dofs[k];
            pn.lo = lo;
            pn.hi = hi;
            for (const auto id : piece.second)
              {
                const Node &n          = vtx[id];
                const auto  g          = n.dofs[k];
                const auto [kd, kb]    = kind_of(g, static_cast<DofKind>(n.kind[k]), n.bc[k]);
                if (kd != DofKind::free)
                  throw InputError(p, "boundary '" + bc.boundary + "' shares a node with boundary '" +
                                        boundary_conditions[kb].boundary +
                                        "', which constrains the same component");
                require(used.count(g) == 0, p,
                        "boundary '" + bc.boundary + "' shares a node with another hinged plate");
                used.insert(g);
                pn.all.emplace_back(g, n.x[axis]);
                if (!owned_dofs.is_element(g))
                  continue;
                const unsigned int j = owned_dofs.index_within_set(g);
                plate.nodes.emplace_back(j, n.x[axis] - plate.x_c);
                reaction_dofs[bc.boundary][j] = k;
              }
            geometry.push_back(std::move(pn));
            if (bc.pin_component >= 0)
              {
                const Node &n       = vtx[pin];
                const auto  g       = n.dofs[bc.pin_component];
                const auto [kd, kb] = kind_of(g, static_cast<DofKind>(n.kind[bc.pin_component]),
                                              n.bc[bc.pin_component]);
                if (kd != DofKind::free && kd != DofKind::zero)
                  throw InputError(p, "the pin of boundary '" + bc.boundary +
                                        "' is at a node where boundary '" +
                                        boundary_conditions[kb].boundary + "' prescribes a value");
                if (kd == DofKind::free)
                  {
                    kind_now[g] = DofKind::zero;
                    bc_now[g]   = int(b);
                    if (owned_dofs.is_element(g))
                      {
                        const unsigned int j = owned_dofs.index_within_set(g);
                        table[j]             = Constraint{j, DofKind::zero, 0., int(b)};
                      }
                  }
                if (owned_dofs.is_element(g))
                  reaction_dofs[bc.boundary][owned_dofs.index_within_set(g)] = bc.pin_component;
              }
            mine.push_back(std::move(plate));
          }
        std::vector<unsigned int> order(mine.size());
        for (unsigned int i = 0; i < order.size(); ++i)
          order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](const unsigned int a, const unsigned int c) { return mine[a].x_c < mine[c].x_c; });
        require(!bc.spreader || mine.size() == 2, p,
                "'spreader' needs a boundary of exactly two pieces (plates); '" + bc.boundary +
                  "' has " + std::to_string(mine.size()));
        const auto master = [&](const types::global_dof_index g) {
          hinged_masters.emplace_back(g, owned_dofs.is_element(g) ? int(owned_dofs.index_within_set(g)) : -1);
          return static_cast<unsigned int>(hinged_masters.size() - 1);
        };
        const auto slave = [&](HingedPlate &plate, const types::global_dof_index g,
                               std::vector<std::pair<unsigned int, double>> terms, const double mean) {
          typename HingedPlate::Slave sl;
          sl.global = g;
          sl.local  = owned_dofs.is_element(g) ? int(owned_dofs.index_within_set(g)) : -1;
          sl.terms  = std::move(terms);
          sl.mean   = mean;
          plate.slaves.push_back(std::move(sl));
        };
        if (!bc.spreader)
          for (const unsigned int i : order)
            {
              // u_j = s_j u_m + (1 - s_j) a, s_j = (x_j - x_c) / (x_m - x_c).
              const PlateNodes &pn = geometry[i];
              const unsigned int M = master(pn.m);
              for (const auto &[g, x] : pn.all)
                if (g != pn.m)
                  {
                    const double s = (x - mine[i].x_c) / (pn.hi - mine[i].x_c);
                    slave(mine[i], g, {{M, s}}, 1. - s);
                  }
            }
        else
          {
            // Spreader, pivot fraction b: (1 - b) a_1 + b a_2 = a. Plate 2 is affine between its
            // end nodes q (-x) and m2 (+x), so a_2 = (u_q + u_m2) / 2; plate 1 follows its +x node
            // m1 and a_1 = (a - b a_2) / (1 - b):
            // u_j = s_j u_m1 + (1 - s_j) (a - b u_q / 2 - b u_m2 / 2) / (1 - b).
            HingedPlate &p1 = mine[order[0]], &p2 = mine[order[1]];
            const PlateNodes &g1 = geometry[order[0]], &g2 = geometry[order[1]];
            const unsigned int M1 = master(g1.m), Q = master(g2.l), M2 = master(g2.m);
            const double       beta = bc.spreader_pivot, c = 1. / (1. - beta);
            for (const auto &[g, x] : g2.all)
              if (g != g2.l && g != g2.m)
                {
                  const double t = (x - g2.lo) / (g2.hi - g2.lo);
                  slave(p2, g, {{Q, 1. - t}, {M2, t}}, 0.);
                }
            for (const auto &[g, x] : g1.all)
              if (g != g1.m)
                {
                  const double s = (x - p1.x_c) / (g1.hi - p1.x_c), w = (1. - s) * c;
                  slave(p1, g, {{M1, s}, {Q, -0.5 * beta * w}, {M2, -0.5 * beta * w}}, w);
                }
            p1.spreader = p2.spreader = true;
          }
        std::vector<HingedPlate> sorted;
        for (const unsigned int i : order)
          sorted.push_back(std::move(mine[i]));
        mine = std::move(sorted);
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
  std::vector<double> SolidProblem<dim>::hinged_plate_masters(const VectorType &u) const
  {
    if (hinged_masters.empty()) // the same on every rank
      return {};
    std::vector<double> m(hinged_masters.size(), 0.);
    for (unsigned int i = 0; i < hinged_masters.size(); ++i)
      if (hinged_masters[i].second >= 0)
        m[i] = u.begin()[hinged_masters[i].second];
    std::vector<double> all(m.size());
    Utilities::MPI::sum(m, comm, all); // one owner per master
    return all;
  }

  template <int dim>
  void SolidProblem<dim>::apply_hinged_plates(
    VectorType &u, const std::function<double(const BoundaryCondition &)> &factor) const
  {
    if (hinged_plates.empty())
      return;
    const auto masters = hinged_plate_masters(u);
    double    *x       = u.begin();
    for (const auto &plate : hinged_plates)
      {
        const BoundaryCondition &bc = boundary_conditions[plate.bc];
        const double             a  = bc.value[plate.component] * factor(bc);
        for (const auto &sl : plate.slaves)
          if (sl.local >= 0)
            {
              double v = 0.;
              for (const auto &[k, c] : sl.terms)
                v += c * masters[k];
              x[sl.local] = v + sl.mean * a;
            }
      }
  }

  template <int dim>
  void SolidProblem<dim>::condense_hinged_plates(VectorType &r) const
  {
    if (hinged_plates.empty())
      return;
    std::vector<double> sums(hinged_masters.size(), 0.);
    double             *x = r.begin();
    for (const auto &plate : hinged_plates)
      for (const auto &sl : plate.slaves)
        if (sl.local >= 0)
          {
            for (const auto &[k, c] : sl.terms)
              sums[k] += c * x[sl.local];
            x[sl.local] = 0.;
          }
    std::vector<double> all(sums.size());
    Utilities::MPI::sum(sums, comm, all);
    for (unsigned int k = 0; k < hinged_masters.size(); ++k)
      if (hinged_masters[k].second >= 0)
        x[hinged_masters[k].second] += all[k];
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
        if (plate.spreader)
          {
            c.push_back("hinge_" + plate.name + "_force");
            c.push_back("hinge_" + plate.name + "_displacement");
          }
      }
    return c;
  }

  template <int dim>
  std::vector<double> SolidProblem<dim>::hinged_plate_values(const VectorType &u,
                                                             const VectorType &r) const
  {
    // Per plate the sums n, sum d, sum u, sum d^2, sum d u, the moment sum r d and the force
    // sum r, over the owned nodes, then over the ranks.
    if (hinged_plates.empty())
      return {};
    std::vector<double> sums(7 * hinged_plates.size(), 0.);
    const double       *pu = u.begin(), *pr = r.begin();
    for (unsigned int i = 0; i < hinged_plates.size(); ++i)
      for (const auto &[j, d] : hinged_plates[i].nodes)
        {
          double *s = &sums[7 * i];
          s[0] += 1;
          s[1] += d;
          s[2] += pu[j];
          s[3] += d * d;
          s[4] += d * pu[j];
          s[5] += pr[j] * d;
          s[6] += pr[j];
        }
    std::vector<double> all(sums.size());
    Utilities::MPI::sum(sums, comm, all);
    std::vector<double> v;
    for (unsigned int i = 0; i < hinged_plates.size(); ++i)
      {
        // Rotation: least-squares slope of u_j over x_j - x_c (exact: u is affine on the plate).
        const double *s = &all[7 * i];
        const double b = (s[0] * s[4] - s[1] * s[2]) / (s[0] * s[3] - s[1] * s[1]);
        v.push_back(b);
        v.push_back(s[5]);
        if (hinged_plates[i].spreader)
          {
            v.push_back(s[6]);
            v.push_back((s[2] - b * s[1]) / s[0]); // the affine fit at the hinge: a
          }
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
  template std::vector<double> SolidProblem<D>::hinged_plate_masters(const VectorType &) const; \
  template std::vector<double>      SolidProblem<D>::hinged_plate_values(const VectorType &,  \
                                                                    const VectorType &) const;
  FRACAS_HINGED_INSTANTIATE(2)
  FRACAS_HINGED_INSTANTIATE(3)
#undef FRACAS_HINGED_INSTANTIATE
} // namespace fracas
