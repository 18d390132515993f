// The nonlocal strain-increment decorator (seed eq. 2.58) around the rve-driven DEM material in an
// explicit FEM x DEM box (the simple-shear scene, tiny block, identical DEM cells at all points,
// no imperfect cell, one row of elements): the field is uniform, and the average of a uniform field is the field, so
// the decorated run must give the undecorated run's stresses; and the scene must still find the
// DEM cells behind the decorator (explicit_box's rve_driven looks through it): DEM steps, grains
// and the time steps of both scales are reported. Before the look-through, the decorated run
// reported no DEM steps at all.
#define BOOST_TEST_MODULE femdem_nonlocal_box
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include "femdem_test_support.h"

#include <fracas/core/driver.h>
#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/femdem/fem_dem_simple_shear.h>
#include <fracas/material/interface.h>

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

  // 3 x 1 x 1 elements of 10 mm (one row: every element has the strain of the sheared top, the
  // field is uniform at every step, dynamics included), 100-grain cells, 30 steps to a shear strain of 1e-3
  std::string input(const bool decorated)
  {
    const std::string &rve = femdem_test::small_dem_rve;
    return std::string(R"(
set Dimension = 3
subsection Scene
  set Model name = fem dem simple shear
  subsection Fem dem simple shear
    set Width = 0.03
    set Height = 0.01
    set Thickness = 0.01
    set Elements across = 3
    set Elements over height = 1
    set Vertical stress = 416e3
    set Final shear strain = 1e-3
    set Loading time = 3.6e-3
    set Ramp time = 1.8e-3
    set Time step = 1.2e-4
    set Mass scaling = 100
    set Imperfect row = 0
    set Output interval = 1
    set Cell statistics interval = 30
  end
end
subsection Finite elements
  set Quadrature = one point
  set Hourglass coefficient = 0.05
end
subsection Material model
)") + (decorated ? R"(
  set Model name = nonlocal strain increment
  subsection Nonlocal strain increment
    set Base model = rve-driven
    set Nonlocal radius = 0.015
    set Gaussian length = 0.0075
  end
)"
                     : "  set Model name = rve-driven\n") +
           rve + "end\n";
  }

} // namespace

BOOST_AUTO_TEST_CASE(decorated_dem_box_under_a_uniform_field_is_the_local_box)
{
  Json local, nonlocal;
  run(input(false), "femdem_nonlocal_box_local", local);
  run(input(true), "femdem_nonlocal_box_nonlocal", nonlocal);
  const auto a = read_csv("femdem_nonlocal_box_local/shear.csv");
  const auto b = read_csv("femdem_nonlocal_box_nonlocal/shear.csv");
  BOOST_TEST(a.at("step").size() == 31u);
  BOOST_TEST(b.at("step").size() == a.at("step").size());
  BOOST_TEST(a.at("tau_bottom").back() > 5e3); // sheared: the DEM cells carry a shear stress
  double worst = 0.;
  for (std::size_t k = 0; k < a.at("step").size(); ++k)
    for (const char *c : {"tau_bottom", "tau_points", "sigma_yy_points", "mean_stress"})
      worst = std::max(worst, std::abs(a.at(c)[k] - b.at(c)[k]) / 416e3);
  BOOST_TEST_MESSAGE("largest stress difference decorated - local: " << worst << " p0; tau local "
                                                                      << a.at("tau_bottom").back() << " nonlocal "
                                                                      << b.at("tau_bottom").back());
  BOOST_TEST(worst < 1e-6);
  // the cells behind the decorator are found: DEM steps and the cell's data are reported
  const double sl = metric(local, "dem_steps"), sn = metric(nonlocal, "dem_steps");
  BOOST_TEST_MESSAGE("DEM steps local " << sl << " nonlocal " << sn);
  BOOST_TEST(sl > 0.);
  BOOST_TEST(sn == sl, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(metric(nonlocal, "grains") == 100.);
  BOOST_TEST(std::isfinite(metric(nonlocal, "alpha_eq_2_66")));
  // the per-cell statistics (committed DEM cells read through the decorated state)
  const auto c = read_csv("femdem_nonlocal_box_nonlocal/cells.csv");
  BOOST_TEST(c.at("row").size() == 2u * 3u);
  for (std::size_t k = 0; k < c.at("row").size(); ++k)
    {
      BOOST_TEST(c.at("grains")[k] == 100.);
      BOOST_TEST(c.at("porosity")[k] > 0.3);
      BOOST_TEST(c.at("porosity")[k] < 0.5);
    }
}

namespace
{
  /** The decorator around a linear-elastic base, parsed from a .prm text (3D). */
  std::unique_ptr<Material<3>> make_decorator(const std::string &lines)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.declare_entry("Model name", "nonlocal strain increment", dealii::Patterns::Anything());
    MaterialRegistry<3>::instance().declare_all(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Material model\n  subsection Nonlocal strain increment\n"
                                "    set Base model = linear elastic\n" + lines + "  end\nend\n");
    prm.enter_subsection("Material model");
    auto m = MaterialRegistry<3>::instance().create("nonlocal strain increment", "Material model/Model name");
    prm.enter_subsection("Nonlocal strain increment");
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    return m;
  }

  std::string refusal(const std::string &lines)
  {
    try
      {
        make_decorator(lines);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

BOOST_AUTO_TEST_CASE(gaussian_length_default_set_and_refused)
{
  // default: l = R / 3 (as before the parameter existed); set: that l; the decorator's base is parsed
  // in its sibling subsection by the shared create_base_material
  BOOST_TEST(make_decorator("    set Nonlocal radius = 0.006\n")->nonlocal_request().gaussian_length == 0.002,
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(make_decorator("    set Nonlocal radius = 0.006\n    set Gaussian length = 0.003\n")
                 ->nonlocal_request()
                 .gaussian_length == 0.003);
  BOOST_TEST(make_decorator("    set Nonlocal radius = 0.006\n    set Kernel = bell\n")->nonlocal_request().gaussian_length ==
             0.);
  const std::string p = "Material model/Nonlocal strain increment/";
  BOOST_TEST(refusal("    set Nonlocal radius = 0.006\n    set Gaussian length = 0.007\n").find(p + "Gaussian length") !=
             std::string::npos);
  BOOST_TEST(refusal("    set Nonlocal radius = 0.006\n    set Kernel = bell\n    set Gaussian length = 0.003\n")
                 .find(p + "Gaussian length") != std::string::npos);
  BOOST_TEST(refusal("    set Nonlocal radius = 0.006\n    set Base model = no such model\n").find(p + "Base model") !=
             std::string::npos);
}
