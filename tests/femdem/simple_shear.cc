// The simple-shear scene (seed §2.3.4) on a tiny block, through the scene class as the driver runs it:
// (1) linear elastic: the periodic ties (x = 0 / x = W and z = 0 / z = T move together), the fixed
//     bottom and the prescribed top as SolidProblem's displacement vector has them, a homogeneous
//     simple shear u_x = gamma y, and tau = G gamma from the bottom reaction and from the top driver
//     (equal and opposite: the loading is quasi-static);
// (2) DEM cells at the points (100 grains) with one imperfect cell (grains removed): the imperfect
//     element is the one asked for, the vertical stress stays at p0, the top and bottom shear
//     reactions agree, and the porosity / coordination / rotation samples are there;
// (3) a row outside the mesh is refused naming the parameter;
// (4) adaptive fidelity: the switching rule alone (its measures, the neighbour rule that does not cascade), and a
//     block whose points start on `dem elastic` and switch to their DEM cells once strained past the threshold.
// (5) Mass damping referred to the homogeneous shear does not resist it (referred to rest it does); c dt >= 1 is refused.
#define BOOST_TEST_MODULE femdem_simple_shear
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include "femdem_test_support.h"

#include <fracas/core/driver.h>
#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/femdem/adaptive_switch.h>
#include <fracas/femdem/fem_dem_simple_shear.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace fracas;

namespace
{
  using femdem_test::MpiFixture;
  BOOST_TEST_GLOBAL_FIXTURE(MpiFixture);
  using femdem_test::Columns;
  using femdem_test::metric;
  using femdem_test::read_csv;

  void run(const std::string &text, const std::string &dir, Json &summary)
  {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(text);
    femdem::FemDemSimpleShearScene scene;
    prm.enter_subsection("Scene");
    prm.enter_subsection("Fem dem simple shear");
    scene.parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    RunContext ctx;
    ctx.comm             = MPI_COMM_WORLD;
    ctx.output_directory = dir;
    ctx.prm              = &prm;
    ctx.summary          = &summary;
    scene.check_consistency(ctx);
    scene.run(ctx);
  }

  // 3 x 2 x 1 elements of 10 mm: W = 30 mm, H = 20 mm, T = 10 mm
  const std::string block = R"(
set Dimension = 3
subsection Scene
  set Model name = fem dem simple shear
  subsection Fem dem simple shear
    set Width = 0.03
    set Height = 0.02
    set Thickness = 0.01
    set Elements across = 3
    set Elements over height = 2
)";
  const std::string fe = R"(
  end
end
subsection Finite elements
  set Quadrature = one point
  set Hourglass coefficient = 0.05
end
)";

  // the DEM blocks' loading: mass scaling 100 (critical step ~0.15 ms, the layer's shear period ~1.8 ms),
  // 4 periods to 0.2 %, the imperfect cell at row 2, column 2 (slot 2), every step in shear.csv
  const std::string dem_loading = R"(
    set Vertical stress = 416e3
    set Final shear strain = 2e-3
    set Loading time = 7.2e-3
    set Ramp time = 3.6e-3
    set Time step = 1.2e-4
    set Mass scaling = 100
    set Imperfect row = 2
    set Imperfect column = 2
    set Imperfect RVE = 2
    set Output interval = 1
    set Cell statistics interval = 20
)";

  /** The ties, the fixed bottom and the prescribed top in nodes.csv (SolidProblem's vector). */
  void check_nodes(const std::string &dir, const double u_top, const unsigned nx, const unsigned ny)
  {
    const auto c = read_csv(dir + "/nodes.csv");
    BOOST_TEST(c.at("i").size() == 2u * (nx + 1) * (ny + 1));
    auto at = [&](unsigned i, unsigned j, unsigned k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
    double top_uy = c.at("u_y")[at(0, ny, 0)];
    for (unsigned k = 0; k < 2; ++k)
      for (unsigned j = 0; j <= ny; ++j)
        for (unsigned i = 0; i <= nx; ++i)
          for (const char *d : {"u_x", "u_y", "u_z"})
            {
              const double v = c.at(d)[at(i, j, k)];
              BOOST_TEST(v == c.at(d)[at(i % nx, j, 0)]); // periodic ties in x and z: exactly equal
              if (j == 0)
                BOOST_TEST(v == 0.);
            }
    for (unsigned i = 0; i <= nx; ++i)
      {
        BOOST_TEST(c.at("u_x")[at(i, ny, 0)] == u_top, boost::test_tools::tolerance(1e-10));
        BOOST_TEST(c.at("u_y")[at(i, ny, 0)] == top_uy); // the platen: one vertical displacement
        BOOST_TEST(c.at("u_z")[at(i, ny, 0)] == 0.);
      }
  }


  // G = 10 MPa / 2.5 = 4 MPa, rho = 1650: c_s = 49.2 m/s, the layer's shear period 4 H / c_s = 1.63 ms;
  // loaded over 20 periods (velocity ramp over 10) to gamma = 1e-3: tau = G gamma = 4 kPa.
  std::string elastic_block(const std::string &scene_extra = "")
  {
    return block + R"(
    set Vertical stress = 0
    set Final shear strain = 1e-3
    set Loading time = 0.0326
    set Ramp time = 0.0163
    set Time step = 5e-5
    set Imperfect row = 0
    set Output interval = 10
    set Cell statistics interval = 100
)" + scene_extra + fe + R"(
subsection Material model
  set Model name = linear elastic
  subsection Linear elastic
    set Density = 1650
    set Young's modulus = 10e6
    set Poisson's ratio = 0.25
  end
end
)";
  }
} // namespace

