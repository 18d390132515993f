// The "dem laboratory" scene run from a parameter string: a 400-grain cell compacted to a
// (lower) target pressure, then a few constant-volume simple-shear increments; bad input named.
#define BOOST_TEST_MODULE dem_laboratory
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include <fracas/core/input_error.h>
#include <fracas/dem/laboratory_scene.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace
{
  void make(dealii::ParameterHandler &prm, const std::string &text)
  {
    prm.enter_subsection("Scene");
    prm.enter_subsection("Dem laboratory");
    fracas::dem::LaboratoryScene::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Scene\nsubsection Dem laboratory\n" + text + "\nend\nend\n");
    prm.enter_subsection("Scene");
    prm.enter_subsection("Dem laboratory");
  }
} // namespace

BOOST_AUTO_TEST_CASE(compaction_then_simple_shear)
{
  const std::string dir = "dem_laboratory_out";
  std::filesystem::create_directories(dir);
  dealii::ParameterHandler prm;
  make(prm, "set Test = simple shear\nset Number of grains = 400\nset Target pressure = 100e3\n"
                  "set Strain increment = 1e-3\nset Final strain = 0.005\nset Unbalanced force tolerance = 0.02\n"
                  "set Stress tolerance = 0.02\nset Density scaling = 100\n");
  fracas::dem::LaboratoryScene scene;
  scene.parse_parameters(prm);
  fracas::Json       summary;
  fracas::RunContext ctx{MPI_COMM_SELF, "", dir, nullptr, &summary};
  scene.run(ctx);
  const std::string s = summary.dump();
  BOOST_TEST_MESSAGE(s);
  // both compaction stages (frictionless, then μ = 0.5) reached I_uf and the target pressure
  {
    std::ifstream cin(dir + "/dem_compaction.csv");
    std::string   l;
    std::getline(cin, l);
    for (int k = 0; k < 2; ++k)
      {
        BOOST_REQUIRE(std::getline(cin, l));
        std::vector<double> v;
        std::stringstream   ss(l);
        for (std::string c; std::getline(ss, c, ',');)
          v.push_back(std::stod(c));
        BOOST_TEST(v[2] == 1.0);                                          // converged
        BOOST_TEST(v[16] == 100e3, boost::test_tools::tolerance(0.02));  // p
        BOOST_TEST(v[18] > 0.30);                                         // porosity
        BOOST_TEST(v[18] < 0.40);
        BOOST_TEST(v[19] > 4.0); // coordination number
      }
  }
  std::ifstream in(dir + "/dem_simple_shear.csv");
  std::string   line;
  int           rows = 0;
  while (std::getline(in, line))
    ++rows;
  BOOST_TEST(rows == 1 + 1 + 5); // header, initial state, 5 increments
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_parameter)
{
  dealii::ParameterHandler prm;
  make(prm, "set Minimum diameter = 2e-3\nset Maximum diameter = 1e-3\n");
  fracas::dem::LaboratoryScene scene;
  try
    {
      scene.parse_parameters(prm);
      BOOST_TEST(false);
    }
  catch (const fracas::InputError &e)
    {
      BOOST_TEST(e.parameter() == "Scene/Dem laboratory/Maximum diameter");
    }
}
