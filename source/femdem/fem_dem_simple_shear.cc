// Scene "fem dem simple shear": the shear band of seed §2.3.4 (see include/fracas/femdem/fem_dem_simple_shear.h).
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/femdem/explicit_box.h>
#include <fracas/femdem/fem_dem_simple_shear.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace fracas::femdem
{
  namespace
  {
    const std::string where = "Scene/Fem dem simple shear/";

  } // namespace

  FemDemSimpleShearScene::FemDemSimpleShearScene()  = default;
  FemDemSimpleShearScene::~FemDemSimpleShearScene() = default;

  void FemDemSimpleShearScene::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Width", "0.0506", Double(0), "Along x, the shearing direction (m); seed: 50.6 mm.");
    prm.declare_entry("Height", "0.118", Double(0), "Along y (m); seed: 118 mm.");
    prm.declare_entry("Thickness", "0.0127", Double(0), "Along z, one element, periodic (m); seed: 12.7 mm.");
    prm.declare_entry("Elements across", "5", Integer(1), "Along x; seed: 5.");
    prm.declare_entry("Elements over height", "12", Integer(1), "Along y (rows); seed: 12.");
    prm.declare_entry("Vertical stress", "416e3", Double(0), "p0 on the top platen (Pa, compression); seed: 416 kPa.");
    prm.declare_entry("Final shear strain", "0.12", Double(0), "u_x(top) / H at the end; seed: 0.2 (0.12 for the profile).");
    prm.declare_entry("Loading time", "1", Double(0), "Coarse (mass-scaled) time to the final strain (s).");
    prm.declare_entry("Ramp time", "0.1", Double(0), "The top velocity rises by a half cosine over this time (s).");
    prm.declare_entry("Time step", "1e-3", Double(0), "Coarse time step (s); at most sqrt(Mass scaling) x the "
                      "critical step of eq. 2.65.");
    prm.declare_entry("Mass scaling", "1", Double(0), "Factor on the coarse nodal masses (seed §2.3.4: mass scaling "
                      "for quasi-static loading).");
    prm.declare_entry("Imperfect row", "9", Integer(0), "Row (1 = bottom) of the imperfect cell; 0: none. Seed: near "
                      "three quarters of the height.");
    prm.declare_entry("Imperfect column", "3", Integer(0), "Column (1..Elements across) of the imperfect cell; 0: the "
                      "whole row.");
    prm.declare_entry("Imperfect RVE", "2", Integer(1, 3), "The rve-driven slot of the imperfect cell (a DEM RVE with "
                      "Grains removed > 0).");
    prm.declare_entry("Output interval", "10", Integer(1), "Steps between rows of shear.csv.");
    prm.declare_entry("Cell statistics interval", "100", Integer(1),
                      "Steps between the per-cell samples of cells.csv (porosity, coordination, grain rotations).");
    prm.declare_entry("Coarse damping ratio", "0", Double(0, 1), "xi^c of eqs. 2.65-2.66 (reported only; the damping "
                      "applied is Mass damping, and with Mass damping > 0 the reports use its ratio at the highest "
                      "coarse mode, c / (2 omega_max), so this must then stay 0).");
    prm.declare_entry("Mass damping", "0", Double(0), "c (1/s) of a mass-proportional damping force -c M (v - v_ref) on "
                      "the free nodes and on the platen (seed §2.3.4: damping on the coarse problem for a static "
                      "equilibrium). 0: undamped; c dt must be below 1.");
    prm.declare_entry("Damping reference", "rest", dealii::Patterns::Selection("rest|affine"),
                      "v_ref of Mass damping on the free nodes. rest: 0 (the damping also resists the homogeneous "
                      "shear, a viscous stress of about rho c v H / 2). affine: the homogeneous simple shear, the "
                      "top's shear velocity and the platen's vertical velocity times y / H, so that only the motion "
                      "away from it (the ringing of the layer) is damped. The platen itself is damped against rest "
                      "in both cases (its mean motion, the dilation, is slow).");
    AdaptiveSwitch::declare_parameters(prm);
  }

  void FemDemSimpleShearScene::parse_parameters(dealii::ParameterHandler &prm)
  {
    width            = prm.get_double("Width");
    height           = prm.get_double("Height");
    thickness        = prm.get_double("Thickness");
    nx               = prm.get_integer("Elements across");
    ny               = prm.get_integer("Elements over height");
    p0               = prm.get_double("Vertical stress");
    final_strain     = prm.get_double("Final shear strain");
    loading_time     = prm.get_double("Loading time");
    ramp_time        = prm.get_double("Ramp time");
    time_step        = prm.get_double("Time step");
    mass_scaling     = prm.get_double("Mass scaling");
    imperfect_row    = prm.get_integer("Imperfect row");
    imperfect_column = prm.get_integer("Imperfect column");
    imperfect_slot   = prm.get_integer("Imperfect RVE");
    output_interval  = prm.get_integer("Output interval");
    stats_interval   = prm.get_integer("Cell statistics interval");
    coarse_damping   = prm.get_double("Coarse damping ratio");
    mass_damping     = prm.get_double("Mass damping");
    damp_affine      = prm.get("Damping reference") == "affine";
    adaptive.parse_parameters(prm);
    require(width > 0 && height > 0 && thickness > 0, where + "Width", "the block needs positive dimensions");
    require(loading_time > 0, where + "Loading time", "must be positive");
    require(ramp_time < loading_time, where + "Ramp time", "must be shorter than the Loading time");
    require(time_step > 0 && time_step <= loading_time, where + "Time step", "must be in (0, Loading time]");
    require(mass_scaling > 0, where + "Mass scaling", "must be positive");
    require(mass_damping * time_step < 1., where + "Mass damping", "c dt must be below 1");
    require(coarse_damping == 0. || mass_damping == 0., where + "Coarse damping ratio",
            "is a reported ratio only; with Mass damping > 0 the ratio reported is the one that damping applies, so "
            "leave this at 0");
    require(imperfect_row <= ny, where + "Imperfect row",
            "row " + std::to_string(imperfect_row) + " does not exist (Elements over height = " + std::to_string(ny) + ")");
    require(imperfect_column <= nx, where + "Imperfect column",
            "column " + std::to_string(imperfect_column) + " does not exist (Elements across = " + std::to_string(nx) + ")");
  }

  void FemDemSimpleShearScene::check_consistency(const fracas::RunContext &ctx) const
  {
    const auto t0  = std::chrono::steady_clock::now();
    auto      &prm = *ctx.prm;
    require(prm.get_integer("Dimension") == 3, "Dimension", "the fem dem simple shear is three-dimensional (set Dimension = 3)");
    mesh    = std::make_unique<BlockMesh>(width, height, thickness, nx, ny);
    problem = std::make_unique<SolidProblem<3>>(ctx.comm);
    problem->output_directory = ctx.output_directory;
    problem->setup(prm, *mesh, PlaneCondition::three_d); // material initialize: packings, probes
    require(problem->constraints().empty(), "Boundary conditions",
            "the fem dem simple shear imposes its own (fixed bottom, sheared top, periodic sides): leave the section empty");
    const double dt_cr = problem->critical_time_step() * std::sqrt(mass_scaling);
    require(time_step <= dt_cr * (1. + 1e-12), where + "Time step",
            "above the critical coarse step " + std::to_string(dt_cr) + " s (eq. 2.65 with the mass scaling)");
    if (imperfect_row > 0)
      {
        const auto *rd = rve_driven(*problem);
        require(rd != nullptr, where + "Imperfect row", "an imperfect cell needs the rve-driven material (or set 0)");
        require_rve_slot(*rd, imperfect_slot, where + "Imperfect RVE");
      }
    adaptive.check(rve_driven(*problem), where);
    prep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void FemDemSimpleShearScene::run(fracas::RunContext &ctx)
  {
    using clock = std::chrono::steady_clock;
    if (!problem)
      check_consistency(ctx);
    const auto        t0      = clock::now();
    const MPI_Comm    comm    = ctx.comm;
    const unsigned    rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned    n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string dir     = ctx.output_directory.empty() ? "." : ctx.output_directory;
    SolidProblem<3>  &P       = *problem;
    const auto       *rd      = rve_driven(P);
    const auto        dems    = dem_rves(rd);

    // ---- node groups: column (x = W tied to x = 0), row of nodes, component; z = 0 and z = T tied
    const double hx = width / nx, hy = height / ny;
    const DofCoordinates coords = dof_coordinates(P, comm);
    const VectorType    &px = coords.x, &py = coords.y, &pz = coords.z, &comp = coords.component;
    const unsigned        n_local = px.locally_owned_size();
    const unsigned        n_nodes = nx * (ny + 1), ng = 3 * n_nodes;
    std::vector<unsigned> group(n_local), member(n_local), node_index(n_local);
    for (unsigned i = 0; i < n_local; ++i)
      {
        const auto ir = static_cast<unsigned>(std::lround(px.begin()[i] / hx));
        const auto j  = static_cast<unsigned>(std::lround(py.begin()[i] / hy));
        const auto k  = static_cast<unsigned>(std::lround(pz.begin()[i] / thickness));
        const auto c  = static_cast<unsigned>(comp.begin()[i]);
        group[i]      = 3 * (j * nx + ir % nx) + c;
        member[i]     = (ir == nx ? 1u : 0u) + 2u * k;
        node_index[i] = 3 * ((k * (ny + 1) + j) * (nx + 1) + ir) + c;
      }
    const NodeGroups    nodes(ng, 4, group, member, comm);
    std::vector<double> M, U(ng, 0.), V(ng, 0.), F(ng, 0.);
    nodes.sum(P.lumped_mass.begin(), M);
    for (auto &m : M)
      m *= mass_scaling;
    auto row_of   = [&](const unsigned g) { return g / 3 / nx; };
    auto comp_of  = [](const unsigned g) { return g % 3; };
    const double area = width * thickness;
    double       M_top = 0.;
    for (unsigned g = 0; g < ng; ++g)
      if (row_of(g) == ny && comp_of(g) == 1)
        M_top += M[g];

    // a point's element (row-major from the bottom: row * nx + col)
    auto column_row = [&](const dealii::Point<3> &c) {
      return std::make_pair(std::min(nx - 1, static_cast<unsigned>(c[0] / hx)),
                            std::min(ny - 1, static_cast<unsigned>(c[1] / hy)));
    };

    // ---- the imperfect cell(s): their points are served by the imperfect slot from the start
    unsigned imperfect_points = 0;
    if (imperfect_row > 0 && rd)
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        const auto [col, row] = column_row(c);
        if (row + 1 == imperfect_row && (imperfect_column == 0 || col + 1 == imperfect_column))
          {
            rd->request_switch(static_cast<unsigned>(q.committed[1]), imperfect_slot - 1);
            ++imperfect_points;
          }
      });
    imperfect_points = dealii::Utilities::MPI::sum(imperfect_points, comm);

    // ---- per-element samples (gathered by element number, each point has one owner: exact)
    const unsigned      n_el = nx * ny, n_pc = 14;
    std::vector<double> cell_values(n_pc * n_el);
    // [porosity, coordination, mechanical coordination, mean rotation, max rotation, grains, contacts,
    //  gamma_xy, sigma_xy, sigma_yy, mean stress, eps_xx, eps_yy, slot]
    auto sample_cells = [&](const bool with_cells) {
      std::fill(cell_values.begin(), cell_values.end(), 0.);
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        const auto [col, row] = column_row(c);
        double        *v   = &cell_values[n_pc * (row * nx + col)];
        dem::CellStatistics s;
        if (with_cells && rd && committed_cell_statistics(*rd, q, s))
          {
            v[0] = s.porosity, v[1] = s.coordination, v[2] = s.mechanical_coordination;
            v[3] = s.mean_rotation, v[4] = s.max_rotation;
            v[6] = static_cast<double>(s.n_contacts);
          }
        else
          v[0] = v[1] = v[2] = v[3] = v[4] = std::numeric_limits<double>::quiet_NaN();
        v[7]  = 2. * q.strain[0][1];
        v[8]  = q.stress[0][1];
        v[9]  = q.stress[1][1];
        v[10] = -dealii::trace(q.stress) / 3.;
        v[11] = q.strain[0][0];
        v[12] = q.strain[1][1];
        v[13] = rd ? q.committed[0] : 0.;
      });
      MPI_Allreduce(MPI_IN_PLACE, cell_values.data(), cell_values.size(), MPI_DOUBLE, MPI_SUM, comm);
    };
    // the grain count of each element's cell (the imperfect one has fewer)
    std::vector<double> grains_of_slot(rd ? rd->max_slots : 0, 0.);
    for (unsigned s = 0; s < grains_of_slot.size(); ++s)
      try
        {
          if (auto *x = dynamic_cast<const DemRVE<3> *>(&rd->rve(s)))
            grains_of_slot[s] = x->data().cell.n_grains();
        }
      catch (const std::out_of_range &)
        {
          break;
        }

    // ---- adaptive fidelity: the rule on each element's committed point, gathered by element so that
    //      every rank decides the same; each rank requests the switches of its own points. A point on a
    //      DEM slot (the imperfect cells, the switched ones) counts as switched. switches.csv has one row
    //      per switch: the point's stress before (its last committed elastic state) and after (its first
    //      committed state on the DEM cell, one step later), the jump an adoption makes.
    constexpr unsigned            n_av = 5; // switched, measure, sigma_xy, sigma_yy, mean stress
    std::vector<double>           adaptive_values(n_av * n_el);
    std::vector<dealii::Point<3>> centres(n_el);
    for (unsigned e = 0; e < n_el; ++e)
      centres[e] = dealii::Point<3>((e % nx + 0.5) * hx, (e / nx + 0.5) * hy, 0.5 * thickness);
    unsigned long         switch_requests = 0;
    double                max_switch_jump = 0.; // max |tau after - tau before| / p0 over the switches
    std::vector<unsigned> pending;              // elements requested at the last call
    std::vector<double>   pending_before;       // their values then (n_av each)
    std::ofstream         scsv;
    if (adaptive.active() && rank == 0)
      {
        scsv.open(dir + "/switches.csv");
        scsv << std::setprecision(10)
             << "step_requested,gamma,row,column,measure,tau_before,tau_after,sigma_yy_before,sigma_yy_after,"
                "mean_stress_before,mean_stress_after\n";
      }
    auto switch_points = [&](const unsigned long step, const double gamma) {
      std::fill(adaptive_values.begin(), adaptive_values.end(), 0.);
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        const auto [col, row] = column_row(c);
        const auto slot       = static_cast<unsigned>(q.committed[0]);
        double    *v          = &adaptive_values[n_av * (row * nx + col)];
        v[0] = slot + 1 == adaptive.target_slot || (slot < grains_of_slot.size() && grains_of_slot[slot] > 0) ? 1. : 0.;
        v[1] = adaptive.measure(q.stress, q.strain);
        v[2] = q.stress[0][1], v[3] = q.stress[1][1], v[4] = -dealii::trace(q.stress) / 3.;
      });
      MPI_Allreduce(MPI_IN_PLACE, adaptive_values.data(), adaptive_values.size(), MPI_DOUBLE, MPI_SUM, comm);
      for (unsigned k = 0; k < pending.size(); ++k)
        {
          const double *b = &pending_before[n_av * k], *v = &adaptive_values[n_av * pending[k]];
          max_switch_jump = std::max(max_switch_jump, std::abs(v[2] - b[2]) / p0);
          if (rank == 0)
            scsv << step - 1 << ',' << b[0] << ',' << pending[k] / nx + 1 << ',' << pending[k] % nx + 1 << ',' << b[1]
                 << ',' << b[2] << ',' << v[2] << ',' << b[3] << ',' << v[3] << ',' << b[4] << ',' << v[4] << '\n';
        }
      pending.clear(), pending_before.clear();
      std::vector<bool>   sw(n_el);
      std::vector<double> measures(n_el);
      for (unsigned e = 0; e < n_el; ++e)
        sw[e] = adaptive_values[n_av * e] > 0.5, measures[e] = adaptive_values[n_av * e + 1];
      const std::vector<bool> req = adaptive.requests(sw, measures, centres);
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        const auto [col, row] = column_row(c);
        if (req[row * nx + col])
          rd->request_switch(static_cast<unsigned>(q.committed[1]), adaptive.target_slot - 1);
      });
      for (unsigned e = 0; e < n_el; ++e)
        if (req[e])
          {
            pending.push_back(e);
            pending_before.insert(pending_before.end(), &adaptive_values[n_av * e], &adaptive_values[n_av * e] + n_av);
            pending_before[pending_before.size() - n_av] = gamma; // the slot flag's place: gamma at the request
          }
      switch_requests += pending.size();
    };

    // ---- start: u = 0, the points at their packing's stress
    VectorType u(P.owned_dofs, comm), f_int(P.owned_dofs, comm);
    VectorType u_g(P.owned_dofs, P.relevant_dofs, comm), u_old_g(P.owned_dofs, P.relevant_dofs, comm);
    u_g     = u;
    u_old_g = u;
    const double dt      = time_step;
    const auto   n_steps = static_cast<unsigned long>(std::ceil(loading_time / dt - 1e-9));
    const double t_end   = n_steps * dt;
    const double v0      = final_strain * height / (t_end - 0.5 * ramp_time);
    P.internal_force(u_g, u_old_g, f_int, 0., dt);
    P.commit_state();

    std::ofstream csv, ccsv;
    if (rank == 0)
      {
        csv.open(dir + "/shear.csv");
        ccsv.open(dir + "/cells.csv");
        if (!csv || !ccsv)
          throw InputError("Output/Directory", "cannot write " + dir + "/shear.csv");
        csv << std::setprecision(10)
            << "time,step,gamma,u_top_x,u_top_y,tau_bottom,tau_top,sigma_v_bottom,tau_points,sigma_yy_points,"
               "mean_stress,porosity,coordination,mechanical_coordination,kinetic_energy,shear_work,"
               "kinetic_over_work,dem_steps,wall_s,dem_points,dem_share\n";
        ccsv << std::setprecision(10)
             << "step,gamma,row,column,y_center,porosity,coordination,mechanical_coordination,mean_rotation,"
                "max_rotation,grains,contacts,gamma_xy,sigma_xy,sigma_yy,mean_stress,eps_xx,eps_yy,slot\n";
      }
    double       R_top = 0., R_bot[3] = {0., 0., 0.}, KE = 0., W_shear = 0.;
    double       peak_tau = -1e300, max_mismatch_after_ramp = 0., max_ke_ratio_after_ramp = 0.;
    double       sigv_dev_max = 0.;
    unsigned     dem_points_last = 0;
    auto         wall_now = [&]() { return std::chrono::duration<double>(clock::now() - t0).count(); };
    auto write_rows = [&](const unsigned long n, const bool with_cells) {
      const double t = n * dt, gamma = U[3 * (ny * nx) + 0] / height;
      sample_cells(with_cells);
      const unsigned long ds = dealii::Utilities::MPI::sum(dem_steps(dems), comm);
      double   tau_pts = 0., syy = 0., pm = 0., por = 0., z = 0., zm = 0.;
      unsigned n_cells = 0, n_dem = 0; // cells with statistics (DEM cells); points on a DEM slot
      for (unsigned e = 0; e < n_el; ++e)
        {
          const double *v = &cell_values[n_pc * e];
          tau_pts += v[8] / n_el, syy += v[9] / n_el, pm += v[10] / n_el;
          const auto slot = static_cast<unsigned>(v[13]);
          n_dem += slot < grains_of_slot.size() && grains_of_slot[slot] > 0 ? 1 : 0;
          if (std::isnan(v[0]))
            continue;
          por += v[0] / n_el, z += v[1] / n_el, zm += v[2] / n_el;
          ++n_cells;
        }
      if (n_cells > 0) // the means over the DEM cells (all of them in an all-DEM run: factor 1)
        por *= double(n_el) / n_cells, z *= double(n_el) / n_cells, zm *= double(n_el) / n_cells;
      dem_points_last = n_dem;
      if (rank != 0)
        return;
      csv << t << ',' << n << ',' << gamma << ',' << U[3 * (ny * nx) + 0] << ',' << U[3 * (ny * nx) + 1] << ','
          << -R_bot[0] / area << ',' << R_top / area << ',' << R_bot[1] / area << ',' << tau_pts << ',' << syy << ','
          << pm << ',';
      if (with_cells && rd && n_cells > 0)
        csv << por << ',' << z << ',' << zm;
      else
        csv << ",,";
      csv << ',' << KE << ',' << W_shear << ',' << (W_shear > 0 ? KE / W_shear : 0.) << ',' << ds << ',' << wall_now()
          << ',' << n_dem << ',' << double(n_dem) / n_el << '\n';
      if (with_cells)
        for (unsigned e = 0; e < n_el; ++e)
          {
            const double  *v   = &cell_values[n_pc * e];
            const unsigned row = e / nx, col = e % nx;
            const unsigned slot = static_cast<unsigned>(v[13]);
            ccsv << n << ',' << gamma << ',' << row + 1 << ',' << col + 1 << ',' << (row + 0.5) * hy;
            for (unsigned k = 0; k < 5; ++k)
              ccsv << ',' << v[k];
            ccsv << ',' << (slot < grains_of_slot.size() ? grains_of_slot[slot] : 0.) << ',' << v[6];
            for (unsigned k = 7; k < 14; ++k)
              ccsv << ',' << v[k];
            ccsv << '\n';
          }
    };

    // ---- the explicit loop; row n describes u_n (forces, reactions and stresses at u_n)
    const unsigned top_x = 3 * (ny * nx) + 0, top_y = 3 * (ny * nx) + 1;
    auto           last_progress = clock::now();
    std::string    stop_reason;
    unsigned long  stop_step = n_steps;
    std::vector<double> U_prev = U;
    // the damped update v' = ((1 - c dt / 2) v + dt F / M + c dt v_ref) / (1 + c dt / 2) (c = 0: undamped)
    const double damp_lo = 1. - 0.5 * mass_damping * dt, damp_hi = 1. + 0.5 * mass_damping * dt;
    for (unsigned long n = 0; n <= n_steps; ++n)
      {
        const double t      = n * dt;
        const double u_now  = ramped_displacement(t, v0, ramp_time);
        const double u_next = ramped_displacement(t + dt, v0, ramp_time);
        // f_ext - f_int per group (f_int assembled by SolidProblem at u_n, hourglass forces included)
        nodes.sum(f_int.begin(), F);
        for (auto &f : F)
          f = -f;
        R_top    = 0.;
        R_bot[0] = R_bot[1] = R_bot[2] = 0.;
        double F_top_y = -p0 * area;
        for (unsigned g = 0; g < ng; ++g)
          {
            if (!std::isfinite(F[g]))
              throw NumericalFailure("fem dem simple shear: non-finite nodal force", n, t);
            if (row_of(g) == 0)
              R_bot[comp_of(g)] -= F[g]; // the support's force: M a - F with a = 0
            else if (row_of(g) == ny && comp_of(g) == 1)
              F_top_y += F[g];
            else if (row_of(g) == ny && comp_of(g) == 0)
              // what the driver applies: M a - F, a from the prescribed motion (at the end: -F)
              R_top += (n < n_steps ? M[g] * ((u_next - U[g]) / dt - V[g]) / dt : 0.) - F[g];
          }
        KE = 0.;
        for (unsigned g = 0; g < ng; ++g)
          KE += 0.5 * M[g] * V[g] * V[g];
        if (t >= ramp_time && n > 0)
          {
            const double tb = -R_bot[0] / area, tt = R_top / area;
            max_mismatch_after_ramp = std::max(max_mismatch_after_ramp, std::abs(tt - tb) / std::max(std::abs(tb), 1e-300));
            max_ke_ratio_after_ramp = std::max(max_ke_ratio_after_ramp, W_shear > 0 ? KE / W_shear : 0.);
            sigv_dev_max            = std::max(sigv_dev_max, std::abs(R_bot[1] / area - p0) / p0);
          }
        peak_tau = std::max(peak_tau, -R_bot[0] / area);
        const bool out_cell = n % stats_interval == 0 || n == n_steps;
        if (out_cell || n % output_interval == 0)
          write_rows(n, out_cell);
        if (n == n_steps)
          break;

        U_prev = U;
        // the affine reference from this step's velocities of the top (before the update)
        const double vref_x = damp_affine ? V[top_x] : 0., vref_y = damp_affine ? V[top_y] : 0.;
        for (unsigned g = 0; g < ng; ++g)
          {
            const unsigned row = row_of(g), c = comp_of(g);
            if (row == 0 || (row == ny && c == 2))
              V[g] = 0.; // fixed bottom; top u_z = 0
            else if (row == ny && c == 0)
              V[g] = (u_next - U[g]) / dt; // prescribed shear
            else if (row == ny && c == 1)
              continue; // the platen, below
            else
              {
                const double v_ref = c == 0 ? vref_x * row / ny : c == 1 ? vref_y * row / ny : 0.;
                V[g] = (damp_lo * V[g] + dt * F[g] / M[g] + mass_damping * dt * v_ref) / damp_hi;
              }
            U[g] += dt * V[g];
          }
        // the top platen: one vertical dof for all top nodes, loaded by -p0 W T (damped against rest)
        const double v_top = (damp_lo * V[top_y] + dt * F_top_y / M_top) / damp_hi, u_top = U[top_y] + dt * v_top;
        for (unsigned g = 0; g < ng; ++g)
          if (row_of(g) == ny && comp_of(g) == 1)
            V[g] = v_top, U[g] = u_top;
        W_shear += R_top * (u_next - u_now);

        nodes.scatter(U, u.begin());
        u_old_g = u_g;
        u_g     = u;
        try
          {
            P.internal_force(u_g, u_old_g, f_int, t + dt, dt);
          }
        catch (const std::exception &e)
          {
            // A DEM cell that cannot go on (e.g. a cell in the band sheared until it is thinner than
            // three contact cut-offs: "the periodic cell is too small for its grains"). On one rank
            // the run ends here with what it has (the last rows describe u_n, the committed state);
            // on several ranks the other ranks may be inside a collective call: re-throw.
            if (n_ranks > 1)
              throw;
            stop_reason = e.what();
            stop_step   = n;
            U           = U_prev;
            nodes.scatter(U, u.begin());
            std::cout << "fem dem simple shear: stopped at step " << n << " (gamma = " << U[top_x] / height
                      << "): " << stop_reason << std::endl;
            break;
          }
        P.commit_state();
        if (adaptive.active())
          switch_points(n + 1, U[top_x] / height);
        const auto now = clock::now();
        if (rank == 0 && std::chrono::duration<double>(now - last_progress).count() > 30.)
          {
            last_progress = now;
            std::cout << "fem dem simple shear: step " << n + 1 << " / " << n_steps << "  gamma = " << U[top_x] / height
                      << "  tau_bottom = " << -R_bot[0] / area << " Pa  wall " << wall_now() << " s" << std::endl;
          }
      }
    const double wall = prep_seconds + wall_now();

    // ---- nodes.csv: SolidProblem's final displacement of every node (the ties and BCs as applied)
    {
      const unsigned      nn = 3 * 2 * (ny + 1) * (nx + 1);
      std::vector<double> table(nn, 0.);
      for (unsigned i = 0; i < n_local; ++i)
        table[node_index[i]] = u.begin()[i];
      MPI_Allreduce(MPI_IN_PLACE, table.data(), table.size(), MPI_DOUBLE, MPI_SUM, comm);
      if (rank == 0)
        {
          std::ofstream o(dir + "/nodes.csv");
          o << std::setprecision(17) << "i,j,k,x,y,z,u_x,u_y,u_z\n";
          for (unsigned k = 0; k < 2; ++k)
            for (unsigned j = 0; j <= ny; ++j)
              for (unsigned i = 0; i <= nx; ++i)
                {
                  const unsigned b = 3 * ((k * (ny + 1) + j) * (nx + 1) + i);
                  o << i << ',' << j << ',' << k << ',' << i * hx << ',' << j * hy << ',' << k * thickness << ','
                    << table[b] << ',' << table[b + 1] << ',' << table[b + 2] << '\n';
                }
        }
    }

    // ---- summary
    const double G   = P.material->elastic_stiffness()[0][1][0][1];
    const double rho = P.material->density() * mass_scaling;
    const double cs  = std::sqrt(std::max(G, 0.) / rho);
    const double T1  = cs > 0 ? 4. * height / cs : 0.; // fundamental shear period of the layer
    Json        &s   = *ctx.summary;
    s.set("scene", "fem dem simple shear").set("ranks", n_ranks).set("cells", static_cast<unsigned long>(P.n_cells_global()));
    Json &m = s.object("metrics");
    m.set("steps", n_steps).set("time_step", dt).set("loading_time", t_end).set("ramp_time", ramp_time);
    m.set("final_shear_strain", U[top_x] / height).set("top_velocity", v0);
    m.set("vertical_stress", p0).set("mass_scaling", mass_scaling).set("mass_damping", mass_damping);
    m.set("damping_reference", damp_affine ? "affine" : "rest");
    m.set("coarse_critical_time_step_eq_2_65", P.critical_time_step());
    m.set("coarse_critical_time_step_mass_scaled", P.critical_time_step() * std::sqrt(mass_scaling));
    m.set("coarse_density_mass_scaled", rho).set("coarse_wave_speed_unscaled", P.wave_speed);
    m.set("shear_modulus_probed", G).set("shear_wave_period_mass_scaled", T1);
    m.set("loading_time_in_shear_periods", T1 > 0 ? t_end / T1 : 0.);
    m.set("imperfect_points", imperfect_points);
    m.set("adaptive_criterion", adaptive.criterion).set("adaptive_threshold", adaptive.active() ? adaptive.threshold : 0.);
    m.set("adaptive_switches", switch_requests).set("dem_points_final", dem_points_last);
    m.set("adaptive_max_switch_shear_jump_over_p0", max_switch_jump);
    m.set("peak_tau_bottom", peak_tau);
    m.set("max_top_bottom_shear_mismatch_after_ramp", max_mismatch_after_ramp);
    m.set("max_kinetic_over_shear_work_after_ramp", max_ke_ratio_after_ramp);
    m.set("max_vertical_stress_deviation_after_ramp", sigv_dev_max);
    m.set("platen_rise", U[top_y]);
    m.set("stopped_early", !stop_reason.empty()).set("last_step", stop_step);
    if (!stop_reason.empty())
      m.set("stop_reason", stop_reason);
    report_dem_metrics(m, dems, P.critical_time_step() * std::sqrt(mass_scaling), coarse_damping, comm,
                       mass_damping);
    Json &tm = s.object("timers");
    tm.set("preparation_s", prep_seconds).set("wall_s", wall);
  }
} // namespace fracas::femdem

FRACAS_REGISTER_SCENE(fracas::femdem::FemDemSimpleShearScene, "fem dem simple shear",
                      "Shear band in a simple-shear test (seed §2.3.4): nx x ny x 1 one-point hexes with DEM cells at the "
                      "points and an imperfect cell near three quarters of the height, periodic lateral faces, fixed "
                      "bottom, top sheared under a constant vertical stress; explicit central difference with mass scaling.")
