// fracas-homogenize FILE.prm [OUTPUT_DIR]: runs the `homogenize` scene of a .prm written for the
// fracas driver (subsection Scene / set Model name = homogenize / subsection Homogenize ...) on
// its own, for the studies in scripts/homogenization_study.py until the driver runs it.
// Exit status: 0 done, 2 input error, 3 numerical failure (as the driver).
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/rve/homogenize_scene.h>

#include <filesystem>
#include <iostream>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::cerr << "usage: fracas-homogenize FILE.prm [OUTPUT_DIR]\n";
      return 2;
    }
  const std::string file = argv[1];
  const std::string out  = argc > 2 ? argv[2] : "output";
  try
    {
      dealii::ParameterHandler prm;
      prm.enter_subsection("Scene");
      prm.declare_entry("Model name", "homogenize", dealii::Patterns::Selection("homogenize"));
      prm.enter_subsection("Homogenize");
      fracas::rve::HomogenizeScene::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      try
        {
          prm.parse_input(file);
        }
      catch (const dealii::ExceptionBase &e)
        {
          throw fracas::InputError(file, std::string("cannot parse: ") + e.what());
        }
      fracas::rve::HomogenizeScene scene;
      prm.enter_subsection("Scene");
      prm.enter_subsection("Homogenize");
      scene.parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      std::filesystem::create_directories(out);
      fracas::Json       summary;
      fracas::RunContext ctx{MPI_COMM_SELF, file, out, &prm, &summary};
      scene.run(ctx);
      fracas::write_file_atomically(out + "/summary.json", summary.dump(2) + "\n");
      return 0;
    }
  catch (const fracas::InputError &e)
    {
      std::cerr << "fracas: input error in " << file << ": " << e.what() << "\n";
      return 2;
    }
  catch (const fracas::NumericalFailure &e)
    {
      std::cerr << "fracas: numerical failure: " << e.what() << "\n";
      return 3;
    }
}