BOOST_AUTO_TEST_CASE(elastic_block_shears_homogeneously_with_equal_and_opposite_reactions)
{
  const std::string text = elastic_block();
  Json summary;
  run(text, "femdem_simple_shear_elastic", summary);
  check_nodes("femdem_simple_shear_elastic", 1e-3 * 0.02, 3, 2);
  const auto   s   = read_csv("femdem_simple_shear_elastic/shear.csv");
  const double tau = 4e6 * 1e-3;
  BOOST_TEST(s.at("gamma").back() == 1e-3, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.at("tau_bottom").back() == tau, boost::test_tools::tolerance(0.03));
  BOOST_TEST(s.at("tau_top").back() == tau, boost::test_tools::tolerance(0.03));
  BOOST_TEST(s.at("tau_points").back() == tau, boost::test_tools::tolerance(0.03));
  // homogeneous: the middle row of nodes moves by gamma y
  const auto n = read_csv("femdem_simple_shear_elastic/nodes.csv");
  BOOST_TEST(n.at("u_x")[4 + 1] == 0.5 * 1e-3 * 0.02, boost::test_tools::tolerance(0.03));
  BOOST_TEST(summary.dump(0).find("max_top_bottom_shear_mismatch_after_ramp") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(dem_block_holds_p0_and_the_imperfect_cell_is_where_asked)
{
  const std::string &cell = femdem_test::small_dem_cell;
  const std::string text = block + dem_loading + fe + R"(
subsection Material model
  set Model name = rve-driven
  subsection Rve-driven
    set Initial RVE = 1
    subsection RVE 1
      set Model name = DEM
      subsection DEM
)" + cell + R"(
      end
    end
    subsection RVE 2
      set Model name = DEM
      subsection DEM
)" + cell + R"(
        set Grains removed = 5
      end
    end
  end
end
)";
  Json summary;
  run(text, "femdem_simple_shear_dem", summary);
  check_nodes("femdem_simple_shear_dem", 2e-3 * 0.02, 3, 2);
  const auto s = read_csv("femdem_simple_shear_dem/shear.csv");
  BOOST_TEST(s.at("step").size() == 61u);
  // the vertical stress from the bottom reaction stays at p0 (the platen carries p0 W T)
  for (std::size_t k = 0; k < s.at("step").size(); ++k)
    BOOST_TEST(s.at("sigma_v_bottom")[k] == 416e3, boost::test_tools::tolerance(0.05));
  // sheared: a positive shear stress, equal from the bottom reaction and from the top driver
  const double tb = s.at("tau_bottom").back(), tt = s.at("tau_top").back();
  BOOST_TEST_MESSAGE("tau bottom " << tb << " top " << tt << " points " << s.at("tau_points").back());
  BOOST_TEST(tb > 20e3);
  BOOST_TEST(tt == tb, boost::test_tools::tolerance(0.1));
  BOOST_TEST(std::isfinite(s.at("porosity").back()));
  BOOST_TEST(std::isnan(s.at("porosity")[1]));
  // the imperfect element (row 2, column 2) has the cell with 5 grains removed, the others 100 grains
  const auto c = read_csv("femdem_simple_shear_dem/cells.csv");
  BOOST_TEST(c.at("row").size() == 4u * 6u); // steps 0, 20, 40, 60
  for (std::size_t k = 0; k < c.at("row").size(); ++k)
    {
      const bool imperfect = c.at("row")[k] == 2 && c.at("column")[k] == 2;
      BOOST_TEST(c.at("grains")[k] == (imperfect ? 95. : 100.));
      BOOST_TEST(c.at("slot")[k] == (imperfect ? 1. : 0.));
      BOOST_TEST(c.at("porosity")[k] > 0.3);
      BOOST_TEST(c.at("porosity")[k] < 0.5);
      BOOST_TEST(c.at("coordination")[k] > 3.);
      BOOST_TEST(c.at("mean_rotation")[k] >= 0.);
    }
  const std::string js = summary.dump(0);
  for (const char *k : {"alpha_eq_2_66", "dem_steps", "imperfect_points", "loading_time_in_shear_periods"})
    BOOST_TEST(js.find(k) != std::string::npos, k);
}

BOOST_AUTO_TEST_CASE(a_row_outside_the_mesh_is_refused)
{
  const std::string text = block + R"(
    set Imperfect row = 3
)" + fe;
  dealii::ParameterHandler prm;
  declare_parameters(prm);
  prm.parse_input_from_string(text);
  femdem::FemDemSimpleShearScene scene;
  prm.enter_subsection("Scene");
  prm.enter_subsection("Fem dem simple shear");
  bool thrown = false;
  try
    {
      scene.parse_parameters(prm);
    }
  catch (const InputError &e)
    {
      thrown = std::string(e.what()).find("Scene/Fem dem simple shear/Imperfect row") != std::string::npos;
      BOOST_TEST_MESSAGE(e.what());
    }
  BOOST_TEST(thrown);
}

