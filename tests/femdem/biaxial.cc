// The plane-strain biaxial scene (seed §2.3.5) on tiny blocks, through the scene class as the
// driver runs it:
// (1) linear elastic, no confinement, only the corner pinned (a homogeneous field meets every
//     condition): the axial stress from the top driver and from the bottom reaction is the
//     plane-strain modulus E / (1 - nu^2) times the axial strain, the points' sigma_xx stays 0, the
//     plane-strain ties hold (u_z = 0);
// (2) DEM cells (100 grains) at 416 kPa with the rough half bottom, local and nonlocal: the
//     confining pressure is held (the points' mean sigma_xx is -p0: every vertical cut carries the
//     side force), the bottom reaction equals the top load, the deviator rises, the DEM steps are
//     counted; the nonlocal run's self weights are below 1 (the average does something);
// (3) bad input: an unknown mesh, a nonlocal regularization without the decorator (and the reverse),
//     a weak zone that holds no point or names an empty RVE slot, are refused naming the parameter;
// (4) the weak zone: exactly the points within its radius are served by its RVE slot from the start.
// (5) Mass damping referred to the affine field does not resist a homogeneous compression (referred to rest it does);
// (6) Packing variants: each point starts from its variant's packing and stress; elements.csv names the variant.
// (7) Top platen: a rough one holds the top row laterally; on the half-rough bottom a rigid smooth one carries a
//     moment and a tilting one does not (it tilts).
#define BOOST_TEST_MODULE femdem_biaxial
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include "femdem_test_support.h"

#include <fracas/core/driver.h>
#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/femdem/fem_dem_biaxial.h>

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
    femdem::FemDemBiaxialScene scene;
    prm.enter_subsection("Scene");
    prm.enter_subsection("Fem dem biaxial");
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


  // 2 x 4 x 1 elements of 10 mm: W = 20 mm, H = 40 mm, T = 10 mm
  const std::string block = R"(
set Dimension = 3
subsection Scene
  set Model name = fem dem biaxial
  subsection Fem dem biaxial
    set Width = 0.02
    set Height = 0.04
    set Thickness = 0.01
    set Mesh = 2x4
)";
  const std::string fe = R"(
  end
end
subsection Finite elements
  set Quadrature = one point
  set Hourglass coefficient = 0.05
