// fracas-dem-lab FILE.prm: runs the "dem laboratory" scene of a .prm directly (Scene/Dem laboratory),
// for the result scripts; `fracas FILE.prm` runs the same scene (libfracas_dem is linked into it).
#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/dem/laboratory_scene.h>

#include <iostream>

int main(int argc, char **argv)
{
  if (argc < 2 || argc > 3)
    {
      std::cerr << "usage: fracas-dem-lab FILE.prm [OUTPUT_DIRECTORY]\n";
      return 2;
    }
  try
    {
      dealii::ParameterHandler prm;
      prm.enter_subsection("Scene");
      prm.declare_entry("Model name", "dem laboratory", dealii::Patterns::Selection("dem laboratory"), "Scene.");
      prm.enter_subsection("Dem laboratory");
      fracas::dem::LaboratoryScene::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.parse_input(argv[1]);
      fracas::dem::LaboratoryScene scene;
      prm.enter_subsection("Scene");
      prm.enter_subsection("Dem laboratory");
      scene.parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      fracas::Json        summary;
      fracas::RunContext  ctx;
      ctx.comm             = MPI_COMM_SELF;
      ctx.prm_file         = argv[1];
      ctx.output_directory = argc == 3 ? argv[2] : ".";
      ctx.prm              = &prm;
      ctx.summary          = &summary;
      scene.run(ctx);
      fracas::write_file_atomically(ctx.output_directory + "/summary.json", summary.dump(2));
      std::cout << summary.dump(2) << std::endl;
    }
  catch (const fracas::InputError &e)
    {
      std::cerr << "fracas-dem-lab: input error: " << e.what() << '\n';
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "fracas-dem-lab: " << e.what() << '\n';
      return 3;
    }
  return 0;
}