BOOST_AUTO_TEST_CASE(the_adaptive_rule_switches_by_its_measure_and_the_neighbours_of_those_that_meet_it)
{
  femdem::AdaptiveSwitch a;
  a.criterion        = "strain invariant";
  a.threshold        = 1e-3;
  a.neighbour_radius = 0.011;
  // simple shear gamma: e_xy = gamma / 2, sqrt(2/3 e:e) = gamma / sqrt(3)
  dealii::SymmetricTensor<2, 3> eps, sig;
  eps[0][1] = 0.5 * 3e-3;
  BOOST_TEST(a.measure(sig, eps) == 3e-3 / std::sqrt(3.), boost::test_tools::tolerance(1e-12));
  // q / p of -p I + tau (e_x e_y + e_y e_x): q = sqrt(3) tau
  femdem::AdaptiveSwitch b = a;
  b.criterion              = "stress ratio";
  for (unsigned i = 0; i < 3; ++i)
    sig[i][i] = -400e3;
  sig[0][1] = 100e3;
  BOOST_TEST(b.measure(sig, eps) == std::sqrt(3.) * 100e3 / 400e3, boost::test_tools::tolerance(1e-12));

  // four points 10 mm apart on a line; only the first meets the criterion
  const std::vector<dealii::Point<3>> x = {dealii::Point<3>(0, 0, 0), dealii::Point<3>(0.01, 0, 0),
                                           dealii::Point<3>(0.02, 0, 0), dealii::Point<3>(0.03, 0, 0)};
  const std::vector<bool> none(4, false);
  auto r = a.requests(none, {2e-3, 0., 0., 0.}, x);
  BOOST_TEST((r == std::vector<bool>{true, true, false, false})); // itself and its neighbour within 11 mm
  // the next step: 0 and 1 switched; 1 (switched as a neighbour) does not pass the rule on to 2
  r = a.requests({true, true, false, false}, {2e-3, 0., 0., 0.}, x);
  BOOST_TEST((r == std::vector<bool>{false, false, false, false}));
  // a switched point is never requested again; its unswitched neighbour is
  r = a.requests({true, false, false, false}, {2e-3, 5e-3, 0., 0.}, x);
  BOOST_TEST((r == std::vector<bool>{false, true, true, false}));
  a.criterion = "none";
  r           = a.requests(none, {2e-3, 2e-3, 2e-3, 2e-3}, x);
  BOOST_TEST((r == none));
  // an active rule without the rve-driven material is refused by name
  a.criterion = "strain invariant";
  bool thrown = false;
  try
    {
      a.check(nullptr, "Scene/Fem dem simple shear/");
    }
  catch (const InputError &e)
    {
      thrown = std::string(e.what()).find("Scene/Fem dem simple shear/Adaptive criterion") != std::string::npos;
    }
  BOOST_TEST(thrown);
}