end
)";
  const std::string &rve = femdem_test::small_dem_rve;
  // mass scaling 100; 3 axial periods (~2.4 ms each) to 0.2 % axial strain
  const std::string dem_loading = R"(
    set Confining pressure = 416e3
    set Final axial strain = 2e-3
    set Loading time = 7.2e-3
    set Ramp time = 3.6e-3
    set Time step = 1.2e-4
    set Mass scaling = 100
    set Mass damping = 300
    set Rough bottom fraction = 0.5
    set Output interval = 1
    set Element output interval = 30
)";
  // A short DEM run of the block (to 2e-4 in 1.2 ms, elements at steps 0 and 10): `scene` adds to the scene's section,
  // `rves` is the Rve-driven section.
  std::string short_dem_run(const std::string &scene, const std::string &rves)
  {
    return block + scene + dem_loading + "    set Final axial strain = 2e-4\n    set Loading time = 1.2e-3\n"
           "    set Ramp time = 6e-4\n    set Element output interval = 10\n" + fe +
           "subsection Material model\n  set Model name = rve-driven\n" + rves + "end\n";
  }
  // The linear elastic block of the first tests: E = 10 MPa, nu = 0.25, rho = 1650, no confinement, only the corner
  // pinned, to 1e-3 in 0.0326 s; `scene` adds the ramp, the element output interval and any damping.
  std::string elastic_block(const std::string &scene)
  {
    return block + R"(
    set Regularization = local
    set Confining pressure = 0
    set Final axial strain = 1e-3
    set Loading time = 0.0326
    set Time step = 5e-5
    set Rough bottom fraction = 0
    set Output interval = 10
)" + scene + fe + R"(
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

BOOST_AUTO_TEST_CASE(elastic_block_compresses_homogeneously_in_plane_strain)
{
  // E = 10 MPa, nu = 0.25, rho = 1650: c_p ~ 85 m/s, the column's axial period 4 H / c_p ~ 1.9 ms;
  // loaded over ~17 periods (ramp over 8) to 1e-3: sigma = E / (1 - nu^2) 1e-3 = 10.67 kPa.
  const std::string text = elastic_block("    set Ramp time = 0.0163\n    set Element output interval = 200\n");
  Json summary;
  run(text, "femdem_biaxial_elastic", summary);
  const auto   s     = read_csv("femdem_biaxial_elastic/biaxial.csv");
  const double sigma = 10e6 / (1 - 0.0625) * 1e-3;
  BOOST_TEST(s.at("axial_strain").back() == 1e-3, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.at("sigma_axial_top").back() == sigma, boost::test_tools::tolerance(0.03));
  BOOST_TEST(s.at("sigma_axial_bottom").back() == sigma, boost::test_tools::tolerance(0.03));
  BOOST_TEST(-s.at("sigma_yy_points").back() == sigma, boost::test_tools::tolerance(0.03));
  BOOST_TEST(std::abs(s.at("sigma_xx_points").back()) < 0.03 * sigma);
  // plane strain: lateral strain nu / (1 - nu) of the axial one (expansion)
  BOOST_TEST(s.at("lateral_strain").back() == 0.25 / 0.75 * 1e-3, boost::test_tools::tolerance(0.05));
  const auto e = read_csv("femdem_biaxial_elastic/elements.csv");
  BOOST_TEST(e.at("row").size() == 5u * 8u); // steps 0, 200, 400, 600 and the end (652)
  for (std::size_t k = e.at("row").size() - 8; k < e.at("row").size(); ++k)
    BOOST_TEST(-e.at("eps_yy")[k] == 1e-3, boost::test_tools::tolerance(0.03)); // homogeneous
}

BOOST_AUTO_TEST_CASE(elastic_block_started_with_the_linear_velocity_profile_has_no_wave)
{
  // Ramp time = 0: every node starts with v_y = -v y / H: the strain is homogeneous along the height
  // from the first steps (with a ramp from rest the top rows lead by a wave transit)
  const std::string text = elastic_block("    set Ramp time = 0\n    set Element output interval = 20\n");
  Json summary;
  run(text, "femdem_biaxial_linear_start", summary);
  const auto e = read_csv("femdem_biaxial_linear_start/elements.csv");
  // at step 20 (1 ms, about half an axial period): every element within 5 % of the homogeneous strain (the lateral motion starts from rest)
  for (std::size_t k = 8; k < 16; ++k)
    {
      BOOST_TEST(e.at("step")[k] == 20.);
      BOOST_TEST(-e.at("eps_yy")[k] == 20 * 5e-5 * 1e-3 / 0.0326, boost::test_tools::tolerance(0.05));
    }
  const auto s = read_csv("femdem_biaxial_linear_start/biaxial.csv");
  BOOST_TEST(s.at("sigma_axial_top").back() == 10e6 / (1 - 0.0625) * 1e-3, boost::test_tools::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(two_rate_loading_reaches_the_slow_strain_at_the_slow_time)
{
  const std::string text = block + R"(
    set Regularization = local
    set Confining pressure = 0
    set Final axial strain = 1e-3
    set Slow strain = 4e-4
    set Slow time = 0.02
    set Loading time = 0.0326
    set Ramp time = 0.005
    set Time step = 5e-5
    set Output interval = 1
    set Element output interval = 1000
)" + fe + R"(
subsection Material model
  set Model name = linear elastic
  subsection Linear elastic
    set Density = 1650
    set Young's modulus = 10e6
    set Poisson's ratio = 0.25
  end
end
)";
  Json summary;
  run(text, "femdem_biaxial_two_rate", summary);
  const auto s = read_csv("femdem_biaxial_two_rate/biaxial.csv");
  BOOST_TEST(s.at("step").size() == 653u);
  BOOST_TEST(s.at("time")[400] == 0.02, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.at("axial_strain")[400] == 4e-4, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.at("axial_strain").back() == 1e-3, boost::test_tools::tolerance(1e-9));
  // slow, then faster: the strain rate after the transition exceeds the slow one
  const double slow = (s.at("axial_strain")[300] - s.at("axial_strain")[200]) / (s.at("time")[300] - s.at("time")[200]);
  const double fast = (s.at("axial_strain")[600] - s.at("axial_strain")[550]) / (s.at("time")[600] - s.at("time")[550]);
  BOOST_TEST(slow == 4e-4 / (0.02 - 0.0025), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(fast > 2. * slow);
  // monotonic: the top never moves up
  for (std::size_t k = 1; k < s.at("axial_strain").size(); ++k)
    BOOST_TEST(s.at("axial_strain")[k] >= s.at("axial_strain")[k - 1]);
}

BOOST_AUTO_TEST_CASE(dem_block_holds_the_confinement_and_balances_local_and_nonlocal)
{
  for (const bool nonlocal : {false, true})
    {
      const std::string material =
        nonlocal ? std::string(R"(
subsection Material model
  set Model name = nonlocal strain increment
  subsection Nonlocal strain increment
    set Base model = rve-driven
    set Nonlocal radius = 0.015
    set Gaussian length = 0.0075
  end
)")
                 : std::string("subsection Material model\n  set Model name = rve-driven\n");
      const std::string text = block + "    set Regularization = " + (nonlocal ? "nonlocal" : "local") + "\n" +
                               dem_loading + fe + material + rve + "end\n";
      const std::string dir = nonlocal ? "femdem_biaxial_dem_nonlocal" : "femdem_biaxial_dem_local";
      Json              summary;
      run(text, dir, summary);
      const auto s = read_csv(dir + "/biaxial.csv");
      BOOST_TEST(s.at("step").size() == 61u);
      const std::size_t last = s.at("step").size() - 1;
      // the confinement: the points' mean sigma_xx at -p0 (equilibrium of every vertical cut)
      for (std::size_t k = 0; k <= last; ++k)
        BOOST_TEST(-s.at("sigma_xx_points")[k] == 416e3, boost::test_tools::tolerance(0.05));
      // loaded: the deviator rises; the bottom reaction equals the top load (quasi-static)
      const double qt = s.at("q_top")[last], qb = s.at("q_bottom")[last];
      BOOST_TEST_MESSAGE((nonlocal ? "nonlocal" : "local") << ": q top " << qt << " bottom " << qb << " sigma_xx "
                                                           << s.at("sigma_xx_points")[last]);
      BOOST_TEST(std::abs(s.at("q_top")[0]) < 0.02 * 416e3); // the start is in equilibrium
      BOOST_TEST(qt > 50e3);
      BOOST_TEST(s.at("sigma_axial_bottom")[last] == s.at("sigma_axial_top")[last], boost::test_tools::tolerance(0.03));
      BOOST_TEST(metric(summary, "dem_steps") > 0.);
      BOOST_TEST(metric(summary, "grains") == 100.);
      if (nonlocal)
        {
          BOOST_TEST(metric(summary, "nonlocal_self_weight_max") < 0.95);
          BOOST_TEST(metric(summary, "nonlocal_self_weight_min") > 0.2);
        }
      else
        BOOST_TEST(std::isnan(metric(summary, "nonlocal_self_weight_max")));
      // the elements: the rough half bottom makes the field non-uniform
      const auto   e   = read_csv(dir + "/elements.csv");
      double       lo = 1e300, hi = -1e300;
      const size_t n  = e.at("row").size();
      BOOST_TEST(n == 3u * 8u); // steps 0, 30, 60
      for (std::size_t k = n - 8; k < n; ++k)
        lo = std::min(lo, -e.at("eps_yy")[k]), hi = std::max(hi, -e.at("eps_yy")[k]);
      BOOST_TEST(hi > lo * 1.01);
    }
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_naming_the_parameter)
{
  auto refused = [](const std::string &scene_lines, const std::string &material, const std::string &param) {
    const std::string text = R"(
set Dimension = 3
subsection Scene
  set Model name = fem dem biaxial
  subsection Fem dem biaxial
)" + scene_lines + fe + material;
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(text);
    femdem::FemDemBiaxialScene scene;
    std::string                msg;
    try
      {
        prm.enter_subsection("Scene");
        prm.enter_subsection("Fem dem biaxial");
        scene.parse_parameters(prm);
        prm.leave_subsection();
        prm.leave_subsection();
        Json       summary;
        RunContext ctx;
        ctx.comm             = MPI_COMM_WORLD;
        ctx.output_directory = "femdem_biaxial_bad";
        ctx.prm              = &prm;
        ctx.summary          = &summary;
        scene.check_consistency(ctx);
      }
    catch (const InputError &e)
      {
        msg = e.what();
      }
    BOOST_TEST_MESSAGE(msg);
    BOOST_TEST(msg.find(param) != std::string::npos, param << " in '" << msg << "'");
  };
  const std::string rd = "subsection Material model\n  set Model name = rve-driven\nend\n";
  const std::string nl = "subsection Material model\n  set Model name = nonlocal strain increment\nend\n";
  refused("    set Mesh = huge\n", rd, "Scene/Fem dem biaxial/Mesh");
  refused("    set Mesh = 8x\n", rd, "Scene/Fem dem biaxial/Mesh");
  refused("    set Mesh = 0x4\n", rd, "Scene/Fem dem biaxial/Mesh");
  refused("    set Regularization = nonlocal\n", rd, "Scene/Fem dem biaxial/Regularization");
  refused("    set Regularization = local\n", nl, "Scene/Fem dem biaxial/Regularization");
  refused("    set Regularization = gradient\n", rd, "Scene/Fem dem biaxial/Regularization");
  const std::string rd_dem = "subsection Material model\n  set Model name = rve-driven\n" + rve + "end\n";
  refused("    set Mesh = 2x4\n    set Width = 0.02\n    set Height = 0.04\n    set Weak zone radius = 1e-3\n"
          "    set Weak zone x = 0.5\n",
          rd_dem, "Scene/Fem dem biaxial/Weak zone radius"); // centre (10, 20) mm: the nearest point is 7 mm away
  refused("    set Mesh = 2x4\n    set Width = 0.02\n    set Height = 0.04\n    set Weak zone radius = 1e-2\n", rd_dem,
          "Scene/Fem dem biaxial/Weak zone RVE"); // slot 2 is empty
  refused("    set Final axial strain = 0.01\n    set Slow strain = 0.02\n    set Slow time = 0.5\n", rd,
          "Scene/Fem dem biaxial/Slow strain");
  refused("    set Final axial strain = 0.01\n    set Slow strain = 0.005\n    set Slow time = 0.95\n", rd,
          "Scene/Fem dem biaxial/Slow time");
  unsigned nx = 0, ny = 0;
  BOOST_TEST(femdem::FemDemBiaxialScene::parse_mesh("12x32", nx, ny));
  BOOST_TEST(nx == 12u);
  BOOST_TEST(ny == 32u);
}

BOOST_AUTO_TEST_CASE(the_weak_zone_points_start_on_their_slot)
{
  // one point within 1 mm of (5, 15) mm: the element of column 1, row 2; slot 2 is the cell with 5 grains removed
  const std::string weak = R"(
    set Regularization = local
    set Weak zone radius = 1e-3
    set Weak zone x = 0.25
    set Weak zone y = 0.375
    set Weak zone RVE = 2
)";
  // slot 2: the test cell of slot 1 with 5 grains removed
  std::string       rve2  = rve;
  const std::size_t from  = rve.find("    subsection RVE 1"), to = rve.rfind("  end");
  std::string       slot2 = rve.substr(from, to - from);
  slot2.replace(slot2.find("RVE 1"), 5, "RVE 2");
  slot2.insert(slot2.find("        set Random seed"), "        set Grains removed = 5\n");
  rve2.insert(to, slot2);
  const std::string text = short_dem_run(weak, rve2);
  Json summary;
  run(text, "femdem_biaxial_weak", summary);
  BOOST_TEST(metric(summary, "weak_zone_points") == 1.);
  const auto e = read_csv("femdem_biaxial_weak/elements.csv");
  BOOST_TEST(e.at("row").size() == 2u * 8u); // steps 0 and 10
  double q_weak = 0., q_other = 0.;
  for (std::size_t k = 0; k < e.at("row").size(); ++k)
    {
      const bool in = e.at("row")[k] == 2. && e.at("column")[k] == 1.;
      BOOST_TEST(e.at("slot")[k] == (in ? 1. : 0.), "row " << e.at("row")[k] << " column " << e.at("column")[k]);
      if (k >= 8)
        (in ? q_weak : q_other) += (e.at("sigma_xx")[k] - e.at("sigma_yy")[k]) / (in ? 1. : 7.);
    }
  // the weak cell is another cell: its deviator differs from the mean of the others
  BOOST_TEST_MESSAGE("q weak " << q_weak << " others " << q_other);
  BOOST_TEST(std::abs(q_weak - q_other) > 1e-3 * std::abs(q_other));
}

BOOST_AUTO_TEST_CASE(packing_variants_make_a_heterogeneous_specimen)
{
  // the test cell with Packing variants = 3: the points start from three packings (seeds 3, 4, 5) by position;
  // elements.csv names each point's variant, and at the start each point carries its variant's stress
  std::string v = rve;
  v.insert(v.find("        set Random seed"), "        set Packing variants = 3\n");
  const std::string text = short_dem_run("    set Regularization = local\n", v);
  Json summary;
  run(text, "femdem_biaxial_variants", summary);
  BOOST_TEST(metric(summary, "packing_variants") == 3.);
  const auto e = read_csv("femdem_biaxial_variants/elements.csv");
  std::map<int, double> syy0; // variant -> sigma_yy at step 0
  for (std::size_t k = 0; k < 8; ++k)
    {
      const int var = static_cast<int>(e.at("variant")[k]);
      BOOST_TEST((var >= 0 && var < 3));
      if (syy0.count(var))
        BOOST_TEST(e.at("sigma_yy")[k] == syy0[var]); // the same packing, the same starting stress
      syy0[var] = e.at("sigma_yy")[k];
    }
  BOOST_TEST(syy0.size() >= 2u); // 8 points over 3 variants: more than one used
  for (const auto &[a, sa] : syy0)
    for (const auto &[b, sb] : syy0)
      if (a < b)
        BOOST_TEST(sa != sb);
}

BOOST_AUTO_TEST_CASE(affine_damping_leaves_the_homogeneous_compression_alone)
{
  // The elastic block started on the linear velocity profile, with a strong mass damping (c dt = 0.5). Referred to
  // rest, the damping resists the loading's own motion: the bottom carries less than the top by about
  // rho c v H / 2 (400 Pa, 4 % of sigma here). Referred to the affine field, the homogeneous compression is not
  // damped: top and bottom carry the elastic sigma within 0.5 %, and the field stays homogeneous.
  auto text = [](const std::string &reference) {
    return elastic_block("    set Ramp time = 0\n    set Element output interval = 200\n    set Mass damping = 1e4\n"
                         "    set Damping reference = " + reference + "\n");
  };
  const double sigma = 10e6 / (1 - 0.0625) * 1e-3;
  Json         s_rest, s_affine;
  run(text("rest"), "femdem_biaxial_damp_rest", s_rest);
  run(text("affine"), "femdem_biaxial_damp_affine", s_affine);
  const auto r = read_csv("femdem_biaxial_damp_rest/biaxial.csv");
  const auto a = read_csv("femdem_biaxial_damp_affine/biaxial.csv");
  BOOST_TEST_MESSAGE("rest: top " << r.at("sigma_axial_top").back() << " bottom " << r.at("sigma_axial_bottom").back()
                                  << "; affine: top " << a.at("sigma_axial_top").back() << " bottom "
                                  << a.at("sigma_axial_bottom").back() << "; sigma " << sigma);
  BOOST_TEST(std::abs(r.at("sigma_axial_top").back() - r.at("sigma_axial_bottom").back()) > 0.02 * sigma);
  BOOST_TEST(std::abs(a.at("sigma_axial_top").back()) == sigma, boost::test_tools::tolerance(0.005));
  BOOST_TEST(std::abs(a.at("sigma_axial_bottom").back()) == sigma, boost::test_tools::tolerance(0.005));
  const auto e = read_csv("femdem_biaxial_damp_affine/elements.csv");
  for (std::size_t k = e.at("row").size() - 8; k < e.at("row").size(); ++k)
    BOOST_TEST(-e.at("eps_yy")[k] == 1e-3, boost::test_tools::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(top_platens_rough_holds_the_top_row_and_tilting_carries_no_moment)
{
  // (a) The elastic block (only the corner pinned below): a rough top holds the top nodes in x, so the top row cannot
  // expand laterally as the homogeneous field does and the block is stiffer than E / (1 - nu^2).
  // (b) With the half-rough bottom the block is stiffer on its left: a rigid smooth top must carry a moment, a tilting
  // one carries none (it rotates instead, its centre at the prescribed displacement). Damped (affine, c dt = 0.05), so
  // the tilt settles.
  const double sigma = 10e6 / (1 - 0.0625) * 1e-3;
  auto text = [](const std::string &platen, const std::string &bottom) {
    return elastic_block("    set Ramp time = 0\n    set Element output interval = 652\n    set Mass damping = 1000\n"
                         "    set Damping reference = affine\n    set Top platen = " + platen + "\n" +
                         "    set Rough bottom fraction = " + bottom + "\n");
  };
  Json s_rough, s_rigid, s_tilt;
  run(text("rough", "0"), "femdem_biaxial_rough_top", s_rough);
  run(text("smooth", "0.5"), "femdem_biaxial_rigid_top", s_rigid);
  run(text("tilting", "0.5"), "femdem_biaxial_tilting_top", s_tilt);
  const auto r = read_csv("femdem_biaxial_rough_top/biaxial.csv");
  const auto e = read_csv("femdem_biaxial_rough_top/elements.csv");
  double top_exx = 0., bottom_exx = 0.;
  for (std::size_t k = e.at("row").size() - 8; k < e.at("row").size(); ++k)
    {
      if (e.at("row")[k] == 4.)
        top_exx += e.at("eps_xx")[k] / 2.;
      if (e.at("row")[k] == 1.)
        bottom_exx += e.at("eps_xx")[k] / 2.;
    }
  BOOST_TEST_MESSAGE("rough top: sigma " << r.at("sigma_axial_top").back() << " (smooth " << sigma << "), eps_xx top row "
                                         << top_exx << " bottom row " << bottom_exx);
  BOOST_TEST(r.at("axial_strain").back() == 1e-3, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.at("sigma_axial_top").back() > 1.005 * sigma);
  BOOST_TEST(top_exx < 0.75 * bottom_exx); // smooth: equal (the homogeneous field)

  const auto g = read_csv("femdem_biaxial_rigid_top/biaxial.csv");
  const auto t = read_csv("femdem_biaxial_tilting_top/biaxial.csv");
  const double W = 0.02, F_rigid = std::abs(g.at("sigma_axial_top").back()) * W * 0.01,
               F_tilt = std::abs(t.at("sigma_axial_top").back()) * W * 0.01;
  BOOST_TEST_MESSAGE("rigid top: moment / (F W) " << g.at("top_moment").back() / (F_rigid * W) << ", tilt "
                     << g.at("top_tilt").back() << "; tilting top: moment / (F W) " << t.at("top_moment").back() / (F_tilt * W)
                     << ", tilt " << t.at("top_tilt").back() << ", axial strain " << t.at("axial_strain").back());
  BOOST_TEST(g.at("top_tilt").back() == 0.);
  BOOST_TEST(std::abs(g.at("top_moment").back()) > 5e-4 * F_rigid * W);
  BOOST_TEST(std::abs(t.at("top_moment").back()) < 0.05 * std::abs(g.at("top_moment").back()));
  BOOST_TEST(std::abs(t.at("top_tilt").back()) > 0.);
  // the centre follows the prescribed displacement; the corners differ by the tilt
  BOOST_TEST(t.at("axial_strain").back() == 1e-3, boost::test_tools::tolerance(1e-9));
}
