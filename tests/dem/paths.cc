// The triaxial and cyclic simple-shear paths of the "dem laboratory" scene (issue #7, item 5) on a
// small cell: a 400-grain cell is packed once and saved, then
//  - triaxial: sigma_xx = sigma_zz stay at the confinement while the axial stress rises;
//  - cyclic simple shear: gamma_xy follows 0 -> +A -> 0 -> -A -> 0, the volume is held, and the
//    shear stress changes sign with gamma.
#define BOOST_TEST_MODULE dem_paths
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include <fracas/dem/laboratory_scene.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace
{
  using Table = std::map<std::string, std::vector<double>>;

  void run(const std::string &text, const std::string &dir)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Scene");
    prm.enter_subsection("Dem laboratory");
    fracas::dem::LaboratoryScene::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Scene\nsubsection Dem laboratory\n" + text + "\nend\nend\n");
    prm.enter_subsection("Scene");
    prm.enter_subsection("Dem laboratory");
    fracas::dem::LaboratoryScene scene;
    scene.parse_parameters(prm);
    std::filesystem::create_directories(dir);
    fracas::Json       summary;
    fracas::RunContext ctx{MPI_COMM_SELF, "", dir, nullptr, &summary};
    scene.run(ctx);
  }

  Table read(const std::string &file)
  {
    std::ifstream in(file);
    BOOST_REQUIRE(in);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> keys;
    {
      std::stringstream ss(line);
      for (std::string k; std::getline(ss, k, ',');)
        keys.push_back(k);
    }
    Table t;
    while (std::getline(in, line))
      {
        std::stringstream ss(line);
        std::size_t       c = 0;
        for (std::string v; std::getline(ss, v, ',') && c < keys.size(); ++c)
          t[keys[c]].push_back(std::stod(v));
      }
    return t;
  }

  const std::string common = "set Target pressure = 100e3\nset Unbalanced force tolerance = 0.02\n"
                             "set Stress tolerance = 0.02\nset Density scaling = 100\n";

  const std::string &packed_state()
  {
    static const std::string state = [] {
      run("set Test = compaction\nset Number of grains = 400\nset Save state = dem_paths_packed.state\n" + common,
          "dem_paths_compaction");
      return std::string("dem_paths_packed.state");
    }();
    return state;
  }
} // namespace

BOOST_AUTO_TEST_CASE(triaxial_holds_the_confinement)
{
  run("set Test = triaxial\nset Initial state = " + packed_state() +
        "\nset Strain increment = 2e-3\nset Final strain = 0.01\nset Apply steps = 20\n" + common,
      "dem_paths_triaxial");
  const Table t = read("dem_paths_triaxial/dem_triaxial.csv");
  BOOST_REQUIRE_EQUAL(t.at("increment").size(), 6u); // initial state + 5 increments
  for (std::size_t k = 1; k < 6; ++k)
    {
      BOOST_TEST(t.at("converged")[k] == 1.0);
      // both lateral stresses servo-held at -100 kPa (Stress tolerance 2 %)
      BOOST_TEST(t.at("sigma_xx")[k] == -100e3, boost::test_tools::tolerance(0.02));
      BOOST_TEST(t.at("sigma_zz")[k] == -100e3, boost::test_tools::tolerance(0.02));
      // axial strain as prescribed, 2e-3 per increment (applied as a velocity gradient over the
      // apply steps, so the product of the step increments differs from 2e-3 by O(1e-4) relative)
      BOOST_TEST(std::log(1 + t.at("F_yy")[k]) == -2e-3 * k, boost::test_tools::tolerance(1e-3));
      // the lateral strains are free: the cell bulges in x and z alike (no plane strain)
      BOOST_TEST(t.at("F_xx")[k] > 0.0);
      BOOST_TEST(t.at("F_zz")[k] > 0.0);
    }
  // the axial stress rises well above the confinement at 1 % axial strain
  BOOST_TEST(t.at("sigma_yy")[5] / t.at("sigma_xx")[5] > 1.5);
}

BOOST_AUTO_TEST_CASE(cyclic_simple_shear_reverses_at_constant_volume)
{
  run("set Test = cyclic simple shear\nset Initial state = " + packed_state() +
        "\nset Strain increment = 5e-4\nset Final strain = 1e-3\nset Cycles = 1\nset Apply steps = 20\n" + common,
      "dem_paths_cyclic");
  const Table t = read("dem_paths_cyclic/dem_cyclic_simple_shear.csv");
  const std::vector<double> gamma = {0, 5e-4, 1e-3, 5e-4, 0, -5e-4, -1e-3, -5e-4, 0};
  BOOST_REQUIRE_EQUAL(t.at("F_xy").size(), gamma.size());
  for (std::size_t k = 0; k < gamma.size(); ++k)
    {
      BOOST_TEST(std::abs(t.at("F_xy")[k] - gamma[k]) < 1e-12);
      BOOST_TEST(std::abs(t.at("volumetric_strain")[k]) < 1e-12); // constant volume
      BOOST_TEST(std::abs(t.at("F_xx")[k]) < 1e-12);
      BOOST_TEST(std::abs(t.at("F_yy")[k]) < 1e-12);
    }
  // tension-positive stress: positive gamma_xy gives positive sigma_xy, and it reverses
  BOOST_TEST(t.at("sigma_xy")[2] > 0.05 * t.at("p")[2]);
  BOOST_TEST(t.at("sigma_xy")[6] < -0.05 * t.at("p")[6]);
  // unloading from +A passes zero stress before gamma returns to zero (hysteresis)
  BOOST_TEST(t.at("sigma_xy")[4] < 0.0);
}
