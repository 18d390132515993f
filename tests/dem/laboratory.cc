// The "dem laboratory" scene run from a parameter string: a 400-grain cell compacted to a
// (lower) target pressure, then a few constant-volume simple-shear increments; bad input named.
#define BOOST_TEST_MODULE dem_laboratory
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include <fracas/core/input_error.h>
#include <fracas/dem/laboratory_scene.h>

#include <filesystem>
#include <fstream>

namespace
{
  dealii::ParameterHandler make(const std::string &text)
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
    return prm;
  }
} // namespace

BOOST_AUTO_TEST_CASE(compaction_then_simple_shear)
{
  const std::string dir = "dem_laboratory_out";
  std::filesystem::create_directories(dir);
  auto prm = make("set Test = simple shear\nset Number of grains = 400\nset Target pressure = 100e3\n"
                  "set Strain increment = 1e-3\nset Final strain = 0.005\nset Unbalanced force tolerance = 0.02\n"
                  "set Stress tolerance = 0.02\nset Density scaling = 100\n");
  fracas::dem::LaboratoryScene scene;
  scene.parse_parameters(prm);
  fracas::Json       summary;
  fracas::RunContext ctx{MPI_COMM_SELF, "", dir, nullptr, &summary};
  scene.run(ctx);
  const std::string s = summary.dump();
  BOOST_TEST_MESSAGE(s);
  BOOST_TEST(s.find("\"compaction_converged\":true") != std::string::npos);
  std::ifstream in(dir + "/dem_simple_shear.csv");
  std::string   line;
  int           rows = 0;
  while (std::getline(in, line))
    ++rows;
  BOOST_TEST(rows == 1 + 1 + 5); // header, initial state, 5 increments
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_parameter)
{
  auto prm = make("set Minimum diameter = 2e-3\nset Maximum diameter = 1e-3\n");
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
