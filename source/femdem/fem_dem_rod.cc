// Scene "fem dem rod": the granular rod of seed §2.3.3 (see include/fracas/femdem/fem_dem_rod.h).
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/femdem/dem_rve.h>
#include <fracas/femdem/explicit_box.h>
#include <fracas/femdem/fem_dem_rod.h>
#include <fracas/rve/rve_driven.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numeric>

namespace fracas::femdem
{
  namespace
  {
    const std::string where = "Scene/Fem dem rod/";

    /** The rod's mesh: 1 x 1 x N hexes along z, faces named x_min ... z_max (colorized). */
    class RodMesh : public MeshScene<3>
    {
    public:
      RodMesh(const double L, const double W, const unsigned n) : L(L), W(W), n(n) {}
      void parse_parameters(dealii::ParameterHandler &) override {}
      void create_mesh(dealii::parallel::distributed::Triangulation<3> &tria) const override
      {
        dealii::GridGenerator::subdivided_hyper_rectangle(tria, {1u, 1u, n}, dealii::Point<3>(0, 0, 0),
                                                          dealii::Point<3>(W, W, L), true);
      }
      std::map<std::string, dealii::types::boundary_id> boundary_names() const override
      {
        return {{"x_min", 0}, {"x_max", 1}, {"y_min", 2}, {"y_max", 3}, {"z_min", 4}, {"z_max", 5}};
      }

    private:
      double   L, W;
      unsigned n;
    };
  } // namespace

  FemDemRodScene::FemDemRodScene()  = default;
  FemDemRodScene::~FemDemRodScene() = default;

