#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/fe/staggered_nonlocal.h>
#include <fracas/material/corotational.h>
#include <fracas/material/elasticity.h>

#include <fstream>
#include <limits>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  SolidProblem<dim>::SolidProblem(MPI_Comm comm)
    : comm(comm)
    , triangulation(comm)
    , fe(FE_Q<dim>(1), dim)
    , dof_handler(triangulation)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , timer(comm, pcout, TimerOutput::never, TimerOutput::wall_times)
  {}

  template <int dim>
  SolidProblem<dim>::~SolidProblem()
  {
    dof_handler.clear();
  }

  template <int dim>
  void SolidProblem<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Finite elements");
    prm.declare_entry("Quadrature", "full", Patterns::Selection("full|one point"),
                      "full: 2^dim Gauss points per Q1 cell; one point: centroid quadrature "
                      "with Flanagan-Belytschko hourglass stiffness.");
    prm.declare_entry("Kinematics", "small strain", Patterns::Selection("small strain|corotational"),
                      "small strain: the material as the .prm names it. corotational: wrap it in "
                      "the corotational finite-strain decorator (issue 6, seed Box 2.1; its "
                      "'Material model/Corotational/Minimum Jacobian' applies), so that any scene "
                      "runs geometrically nonlinear. A material named 'corotational' is always "
                      "finite strain.");
    prm.declare_entry("Hourglass coefficient", "0.05", Patterns::Double(0., 1.),
                      "Hourglass stiffness kappa (one-point quadrature only): the hourglass "
                      "modes get kappa * C_max * V * (b:b) / n_vertices.");
    prm.declare_entry("Mass scaling time step", "0", Patterns::Double(0.),
                      "If > 0: scale the density of every cell whose critical step is below "
                      "this value (s) so that it reaches it; the added mass is reported.");
    prm.leave_subsection();
    declare_boundary_condition_parameters(prm);
  }

  template <int dim>
  void SolidProblem<dim>::setup(ParameterHandler &prm, MeshScene<dim> &scene,
                                const PlaneCondition plane_condition)
  {
    TimerOutput::Scope t(timer, "setup");
    plane = plane_condition;

    prm.enter_subsection("Finite elements");
    one_point             = prm.get("Quadrature") == "one point";
    hourglass_coefficient = prm.get_double("Hourglass coefficient");
    mass_scaling_dt       = prm.get_double("Mass scaling time step");
    const bool corotational_kinematics = prm.get("Kinematics") == "corotational";
    prm.leave_subsection();

    prm.enter_subsection("Material model");
    material_name = prm.get("Model name");
    const std::string base_material_name = material_name;
    material = MaterialRegistry<dim>::instance().create(material_name, "Material model/Model name");
    prm.enter_subsection(MaterialRegistry<dim>::subsection_name(material_name));
    material->parse_parameters(prm);
    prm.leave_subsection();
    if (corotational_kinematics && !material->finite_strain()) // Kinematics = corotational
      {
        prm.enter_subsection("Corotational");
        const double jmin = prm.get_double("Minimum Jacobian");
        prm.leave_subsection();
        auto wrapper = std::make_unique<Corotational<dim>>();
        wrapper->set_base(std::move(material), material_name, jmin);
        material      = std::move(wrapper);
        material_name = "corotational(" + material_name + ")";
      }
    prm.leave_subsection();
    MaterialContext context;
    context.dim   = dim;
    context.plane = plane;
    material->initialize(context);

    scene.create_mesh(triangulation); // first: a missing mesh file is the error to report
    boundary_ids        = scene.boundary_names();
    boundary_conditions = parse_boundary_conditions(prm, boundary_ids, dim);
    for (const auto &bc : scene.scene_boundary_conditions())
      boundary_conditions.push_back(bc);

    dof_handler.distribute_dofs(fe);
    owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);

    setup_cells();
    setup_constraints();
    setup_traction();
    compute_mass_and_time_step();
    setup_probes(scene);

    // Staggered nonlocal operator (seed eqs. 4.41-4.45), only if the material asks for it.
    nonlocal.reset();
    const NonlocalRequest request = material->nonlocal_request();
    nonlocal_current_increment    = request.enabled && request.current_strain_increment;
    nonlocal_request_field        = request.field;
    if (nonlocal_current_increment)
      require(!material->finite_strain() && request.field.size() == dim * (dim + 1) / 2,
              "Finite elements/Kinematics",
              "the nonlocal strain increment is averaged on the small-strain path only (the "
              "corotational frame would average increments of different frames); use Kinematics "
              "= small strain with it");
    if (request.enabled)
      {
        const QGauss<dim>                  gauss(2);
        FEValues<dim>                      fv(fe, gauss, update_quadrature_points | update_JxW_values);
        std::vector<Point<dim>>            positions;
        std::vector<double>                volumes; // integration volume of each point (JxW)
        std::vector<std::vector<double> *> states, trials;
        for (unsigned int ci = 0; ci < cells.size(); ++ci)
          {
            fv.reinit(cell_iterators[ci]);
            for (unsigned int q = 0; q < n_q; ++q)
              {
                Point<dim> x;
                double     v = 0.;
                if (one_point) // the centroid, and the whole cell
                  for (unsigned int p = 0; p < gauss.size(); ++p)
                    {
                      x += fv.quadrature_point(p) / double(gauss.size());
                      v += fv.JxW(p);
                    }
                else
                  {
                    x = fv.quadrature_point(q);
                    v = fv.JxW(q);
                  }
                positions.push_back(x);
                volumes.push_back(v);
                states.push_back(&cells[ci].points[q]->committed);
                trials.push_back(&cells[ci].points[q]->state);
              }
          }
        TimerOutput::Scope t(timer, "nonlocal setup");
        // A radius the operator refuses (no neighbour at all, or weights too large for the
        // machine) is bad input, reported before any output is written.
        const std::string radius_parameter =
          "Material model/" + MaterialRegistry<dim>::subsection_name(base_material_name) + "/Nonlocal radius";
        try
          {
            nonlocal = std::make_unique<NonlocalPointField<dim>>(comm, positions, states, request, trials,
                                                                 volumes);
          }
        catch (const std::length_error &e)
          {
            throw InputError(radius_parameter, e.what());
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(radius_parameter, e.what());
          }
        // R below the spacing of the quadrature points: no point has a neighbour, every average
        // is the point's own value and the regularization silently does nothing.
        const unsigned long n_points_total =
          Utilities::MPI::sum<unsigned long>(positions.size(), comm);
        const unsigned long n_pairs_total =
          Utilities::MPI::sum<unsigned long>(nonlocal->op().n_pairs(), comm);
        if (n_points_total > 1 && n_pairs_total == 0)
          {
            std::ostringstream m;
            m << "the nonlocal radius R = " << request.radius << " m: none of the " << n_points_total
              << " quadrature points has a neighbour within R, so every average would be the "
                 "point's own value and the regularization would do nothing. R must exceed the "
                 "spacing of the quadrature points (it is meant to be a few element sizes)";
            throw InputError(radius_parameter, m.str());
          }
        // How well R resolves the mesh: the self weight alpha*_II of a point is the share of its
        // own value in its average (1: no neighbour). Reported with every run; a large mean
        // warns, since the average then hardly couples the points (the four-point beam's coarse
        // mesh, R/h = 1.04, mean self weight 0.25: its nonlocal peak is 7 % above the
        // extrapolated one, results/four_point_bending_convergence.md).
        const auto &op  = nonlocal->op();
        double      sum = 0., lo = 1., hi = 0.;
        for (unsigned int i = 0; i < op.n_owned(); ++i)
          {
            sum += op.self_weight(i);
            lo = std::min(lo, op.self_weight(i));
            hi = std::max(hi, op.self_weight(i));
          }
        sum                = Utilities::MPI::sum(sum, comm);
        lo                 = Utilities::MPI::min(lo, comm);
        hi                 = Utilities::MPI::max(hi, comm);
        nonlocal_self_mean = sum / double(n_points_total);
        nonlocal_self_min  = lo;
        nonlocal_self_max  = hi;
        pcout << "staggered nonlocal: " << n_points_total << " points, R = " << request.radius
              << " m, " << double(n_pairs_total) / double(n_points_total)
              << " neighbours per point, self weight mean " << nonlocal_self_mean << " (min " << lo
              << ", max " << hi << ")" << std::endl;
        // Ch. 2's averaged strain increment (eq. 2.58) is the strain the material sees: a negative
        // eigenvalue of the weights is a negative-stiffness mode of the mesh, which an explicit
        // run amplifies whatever its time step (results/fem_dem_biaxial_dm.md). The softening
        // strains of Ch. 4 are not a stiffness, so their average is not checked.
        if (request.current_strain_increment)
          {
            const double m            = request.average_fraction;
            nonlocal_eigenvalue_bound = 1. - m + m * op.smallest_eigenvalue_bound();
            pcout << "staggered nonlocal: smallest eigenvalue of the weights"
                  << (m < 1. ? " mixed with the own increment" : "") << " <= " << nonlocal_eigenvalue_bound << std::endl;
            if (nonlocal_eigenvalue_bound < -1e-3)
              pcout << "warning: " << radius_parameter << " = " << request.radius
                    << " m: the nonlocal weights have a negative eigenvalue (<= " << nonlocal_eigenvalue_bound
                    << "), so the averaged strain increment has a negative-stiffness mode and an explicit run "
                       "grows it at any time step; cut the kernel further out (a Gaussian at 3 l or more: "
                       "Nonlocal radius >= 3 x Gaussian length)"
                    << std::endl;
          }
        if (nonlocal_self_mean > 0.2)
          pcout << "warning: " << radius_parameter << " = " << request.radius
                << " m hardly averages on this mesh (mean self weight " << nonlocal_self_mean
                << " > 0.2, about one element per R): expect a mesh-dependent answer; refine the "
                   "mesh (R / h of 2 or more) for a regularized one"
                << std::endl;
      }
  }

  namespace
  {
    /** Hourglass base vector alpha at reference vertex v (deal.II lexicographic order). */
    template <int dim>
    double hourglass_base(const unsigned int alpha, const unsigned int v)
    {
      const auto s = [v](const unsigned int d) { return ((v >> d) & 1U) ? 1. : -1.; };
      if (dim == 2)
        return s(0) * s(1);
      switch (alpha)
        {
          case 0: return s(0) * s(1);
          case 1: return s(1) * s(2);
          case 2: return s(0) * s(2);
          default: return s(0) * s(1) * s(2);
        }
    }
    constexpr unsigned int n_hourglass_modes(const int dim) { return dim == 2 ? 1 : 4; }
  } // namespace

  template <int dim>
  void SolidProblem<dim>::setup_cells()
  {
    // Full: 2^dim Gauss points. One point: the Flanagan-Belytschko mean gradient
    // b_iI = (1/V) int N_I,i dV with the exact volume V (integrated with 2^dim points), which
    // passes the patch test on distorted hexahedra where the centroid gradient does not.
    const QGauss<dim> quadrature(2);
    n_q = one_point ? 1 : quadrature.size();
    n_v = GeometryInfo<dim>::vertices_per_cell;
    FEValues<dim> fe_values(fe, quadrature,
                            update_gradients | update_JxW_values | update_quadrature_points);
    dof_vertex.resize(fe.n_dofs_per_cell());
    dof_component.resize(fe.n_dofs_per_cell());
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        dof_component[i] = fe.system_to_component_index(i).first;
        dof_vertex[i]    = fe.system_to_component_index(i).second;
      }

    const auto   C    = material->elastic_stiffness();
    double       Cmax = 0;
    for (unsigned int i = 0; i < dim; ++i)
      Cmax = std::max(Cmax, C[i][i][i][i]);

    qp_storage.initialize(triangulation.begin_active(), triangulation.end(), n_q);
    cells.clear();
    cell_iterators.clear();
    const unsigned int n_state = material->n_state_variables();
    min_element_size           = std::numeric_limits<double>::max();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          CellCache c;
          c.dofs.resize(fe.n_dofs_per_cell());
          cell->get_dof_indices(c.dofs);
          c.grad.assign(n_q * n_v * dim, 0.);
          c.JxW.assign(n_q, 0.);
          for (unsigned int p = 0; p < quadrature.size(); ++p)
            {
              const unsigned int q = one_point ? 0 : p;
              c.JxW[q] += fe_values.JxW(p);
              for (unsigned int v = 0; v < n_v; ++v)
                {
                  const auto g = fe_values.shape_grad_component(fe.component_to_system_index(0, v), p, 0);
                  for (unsigned int d = 0; d < dim; ++d)
                    c.grad[(q * n_v + v) * dim + d] += one_point ? g[d] * fe_values.JxW(p) : g[d];
                }
            }
          if (one_point)
            for (auto &g : c.grad)
              g /= c.JxW[0];
          const double volume = cell->measure();
          c.element_size      = std::pow(volume, 1. / dim); // seed eq. (4.52): h_e
          min_element_size    = std::min(min_element_size, cell->minimum_vertex_distance());
          c.center            = cell->center();
          if (one_point)
            {
              // Flanagan-Belytschko: gamma_a = h_a - (h_a . x_i) b_i, orthogonal to linear fields.
              const unsigned int nm = n_hourglass_modes(dim);
              c.gamma.assign(nm * n_v, 0.);
              double bb = 0;
              for (unsigned int v = 0; v < n_v; ++v)
                for (unsigned int d = 0; d < dim; ++d)
                  bb += c.grad[v * dim + d] * c.grad[v * dim + d];
              for (unsigned int a = 0; a < nm; ++a)
                {
                  Tensor<1, dim> hx;
                  for (unsigned int v = 0; v < n_v; ++v)
                    hx += hourglass_base<dim>(a, v) * cell->vertex(v);
                  for (unsigned int v = 0; v < n_v; ++v)
                    {
                      double s = hourglass_base<dim>(a, v);
                      for (unsigned int d = 0; d < dim; ++d)
                        s -= hx[d] * c.grad[v * dim + d];
                      c.gamma[a * n_v + v] = s;
                    }
                }
              c.hourglass_stiffness = hourglass_coefficient * Cmax * volume * bb / n_v;
            }
          const auto pts = qp_storage.get_data(cell);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              pts[q]->state.resize(n_state);
              material->initialize_state(make_array_view(pts[q]->state));
              pts[q]->committed = pts[q]->state;
              c.points.push_back(pts[q].get());
            }
          cells.push_back(std::move(c));
          cell_iterators.push_back(cell);
        }
    min_element_size = Utilities::MPI::min(min_element_size, comm);
  }

  template <int dim>
  void SolidProblem<dim>::setup_constraints()
  {
    // Per owned dof: kind, value, bc index. Conflicts and empty boundaries are collective errors.
    const unsigned int               n_owned = owned_dofs.n_elements();
    std::vector<Constraint>          table(n_owned, Constraint{0, DofKind::free, 0., -1});
    std::string                      conflict;
    std::vector<unsigned long>       face_count(boundary_conditions.size(), 0);
    std::map<std::string, std::map<unsigned int, unsigned int>> reaction_dofs;
    bool                             not_axis_aligned = false;
    std::string                      not_aligned_name;

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto face = cell->face(f);
              for (unsigned int b = 0; b < boundary_conditions.size(); ++b)
                {
                  const BoundaryCondition &bc = boundary_conditions[b];
                  if (bc.type == BoundaryCondition::Type::traction ||
                      boundary_ids.at(bc.boundary) != face->boundary_id())
                    continue;
                  if (cell->is_locally_owned())
                    ++face_count[b];
                  if (bc.type == BoundaryCondition::Type::hinged) // setup_hinged_plates() below
                    continue;
                  std::array<bool, 3> comps = bc.components;
                  if (bc.type == BoundaryCondition::Type::symmetry)
                    {
                      // The normal is the axis along which the face has no extent.
                      double   lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
                      for (unsigned int v = 0; v < face->n_vertices(); ++v)
                        for (unsigned int d = 0; d < dim; ++d)
                          {
                            lo[d] = std::min(lo[d], face->vertex(v)[d]);
                            hi[d] = std::max(hi[d], face->vertex(v)[d]);
                          }
                      unsigned int axis = 0;
                      for (unsigned int d = 1; d < dim; ++d)
                        if (hi[d] - lo[d] < hi[axis] - lo[axis])
                          axis = d;
                      if (hi[axis] - lo[axis] > 1e-8 * face->diameter())
                        {
                          not_axis_aligned = true;
                          not_aligned_name = bc.boundary;
                        }
                      comps       = {{false, false, false}};
                      comps[axis] = true;
                    }
                  for (unsigned int v = 0; v < face->n_vertices(); ++v)
                    for (unsigned int d = 0; d < dim; ++d)
                      if (comps[d])
                        {
                          const auto dof = face->vertex_dof_index(v, d);
                          if (!owned_dofs.is_element(dof))
                            continue;
                          const unsigned int local = owned_dofs.index_within_set(dof);
                          DofKind            kind  = DofKind::zero;
                          double             value = 0.;
                          if (bc.type == BoundaryCondition::Type::velocity ||
                              bc.type == BoundaryCondition::Type::displacement)
                            {
                              value = bc.value[d];
                              if (value != 0. || bc.type == BoundaryCondition::Type::velocity)
                                kind = bc.type == BoundaryCondition::Type::velocity ?
                                         DofKind::velocity :
                                         DofKind::displacement;
                            }
                          Constraint &c = table[local];
                          if (c.kind != DofKind::free &&
                              !(c.kind == kind && c.value == value) &&
                              !(c.kind == DofKind::zero && kind == DofKind::zero))
                            conflict = "boundary '" + bc.boundary + "' and boundary '" +
                                       boundary_conditions[c.bc].boundary +
                                       "' prescribe different values of the same component at a "
                                       "shared node";
                          c = Constraint{local, kind, value, static_cast<int>(b)};
                          reaction_dofs[bc.boundary][local] = d;
                        }
                }
            }
    // Collective checks.
    if (Utilities::MPI::max(static_cast<int>(!conflict.empty()), comm))
      throw InputError("Boundary conditions", conflict.empty() ? "conflicting constraints at a node shared by two boundaries" : conflict);
    if (Utilities::MPI::max(static_cast<int>(not_axis_aligned), comm))
      throw InputError("Boundary conditions/Symmetry",
                       "boundary '" + not_aligned_name + "' is not axis-aligned");
    for (unsigned int b = 0; b < boundary_conditions.size(); ++b)
      if (Utilities::MPI::sum(face_count[b], comm) == 0 &&
          boundary_conditions[b].type != BoundaryCondition::Type::traction)
        throw InputError("Boundary conditions",
                         "boundary '" + boundary_conditions[b].boundary +
                           "' has no faces in this mesh");

    setup_hinged_plates(table, reaction_dofs); // issue 5; nothing without a Hinged plate
    kinematic.clear();
    for (const auto &c : table)
      if (c.kind != DofKind::free)
        kinematic.push_back(c);

    // Reaction columns: every boundary with kinematic constraints, in the order of the names.
    reaction_data.clear();
    for (const auto &bc : boundary_conditions)
      if (bc.type != BoundaryCondition::Type::traction)
        {
          bool seen = false;
          for (const auto &r : reaction_data)
            seen = seen || r.name == bc.boundary;
          if (seen)
            continue;
          ReactionData r;
          r.name = bc.boundary;
          for (const auto &[local, comp] : reaction_dofs[bc.boundary])
            {
              r.local.push_back(local);
              r.component.push_back(comp);
            }
          reaction_data.push_back(r);
        }
  }

  template <int dim>
  void SolidProblem<dim>::setup_traction()
  {
    traction_loads.clear();
    const QGauss<dim - 1> face_quadrature(2);
    FEFaceValues<dim>     fe_face(fe, face_quadrature, update_values | update_JxW_values);
    for (unsigned int b = 0; b < boundary_conditions.size(); ++b)
      {
        const BoundaryCondition &bc = boundary_conditions[b];
        if (bc.type != BoundaryCondition::Type::traction)
          continue;
        VectorType                           F(owned_dofs, comm);
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        Vector<double>                       local(fe.n_dofs_per_cell());
        unsigned long                        n_faces = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == boundary_ids.at(bc.boundary))
                {
                  ++n_faces;
                  fe_face.reinit(cell, f);
                  local = 0;
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                      local(i) += fe_face.shape_value(i, q) * bc.value[dof_component[i]] *
                                  fe_face.JxW(q);
                  cell->get_dof_indices(dofs);
                  F.add(dofs, local);
                }
        F.compress(VectorOperation::add);
        if (Utilities::MPI::sum(n_faces, comm) == 0)
          throw InputError("Boundary conditions/Traction",
                           "boundary '" + bc.boundary + "' has no faces in this mesh");
        traction_loads.emplace_back(b, std::vector<double>(F.begin(), F.end()));
      }
  }

  template <int dim>
  void SolidProblem<dim>::external_force(const double time, VectorType &f) const
  {
    f = 0.;
    double *p = f.begin();
    for (const auto &[b, F] : traction_loads)
      {
        const double r = boundary_conditions[b].ramp(time);
        for (std::size_t i = 0; i < F.size(); ++i)
          p[i] += r * F[i];
      }
  }

  template <int dim>
  void SolidProblem<dim>::compute_mass_and_time_step()
  {
    // Critical step: dt_e = L_e / c_d with the dilatational wave speed c_d of the undamaged
    // stiffness and the characteristic length L_e = area / longest edge (2D) or volume /
    // largest face (3D); minimum over the cells. For squares and cubes L_e = h, and h / c_d
    // is the stability limit of the lumped-mass Q1 mesh (checked by the stability tests: a
    // uniform mesh runs at 0.9 and blows up at 1.1 times this step).
    // Mass scaling raises the density of a cell whose dt_e is below the target by
    // (target / dt_e)^2, so that its wave speed, and dt_e, reach the target.
    const double       rho = material->density();
    const double       c_d = dilatational_wave_speed<dim>(material->elastic_stiffness(), rho);
    const QGauss<dim>  mass_quadrature(2);
    FEValues<dim>      fe_values(fe, mass_quadrature, update_values | update_JxW_values);
    VectorType         mass(owned_dofs, comm);
    Vector<double>     local(fe.n_dofs_per_cell());
    double             dt_min = std::numeric_limits<double>::max(), added = 0, total = 0;
    for (unsigned int ci = 0; ci < cells.size(); ++ci)
      {
        const auto &cell = cell_iterators[ci];
        fe_values.reinit(cell);
        std::vector<double> m(n_v, 0.);
        for (unsigned int q = 0; q < mass_quadrature.size(); ++q)
          for (unsigned int v = 0; v < n_v; ++v)
            m[v] += rho * fe_values.shape_value(fe.component_to_system_index(0, v), q) *
                    fe_values.JxW(q);
        double largest = 0;
        for (const unsigned int f : cell->face_indices())
          largest = std::max(largest, cell->face(f)->measure());
        const double L_e    = cell->measure() / largest;
        double       dt_e   = L_e / c_d;
        double       factor = 1.;
        if (mass_scaling_dt > 0 && dt_e < mass_scaling_dt)
          {
            factor = (mass_scaling_dt / dt_e) * (mass_scaling_dt / dt_e);
            dt_e   = mass_scaling_dt;
          }
        dt_min = std::min(dt_min, dt_e);
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          local(i) = factor * m[dof_vertex[i]];
        for (unsigned int v = 0; v < n_v; ++v)
          {
            total += m[v];
            added += (factor - 1.) * m[v];
          }
        mass.add(cells[ci].dofs, local);
      }
    mass.compress(VectorOperation::add);
    lumped_mass         = mass;
    dt_critical         = Utilities::MPI::min(dt_min, comm);
    added_mass_fraction = Utilities::MPI::sum(added, comm) /
                          std::max(Utilities::MPI::sum(total, comm), 1e-300);
    wave_speed  = c_d;
    dt_estimate = min_element_size / c_d;
  }

  template <int dim>
  void SolidProblem<dim>::small_strain_inputs(const CellCache &c, const std::vector<double> &ul,
                                              const std::vector<double> &uo,
                                              MaterialInputs<dim> &in) const
  {
    const unsigned int nd = fe.n_dofs_per_cell();
    for (unsigned int q = 0; q < n_q; ++q)
      {
        SymmetricTensor<2, dim> eps, eps_old;
        const double           *g = &c.grad[q * n_v * dim];
        for (unsigned int i = 0; i < nd; ++i)
          {
            const unsigned int v = dof_vertex[i], a = dof_component[i];
            // Symmetric access: [a][b] and [b][a] are one entry, so the two halves of
            // an off-diagonal pair add up to sym(grad u).
            for (unsigned int b = 0; b < dim; ++b)
              {
                const double w = (a == b) ? 1. : 0.5;
                eps[a][b] += w * ul[i] * g[v * dim + b];
                eps_old[a][b] += w * uo[i] * g[v * dim + b];
              }
          }
        in.strain[q]           = eps;
        in.strain_increment[q] = eps - eps_old;
        in.position[q]         = c.center;
        QuadraturePointState<dim> *p = c.points[q];
        in.committed[q] = make_array_view(std::as_const(p->committed));
        in.state[q]     = make_array_view(p->state);
      }
  }

  template <int dim>
  void SolidProblem<dim>::store_point_results(const CellCache &c, const unsigned int q,
                                              const MaterialInputs<dim>  &in,
                                              const MaterialOutputs<dim> &out, ForceTotals &t) const
  {
    QuadraturePointState<dim> *p = c.points[q];
    p->stress                    = out.stress[q];
    p->strain                    = in.strain[q];
    p->stored_energy             = out.stored_energy_density[q];
    p->dissipated_energy         = out.dissipated_energy_density[q];
    t.stored_energy += out.stored_energy_density[q] * c.JxW[q];
    t.dissipated_energy += out.dissipated_energy_density[q] * c.JxW[q];
  }

  template <int dim>
  void SolidProblem<dim>::add_small_strain_force(const CellCache &c, const unsigned int q,
                                                 const MaterialOutputs<dim> &out,
                                                 std::vector<double>        &fl) const
  {
    const unsigned int nd = fe.n_dofs_per_cell();
    const double      *g  = &c.grad[q * n_v * dim];
    for (unsigned int i = 0; i < nd; ++i)
      {
        const unsigned int v = dof_vertex[i], a = dof_component[i];
        double             s = 0;
        for (unsigned int b = 0; b < dim; ++b)
          s += out.stress[q][a][b] * g[v * dim + b];
        fl[i] += s * c.JxW[q];
      }
  }

  template <int dim>
  void SolidProblem<dim>::add_hourglass_force(const CellCache &c, const std::vector<double> &ul,
                                              std::vector<double> &fl, ForceTotals &t) const
  {
    // Hourglass stiffness forces f_iI = k sum_a (sum_J u_iJ gamma_aJ) gamma_aI.
    const unsigned int nd = fe.n_dofs_per_cell();
    const unsigned int nm = c.gamma.size() / n_v;
    for (unsigned int al = 0; al < nm; ++al)
      {
        double qa[3] = {0, 0, 0};
        for (unsigned int i = 0; i < nd; ++i)
          qa[dof_component[i]] += ul[i] * c.gamma[al * n_v + dof_vertex[i]];
        for (unsigned int i = 0; i < nd; ++i)
          fl[i] += c.hourglass_stiffness * qa[dof_component[i]] * c.gamma[al * n_v + dof_vertex[i]];
        for (unsigned int d = 0; d < dim; ++d)
          t.hourglass_energy += 0.5 * c.hourglass_stiffness * qa[d] * qa[d];
      }
  }

  template <int dim>
  void SolidProblem<dim>::write_current_strain_increments(const VectorType &u, const VectorType &u_old)
  {
    // Ch. 2, eq. 2.58: the strain increment is kinematic, so every point's increment of this
    // step is known before any stress is evaluated; it is written into the field slots that the
    // nonlocal pre-pass reads (the material writes the same values into its state).
    const unsigned int                      nd = fe.n_dofs_per_cell();
    static thread_local MaterialInputs<dim> in;
    in.resize(n_q);
    std::vector<double> ul(nd), uo(nd);
    for (CellCache &c : cells)
      {
        if (c.eroded)
          continue;
        for (unsigned int i = 0; i < nd; ++i)
          {
            ul[i] = u(c.dofs[i]);
            uo[i] = u_old(c.dofs[i]);
          }
        small_strain_inputs(c, ul, uo, in);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            auto        &committed = c.points[q]->committed;
            unsigned int k         = 0;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j, ++k)
                committed[nonlocal_request_field[k]] = in.strain_increment[q][i][j];
          }
      }
  }

  template <int dim>
  ForceTotals SolidProblem<dim>::internal_force(const VectorType &u, const VectorType &u_old,
                                                VectorType &f, const double time,
                                                const double time_step)
  {
    if (!hinged_plates.empty()) // issue 5: the explicit paths do not apply the plate constraints
      throw InputError("Boundary conditions/Hinged plate",
                       "hinged plates are applied by the quasi-static newton integrator only (the "
                       "explicit and dynamic-relaxation paths do not impose multi-point "
                       "constraints); use Fixed / Prescribed displacement here");
    if (material->finite_strain()) // corotational kinematics (issue 6): see the end of this file
      return internal_force_finite_strain(u, u_old, f, time, time_step);
    if (nonlocal) // staggered nonlocal pre-pass: neighbours' converged values (eq. 4.45)
      {
        TimerOutput::Scope t(timer, "nonlocal pre-pass");
        if (nonlocal_current_increment)
          write_current_strain_increments(u, u_old);
        nonlocal->update();
      }
    ForceTotals                  totals;
    const unsigned int           nd = fe.n_dofs_per_cell();
    static thread_local MaterialInputs<dim>  in;
    static thread_local MaterialOutputs<dim> out;
    in.resize(n_q);
    out.resize(n_q);
    in.time         = time;
    in.time_step    = time_step;
    in.need_tangent = false;
    std::vector<double> ul(nd), uo(nd), fl(nd);
    f = 0.;
    for (CellCache &c : cells)
      {
        if (c.eroded) // element erosion: no force, its energy at erosion stays dissipated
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
        small_strain_inputs(c, ul, uo, in);
        material->evaluate(in, out);
        std::fill(fl.begin(), fl.end(), 0.);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            store_point_results(c, q, in, out, totals);
            add_small_strain_force(c, q, out, fl);
          }
        totals.qp_updates += n_q;
        if (one_point)
          add_hourglass_force(c, ul, fl, totals);
        f.add(c.dofs, fl);
      }
    f.compress(VectorOperation::add);
    totals.stored_energy += totals.hourglass_energy;
    return totals;
  }

  template <int dim>
  void SolidProblem<dim>::interpolate_nodal(
    const std::function<Tensor<1, dim>(const Point<dim> &)> &field, VectorType &v) const
  {
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int k = 0; k < n_v; ++k)
          {
            const Tensor<1, dim> value = field(cell->vertex(k));
            for (unsigned int d = 0; d < dim; ++d)
              {
                const auto dof = cell->vertex_dof_index(k, d);
                if (owned_dofs.is_element(dof))
                  v(dof) = value[d];
              }
          }
    v.compress(VectorOperation::insert);
  }

  template <int dim>
  void SolidProblem<dim>::elastic_force(const VectorType &v, VectorType &f) const
  {
    const auto          C  = material->elastic_stiffness();
    const unsigned int  nd = fe.n_dofs_per_cell();
    std::vector<double> vl(nd), fl(nd);
    f = 0.;
    for (const CellCache &c : cells)
      {
        if (c.eroded) // an eroded cell carries no force, damping included
          continue;
        for (unsigned int i = 0; i < nd; ++i)
          vl[i] = v(c.dofs[i]);
        std::fill(fl.begin(), fl.end(), 0.);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            SymmetricTensor<2, dim> e;
            const double           *g = &c.grad[q * n_v * dim];
            for (unsigned int i = 0; i < nd; ++i)
              for (unsigned int b = 0; b < dim; ++b)
                e[dof_component[i]][b] += (dof_component[i] == b ? 1. : 0.5) * vl[i] * g[dof_vertex[i] * dim + b];
            const SymmetricTensor<2, dim> s = C * e;
            for (unsigned int i = 0; i < nd; ++i)
              {
                double sum = 0;
                for (unsigned int b = 0; b < dim; ++b)
                  sum += s[dof_component[i]][b] * g[dof_vertex[i] * dim + b];
                fl[i] += sum * c.JxW[q];
              }
          }
        f.add(c.dofs, fl);
      }
    f.compress(VectorOperation::add);
  }

  template <int dim>
  void SolidProblem<dim>::commit_state()
  {
    if (material->n_state_variables() == 0)
      return;
    for (CellCache &c : cells)
      {
        if (c.eroded)
          continue;
        bool all_failed = true;
        for (auto *p : c.points)
          {
            p->committed = p->state;
            all_failed   = all_failed && material->point_failed(make_array_view(std::as_const(p->committed)));
          }
        if (all_failed)
          {
            // Erosion (issue 3 item 3): permanent. The energy still stored in the cell cannot
            // be recovered once it carries no force, so it joins the dissipated energy.
            c.eroded        = true;
            c.eroded_energy = 0;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                QuadraturePointState<dim> *p = c.points[q];
                c.eroded_energy += (p->stored_energy + p->dissipated_energy) * c.JxW[q];
                p->stress = 0;
              }
          }
      }
  }

  template <int dim>
  unsigned long SolidProblem<dim>::n_eroded_cells() const
  {
    unsigned long n = 0;
    for (const auto &c : cells)
      n += c.eroded ? 1 : 0;
    return Utilities::MPI::sum(n, comm);
  }

  template class SolidProblem<2>;
  template class SolidProblem<3>;
} // namespace fracas
