// Scene "fem dem biaxial": plane-strain biaxial compression, local against nonlocal, on several
// meshes (seed §2.3.5; see include/fracas/femdem/fem_dem_biaxial.h).
#include <deal.II/base/mpi.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/femdem/explicit_box.h>
#include <fracas/femdem/fem_dem_biaxial.h>
#include <fracas/material/nonlocal_strain_increment.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace fracas::femdem
{
  namespace
  {
    const std::string where = "Scene/Fem dem biaxial/";

    /** The top's downward displacement: a slow phase (velocity ramped over t_r to v1, reaching d1 at
        t1), a half-cosine transition over t_r to v2, then v2; without a slow phase (t1 = 0) v2 from
        the start. */
    struct TwoRateLoading
    {
      double t_r = 0., t1 = 0., v1 = 0., v2 = 0., d1 = 0.;
      double operator()(const double t) const
      {
        if (t1 <= 0.)
          return ramped_displacement(t, v2, t_r);
        if (t < t1)
          return ramped_displacement(t, v1, t_r);
        const double tau = t - t1;
        if (tau < t_r)
          return d1 + v1 * tau + (v2 - v1) * (0.5 * tau - t_r / (2. * M_PI) * std::sin(M_PI * tau / t_r));
        return d1 + v1 * t_r + 0.5 * (v2 - v1) * t_r + v2 * (tau - t_r);
      }
    };
  } // namespace

  FemDemBiaxialScene::FemDemBiaxialScene()  = default;
  FemDemBiaxialScene::~FemDemBiaxialScene() = default;

  bool FemDemBiaxialScene::parse_mesh(const std::string &text, unsigned &nx_out, unsigned &ny_out)
  {
    // the three meshes of the study (element sizes 5.0, 4.0 and 3.3 mm: all below R = 6.75 mm, so
    // every point has neighbours within the seed's 2R = 13.5 mm)
    if (text == "coarse")
      return nx_out = 8, ny_out = 21, true;
    if (text == "medium")
      return nx_out = 10, ny_out = 26, true;
    if (text == "fine")
      return nx_out = 12, ny_out = 32, true;
    const auto x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 >= text.size())
      return false;
    const std::string a = text.substr(0, x), b = text.substr(x + 1);
    auto digits = [](const std::string &s) { return !s.empty() && s.size() < 5 && std::all_of(s.begin(), s.end(), ::isdigit); };
    if (!digits(a) || !digits(b))
      return false;
    nx_out = static_cast<unsigned>(std::stoul(a));
    ny_out = static_cast<unsigned>(std::stoul(b));
    return nx_out > 0 && ny_out > 0;
  }

  void FemDemBiaxialScene::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Width", "0.04", Double(0), "Along x, the confined direction (m); seed: 40 mm.");
    prm.declare_entry("Height", "0.105", Double(0), "Along y, the loaded direction (m); seed: 105 mm.");
    prm.declare_entry("Thickness", "0.005", Double(0), "Along z, one element, plane strain (m); seed: 5 mm.");
    prm.declare_entry("Mesh", "coarse", Anything(),
                      "coarse (8 x 21 elements), medium (10 x 26), fine (12 x 32), or NXxNY (e.g. 4x10).");
    prm.declare_entry("Regularization", "local", Anything(),
                      "local (Material model/Model name = rve-driven) or nonlocal (Model name = nonlocal strain "
                      "increment around rve-driven, seed eq. 2.58); the scene checks that the material matches.");
    prm.declare_entry("Confining pressure", "416e3", Double(0), "p0 on the vertical sides (Pa); seed: as in §2.3.4, 416 kPa.");
    prm.declare_entry("Final axial strain", "0.04", Double(0), "-u_y(top) / H at the end.");
    prm.declare_entry("Loading time", "1", Double(0), "Coarse (mass-scaled) time to the final strain (s).");
    prm.declare_entry("Ramp time", "0.1", Double(0), "The top velocity rises by a half cosine over this time (s). 0: the "
                      "top moves at its velocity from the start and every node starts with the vertical velocity of "
                      "the homogeneous solution, -v y / H (no wave from the loaded top).");
    prm.declare_entry("Slow strain", "0", Double(0),
                      "A slow first phase: the axial strain reached at the Slow time (after the ramp), before a "
                      "half-cosine transition over the Ramp time to the faster rate that reaches the Final axial "
                      "strain at the Loading time. It lets the pre-peak branch span several axial periods (a peak "
                      "reached within one period is reached first at the loaded top). 0: one rate.");
    prm.declare_entry("Slow time", "0", Double(0), "The end of the slow phase (s); with Slow strain > 0.");
    prm.declare_entry("Time step", "0", Double(0), "Coarse time step (s); at most sqrt(Mass scaling) x the critical "
                      "step of eq. 2.65. 0: 0.9 x that step (each mesh its own).");
    prm.declare_entry("Mass scaling", "1", Double(0), "Factor on the coarse nodal masses (quasi-static loading).");
    prm.declare_entry("Mass damping", "0", Double(0), "c (1/s) of a mass-proportional damping force -c M (v - v_ref) on "
                      "the free dofs (0: undamped).");
    prm.declare_entry("Damping reference", "rest", dealii::Patterns::Selection("rest|affine"),
                      "v_ref of Mass damping. rest: 0 (the damping also resists the loading's own homogeneous motion, "
                      "a viscous stress of about rho c v H / 2 between top and bottom). affine: the velocity interpolated "
                      "linearly between each row's two side nodes (x) and each column's bottom and top nodes (y), so "
                      "that a homogeneous deformation is not resisted and only the non-affine motion (the ringing of "
                      "the coarse mesh, and any slow non-uniform flow) is damped; the side nodes themselves are the "
                      "reference, so their own x motion is not damped.");
    prm.declare_entry("Rough bottom fraction", "0.5", Double(0, 1),
                      "The bottom nodes with x <= this fraction of the width are fixed in x (rough), the others are "
                      "free in x (smooth); all are fixed in y. The corner x = 0 is always pinned. 0.5: the "
                      "asymmetric bottom of this scene (0: only the corner, which a homogeneous field satisfies).");
    prm.declare_entry("Top platen", "smooth", dealii::Patterns::Selection("smooth|rough|tilting"),
                      "smooth: the top nodes free in x; rough: fixed in x; tilting: smooth, and the platen rigid but "
                      "free to rotate about its centre (whose vertical displacement is the prescribed one), so it "
                      "carries no moment and a one-sided band can rotate it (the tilt is in biaxial.csv).");
    prm.declare_entry("Weak zone radius", "0", Double(0),
                      "A weak zone that starts the band (as the imperfect cells of the simple shear): the points within "
                      "this radius (m) of the zone's centre are served by the RVE of slot 'Weak zone RVE' from the "
                      "start (e.g. the packing with Grains removed > 0). 0: none.");
    prm.declare_entry("Weak zone x", "0.5", Double(0, 1), "The zone's centre, as a fraction of the width.");
    prm.declare_entry("Weak zone y", "0.5", Double(0, 1), "The zone's centre, as a fraction of the height.");
    prm.declare_entry("Weak zone RVE", "2", Integer(1, 3), "The rve-driven slot of the weak zone's points.");
    prm.declare_entry("Output interval", "10", Integer(1), "Steps between rows of biaxial.csv.");
    prm.declare_entry("Element output interval", "50", Integer(1), "Steps between the per-element rows of elements.csv.");
  }

  void FemDemBiaxialScene::parse_parameters(dealii::ParameterHandler &prm)
  {
    width            = prm.get_double("Width");
    height           = prm.get_double("Height");
    thickness        = prm.get_double("Thickness");
    mesh_name        = prm.get("Mesh");
    regularization   = prm.get("Regularization");
    p0               = prm.get_double("Confining pressure");
    final_strain     = prm.get_double("Final axial strain");
    loading_time     = prm.get_double("Loading time");
    ramp_time        = prm.get_double("Ramp time");
    time_step        = prm.get_double("Time step");
    mass_scaling     = prm.get_double("Mass scaling");
    mass_damping     = prm.get_double("Mass damping");
    damp_affine      = prm.get("Damping reference") == "affine";
    rough_fraction   = prm.get_double("Rough bottom fraction");
    top_platen       = prm.get("Top platen");
    slow_strain      = prm.get_double("Slow strain");
    slow_time        = prm.get_double("Slow time");
    output_interval  = prm.get_integer("Output interval");
    element_interval = prm.get_integer("Element output interval");
    weak_radius      = prm.get_double("Weak zone radius");
    weak_x           = prm.get_double("Weak zone x");
    weak_y           = prm.get_double("Weak zone y");
    weak_slot        = prm.get_integer("Weak zone RVE");
    require(width > 0 && height > 0 && thickness > 0, where + "Width", "the block needs positive dimensions");
    require(parse_mesh(mesh_name, nx, ny), where + "Mesh",
            "unknown mesh '" + mesh_name + "': coarse (8x21), medium (10x26), fine (12x32) or NXxNY, e.g. 4x10");
    require(regularization == "local" || regularization == "nonlocal", where + "Regularization",
            "'" + regularization + "': local or nonlocal");
    require(final_strain > 0 && final_strain < 0.5, where + "Final axial strain", "must be in (0, 0.5)");
    require(loading_time > 0, where + "Loading time", "must be positive");
    require(ramp_time < loading_time, where + "Ramp time", "must be shorter than the Loading time");
    if (slow_strain > 0.)
      {
        require(slow_strain < final_strain, where + "Slow strain", "must be below the Final axial strain");
        require(slow_time >= ramp_time && slow_time + ramp_time < loading_time, where + "Slow time",
                "must leave the Ramp time before and after it within the Loading time");
      }
    require(time_step <= loading_time, where + "Time step", "must be in [0, Loading time] (0: 0.9 x critical)");
    require(mass_scaling > 0, where + "Mass scaling", "must be positive");
  }

  void FemDemBiaxialScene::check_consistency(const fracas::RunContext &ctx) const
  {
    const auto t0  = std::chrono::steady_clock::now();
    auto      &prm = *ctx.prm;
    require(prm.get_integer("Dimension") == 3, "Dimension", "the fem dem biaxial is three-dimensional (set Dimension = 3)");
    prm.enter_subsection("Material model");
    const std::string material = prm.get("Model name");
    prm.leave_subsection();
    // the regularization asked for must be the material's (before the costly set-up)
    if (regularization == "nonlocal")
      require(material == "nonlocal strain increment", where + "Regularization",
              "nonlocal needs Material model/Model name = nonlocal strain increment (with Base model = rve-driven), "
              "not '" + material + "'");
    else
      require(material != "nonlocal strain increment", where + "Regularization",
              "local, but Material model/Model name is the nonlocal strain increment: set Regularization = nonlocal "
              "or Model name = rve-driven");
    mesh    = std::make_unique<BlockMesh>(width, height, thickness, nx, ny);
    problem = std::make_unique<SolidProblem<3>>(ctx.comm);
    problem->output_directory = ctx.output_directory;
    problem->setup(prm, *mesh, PlaneCondition::three_d); // material initialize: packings, probes; nonlocal weights
    require(problem->constraints().empty(), "Boundary conditions",
            "the fem dem biaxial imposes its own (plane strain, loaded top, confined sides, asymmetric bottom): leave "
            "the section empty");
    const double dt_cr = problem->critical_time_step() * std::sqrt(mass_scaling);
    require(time_step <= dt_cr * (1. + 1e-12), where + "Time step",
            "above the critical coarse step " + std::to_string(dt_cr) + " s (eq. 2.65 with the mass scaling)");
    if (weak_radius > 0.)
      {
        const auto *rd = rve_driven(*problem);
        require(rd != nullptr, where + "Weak zone radius", "a weak zone needs the rve-driven material (or set 0)");
        unsigned n = 0;
        problem->for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &) {
          n += in_weak_zone(c);
        });
        require(dealii::Utilities::MPI::sum(n, ctx.comm) > 0, where + "Weak zone radius",
                std::to_string(weak_radius) + " m holds no quadrature point of this mesh: enlarge it or set 0");
        require_rve_slot(*rd, weak_slot, where + "Weak zone RVE");
      }
    dt_run = time_step > 0. ? time_step : 0.9 * dt_cr;
    require(dt_run <= loading_time, where + "Time step", "0.9 x the critical step exceeds the Loading time");
    require(mass_damping * dt_run < 1., where + "Mass damping", "c dt must be below 1");
    prep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void FemDemBiaxialScene::run(fracas::RunContext &ctx)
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

    // ---- node groups: node (i, j), component; the faces z = 0 and z = T tied (plane strain)
    const double hx = width / nx, hy = height / ny;
    const DofCoordinates coords = dof_coordinates(P, comm);
    const VectorType    &px = coords.x, &py = coords.y, &pz = coords.z, &comp = coords.component;
    const unsigned        n_local = px.locally_owned_size();
    const unsigned        n_nodes = (nx + 1) * (ny + 1), ng = 3 * n_nodes;
    std::vector<unsigned> group(n_local), member(n_local);
    for (unsigned i = 0; i < n_local; ++i)
      {
        const auto ir = static_cast<unsigned>(std::lround(px.begin()[i] / hx));
        const auto j  = static_cast<unsigned>(std::lround(py.begin()[i] / hy));
        const auto k  = static_cast<unsigned>(std::lround(pz.begin()[i] / thickness));
        const auto c  = static_cast<unsigned>(comp.begin()[i]);
        group[i]      = 3 * (j * (nx + 1) + ir) + c;
        member[i]     = k;
      }
    const NodeGroups    nodes(ng, 2, group, member, comm);
    std::vector<double> M, U(ng, 0.), V(ng, 0.), F(ng, 0.);
    nodes.sum(P.lumped_mass.begin(), M);
    for (auto &m : M)
      m *= mass_scaling;
    auto col_of  = [&](const unsigned g) { return (g / 3) % (nx + 1); };
    auto row_of  = [&](const unsigned g) { return (g / 3) / (nx + 1); };
    auto comp_of = [](const unsigned g) { return g % 3; };
    auto gid     = [&](const unsigned i, const unsigned j, const unsigned c) { return 3 * (j * (nx + 1) + i) + c; };
    // the bottom's rough part (fixed in x): x <= fraction W, and always the corner
    std::vector<char> bottom_fixed_x(nx + 1, 0);
    unsigned          n_rough = 0;
    for (unsigned i = 0; i <= nx; ++i)
      if (i == 0 || i * hx <= rough_fraction * width * (1. + 1e-12))
        bottom_fixed_x[i] = 1, ++n_rough;
    // the top platen: rough (its nodes fixed in x), or tilting (rigid, free to rotate about its centre by theta)
    const bool rough_top = top_platen == "rough", tilting = top_platen == "tilting";
    double     theta = 0., omega = 0., J_top = 0.; // the tilt, its rate, the inertia sum M_i (x_i - W/2)^2
    auto       lever = [&](const unsigned i) { return i * hx - 0.5 * width; };
    for (unsigned i = 0; i <= nx; ++i)
      J_top += M[gid(i, ny, 1)] * lever(i) * lever(i);
    // the top's vertical displacement at its centre (the prescribed one; with a tilt the corners differ)
    auto u_top_centre = [&]() { return U[gid(0, ny, 1)] + theta * 0.5 * width; };
    // a free dof: integrated by the explicit loop (the others are prescribed)
    auto free_dof = [&](const unsigned g) {
      const unsigned j = row_of(g), c = comp_of(g);
      if (c == 2)
        return false; // plane strain
      if (j == 0)
        return c == 0 && !bottom_fixed_x[col_of(g)];
      if (j == ny)
        return c == 0 && !rough_top; // u_y prescribed (the centre's, with a tilt)
      return true;
    };
    const double area = width * thickness;

    // ---- the weak zone: its points are served by the weak slot from the start
    unsigned weak_points = 0;
    if (weak_radius > 0. && rd)
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        if (in_weak_zone(c))
          {
            rd->request_switch(static_cast<unsigned>(q.committed[1]), weak_slot - 1);
            ++weak_points;
          }
      });
    weak_points = dealii::Utilities::MPI::sum(weak_points, comm);

    // ---- per-element samples (gathered by element number; each point has one owner: exact)
    const unsigned      n_el = nx * ny, n_pc = 9;
    std::vector<double> el(n_pc * n_el);
    // [eps_xx, eps_yy, gamma_xy, sigma_xx, sigma_yy, sigma_xy, mean stress, slot, packing variant of the first DEM RVE]
    auto sample = [&]() {
      std::fill(el.begin(), el.end(), 0.);
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        const unsigned col = std::min(nx - 1, static_cast<unsigned>(c[0] / hx));
        const unsigned row = std::min(ny - 1, static_cast<unsigned>(c[1] / hy));
        double        *v   = &el[n_pc * (row * nx + col)];
        v[0] = q.strain[0][0], v[1] = q.strain[1][1], v[2] = 2. * q.strain[0][1];
        v[3] = q.stress[0][0], v[4] = q.stress[1][1], v[5] = q.stress[0][1];
        v[6] = -dealii::trace(q.stress) / 3.;
        v[7] = rd ? q.committed[0] : 0.;
        v[8] = dems.empty() ? 0. : dems.front()->variant_of(c);
      });
      MPI_Allreduce(MPI_IN_PLACE, el.data(), el.size(), MPI_DOUBLE, MPI_SUM, comm);
    };

    // ---- start: u = 0, the points at their packing's stress
    VectorType u(P.owned_dofs, comm), f_int(P.owned_dofs, comm);
    VectorType u_g(P.owned_dofs, P.relevant_dofs, comm), u_old_g(P.owned_dofs, P.relevant_dofs, comm);
    u_g     = u;
    u_old_g = u;
    const double dt      = dt_run;
    const auto   n_steps = static_cast<unsigned long>(std::ceil(loading_time / dt - 1e-9));
    const double t_end   = n_steps * dt;
    TwoRateLoading load;
    load.t_r = ramp_time;
    if (slow_strain > 0.)
      {
        load.t1 = slow_time;
        load.d1 = slow_strain * height;
        load.v1 = load.d1 / (slow_time - 0.5 * ramp_time);
        load.v2 = (final_strain * height - load.d1 - 0.5 * ramp_time * load.v1) / (t_end - slow_time - 0.5 * ramp_time);
        if (!(load.v2 > 0.))
          throw InputError(where + "Slow strain", "leaves no room for the fast phase (its velocity would not be positive)");
      }
    else
      load.v2 = final_strain * height / (t_end - 0.5 * ramp_time);
    const double v0 = load.v2;
    P.internal_force(u_g, u_old_g, f_int, 0., dt);
    P.commit_state();

    std::ofstream csv, ecsv;
    if (rank == 0)
      {
        csv.open(dir + "/biaxial.csv");
        ecsv.open(dir + "/elements.csv");
        if (!csv || !ecsv)
          throw InputError("Output/Directory", "cannot write " + dir + "/biaxial.csv");
        csv << std::setprecision(10)
            << "time,step,axial_strain,u_top,sigma_axial_top,sigma_axial_bottom,q_top,q_bottom,sigma_xx_points,"
               "sigma_yy_points,mean_stress_points,lateral_strain,volumetric_strain,kinetic_energy,work,"
               "kinetic_over_work,dem_steps,wall_s,top_tilt,top_moment\n";
        ecsv << std::setprecision(10)
             << "step,axial_strain,row,column,x_center,y_center,eps_xx,eps_yy,gamma_xy,sigma_xx,sigma_yy,sigma_xy,"
                "mean_stress,slot,variant\n";
      }
    double R_top = 0., R_bot = 0., KE = 0., W_ext = 0.;
    double M_top = 0., max_moment_ratio_after_ramp = 0.; // the driver's moment on the specimen about the top's centre
    double peak_q = -1e300, peak_strain = 0., max_mismatch_after_ramp = 0., max_ke_ratio_after_ramp = 0.;
    double min_ke_ratio_after_ramp = 1e300;
    double sxx_dev_max = 0.;
    auto   wall_now = [&]() { return std::chrono::duration<double>(clock::now() - t0).count(); };
    auto   write_rows = [&](const unsigned long n, const bool with_elements) {
      const double t = n * dt, u_top = u_top_centre(), strain = -u_top / height;
      sample();
      const unsigned long ds = dealii::Utilities::MPI::sum(dem_steps(dems), comm);
      double sxx = 0., syy = 0., pm = 0.;
      for (unsigned e = 0; e < n_el; ++e)
        sxx += el[n_pc * e + 3] / n_el, syy += el[n_pc * e + 4] / n_el, pm += el[n_pc * e + 6] / n_el;
      // lateral strain: the mean of the sides' x displacements at mid height; volumetric (plane strain)
      double ul = 0., ur = 0.;
      for (unsigned j = 0; j <= ny; ++j)
        ul += U[gid(0, j, 0)] / (ny + 1), ur += U[gid(nx, j, 0)] / (ny + 1);
      const double lat = (ur - ul) / width;
      if (rank != 0)
        return;
      const double sa_top = -R_top / area, sa_bot = -R_bot / area;
      csv << t << ',' << n << ',' << strain << ',' << u_top << ',' << sa_top << ',' << sa_bot << ',' << sa_top - p0
          << ',' << sa_bot - p0 << ',' << sxx << ',' << syy << ',' << pm << ',' << lat << ',' << lat - strain << ','
          << KE << ',' << W_ext << ',' << (W_ext > 0 ? KE / W_ext : 0.) << ',' << ds << ',' << wall_now() << ','
          << theta << ',' << M_top << '\n';
      if (with_elements)
        for (unsigned e = 0; e < n_el; ++e)
          {
            const double  *v   = &el[n_pc * e];
            const unsigned row = e / nx, col = e % nx;
            ecsv << n << ',' << strain << ',' << row + 1 << ',' << col + 1 << ',' << (col + 0.5) * hx << ','
                 << (row + 0.5) * hy;
            for (unsigned k = 0; k < n_pc; ++k)
              ecsv << ',' << v[k];
            ecsv << '\n';
          }
    };

    // ---- the explicit loop; row n describes u_n (forces, reactions and stresses at u_n)
    auto                last_progress = clock::now();
    std::string         stop_reason;
    unsigned long       stop_step = n_steps;
    std::vector<double> U_prev    = U;
    // Ramp time = 0: the specimen starts with the homogeneous solution's vertical velocity profile
    // v_y = -v y / H (v the top's first velocity), so no wave runs down from the loaded top (the
    // usual start of a quasi-static explicit run; a peak reached before such a wave has settled is
    // reached first at the top, which then takes the deformation)
    if (ramp_time <= 0.)
      {
        const double v_start = slow_strain > 0. ? load.v1 : load.v2;
        for (unsigned g = 0; g < ng; ++g)
          if (comp_of(g) == 1 && row_of(g) > 0)
            V[g] = -v_start * row_of(g) * hy / height;
      }
    const double        damp_lo = 1. - 0.5 * mass_damping * dt, damp_hi = 1. + 0.5 * mass_damping * dt;
    std::vector<double> V_ref(ng, 0.); // the damping's reference velocity (0: Damping reference = rest)
    for (unsigned long n = 0; n <= n_steps; ++n)
      {
        const double t      = n * dt;
        const double u_now  = -load(t);
        const double u_next = -load(t + dt);
        nodes.sum(f_int.begin(), F);
        for (auto &f : F)
          f = -f;
        // the confining pressure on the sides: p0 T times the node's tributary length (reference
        // configuration, as the small-strain stresses are: a pressure over the current, shortened
        // length would lower the confinement of the most compressed rows by their strain, a softening
        // of this model's own that gathered the deformation in the top rows)
        for (const unsigned i : {0u, nx})
          for (unsigned j = 0; j <= ny; ++j)
            F[gid(i, j, 0)] += (i == 0 ? 1. : -1.) * p0 * thickness * hy * (j == 0 || j == ny ? 0.5 : 1.);
        // the tilting platen: J alpha = the moment of the top nodes' forces about the centre (damped as the free
        // dofs, referred to no rotation: the homogeneous compression does not tilt it)
        double theta_next = 0.;
        if (tilting && n < n_steps)
          {
            double moment = 0.;
            for (unsigned i = 0; i <= nx; ++i)
              moment += F[gid(i, ny, 1)] * lever(i);
            omega      = (damp_lo * omega + dt * moment / J_top) / damp_hi;
            theta_next = theta + dt * omega;
          }
        // the top nodes' next vertical displacement
        auto top_next = [&](const unsigned i) { return tilting ? u_next + theta_next * lever(i) : u_next; };
        R_top = 0., R_bot = 0., M_top = 0.;
        for (unsigned g = 0; g < ng; ++g)
          {
            if (!std::isfinite(F[g]))
              throw NumericalFailure("fem dem biaxial: non-finite nodal force", n, t);
            if (comp_of(g) != 1)
              continue;
            if (row_of(g) == 0)
              R_bot -= F[g]; // the support's force: M a - F with a = 0 (upwards positive)
            else if (row_of(g) == ny)
              {
                // what the driver applies: M a - F, a from the prescribed motion (at the end: -F)
                const double f = (n < n_steps ? M[g] * ((top_next(col_of(g)) - U[g]) / dt - V[g]) / dt : 0.) - F[g];
                R_top += f;
                M_top += f * lever(col_of(g));
              }
          }
        R_bot = -R_bot; // as the top: the force on the specimen, negative in compression
        KE    = 0.;
        for (unsigned g = 0; g < ng; ++g)
          KE += 0.5 * M[g] * V[g] * V[g];
        const double q_now = -R_top / area - p0;
        if (t >= ramp_time && n > 0)
          {
            max_mismatch_after_ramp = std::max(max_mismatch_after_ramp, std::abs(R_top - R_bot) / std::max(std::abs(R_bot), 1e-300));
            max_ke_ratio_after_ramp = std::max(max_ke_ratio_after_ramp, W_ext > 0 ? KE / W_ext : 0.);
            max_moment_ratio_after_ramp =
              std::max(max_moment_ratio_after_ramp, std::abs(M_top) / std::max(std::abs(R_top) * width, 1e-300));
          }
        if (q_now > peak_q)
          peak_q = q_now, peak_strain = -u_top_centre() / height;
        // A blow-up: the kinetic energy passes the work done on the specimen and has grown a
        // hundredfold from its lowest share. Every healthy run here stays below 0.04 past its first
        // tenth; an averaged strain with near-zero or negative weight eigenvalues on a fine mesh
        // grows past the peak (results/fem_dem_biaxial_dm.md). KE and W_ext are the same on every
        // rank, so all ranks stop at the same step.
        if (t >= ramp_time && n > 0 && W_ext > 0.)
          {
            const double ratio = KE / W_ext;
            if (ratio > 0.)
              min_ke_ratio_after_ramp = std::min(min_ke_ratio_after_ramp, ratio);
            if (ratio > 1. && ratio > 100. * min_ke_ratio_after_ramp)
              {
                std::ostringstream why;
                why << "the kinetic energy is " << ratio << " times the work done on the specimen (its lowest share was "
                    << min_ke_ratio_after_ramp << "): the explicit solution is unstable";
                stop_reason = why.str();
                stop_step   = n;
                write_rows(n, true);
                std::cout << "fem dem biaxial: stopped at step " << n << " (axial strain " << -u_top_centre() / height
                          << "): " << stop_reason << std::endl;
                break;
              }
          }
        const bool out_el = n % element_interval == 0 || n == n_steps;
        if (out_el || n % output_interval == 0)
          {
            write_rows(n, out_el);
            if (t >= ramp_time && n > 0)
              {
                double sxx = 0.;
                for (unsigned e = 0; e < n_el; ++e)
                  sxx += el[n_pc * e + 3] / n_el;
                sxx_dev_max = std::max(sxx_dev_max, std::abs(-sxx - p0) / p0);
              }
          }
        if (n == n_steps)
          break;

        U_prev = U;
        if (damp_affine && mass_damping > 0.)
          for (unsigned g = 0; g < ng; ++g)
            {
              // the affine reference from this step's velocities (before the update)
              const unsigned i = col_of(g), j = row_of(g), c = comp_of(g);
              if (c == 0)
                V_ref[g] = V[gid(0, j, 0)] + (double(i) / nx) * (V[gid(nx, j, 0)] - V[gid(0, j, 0)]);
              else if (c == 1)
                V_ref[g] = V[gid(i, 0, 1)] + (double(j) / ny) * (V[gid(i, ny, 1)] - V[gid(i, 0, 1)]);
            }
        for (unsigned g = 0; g < ng; ++g)
          {
            if (free_dof(g))
              V[g] = (damp_lo * V[g] + dt * F[g] / M[g] + mass_damping * dt * V_ref[g]) / damp_hi;
            else if (row_of(g) == ny && comp_of(g) == 1)
              V[g] = (top_next(col_of(g)) - U[g]) / dt; // the loaded top
            else
              V[g] = 0.;
            U[g] += dt * V[g];
          }
        W_ext += R_top * (u_next - u_now);
        theta = theta_next;

        nodes.scatter(U, u.begin());
        u_old_g = u_g;
        u_g     = u;
        try
          {
            P.internal_force(u_g, u_old_g, f_int, t + dt, dt);
          }
        catch (const std::exception &e)
          {
            // a DEM cell that cannot go on: on one rank the run ends with what it has (the last rows
            // describe the committed state); on several ranks the others may be in a collective call
            if (n_ranks > 1)
              throw;
            stop_reason = e.what();
            stop_step   = n;
            U           = U_prev;
            nodes.scatter(U, u.begin());
            theta = theta_next - dt * omega; // U is back at step n
            std::cout << "fem dem biaxial: stopped at step " << n << " (axial strain " << -u_top_centre() / height
                      << "): " << stop_reason << std::endl;
            break;
          }
        P.commit_state();
        const auto now = clock::now();
        if (rank == 0 && std::chrono::duration<double>(now - last_progress).count() > 30.)
          {
            last_progress = now;
            std::cout << "fem dem biaxial (" << mesh_name << ", " << regularization << "): step " << n + 1 << " / "
                      << n_steps << "  axial strain " << -u_top_centre() / height << "  q " << q_now << " Pa  wall "
                      << wall_now() << " s" << std::endl;
          }
      }
    const double wall = prep_seconds + wall_now();

    // ---- summary
    const double E   = P.material->elastic_stiffness()[1][1][1][1];
    const double rho = P.material->density() * mass_scaling;
    const double cp  = std::sqrt(std::max(E, 0.) / rho);
    const double T1  = cp > 0 ? 4. * height / cp : 0.; // fundamental axial period of the column (fixed-free)
    Json        &s   = *ctx.summary;
    s.set("scene", "fem dem biaxial").set("ranks", n_ranks).set("cells", static_cast<unsigned long>(P.n_cells_global()));
    Json &m = s.object("metrics");
    m.set("mesh", mesh_name).set("elements_x", nx).set("elements_y", ny).set("regularization", regularization);
    m.set("steps", n_steps).set("time_step", dt).set("loading_time", t_end).set("ramp_time", ramp_time);
    m.set("final_axial_strain", -u_top_centre() / height).set("top_velocity", v0);
    m.set("slow_strain", slow_strain).set("slow_time", slow_time).set("slow_top_velocity", load.v1);
    m.set("confining_pressure", p0).set("mass_scaling", mass_scaling).set("mass_damping", mass_damping);
    m.set("damping_reference", damp_affine ? "affine" : "rest");
    m.set("weak_zone_radius", weak_radius).set("weak_zone_points", weak_points);
    m.set("rough_bottom_nodes", n_rough).set("top_platen", top_platen).set("final_top_tilt", theta);
    m.set("max_top_moment_over_force_width_after_ramp", max_moment_ratio_after_ramp);
    m.set("coarse_critical_time_step_eq_2_65", P.critical_time_step());
    m.set("coarse_critical_time_step_mass_scaled", P.critical_time_step() * std::sqrt(mass_scaling));
    m.set("p_wave_modulus_probed", E).set("axial_period_mass_scaled", T1);
    m.set("loading_time_in_axial_periods", T1 > 0 ? t_end / T1 : 0.);
    m.set("peak_q", peak_q).set("peak_axial_strain", peak_strain);
    m.set("max_top_bottom_mismatch_after_ramp", max_mismatch_after_ramp);
    m.set("max_kinetic_over_work_after_ramp", max_ke_ratio_after_ramp);
    m.set("max_points_sigma_xx_deviation_after_ramp", sxx_dev_max);
    m.set("stopped_early", !stop_reason.empty()).set("last_step", stop_step);
    if (!stop_reason.empty())
      m.set("stop_reason", stop_reason);
    if (auto *nl = dynamic_cast<const NonlocalStrainIncrement<3> *>(P.material.get()))
      {
        // the self weight alpha*_II of the nonlocal average (eq. 2.58): its spread over the points
        double w_min = 1e300, w_max = -1e300, w_sum = 0.;
        unsigned long n_pts = 0;
        P.for_each_point([&](const dealii::Point<3> &, double, const QuadraturePointState<3> &q) {
          const double w = q.committed[nl->self_weight_index()];
          w_min = std::min(w_min, w), w_max = std::max(w_max, w), w_sum += w, ++n_pts;
        });
        w_min = dealii::Utilities::MPI::min(w_min, comm);
        w_max = dealii::Utilities::MPI::max(w_max, comm);
        w_sum = dealii::Utilities::MPI::sum(w_sum, comm);
        n_pts = dealii::Utilities::MPI::sum(n_pts, comm);
        m.set("nonlocal_self_weight_min", w_min).set("nonlocal_self_weight_max", w_max);
        m.set("nonlocal_self_weight_mean", n_pts ? w_sum / n_pts : 0.);
        m.set("nonlocal_weights_smallest_eigenvalue_bound", P.nonlocal_eigenvalue_bound);
      }
    report_dem_metrics(m, dems, P.critical_time_step() * std::sqrt(mass_scaling), 0., comm, mass_damping);
    Json &tm = s.object("timers");
    tm.set("preparation_s", prep_seconds).set("wall_s", wall);
  }
} // namespace fracas::femdem

FRACAS_REGISTER_SCENE(fracas::femdem::FemDemBiaxialScene, "fem dem biaxial",
                      "Plane-strain biaxial compression (seed §2.3.5): nx x ny x 1 one-point hexes with DEM cells at "
                      "the points, local or driven by the nonlocal strain increment (eq. 2.58), loaded top, constant "
                      "confining pressure on the sides, asymmetric (partly rough) bottom; explicit central difference "
                      "with mass scaling.")