  void FemDemRodScene::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Length", "0.1", Double(0), "Rod length along z (m); seed: 100 mm.");
    prm.declare_entry("Width", "0.01", Double(0), "Square cross-section side (m); seed: 10 mm.");
    prm.declare_entry("Elements", "10", Integer(1), "One-point hexes in a row; seed: 10.");
    prm.declare_entry("Amplitude", "1e-4", Double(0), "Transverse end displacement amplitude a (m); seed: 0.1 mm.");
    prm.declare_entry("Frequency", "1e4", Double(0), "f of u_y = a sin(2 pi f t) at z = L (Hz); seed: 10 kHz.");
    prm.declare_entry("End time", "1e-3", Double(0), "s; seed: 1 ms.");
    prm.declare_entry("Time step", "1e-6", Double(0), "Coarse time step (s); seed: 1 us. Must not exceed the "
                      "critical step of eq. 2.65.");
    prm.declare_entry("Probe element", "9", Integer(1), "Element (1 = at the fixed end) whose point is recorded.");
    prm.declare_entry("Cell statistics interval", "10", Integer(1),
                      "Steps between the porosity / coordination-number samples of the probe's DEM cell.");
    prm.declare_entry("Coarse damping ratio", "0", Double(0, 1), "xi^c of eqs. 2.65-2.66 (no damping is applied).");
  }

  void FemDemRodScene::parse_parameters(dealii::ParameterHandler &prm)
  {
    length         = prm.get_double("Length");
    width          = prm.get_double("Width");
    n_elements     = prm.get_integer("Elements");
    amplitude      = prm.get_double("Amplitude");
    frequency      = prm.get_double("Frequency");
    end_time       = prm.get_double("End time");
    time_step      = prm.get_double("Time step");
    probe_element  = prm.get_integer("Probe element");
    stats_interval = prm.get_integer("Cell statistics interval");
    coarse_damping = prm.get_double("Coarse damping ratio");
    require(length > 0 && width > 0, where + "Length", "the rod needs a positive length and width");
    require(end_time > 0, where + "End time", "must be positive");
    require(time_step > 0 && time_step <= end_time, where + "Time step", "must be in (0, End time]");
    require(probe_element <= n_elements, where + "Probe element",
            "element " + std::to_string(probe_element) + " does not exist (Elements = " + std::to_string(n_elements) + ")");
  }

  void FemDemRodScene::check_consistency(const fracas::RunContext &ctx) const
  {
    const auto t0  = std::chrono::steady_clock::now();
    auto      &prm = *ctx.prm;
    require(prm.get_integer("Dimension") == 3, "Dimension", "the fem dem rod is three-dimensional (set Dimension = 3)");
    mesh    = std::make_unique<RodMesh>(length, width, n_elements);
    problem = std::make_unique<SolidProblem<3>>(ctx.comm);
    problem->output_directory = ctx.output_directory;
    problem->setup(prm, *mesh, PlaneCondition::three_d); // material initialize: packing, probes
    require(problem->constraints().empty(), "Boundary conditions",
            "the fem dem rod imposes its own (fixed end, driven end, periodic sides): leave the section empty");
    require(time_step <= problem->critical_time_step() * (1. + 1e-12), where + "Time step",
            "above the critical coarse step " + std::to_string(problem->critical_time_step()) + " s (eq. 2.65)");
    prep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void FemDemRodScene::run(fracas::RunContext &ctx)
  {
    using clock          = std::chrono::steady_clock;
    if (!problem)
      check_consistency(ctx);
    const auto        t0      = clock::now();
    const MPI_Comm    comm    = ctx.comm;
    const unsigned    rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned    n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string dir     = ctx.output_directory.empty() ? "." : ctx.output_directory;
    SolidProblem<3>  &P       = *problem;

    // The DEM RVEs of the material: counters, time steps, the probe's cell.
    const auto *rd   = rve_driven(P);
    const auto  dems = dem_rves(rd);

    // Owned dofs -> (layer of nodes, component); every layer moves as one slice (periodic sides).
    const unsigned  n_layers = n_elements + 1;
    const double    h        = length / n_elements;
    VectorType      zpos(P.owned_dofs, comm), comp(P.owned_dofs, comm), corner(P.owned_dofs, comm);
    P.interpolate_nodal([](const dealii::Point<3> &x) { return dealii::Tensor<1, 3>({x[2], x[2], x[2]}); }, zpos);
    const double W = width;
    P.interpolate_nodal(
      [W](const dealii::Point<3> &x) {
        const double k = (x[0] > 0.5 * W ? 1. : 0.) + (x[1] > 0.5 * W ? 2. : 0.);
        return dealii::Tensor<1, 3>({k, k, k});
      },
      corner);
    P.interpolate_nodal([](const dealii::Point<3> &) { return dealii::Tensor<1, 3>({0., 1., 2.}); }, comp);
    // Slice sums add the four corner nodes of a slice in a fixed order (by position, not by dof
    // number, which depends on the partition), so that 1 and N ranks run the same arithmetic.
    const unsigned        n_local = zpos.locally_owned_size();
    const unsigned        ng      = 3 * n_layers;
    std::vector<unsigned> group(n_local), member(n_local);
    for (unsigned i = 0; i < n_local; ++i)
      {
        group[i]  = 3 * static_cast<unsigned>(std::lround(zpos.begin()[i] / h)) + static_cast<unsigned>(comp.begin()[i]);
        member[i] = static_cast<unsigned>(corner.begin()[i]);
      }
    const NodeGroups    slices(ng, 4, group, member, comm);
    std::vector<double> M(ng, 0.), U(ng, 0.), V(ng, 0.), F(ng, 0.);
    const double        area       = width * width;
    auto                slice_sums = [&](const double *owned, std::vector<double> &out) { slices.sum(owned, out); };
    // Slice masses: rho V / 2 from each element a slice touches (the lumped mass of a box hex is
    // rho V / 8 per node); SolidProblem's lumped masses, whose last bits depend on the partition,
    // must sum to the same (checked).
    slice_sums(P.lumped_mass.begin(), F);
    const double rho = P.material->density();
    double       mass_consistency = 0.;
    for (unsigned g = 0; g < ng; ++g)
      {
        const unsigned layer = g / 3;
        M[g]             = 0.5 * rho * area * h * ((layer > 0 ? 1. : 0.) + (layer < n_elements ? 1. : 0.));
        mass_consistency = std::max(mass_consistency, std::abs(F[g] - M[g]) / M[g]);
      }
    require(mass_consistency < 1e-10, "Scene/Fem dem rod", "the slice masses do not match SolidProblem's lumped mass");
    VectorType u(P.owned_dofs, comm), f_int(P.owned_dofs, comm);

    // The internal force of a slice from the stresses of the two elements it joins: with the four
    // nodes of a cross-section moving together, the one-point hex's nodal forces V sigma grad N_a
    // summed over its top nodes are exactly A sigma . e_z (the lateral components cancel, the
    // hourglass modes are not excited), and -A sigma . e_z over its bottom nodes. Taken from the
    // point stresses (each has one owner, so gathering them is exact) rather than from the
    // assembled f_int, whose last bits depend on the partition; SolidProblem's f_int is compared
    // with it every step (slice_force_consistency in summary.json).
    std::vector<double> sig_all(6 * n_elements, 0.), F_check(ng, 0.);
    double              consistency = 0.;
    auto                slice_forces = [&](std::vector<double> &out) {
      std::fill(sig_all.begin(), sig_all.end(), 0.);
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        const unsigned e = std::min<unsigned>(n_elements - 1, static_cast<unsigned>(c[2] / h));
        for (unsigned k = 0; k < 6; ++k)
          sig_all[6 * e + k] = q.stress.access_raw_entry(k);
      });
      MPI_Allreduce(MPI_IN_PLACE, sig_all.data(), sig_all.size(), MPI_DOUBLE, MPI_SUM, comm);
      static constexpr unsigned iz[3] = {4, 5, 2}; // raw entries xz, yz, zz
      std::fill(out.begin(), out.end(), 0.);
      for (unsigned e = 0; e < n_elements; ++e)
        for (unsigned c = 0; c < 3; ++c)
          {
            const double f = area * sig_all[6 * e + iz[c]];
            out[3 * e + c] += f;       // -f_int on the bottom slice of e
            out[3 * (e + 1) + c] -= f; // -f_int on its top slice
          }
      slice_sums(f_int.begin(), F_check);
      double scale = 0.;
      for (unsigned g = 0; g < ng; ++g)
        scale = std::max(scale, std::abs(out[g]));
      for (unsigned g = 0; g < ng; ++g)
        consistency = std::max(consistency, std::abs(out[g] + F_check[g]) / std::max(scale, 1e-300));
    };

    VectorType u_g(P.owned_dofs, P.relevant_dofs, comm), u_old_g(P.owned_dofs, P.relevant_dofs, comm);
    const double dt      = time_step;
    const auto   n_steps = static_cast<unsigned long>(std::llround(end_time / dt));
    const double omega   = 2. * M_PI * frequency;

    // The probe point: stress, strain, and (every stats_interval steps) its cell's statistics.
    const double z_probe = (probe_element - 0.5) * h;
    auto         probe   = [&](const bool with_cell, std::vector<double> &out) {
      out.assign(16, 0.); // found, sigma (6), eps (6), porosity, coordination, mechanical coordination
      P.for_each_point([&](const dealii::Point<3> &c, double, const QuadraturePointState<3> &q) {
        if (std::abs(c[2] - z_probe) > 0.25 * h)
          return;
        out[0] = 1.;
        for (unsigned k = 0; k < 6; ++k)
          {
            out[1 + k] = q.stress.access_raw_entry(k);
            out[7 + k] = q.strain.access_raw_entry(k);
          }
        dem::CellStatistics s;
        if (with_cell && rd && !dems.empty() && committed_cell_statistics(*rd, q, s))
          {
            out[13] = s.porosity;
            out[14] = s.coordination;
            out[15] = s.mechanical_coordination;
          }
      });
      MPI_Allreduce(MPI_IN_PLACE, out.data(), out.size(), MPI_DOUBLE, MPI_SUM, comm);
    };

    // Start: u = 0, the points at the packing's stress; the end traction holds the axial stress.
    u_g     = u;
    u_old_g = u;
    P.internal_force(u_g, u_old_g, f_int, 0., dt);
    P.commit_state();
    std::vector<double> pr;
    probe(true, pr);
    // raw entries: xx yy zz xy xz yz (tension positive); the end traction sigma_0 . e_z balances
    // f_int of the end slice at u = 0 (its y component is taken by the prescribed motion)
    const double sigma_zz0 = pr[1 + 2];
    const double F_end[3]  = {pr[1 + 4] * area, pr[1 + 5] * area, sigma_zz0 * area};

    std::ofstream csv;
    if (rank == 0)
      {
        csv.open(dir + "/rod.csv");
        if (!csv)
          throw InputError("Output/Directory", "cannot write " + dir + "/rod.csv");
        csv << std::setprecision(17)
            << "time,step,u_end_y,reaction_end_y,u_probe_y,eps_zz,gamma_yz,sigma_zz,sigma_yz,sigma_xx,sigma_yy,"
               "porosity,coordination,mechanical_coordination,dem_steps,wall_s\n";
      }
    auto write_row = [&](const double t, const unsigned long n, const double R, const std::vector<double> &p,
                         const bool cell) {
      const unsigned long ds = dealii::Utilities::MPI::sum(dem_steps(dems), comm);
      if (rank != 0)
        return;
      // raw entries of a SymmetricTensor<2,3>: xx yy zz xy xz yz
      csv << t << ',' << n << ',' << U[3 * n_elements + 1] << ',' << R << ',' << U[3 * (probe_element) + 1] << ','
          << p[7 + 2] << ',' << 2. * p[7 + 5] << ',' << p[1 + 2] << ',' << p[1 + 5] << ',' << p[1 + 0] << ','
          << p[1 + 1] << ',';
      if (cell)
        csv << p[13] << ',' << p[14] << ',' << p[15];
      else
        csv << ",,";
      csv << ',' << ds << ',' << std::chrono::duration<double>(clock::now() - t0).count() << '\n';
    };
    write_row(0., 0, 0., pr, true);

    auto       last_progress = clock::now();
    double     R             = 0.;
    const auto run_start     = clock::now();
    for (unsigned long n = 0; n < n_steps; ++n)
      {
        const double t = n * dt;
        // f_ext - f_int per slice, f_int from the element stresses (see slice_forces)
        slice_forces(F);
        for (unsigned c = 0; c < 3; ++c)
          F[3 * n_elements + c] += F_end[c];
        for (unsigned g = 0; g < ng; ++g)
          {
            const unsigned layer = g / 3, c = g % 3;
            if (layer == 0)
              V[g] = 0.; // fixed end
            else if (layer == n_elements && c == 1)
              {
                const double v_new = (amplitude * std::sin(omega * (t + dt)) - U[g]) / dt;
                R                  = M[g] * (v_new - V[g]) / dt - F[g]; // what the driver applies
                V[g]               = v_new;
              }
            else
              V[g] += dt * F[g] / M[g];
            U[g] += dt * V[g];
          }
        slices.scatter(U, u.begin());
        u_old_g = u_g;
        u_g     = u;
        P.internal_force(u_g, u_old_g, f_int, t + dt, dt);
        P.commit_state();

        const bool cell = (n + 1) % stats_interval == 0 || n + 1 == n_steps;
        probe(cell, pr);
        for (unsigned k = 1; k < 13; ++k)
          if (!std::isfinite(pr[k]))
            throw NumericalFailure("fem dem rod: non-finite stress or strain at the probe point", n + 1, t + dt);
        write_row(t + dt, n + 1, R, pr, cell);
        const auto now = clock::now();
        if (rank == 0 && (std::chrono::duration<double>(now - last_progress).count() > 10. || n + 1 == n_steps))
          {
            last_progress = now;
            std::cout << "fem dem rod: step " << n + 1 << " / " << n_steps << "  t = " << t + dt
                      << " s  sigma_yz(probe) = " << pr[1 + 5] << " Pa  wall "
                      << std::chrono::duration<double>(now - run_start).count() << " s" << std::endl;
          }
      }
    const double wall = prep_seconds + std::chrono::duration<double>(clock::now() - t0).count();

    Json &s = *ctx.summary;
    s.set("scene", "fem dem rod").set("ranks", n_ranks).set("cells", static_cast<unsigned long>(P.n_cells_global()));
    Json &m = s.object("metrics");
    m.set("steps", n_steps).set("time_step", dt).set("end_time", n_steps * dt);
    m.set("coarse_critical_time_step_eq_2_65", P.critical_time_step());
    m.set("coarse_density", P.material->density()).set("coarse_wave_speed", P.wave_speed);
    m.set("initial_sigma_zz", sigma_zz0);
    m.set("slice_mass_consistency", mass_consistency);
    m.set("slice_force_consistency", consistency); // max |A sigma . e_z - sum f_int| / max slice force
    // load balance (DEM steps of each rank) and the time steps at both scales (eqs. 2.63-2.66)
    report_dem_metrics(m, dems, P.critical_time_step(), coarse_damping, comm);
    Json &tm = s.object("timers");
    tm.set("preparation_s", prep_seconds).set("wall_s", wall);
  }
} // namespace fracas::femdem

FRACAS_REGISTER_SCENE(fracas::femdem::FemDemRodScene, "fem dem rod",
                      "Wave propagation in a granular rod (seed §2.3.3): N one-point hexes in a row with DEM cells "
                      "at the points, fixed end, transverse harmonic end displacement, periodic sides; explicit "
                      "central difference on the foundation's SolidProblem.")