BOOST_AUTO_TEST_CASE(adaptive_block_switches_its_strained_points_to_their_dem_cells)
{
  const std::string &cell = femdem_test::small_dem_cell;
  const double      threshold = 6e-4;
  const std::string text      = block + dem_loading + R"(
    set Adaptive criterion = strain invariant
    set Adaptive threshold = )" + std::to_string(threshold) + R"(
    set Adaptive target RVE = 3
)" + fe + R"(
subsection Material model
  set Model name = rve-driven
  subsection Rve-driven
    set Initial RVE = 1
    subsection RVE 1
      set Model name = dem elastic
      subsection Dem elastic
)" + cell + R"(
      end
    end
    subsection RVE 2
      set Model name = DEM
      subsection DEM
)" + cell + R"(
        set Grains removed = 5
      end
    end
    subsection RVE 3
      set Model name = DEM
      subsection DEM
)" + cell + R"(
      end
    end
  end
end
)";
  Json summary;
  run(text, "femdem_simple_shear_adaptive", summary);
  const auto s = read_csv("femdem_simple_shear_adaptive/shear.csv");
  const auto &n_dem = s.at("dem_points");
  BOOST_TEST(n_dem.front() == 1.); // the imperfect cell only
  for (std::size_t k = 1; k < n_dem.size(); ++k)
    BOOST_TEST(n_dem[k] >= n_dem[k - 1]); // a switch is for good
  BOOST_TEST_MESSAGE("DEM points at the end: " << n_dem.back() << " of 6");
  BOOST_TEST(n_dem.back() > 1.); // some points passed the threshold ...
  BOOST_TEST(n_dem.back() < 6.); // ... and some did not
  BOOST_TEST(std::isfinite(s.at("porosity").back())); // the mean over the DEM cells
  BOOST_TEST(metric(summary, "dem_points_final") == n_dem.back());
  // every DEM cell that serves a point was adopted once: the imperfect one at the start, the switched ones after
  BOOST_TEST(metric(summary, "dem_adoptions") == n_dem.back());

  // per cell: a point on its elastic slot has no cell statistics; a point whose strain invariant was above the
  // threshold at the sample of step 40 is on its DEM slot (index 2) at step 60
  const auto c  = read_csv("femdem_simple_shear_adaptive/cells.csv");
  unsigned   checked_above = 0;
  for (std::size_t k = 0; k < c.at("row").size(); ++k)
    {
      const bool   imperfect = c.at("row")[k] == 2 && c.at("column")[k] == 2;
      const double slot      = c.at("slot")[k];
      if (imperfect)
        BOOST_TEST(slot == 1.);
      else
        BOOST_TEST((slot == 0. || slot == 2.));
      BOOST_TEST(std::isnan(c.at("porosity")[k]) == (slot == 0.));
      if (c.at("step")[k] != 40 || imperfect)
        continue;
      const double exx = c.at("eps_xx")[k], eyy = c.at("eps_yy")[k], exy = 0.5 * c.at("gamma_xy")[k];
      const double m   = (exx + eyy) / 3.;
      const double e2  = (exx - m) * (exx - m) + (eyy - m) * (eyy - m) + m * m + 2. * exy * exy;
      if (std::sqrt(2. / 3. * e2) <= threshold)
        continue;
      ++checked_above;
      for (std::size_t j = 0; j < c.at("row").size(); ++j)
        if (c.at("step")[j] == 60 && c.at("row")[j] == c.at("row")[k] && c.at("column")[j] == c.at("column")[k])
          BOOST_TEST(c.at("slot")[j] == 2.);
    }
  BOOST_TEST(checked_above > 0u);

  // switches.csv: one row per switched point (none was pending at the end here), each above the threshold when
  // requested, with its shear stress before (elastic) and after (its first state on the DEM cell)
  const auto w = read_csv("femdem_simple_shear_adaptive/switches.csv");
  BOOST_TEST(w.at("row").size() == static_cast<std::size_t>(n_dem.back() - 1.));
  for (std::size_t k = 0; k < w.at("row").size(); ++k)
    {
      BOOST_TEST(w.at("measure")[k] > threshold);
      BOOST_TEST(!(w.at("row")[k] == 2 && w.at("column")[k] == 2));
      BOOST_TEST(std::isfinite(w.at("tau_before")[k]));
      BOOST_TEST(std::isfinite(w.at("tau_after")[k]));
    }
}

