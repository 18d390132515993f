// The granular-rod scene (seed §2.3.3) on short rods, through the same code path as `fracas FILE.prm`:
// (1) with a linear elastic material the transverse wave front from the driven end reaches a point
//     at the shear-wave speed sqrt(G / rho) (the periodic-slice kinematics and the explicit loop);
// (2) with DEM cells at the points (rve-driven + DEM, a generated 100-grain cell) it runs, drives
//     the end as prescribed, samples the probe cell's porosity and coordination number, and reports
//     the time steps of eqs. 2.63-2.66 and the DEM steps per rank.
#define BOOST_TEST_MODULE femdem_rod
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include "femdem_test_support.h"

#include <fracas/core/driver.h>
#include <fracas/core/json.h>
#include <fracas/femdem/fem_dem_rod.h>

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

  /** Runs the scene on prm text; returns rod.csv as columns. */
  std::map<std::string, std::vector<double>> run(const std::string &text, const std::string &dir, Json &summary)
  {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(text);
    femdem::FemDemRodScene scene;
    prm.enter_subsection("Scene");
    prm.enter_subsection("Fem dem rod");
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
    std::ifstream                               in(dir + "/rod.csv");
    std::string                                 line, h;
    std::getline(in, line);
    std::vector<std::string>                    names;
    std::istringstream                          hs(line);
    while (std::getline(hs, h, ','))
      names.push_back(h);
    std::map<std::string, std::vector<double>> cols;
    while (std::getline(in, line))
      {
        std::istringstream ls(line);
        std::string        v;
        for (const auto &n : names)
          {
            std::getline(ls, v, ',');
            cols[n].push_back(v.empty() ? NAN : std::stod(v));
          }
      }
    return cols;
  }

  const std::string rod = R"(
set Dimension = 3
subsection Scene
  set Model name = fem dem rod
  subsection Fem dem rod
    set Length = @L@
    set Width = 0.01
    set Elements = @N@
    set Amplitude = 1e-5
    set Frequency = @F@
    set End time = @T@
    set Time step = @DT@
    set Probe element = @P@
    set Cell statistics interval = 5
  end
end
subsection Finite elements
  set Quadrature = one point
end
)";
  std::string with(std::string s, const std::map<std::string, std::string> &v)
  {
    for (const auto &[k, x] : v)
      s.replace(s.find(k), k.size(), x);
    return s;
  }
} // namespace

BOOST_AUTO_TEST_CASE(elastic_rod_shear_front_travels_at_the_shear_wave_speed)
{
  // G = E / (2 (1 + nu)) = 10 MPa / 2.5 = 4 MPa, rho = 1650: c_s = 49.2 m/s; 2 kHz: 25 elements of
  // 1 mm per wavelength;
  // the front leaves z = L at t = 0 and reaches the top node of element 50 (z = 50 mm) after 1.0 ms.
  const std::string text = with(rod, {{"@F@", "2e3"}, {"@L@", "0.1"}, {"@N@", "100"}, {"@T@", "1.4e-3"}, {"@DT@", "2e-6"}, {"@P@", "50"}}) + R"(
subsection Material model
  set Model name = linear elastic
  subsection Linear elastic
    set Density = 1650
    set Young's modulus = 10e6
    set Poisson's ratio = 0.25
  end
end
)";
  Json       summary;
  const auto c   = run(text, "femdem_rod_elastic", summary);
  const double cs = std::sqrt(4e6 / 1650.), a = 1e-5;
  const auto  &t = c.at("time"), &u = c.at("u_probe_y"), &ue = c.at("u_end_y");
  BOOST_TEST(t.size() == 701u);
  for (std::size_t k = 0; k < t.size(); ++k)
    BOOST_TEST(std::abs(ue[k] - a * std::sin(2 * M_PI * 2e3 * t[k])) < 1e-16);
  double arrival = -1;
  for (std::size_t k = 0; k < t.size() && arrival < 0; ++k)
    if (std::abs(u[k]) > 0.05 * a)
      arrival = t[k];
  BOOST_TEST_MESSAGE("front at z = 50 mm: " << arrival << " s, expected " << 0.05 / cs << " s");
  BOOST_TEST(arrival == 0.05 / cs, boost::test_tools::tolerance(0.1));
}

BOOST_AUTO_TEST_CASE(dem_rod_runs_with_dem_cells_and_reports_both_time_steps)
{
  const std::string text = with(rod, {{"@F@", "1e4"}, {"@L@", "0.03"}, {"@N@", "3"}, {"@T@", "1e-5"}, {"@DT@", "1e-6"}, {"@P@", "2"}}) + R"(
subsection Material model
  set Model name = rve-driven
  subsection Rve-driven
    subsection RVE 1
      set Model name = DEM
      subsection DEM
        set Number of grains = 100
        set Minimum diameter = 0.8e-3
        set Maximum diameter = 1.0e-3
        set Size distribution = uniform diameter
        set Random seed = 3
        set Unbalanced force tolerance = 0.05
        set Apply steps = 20
        set Minimum relaxation steps = 20
        set State storage = hdf5
        set State directory = femdem_rod_dem/states
      end
    end
  end
end
)";
  Json       summary;
  const auto c = run(text, "femdem_rod_dem", summary);
  BOOST_TEST(c.at("time").size() == 11u);
  const std::string js = summary.dump(0);
  BOOST_TEST_MESSAGE(js);
  for (const char *k : {"alpha_eq_2_66", "fine_critical_time_step_eq_2_63", "coarse_critical_time_step_eq_2_65",
                        "dem_steps_per_rank", "dem_steps_max_over_mean", "grains"})
    BOOST_TEST(js.find(k) != std::string::npos, k);
  // the probe's cell is sampled every 5 steps: porosity and coordination of a dense packing
  const auto &n = c.at("porosity"), &z = c.at("coordination");
  BOOST_TEST(std::isfinite(n[5]));
  BOOST_TEST(std::isnan(n[4]));
  BOOST_TEST(n[10] > 0.3);
  BOOST_TEST(n[10] < 0.5);
  BOOST_TEST(z[10] > 3.);
  // the stress is the cell's: compressive near 416 kPa, and sheared by the end motion by the end
  BOOST_TEST(-c.at("sigma_zz")[0] == 416e3, boost::test_tools::tolerance(0.05));
  BOOST_TEST(std::abs(c.at("sigma_yz").back()) > 0.);
  BOOST_TEST(c.at("dem_steps").back() > 10 * 3 * 40.); // >= apply + minimum relaxation steps per update
  BOOST_TEST(std::filesystem::exists("femdem_rod_dem/states/point_0_1.h5"));
}
