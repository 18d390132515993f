// Scene "dem laboratory": parameters, the sequence of a virtual laboratory test, CSV output.
#include <fracas/core/input_error.h>
#include <fracas/dem/laboratory_scene.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fracas::dem
{
  namespace
  {
    const std::string where = "Scene/Dem laboratory/";
  }

  void LaboratoryScene::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Test", "compaction",
                      dealii::Patterns::Selection("compaction|moduli|biaxial|triaxial|simple shear|cyclic simple shear|strain path"),
                      "compaction: pack a sparse cloud to the target pressure; moduli: K (uniform compression) and "
                      "G (simple shear) at small strain; biaxial: plane-strain compression along y at constant "
                      "sigma_xx; triaxial: compression along y at constant sigma_xx = sigma_zz; simple shear: "
                      "constant-volume simple shear gamma_xy; cyclic simple shear: constant volume, amplitude = "
                      "Final strain; strain path: the cell follows the strain history of Strain path file, "
                      "fully strain controlled (no servo), one increment per row.");
    prm.declare_entry("Strain path file", "", dealii::Patterns::Anything(),
                      "Test = strain path: a CSV file with a header row naming any of the columns eps_xx, eps_yy, "
                      "eps_zz, eps_xy, eps_yz, eps_xz (absent columns are 0): the cumulative small strain (tensor "
                      "shear components, the integral of the velocity gradient) at the end of each increment; row "
                      "k is reached from row k-1 (from 0 for the first row) by one increment applied "
                      "proportionally over Apply steps and relaxed. E.g. a FEM x DEM point's history.");
    prm.declare_entry("Initial state", "", dealii::Patterns::FileName(),
                      "A saved unit-cell state to start from; empty: generate and compact a packing first.");
    prm.declare_entry("Save state", "", dealii::Patterns::FileName(), "Write the final state here (binary).");
    prm.declare_entry("Number of grains", "400", Integer(2, 1000000), "Grains in the cell.");
    prm.declare_entry("Minimum diameter", "0.43e-3", Double(0), "m (seed §2.3.1: 0.43 mm).");
    prm.declare_entry("Maximum diameter", "1.18e-3", Double(0), "m (seed §2.3.1: 1.18 mm); uniform in diameter.");
    prm.declare_entry("Initial solid fraction", "0.3", Double(0.01, 0.4), "Of the random cloud.");
    prm.declare_entry("Size distribution", "uniform diameter", dealii::Patterns::Selection("uniform diameter|uniform volume"),
                      "uniform diameter: diameters uniform by number; uniform volume: equal solid volume per "
                      "diameter interval (number density proportional to d^-3).");
    prm.declare_entry("Compaction strain per step", "1e-5", Double(0), "Largest strain increment per step of the servo while packing.");
    prm.declare_entry("Random seed", "1", Integer(0), "Seed of the cloud.");
    prm.declare_entry("Grain shear modulus", "29.0e9", Double(0), "Pa (Table 2.1).");
    prm.declare_entry("Poisson ratio", "0.15", Double(-0.99, 0.5), "(Table 2.1).");
    prm.declare_entry("Friction", "0.5", Double(0), "Contact friction coefficient (Table 2.1).");
    prm.declare_entry("Compaction friction", "0.0", Double(0),
                      "Friction while packing (lower gives a denser packing); set to Friction afterwards.");
    prm.declare_entry("Normal contact damping", "0.12", Double(0, 1), "Fraction of critical (Table 2.1: 0.12).");
    prm.declare_entry("Tangential contact damping", "0.12", Double(0, 1), "Fraction of critical (eq. 2.56).");
    prm.declare_entry("Body damping", "0.0", Double(0, 1), "Local damping, translation and rotation (Table 2.1: 0).");
    prm.declare_entry("Compaction body damping", "0.2", Double(0, 1), "Local damping while packing.");
    prm.declare_entry("Grain density", "2650", Double(0), "kg/m^3.");
    prm.declare_entry("Density scaling", "1.0", Double(0), "Mass scaling factor of dynamic relaxation.");
    prm.declare_entry("Time step safety", "0.2", Double(0, 1), "dt = safety x critical step (eqs. 2.63-2.64).");
    prm.declare_entry("Threads", "1", Integer(1, 256), "Threads of the contact loop.");
    prm.declare_entry("Target pressure", "416e3", Double(0), "Pa: isotropic compaction and confinement.");
    prm.declare_entry("Strain increment", "2e-4", Double(0), "Per quasi-static increment.");
    prm.declare_entry("Final strain", "0.2", Double(0), "Axial strain (biaxial/triaxial) or shear strain gamma.");
    prm.declare_entry("Modulus strain", "1e-5", Double(0), "Strain of the moduli test.");
    prm.declare_entry("Apply steps", "20", Integer(1), "Steps over which an increment is applied.");
    prm.declare_entry("Cycles", "2", Integer(1), "Cycles of cyclic simple shear.");
    prm.declare_entry("Unbalanced force tolerance", "0.01", Double(0), "I_uf (eq. 2.57) per increment.");
    prm.declare_entry("Stress tolerance", "0.01", Double(0), "Relative, on servo-controlled components.");
    prm.declare_entry("Maximum relaxation steps", "20000", Integer(1), "Per increment; reaching it is reported.");
    prm.declare_entry("Compaction maximum steps", "2000000", Integer(1), "For packing generation.");
    prm.declare_entry("Servo modulus", "3e8", Double(0), "Pa, stiffness estimate of the stress servo.");
    prm.declare_entry("Servo steps", "100", Double(1), "The servo closes a stress gap over about this many steps.");
    prm.declare_entry("Servo strain per step", "2e-5", Double(0),
                      "Largest strain increment per step of the stress servo in the tests (not packing).");
  }

  void LaboratoryScene::parse_parameters(dealii::ParameterHandler &prm)
  {
    test          = prm.get("Test");
    initial_state = prm.get("Initial state");
    save_state    = prm.get("Save state");
    strain_path_file = prm.get("Strain path file");
    require(test != "strain path" || !strain_path_file.empty(), where + "Strain path file",
            "Test = strain path needs a file");
    n_grains      = prm.get_integer("Number of grains");
    d_min         = prm.get_double("Minimum diameter");
    d_max         = prm.get_double("Maximum diameter");
    require(d_min > 0 && d_max >= d_min, where + "Maximum diameter", "need 0 < Minimum diameter <= Maximum diameter");
    solid_fraction = prm.get_double("Initial solid fraction");
    seed           = prm.get_integer("Random seed");
    distribution   = prm.get("Size distribution") == "uniform volume" ? SizeDistribution::uniform_volume :
                                                                       SizeDistribution::uniform_diameter;
    compaction_strain_per_step = prm.get_double("Compaction strain per step");
    require(compaction_strain_per_step > 0, where + "Compaction strain per step", "must be positive");
    contact.shear_modulus   = prm.get_double("Grain shear modulus");
    contact.poisson_ratio   = prm.get_double("Poisson ratio");
    contact.friction        = prm.get_double("Friction");
    contact.normal_damping  = prm.get_double("Normal contact damping");
    contact.tangent_damping = prm.get_double("Tangential contact damping");
    require(contact.shear_modulus > 0, where + "Grain shear modulus", "must be positive");
    compaction_friction     = prm.get_double("Compaction friction");
    body_damping            = prm.get_double("Body damping");
    compaction_body_damping = prm.get_double("Compaction body damping");
    density                 = prm.get_double("Grain density");
    density_scaling         = prm.get_double("Density scaling");
    require(density * density_scaling > 0, where + "Density scaling", "density x scaling must be positive");
    safety           = prm.get_double("Time step safety");
    threads          = prm.get_integer("Threads");
    pressure         = prm.get_double("Target pressure");
    require(pressure > 0, where + "Target pressure", "must be positive");
    strain_increment = prm.get_double("Strain increment");
    final_strain     = prm.get_double("Final strain");
    require(test == "compaction" || test == "moduli" || test == "strain path" || strain_increment > 0,
            where + "Strain increment",
            "must be positive");
    modulus_strain   = prm.get_double("Modulus strain");
    apply_steps      = prm.get_integer("Apply steps");
    cycles           = prm.get_integer("Cycles");
    relax.unbalanced_force_tolerance = prm.get_double("Unbalanced force tolerance");
    relax.stress_tolerance           = prm.get_double("Stress tolerance");
    relax.max_steps                  = prm.get_integer("Maximum relaxation steps");
    relax.servo_modulus              = prm.get_double("Servo modulus");
    relax.servo_steps                = prm.get_double("Servo steps");
    require(relax.servo_modulus > 0, where + "Servo modulus", "must be positive");
    compaction_max_steps             = prm.get_integer("Compaction maximum steps");
    servo_strain_per_step            = prm.get_double("Servo strain per step");
    require(servo_strain_per_step > 0, where + "Servo strain per step", "must be positive");
  }

  namespace
  {
    struct Csv
    {
      std::ofstream out;
      explicit Csv(const std::string &file) : out(file)
      {
        if (!out)
          throw fracas::InputError("output directory", "cannot write " + file);
        out << "increment,steps,converged,I_uf,F_xx,F_yy,F_zz,F_xy,F_yx,volumetric_strain,"
               "sigma_xx,sigma_yy,sigma_zz,sigma_xy,sigma_yz,sigma_xz,p,q,porosity,coordination,"
               "mechanical_coordination,contacts,mean_rotation,fabric_xx,fabric_yy,fabric_zz\n";
        out << std::setprecision(10);
      }
      void row(unsigned long inc, const IncrementReport &rep, const UnitCell &c, const Eigen::Matrix3d &H0)
      {
        const CellStatistics st = c.statistics();
        const Eigen::Matrix3d F = deformation_gradient(c, H0);
        const Eigen::Matrix3d &s = st.stress;
        const Eigen::Matrix3d dev = s - s.trace() / 3.0 * Eigen::Matrix3d::Identity();
        const double q = std::sqrt(1.5 * (dev.array() * dev.array()).sum());
        out << inc << ',' << rep.steps << ',' << (rep.converged ? 1 : 0) << ',' << rep.unbalanced_force_index << ','
            << F(0, 0) - 1 << ',' << F(1, 1) - 1 << ',' << F(2, 2) - 1 << ',' << F(0, 1) << ',' << F(1, 0) << ','
            << std::log(F.determinant()) << ',' << s(0, 0) << ',' << s(1, 1) << ',' << s(2, 2) << ','
            << 0.5 * (s(0, 1) + s(1, 0)) << ',' << 0.5 * (s(1, 2) + s(2, 1)) << ',' << 0.5 * (s(0, 2) + s(2, 0))
            << ',' << st.mean_pressure << ',' << q << ',' << st.porosity << ',' << st.coordination << ','
            << st.mechanical_coordination << ',' << st.n_contacts << ',' << st.mean_rotation << ','
            << st.fabric(0, 0) << ',' << st.fabric(1, 1) << ',' << st.fabric(2, 2) << '\n';
        out.flush();
      }
    };
  } // namespace

  namespace
  {
    // The cumulative strains of a strain-path file (see the parameter "Strain path file").
    std::vector<Eigen::Matrix3d> read_strain_path(const std::string &file)
    {
      std::ifstream in(file);
      if (!in)
        throw fracas::InputError(where + "Strain path file", "cannot open " + file);
      auto split = [](const std::string &line) {
        std::vector<std::string> v;
        std::stringstream        ss(line);
        std::string              c;
        while (std::getline(ss, c, ','))
          v.push_back(c);
        return v;
      };
      std::string line;
      std::getline(in, line);
      const auto  head   = split(line);
      const char *name[6] = {"eps_xx", "eps_yy", "eps_zz", "eps_xy", "eps_yz", "eps_xz"};
      const int   ii[6] = {0, 1, 2, 0, 1, 0}, jj[6] = {0, 1, 2, 1, 2, 2};
      int         col[6];
      bool        any = false;
      for (int k = 0; k < 6; ++k)
        {
          col[k] = -1;
          for (unsigned c = 0; c < head.size(); ++c)
            if (head[c] == name[k])
              col[k] = c;
          any = any || col[k] >= 0;
        }
      if (!any)
        throw fracas::InputError(where + "Strain path file", file + ": the header names none of eps_xx ... eps_xz");
      std::vector<Eigen::Matrix3d> path;
      while (std::getline(in, line))
        {
          if (line.empty())
            continue;
          const auto      v = split(line);
          Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
          for (int k = 0; k < 6; ++k)
            if (col[k] >= 0)
              {
                if (col[k] >= int(v.size()))
                  throw fracas::InputError(where + "Strain path file", file + ": short row " + std::to_string(path.size() + 1));
                e(ii[k], jj[k]) = e(jj[k], ii[k]) = std::stod(v[col[k]]);
              }
          path.push_back(e);
        }
      if (path.empty())
        throw fracas::InputError(where + "Strain path file", file + " has no rows");
      return path;
    }
  } // namespace

  void LaboratoryScene::run(fracas::RunContext &ctx)
  {
    using clock     = std::chrono::steady_clock;
    const auto t0   = clock::now();
    Json      *metr = ctx.summary ? &ctx.summary->object("metrics") : nullptr;
    const std::string dir = ctx.output_directory.empty() ? "." : ctx.output_directory;
    UnitCell   cell;
    const double rho = density * density_scaling;
    unsigned long total_steps = 0;

    if (initial_state.empty())
      {
        const Cloud cloud = random_cloud(n_grains, d_min, d_max, solid_fraction, seed, distribution);
        cell.initialize(cloud.H, cloud.x, cloud.radii, rho);
        ContactParameters cp = contact;
        cp.friction          = compaction_friction;
        cell.set_contact_parameters(cp);
        cell.set_body_damping({compaction_body_damping, compaction_body_damping});
        cell.set_threads(threads);
        cell.set_time_step(estimate_time_step(contact, 0.5 * d_min, 0.5 * d_max, rho, pressure, safety));
        // isotropic servo compaction (seed §2.3.1), first without then with the test friction
        MixedControl mc;
        mc.stress_controlled = {{true, true, true}};
        mc.target_stress     = Eigen::Vector3d::Constant(-pressure);
        RelaxationSettings rs = relax;
        rs.max_steps          = compaction_max_steps;
        rs.max_strain_rate    = compaction_strain_per_step / cell.time_step();
        Csv csv(dir + "/dem_compaction.csv");
        IncrementReport r1 = quasi_static_increment(cell, mc, 1, rs);
        total_steps += r1.steps;
        csv.row(0, r1, cell, cell.periodic_cell().H);
        cell.set_contact_parameters(contact);
        cell.set_body_damping({body_damping, body_damping});
        IncrementReport r2 = quasi_static_increment(cell, mc, 1, rs);
        total_steps += r2.steps;
        csv.row(1, r2, cell, cell.periodic_cell().H);
        if (metr)
          {
            const CellStatistics st = cell.statistics();
            metr->set("compaction_steps", r1.steps + r2.steps);
            metr->set("compaction_converged", r1.converged && r2.converged);
            metr->set("porosity", st.porosity);
            metr->set("coordination_number", st.coordination);
            metr->set("mechanical_coordination_number", st.mechanical_coordination);
            metr->set("mean_pressure", st.mean_pressure);
          }
      }
    else
      {
        cell.load(initial_state);
        cell.set_contact_parameters(contact);
        cell.set_body_damping({body_damping, body_damping});
        cell.set_threads(threads);
      }

    const Eigen::Matrix3d H0 = cell.periodic_cell().H;
    relax.max_strain_rate    = servo_strain_per_step / cell.time_step();
    if (test == "moduli")
      {
        // K from uniform compression, G from simple shear (seed §2.3.1, Table 2.2), each from the
        // same initial state (saved and restored in memory through a file in the output folder).
        const std::string tmp = dir + "/dem_moduli_initial.state";
        cell.save(tmp);
        const Eigen::Matrix3d s0 = cell.stress();
        // The initial state is in equilibrium only to I_uf and the stress tolerance, so a
        // null increment (no strain, same relaxation) measures the drift, which is subtracted.
        auto from_initial = [&](const Eigen::Matrix3d &dE, Eigen::Matrix3d &ds) {
          cell.load(tmp);
          cell.set_contact_parameters(contact);
          MixedControl mc;
          mc.strain_increment = dE;
          const IncrementReport rep = quasi_static_increment(cell, mc, apply_steps, relax);
          ds = cell.stress() - s0;
          return rep;
        };
        Eigen::Matrix3d dn, dk, dg, shear = Eigen::Matrix3d::Zero();
        shear(0, 1) = modulus_strain; // γ_xy, x displaced in proportion to y
        const IncrementReport rn = from_initial(Eigen::Matrix3d::Zero(), dn);
        const IncrementReport rk = from_initial(-modulus_strain * Eigen::Matrix3d::Identity(), dk);
        const IncrementReport rg = from_initial(shear, dg);
        const double K = (-(dk - dn).trace() / 3.0) / (3.0 * modulus_strain);
        const double G = 0.5 * ((dg - dn)(0, 1) + (dg - dn)(1, 0)) / modulus_strain;
        std::ofstream o(dir + "/dem_moduli.csv");
        o << std::setprecision(10)
          << "K,G,p0,porosity,coordination,drift_p,K_steps,K_converged,K_I_uf,G_steps,G_converged,G_I_uf\n"
          << K << ',' << G << ',' << -s0.trace() / 3.0 << ',' << cell.porosity() << ','
          << (cell.load(tmp), cell.statistics().coordination) << ',' << -dn.trace() / 3.0 << ',' << rk.steps << ','
          << rk.converged << ',' << rk.unbalanced_force_index << ',' << rg.steps << ',' << rg.converged << ','
          << rg.unbalanced_force_index << '\n';
        total_steps += rn.steps + rk.steps + rg.steps;
        if (metr)
          metr->set("bulk_modulus", K).set("shear_modulus", G);
      }
    else if (test == "strain path")
      {
        // the cell follows a given strain history, fully strain controlled (e.g. the strain path a
        // FEM x DEM point went through, to drive the pure-DEM cell along it)
        const auto      path = read_strain_path(strain_path_file);
        Csv             csv(dir + "/dem_strain_path.csv");
        IncrementReport rep;
        csv.row(0, rep, cell, H0);
        Eigen::Matrix3d prev          = Eigen::Matrix3d::Zero();
        unsigned long   not_converged = 0;
        for (unsigned long k = 1; k <= path.size(); ++k)
          {
            MixedControl mc;
            mc.strain_increment = path[k - 1] - prev;
            prev                = path[k - 1];
            rep                 = quasi_static_increment(cell, mc, apply_steps, relax);
            total_steps += rep.steps;
            not_converged += rep.converged ? 0 : 1;
            csv.row(k, rep, cell, H0);
          }
        if (metr)
          metr->set("increments", path.size()).set("increments_not_converged", not_converged);
      }
    else if (test != "compaction")
      {
        Csv csv(dir + "/dem_" + (test == "simple shear" ? std::string("simple_shear") :
                                 test == "cyclic simple shear" ? std::string("cyclic_simple_shear") : test) + ".csv");
        IncrementReport rep;
        csv.row(0, rep, cell, H0);
        unsigned long n_inc = static_cast<unsigned long>(std::ceil(final_strain / strain_increment));
        if (test == "cyclic simple shear")
          n_inc *= 4 * cycles;
        unsigned long not_converged = 0;
        for (unsigned long k = 1; k <= n_inc; ++k)
          {
            MixedControl mc;
            if (test == "biaxial" || test == "triaxial")
              {
                // axial compression along y; confinement on x (biaxial: plane strain in z)
                mc.strain_increment(1, 1) = -strain_increment;
                mc.stress_controlled      = {{true, false, test == "triaxial"}};
                mc.target_stress          = Eigen::Vector3d::Constant(-pressure);
              }
            else
              {
                double sign = 1.0;
                if (test == "cyclic simple shear")
                  {
                    const unsigned long q = n_inc / (4 * cycles); // increments per quarter cycle
                    const unsigned long ph = ((k - 1) / q) % 4;
                    sign = (ph == 0 || ph == 3) ? 1.0 : -1.0;
                  }
                mc.strain_increment(0, 1) = sign * strain_increment; // constant volume: det(I + γ e_x⊗e_y) = 1
              }
            rep = quasi_static_increment(cell, mc, apply_steps, relax);
            total_steps += rep.steps;
            not_converged += rep.converged ? 0 : 1;
            csv.row(k, rep, cell, H0);
          }
        if (metr)
          metr->set("increments", n_inc).set("increments_not_converged", not_converged);
      }
    if (!save_state.empty())
      cell.save(save_state);
    const double secs = std::chrono::duration<double>(clock::now() - t0).count();
    if (ctx.summary)
      {
        ctx.summary->object("metrics").set("grains", cell.n_grains()).set("total_steps", total_steps);
        // eqs. 2.63-2.64 from the contacts of the final state, against the step used
        ctx.summary->object("metrics")
          .set("time_step", cell.time_step())
          .set("critical_time_step_final_contacts",
               cell.critical_time_step_from_contacts(std::max(contact.normal_damping, contact.tangent_damping)));
        ctx.summary->object("timers").set("wall_seconds", secs);
      }
  }
} // namespace fracas::dem

FRACAS_REGISTER_SCENE(fracas::dem::LaboratoryScene, "dem laboratory",
                      "A periodic DEM unit cell as a virtual laboratory (seed §2.2.3, §2.3.1).")