BOOST_AUTO_TEST_CASE(affine_damping_leaves_the_homogeneous_shear_alone)
{
  // The elastic block with a strong mass damping (c dt = 0.5). Referred to rest, the damping resists the loading's
  // own motion: the bottom carries less shear than the top driver, by rho c v H / 4 on this block's one free row of
  // nodes (67 Pa at the end, 1.7 % of tau). Referred to the homogeneous simple shear, it does not: top and bottom carry G gamma within 0.5 %, closer
  // than undamped (whose layer still rings: 3 % is the undamped test's bound), and the middle nodes move by gamma y.
  auto text = [](const std::string &reference) {
    return elastic_block("    set Mass damping = 1e4\n    set Damping reference = " + reference + "\n");
  };
  const double tau = 4e6 * 1e-3;
  Json         s_rest, s_affine, s_bad;
  run(text("rest"), "femdem_simple_shear_damp_rest", s_rest);
  run(text("affine"), "femdem_simple_shear_damp_affine", s_affine);
  const auto r = read_csv("femdem_simple_shear_damp_rest/shear.csv");
  const auto a = read_csv("femdem_simple_shear_damp_affine/shear.csv");
  BOOST_TEST_MESSAGE("rest: top " << r.at("tau_top").back() << " bottom " << r.at("tau_bottom").back()
                                  << "; affine: top " << a.at("tau_top").back() << " bottom " << a.at("tau_bottom").back()
                                  << "; tau " << tau);
  BOOST_TEST(r.at("tau_top").back() - r.at("tau_bottom").back() > 0.01 * tau);
  BOOST_TEST(a.at("tau_top").back() == tau, boost::test_tools::tolerance(0.005));
  BOOST_TEST(a.at("tau_bottom").back() == tau, boost::test_tools::tolerance(0.005));
  BOOST_TEST(a.at("tau_points").back() == tau, boost::test_tools::tolerance(0.005));
  const auto n = read_csv("femdem_simple_shear_damp_affine/nodes.csv");
  BOOST_TEST(n.at("u_x")[4 + 1] == 0.5 * 1e-3 * 0.02, boost::test_tools::tolerance(0.005));
  BOOST_TEST(metric(s_affine, "mass_damping") == 1e4);
  // the damping ratio of eqs. 2.65-2.66 is the one Mass damping gives the highest coarse mode, c / (2 omega_max)
  const double dt_cr = metric(s_affine, "coarse_critical_time_step_mass_scaled");
  BOOST_TEST(metric(s_affine, "coarse_damping_ratio") == 1e4 * dt_cr / 4., boost::test_tools::tolerance(1e-12));
  // c dt >= 1 is refused by name
  bool refused = false;
  try
    {
      run(elastic_block("    set Mass damping = 2e4\n"), "femdem_simple_shear_damp_bad", s_bad);
    }
  catch (const InputError &e)
    {
      refused = std::string(e.what()).find("Mass damping") != std::string::npos;
    }
  BOOST_TEST(refused);
  // a Coarse damping ratio beside Mass damping would report a ratio that is not applied: refused by name
  refused = false;
  try
    {
      run(elastic_block("    set Mass damping = 1e4\n    set Coarse damping ratio = 0.1\n"), "femdem_simple_shear_xi_bad",
          s_bad);
    }
  catch (const InputError &e)
    {
      refused = std::string(e.what()).find("Coarse damping ratio") != std::string::npos;
    }
  BOOST_TEST(refused);
}
