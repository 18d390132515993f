// fracas-fem-dem FILE.prm [OUTPUT_DIRECTORY]: runs the "fem dem" scene of a .prm directly (Scene/Fem dem
// plus the Material model section), for scripts/fem_dem*.sh. Exit 2 on input errors, 3 on failures.
#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/femdem/fem_dem_scene.h>
#include <fracas/material/interface.h>

#include <iostream>

int main(int argc, char **argv)
{
  if (argc < 2 || argc > 3)
    {
      std::cerr << "usage: fracas-fem-dem FILE.prm [OUTPUT_DIRECTORY]\n";
      return 2;
    }
  try
    {
      dealii::ParameterHandler prm;
      prm.enter_subsection("Scene");
      prm.declare_entry("Model name", "fem dem", dealii::Patterns::Selection("fem dem"), "Scene.");
      prm.enter_subsection("Fem dem");
      fracas::femdem::FemDemScene::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.enter_subsection("Material model");
      prm.declare_entry("Model name", "rve-driven", dealii::Patterns::Anything(), "Material.");
      fracas::MaterialRegistry<3>::instance().declare_all(prm);
      prm.leave_subsection();
      prm.parse_input(argv[1]);
      fracas::femdem::FemDemScene scene;
      prm.enter_subsection("Scene");
      prm.enter_subsection("Fem dem");
      scene.parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      fracas::Json       summary;
      fracas::RunContext ctx;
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
      std::cerr << "fracas-fem-dem: input error: " << e.what() << '\n';
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "fracas-fem-dem: " << e.what() << '\n';
      return 3;
    }
  return 0;
}
