// Scene "fem dem": parameters, boundary conditions of the tests, adaptive switching, output.
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/femdem/dem_rve.h>
#include <fracas/femdem/explicit_box.h>
#include <fracas/femdem/fem_dem_scene.h>
#include <fracas/femdem/quasi_static_box.h>
#include <fracas/femdem/rve_lookup.h>
#include <fracas/rve/rve_driven.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace fracas::femdem
{
  namespace
  {
    const std::string where = "Scene/Fem dem/";
  }

  void FemDemScene::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Test", "biaxial", dealii::Patterns::Selection("biaxial|simple shear|footing"),
                      "biaxial: plane-strain compression along y, pressure on x = Lx, rollers elsewhere; simple "
                      "shear: constant-volume simple shear u_x = gamma y on every boundary node; footing: "
                      "compression of the top face over x in [0, Footing width * Lx], pressure on the rest of "
                      "the top, rollers on the other faces, plane strain.");
    prm.declare_entry("Lateral face", "free", dealii::Patterns::Selection("free|flat"),
                      "biaxial: free: the nodes of the pressure face x = Lx move independently (the face can "
                      "shear: sigma_xy -> 0); flat: they move together in x, so the element is not sheared "
                      "(eps_xy = eps_xz = 0), the kinematics of the periodic DEM cell in the laboratory test.");
    prm.declare_entry("Lengths", "0.01, 0.01, 0.01", dealii::Patterns::List(Double(0), 3, 3), "Lx, Ly, Lz (m).");
    prm.declare_entry("Cells", "1, 1, 1", dealii::Patterns::List(Integer(1), 3, 3), "Elements along x, y, z.");
    prm.declare_entry("Confining pressure", "416e3", Double(0), "Pa (seed §2.3: 416 kPa).");
    prm.declare_entry("Strain increment", "5e-4", Double(0), "Axial strain, shear strain gamma or footing "
                      "settlement / Ly per load increment.");
    prm.declare_entry("Final strain", "0.1", Double(0), "Of the loading.");
    prm.declare_entry("Footing width", "0.5", Double(0, 1), "Fraction of Lx loaded by the footing.");
    prm.declare_entry("Hourglass coefficient", "0.05", Double(0, 1), "Flanagan-Belytschko stiffness kappa.");
    prm.declare_entry("Residual tolerance", "5e-3", Double(0),
                      "Equilibrium: largest nodal residual <= this x Confining pressure x element face area.");
    prm.declare_entry("Maximum iterations", "40", Integer(1), "Quasi-Newton iterations per increment.");
    prm.declare_entry("Maximum cutbacks", "0", Integer(0, 10),
                      "0: an increment that does not converge is committed as it is (counted in "
                      "increments_not_converged). N > 0: if its residual is above 'Cutback residual factor' x "
                      "the tolerance, it is discarded and applied in two halves, at most N levels deep.");
    prm.declare_entry("Cutback residual factor", "10", Double(1), "See 'Maximum cutbacks'.");
    prm.declare_entry("Coarse damping ratio", "0", Double(0, 1), "xi^c of eqs. 2.65-2.66 (reported only).");
    prm.declare_entry("Stop after increment", "0", Integer(0), "0: run to the end; else stop after it.");
    prm.declare_entry("Checkpoint file", "", dealii::Patterns::Anything(),
                      "Written when the run stops (relative to the output directory).");
    prm.declare_entry("Restart file", "", dealii::Patterns::Anything(),
                      "A checkpoint of the same set-up to continue from (path as given).");
    AdaptiveSwitch::declare_parameters(prm);
  }

  void FemDemScene::parse_parameters(dealii::ParameterHandler &prm)
  {
    test            = prm.get("Test");
    const auto l    = dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(prm.get("Lengths")));
    const auto c    = dealii::Utilities::string_to_int(dealii::Utilities::split_string_list(prm.get("Cells")));
    for (int d = 0; d < 3; ++d)
      {
        require(l[d] > 0, where + "Lengths", "must be positive");
        L[d] = l[d];
        N[d] = c[d];
      }
    pressure         = prm.get_double("Confining pressure");
    require(pressure > 0, where + "Confining pressure", "must be positive");
    strain_increment = prm.get_double("Strain increment");
    require(strain_increment > 0, where + "Strain increment", "must be positive");
    final_strain     = prm.get_double("Final strain");
    footing_width    = prm.get_double("Footing width");
    require(test != "footing" || footing_width > 0, where + "Footing width", "must be positive");
    hourglass        = prm.get_double("Hourglass coefficient");
    tolerance        = prm.get_double("Residual tolerance");
    require(tolerance > 0, where + "Residual tolerance", "must be positive");
    max_iterations   = prm.get_integer("Maximum iterations");
    max_cutbacks     = prm.get_integer("Maximum cutbacks");
    cutback_factor   = prm.get_double("Cutback residual factor");
    coarse_damping   = prm.get_double("Coarse damping ratio");
    stop_after       = prm.get_integer("Stop after increment");
    checkpoint_file  = prm.get("Checkpoint file");
    restart_file     = prm.get("Restart file");
    flat_lateral_face = prm.get("Lateral face") == "flat";
    adaptive.parse_parameters(prm);
  }

  void FemDemScene::check_consistency(const fracas::RunContext &ctx) const
  {
    // The quasi-static box is small-strain on the undeformed geometry: it gives its points no
    // deformation gradient, so the corotational frame (the decorator, or the kinematics of the
    // explicit scenes) cannot be applied here; refuse it rather than ignore it.
    if (!ctx.prm)
      return;
    const auto value = [&](const std::string &section, const std::string &entry) {
      try
        {
          return ctx.prm->get({section}, entry);
        }
      catch (...) // not declared in a stand-alone parameter tree
        {
          return std::string();
        }
    };
    const std::string why = "the fem dem scene's quasi-static box is small-strain (no deformation "
                            "gradient at its points); the corotational frame runs in the explicit "
                            "FEM x DEM scenes (fem dem simple shear, fem dem biaxial, fem dem rod)";
    require(value("Finite elements", "Kinematics") != "corotational", "Finite elements/Kinematics", why);
    require(value("Material model", "Model name") != "corotational", "Material model/Model name", why);
  }

  void FemDemScene::run(fracas::RunContext &ctx)
  {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    require(ctx.prm != nullptr, "Material model", "the scene needs the whole parameter tree");
    dealii::ParameterHandler &prm = *ctx.prm;
    prm.enter_subsection("Material model");
    const std::string name = prm.get("Model name");
    auto              mat  = MaterialRegistry<3>::instance().create(name, "Material model/Model name");
    prm.enter_subsection(MaterialRegistry<3>::subsection_name(name));
    mat->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    MaterialContext mc;
    mc.dim = 3;
    mat->initialize(mc); // builds the packing, the probes (once per distinct cell)
    const double prep_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    const auto *rd = rve_driven(*mat);
    adaptive.check(rd, where);

    QuasiStaticBox box(*mat, {{L[0], L[1], L[2]}}, {{N[0], N[1], N[2]}}, hourglass);
    using QB = QuasiStaticBox;
    std::vector<QB::Displacement> d;
    std::vector<QB::Pressure>     p;
    std::vector<QB::Tie>          ties;
    unsigned int                  response_bc = 0;
    if (test == "biaxial")
      {
        d.push_back({QB::y_min, 1, 0., {{0., -1., 0.}}});
        d.push_back({QB::y_max, 1, 0., {{0., -1., 0.}}});
        d.push_back({QB::x_min, 0});
        d.push_back({QB::z_min, 2});
        d.push_back({QB::z_max, 2});
        p.push_back({QB::x_max, pressure});
        if (flat_lateral_face)
          ties.push_back({QB::x_max, 0});
        response_bc = 1;
      }
    else if (test == "simple shear")
      {
        for (int f = 0; f < 6; ++f)
          {
            d.push_back({QB::Face(f), 0, 0., {{0., 1., 0.}}});
            d.push_back({QB::Face(f), 1});
            d.push_back({QB::Face(f), 2});
          }
      }
    else // footing
      {
        QB::Displacement footing{QB::y_max, 1, -L[1]};
        footing.range_axis = 0;
        footing.lo         = 0.;
        footing.hi         = footing_width * L[0];
        d.push_back(footing);
        d.push_back({QB::y_min, 1});
        d.push_back({QB::x_min, 0});
        d.push_back({QB::x_max, 0});
        d.push_back({QB::z_min, 2});
        d.push_back({QB::z_max, 2});
        p.push_back({QB::y_max, pressure});
        response_bc = 0;
      }
    box.set_boundary_conditions(d, p, ties);
    box.set_tolerance(tolerance, pressure, max_iterations);
    box.set_cutbacks(max_cutbacks, cutback_factor);
    if (!restart_file.empty())
      {
        try
          {
            box.restore(restart_file);
          }
        catch (const std::exception &e)
          {
            throw InputError(where + "Restart file", e.what());
          }
      }

    const std::string dir = ctx.output_directory.empty() ? "." : ctx.output_directory;
    std::ofstream     h(dir + "/history.csv");
    if (!h)
      throw InputError("output directory", "cannot write " + dir + "/history.csv");
    h << std::setprecision(17);
    h << "increment,strain,response,iterations,converged,residual,sigma_xx,sigma_yy,sigma_zz,sigma_xy,sigma_yz,"
         "sigma_xz,eps_xx,eps_yy,eps_xy,dem_points,dem_share,dem_steps,wall_s,eps_zz,eps_yz,eps_xz\n";
    // DEM RVEs of the material (for counters and time steps)
    std::vector<const DemRVE<3> *> dems;
    const DemElasticRVE<3>        *elastic = nullptr;
    if (rd)
      for (unsigned s = 0; s < rd->max_slots; ++s)
        {
          try
            {
              const auto &r = rd->rve(s);
              if (auto *x = dynamic_cast<const DemRVE<3> *>(&r))
                dems.push_back(x);
              if (auto *x = dynamic_cast<const DemElasticRVE<3> *>(&r))
                elastic = x;
            }
          catch (const std::out_of_range &)
            {
              break;
            }
        }
    const unsigned int n_inc_total = static_cast<unsigned int>(std::ceil(final_strain / strain_increment - 1e-9));
    unsigned long      not_converged = 0;
    const unsigned int first         = box.n_increments() + 1;
    auto               switched      = [&](unsigned e) {
      return rd && rd->slot_of(static_cast<unsigned>(box.committed_state(e)[1])) == adaptive.target_slot - 1;
    };
    for (unsigned int k = first; k <= n_inc_total; ++k)
      {
        const double lambda = std::min(final_strain, k * strain_increment);
        const bool   ok     = box.increment(lambda);
        not_converged += ok ? 0 : 1;
        // adaptive fidelity: decide on the committed states, act at the next increment
        unsigned int n_dem = 0;
        if (rd)
          {
            std::vector<bool> sw(box.n_points());
            for (unsigned e = 0; e < box.n_points(); ++e)
              sw[e] = switched(e);
            if (adaptive.active())
              {
                std::vector<double>           v(box.n_points());
                std::vector<dealii::Point<3>> c(box.n_points());
                for (unsigned e = 0; e < box.n_points(); ++e)
                  v[e] = adaptive.measure(box.stress(e), box.strain(e)), c[e] = box.centre(e);
                const std::vector<bool> req = adaptive.requests(sw, v, c);
                for (unsigned e = 0; e < box.n_points(); ++e)
                  if (req[e])
                    rd->request_switch(static_cast<unsigned>(box.committed_state(e)[1]), adaptive.target_slot - 1);
              }
            for (unsigned e = 0; e < box.n_points(); ++e)
              n_dem += sw[e] ? 1 : 0;
          }
        const auto   s   = box.average_stress();
        const auto   e   = box.average_strain();
        double       response;
        if (test == "biaxial")
          response = box.reaction(QB::y_max, 1) / (L[0] * L[2]); // sigma_yy (tension +)
        else if (test == "simple shear")
          response = s[0][1];
        else
          response = box.support_force(response_bc) / (footing_width * L[0] * L[2]); // mean footing stress
        const double wall = std::chrono::duration<double>(clock::now() - t0).count();
        h << k << ',' << lambda << ',' << response << ',' << box.last_iterations() << ',' << (ok ? 1 : 0) << ','
          << box.residual_norm() << ',' << s[0][0] << ',' << s[1][1] << ',' << s[2][2] << ',' << s[0][1] << ','
          << s[1][2] << ',' << s[0][2] << ',' << e[0][0] << ',' << e[1][1] << ',' << e[0][1] << ',' << n_dem << ','
          << double(n_dem) / box.n_points() << ',' << femdem::dem_steps(dems) << ',' << wall << ',' << e[2][2] << ',' << e[1][2]
          << ',' << e[0][2] << '\n';
        h.flush();
        if (stop_after > 0 && k >= stop_after)
          break;
      }
    if (!checkpoint_file.empty())
      box.save(dir + "/" + checkpoint_file);

    const double secs = std::chrono::duration<double>(clock::now() - t0).count();
    if (ctx.summary)
      {
        Json &m = ctx.summary->object("metrics");
        m.set("test", test).set("elements", box.n_points()).set("increments", box.n_increments());
        m.set("increments_not_converged", not_converged).set("quasi_newton_iterations", box.total_iterations());
        m.set("increment_cutbacks", box.n_cutbacks_made());
        const DemCounterTotals c = dem_counter_totals(dems);
        m.set("dem_steps", c.steps + c.adoption_steps);
        m.set("dem_updates", c.updates).set("dem_relaxations_not_converged", c.unconverged);
        m.set("dem_adoptions", c.adoptions);
        m.set("dem_adoption_steps", c.adoption_steps); // part of dem_steps: bringing switched cells to their state
        const DemCellData *cd = !dems.empty() ? &dems.front()->data() : elastic ? &elastic->data() : nullptr;
        if (cd)
          {
            // time steps at both scales (seed eqs. 2.63-2.66)
            const DemCellSettings &cs = !dems.empty() ? dems.front()->settings() : DemCellSettings();
            const double xi_f  = std::max(cs.contact.normal_damping, cs.contact.tangent_damping);
            const double xi_c  = coarse_damping;
            const double rho   = mat->density();
            const double cd_w  = dilatational_wave_speed<3>(mat->elastic_stiffness(), rho);
            const double hmin  = std::min({L[0] / N[0], L[1] / N[1], L[2] / N[2]});
            const double w_c   = 2. * cd_w / hmin; // one-point hex: dt_cr = h / c_d undamped
            const double dtc   = 2. / w_c * (std::sqrt(1 + xi_c * xi_c) - xi_c);
            const double psi   = (std::sqrt(1 + xi_c * xi_c) - xi_c) / (std::sqrt(1 + xi_f * xi_f) - xi_f);
            const double alpha = psi * cd->omega_max / w_c;
            m.set("grains", cd->cell.n_grains()).set("porosity", cd->porosity).set("coordination", cd->coordination);
            m.set("fine_time_step", cd->cell.time_step()).set("fine_critical_time_step_eq_2_63", cd->critical_time_step);
            m.set("omega_max_fine", cd->omega_max).set("omega_max_coarse", w_c);
            m.set("coarse_critical_time_step_eq_2_65", dtc).set("alpha_eq_2_66", alpha).set("psi_eq_2_66", psi);
            m.set("coarse_density", rho).set("coarse_wave_speed", cd_w);
            const auto &C = cd->C;
            m.set("probed_bulk_modulus", (C.block<3, 3>(0, 0).sum()) / 9.);
            m.set("probed_shear_modulus_xy", C(5, 5));
            m.set("preparation_dem_steps", cd->preparation_steps);
          }
        ctx.summary->object("timers").set("wall_seconds", secs).set("preparation_seconds", prep_seconds);
      }
  }
} // namespace fracas::femdem

FRACAS_REGISTER_SCENE(fracas::femdem::FemDemScene, "fem dem",
                      "Quasi-static box of one-point hexes with DEM-driven RVEs at the points (seed Ch. 2): "
                      "biaxial, simple shear, footing; adaptive fidelity; checkpoint/restart.")
