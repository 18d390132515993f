// dm_run FILE.prm OUTPUT_DIR: runs a registered scene of this subsystem ("dm lab test",
// "dm calibration") until the lead's `fracas FILE.prm` driver lands. Exit 2 on input errors.
#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/core/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <iostream>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 3)
    {
      std::cerr << "usage: dm_run FILE.prm OUTPUT_DIR\n";
      return 2;
    }
  try
    {
      auto                    &reg = fracas::SceneRegistry::instance();
      dealii::ParameterHandler prm;
      prm.enter_subsection("Scene");
      prm.declare_entry("Model name", "dm lab test", dealii::Patterns::Selection(reg.selection()), "Scene.");
      reg.declare_all(prm);
      prm.leave_subsection();
      prm.parse_input(argv[1], "", true);
      prm.enter_subsection("Scene");
      const std::string name  = prm.get("Model name");
      auto              scene = reg.create(name, "Scene/Model name");
      prm.enter_subsection(fracas::SceneRegistry::subsection_name(name));
      scene->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      std::filesystem::create_directories(argv[2]);
      fracas::Json       summary;
      fracas::RunContext ctx{MPI_COMM_WORLD, argv[1], argv[2], &prm, &summary};
      scene->check_consistency(ctx);
      scene->run(ctx);
      fracas::write_file_atomically(std::string(argv[2]) + "/summary.json", summary.dump(2));
    }
  catch (const fracas::InputError &e)
    {
      std::cerr << "dm_run: input error in " << argv[1] << ": " << e.what() << "\n";
      return 2;
    }
  catch (const fracas::NumericalFailure &e)
    {
      std::cerr << "dm_run: numerical failure: " << e.what() << "\n";
      return 3;
    }
  catch (const std::exception &e)
    {
      std::cerr << "dm_run: " << e.what() << "\n";
      return 1;
    }
  return 0;
}
