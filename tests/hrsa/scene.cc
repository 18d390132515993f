// The "hrsa" scene from a .prm text: registered, runs, writes its files, reproducible, and bad
// input names the parameter.
#define BOOST_TEST_MODULE hrsa scene
#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>
#include <fracas/core/scene.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
  std::string run_scene(const std::string &body, const std::string &dir, fracas::Json &summary)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Scene");
    prm.enter_subsection("Hrsa");
    fracas::SceneRegistry::instance().all().at("hrsa").declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Scene\nsubsection Hrsa\n" + body + "\nend\nend\n");
    auto scene = fracas::SceneRegistry::instance().create("hrsa", "Scene/Model name");
    prm.enter_subsection("Scene");
    prm.enter_subsection("Hrsa");
    scene->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    fracas::RunContext ctx{MPI_COMM_SELF, "", dir, &prm, &summary};
    scene->run(ctx);
    std::ifstream     f(dir + "/inclusions.csv");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
} // namespace

BOOST_AUTO_TEST_CASE(committed_prm_files_parse)
{
  for (const char *name : {"hrsa_spheres.prm", "hrsa_fibres.prm", "hrsa_nevada_sand.prm"})
    {
      dealii::ParameterHandler prm;
      prm.enter_subsection("Scene");
      prm.declare_entry("Model name", "hrsa", dealii::Patterns::Selection(fracas::SceneRegistry::instance().selection()));
      prm.enter_subsection("Hrsa");
      fracas::SceneRegistry::instance().all().at("hrsa").declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.parse_input(std::string(FRACAS_SOURCE_DIR) + "/prm/" + name);
      prm.enter_subsection("Scene");
      BOOST_TEST(prm.get("Model name") == "hrsa");
      prm.enter_subsection("Hrsa");
      auto scene = fracas::SceneRegistry::instance().create("hrsa", "Scene/Model name");
      scene->parse_parameters(prm); // throws InputError on a bad value
      prm.leave_subsection();
      prm.leave_subsection();
    }
}

BOOST_AUTO_TEST_CASE(scene_runs_and_is_reproducible)
{
  int                                      argc = 0;
  char                                   **argv = nullptr;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  BOOST_TEST(fracas::SceneRegistry::instance().has("hrsa"));
  const std::string body = "set Random seed = 42\nset Cell size = 8\nset Target volume fraction = 0.2\n"
                           "set Semi-axes min = 0.7,0.7,0.7\nset Semi-axes max = 1,1,1\nset Voxel resolution = 32";
  fracas::Json      s1, s2;
  const auto        a = run_scene(body, "hrsa_scene_out1", s1);
  const auto        b = run_scene(body, "hrsa_scene_out2", s2);
  BOOST_TEST(a.size() > 100u);
  BOOST_TEST(a == b);
  for (const char *f : {"phase_map.vtk", "cell.ply", "dem_packing.csv", "inclusions.h5"})
    BOOST_TEST(std::filesystem::exists(std::string("hrsa_scene_out1/") + f));
  BOOST_TEST(s1.dump().find("achieved_fraction") != std::string::npos);
  fracas::Json s3;
  const auto   c = run_scene("set Random seed = 43\nset Cell size = 8\nset Target volume fraction = 0.2\n"
                             "set Semi-axes min = 0.7,0.7,0.7\nset Semi-axes max = 1,1,1\nset Voxel resolution = 32",
                             "hrsa_scene_out3", s3);
  BOOST_TEST(a != c);
  // Ellipsoid fibre cell with eq. (5.6) correction runs too.
  fracas::Json s4;
  run_scene("set Shape = cylinder\nset Semi-axes min = 2,0.4,0.4\nset Semi-axes max = 2,0.4,0.4\n"
            "set Target volume fraction = 0.08\nset Voxel resolution = 24\nset Volume fraction correction = true",
            "hrsa_scene_out4", s4);
  BOOST_TEST(s4.dump().find("eq56_voxel_error") != std::string::npos);

  // Bad input names the parameter.
  fracas::Json s5;
  try
    {
      run_scene("set Cell size = 1\nset Semi-axes min = 1,1,1", "hrsa_scene_out5", s5);
      BOOST_TEST(false);
    }
  catch (const fracas::InputError &e)
    {
      BOOST_TEST(e.parameter() == "Scene/Hrsa/Cell size");
    }
  try
    {
      run_scene("set Semi-axes min = 2,2,2\nset Semi-axes max = 1,1,1", "hrsa_scene_out5", s5);
      BOOST_TEST(false);
    }
  catch (const fracas::InputError &e)
    {
      BOOST_TEST(e.parameter() == "Scene/Hrsa/Semi-axes max");
    }
  try
    {
      run_scene("set Strategy = semi-random\nset Shape = ellipsoid", "hrsa_scene_out5", s5);
      BOOST_TEST(false);
    }
  catch (const fracas::InputError &e)
    {
      BOOST_TEST(e.parameter() == "Scene/Hrsa/Shape");
    }
}
