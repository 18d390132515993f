#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/driver.h>
#include <fracas/core/input_error.h>
#include <fracas/core/scene.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/integrator/interface.h>
#include <fracas/material/interface.h>
#include <fracas/output/writer.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  namespace
  {
    constexpr int exit_ok = 0, exit_input = 2, exit_numerical = 3;

    template <class Registry>
    void declare_family(ParameterHandler &prm, const std::string &section, const Registry &reg,
                        const std::string &default_name, const std::string &doc)
    {
      prm.enter_subsection(section);
      prm.declare_entry("Model name", default_name, Patterns::Selection(reg.selection()), doc);
      reg.declare_all(prm);
      prm.leave_subsection();
    }

  } // namespace

  void declare_parameters(ParameterHandler &prm)
  {
      prm.declare_entry("Dimension", "2", Patterns::Integer(2, 3), "Spatial dimension.");
      prm.declare_entry("Plane condition", "auto",
                        Patterns::Selection("auto|plane strain|plane stress"),
                        "2D only: plane strain or plane stress (auto: plane strain in 2D, none "
                        "in 3D).");
      const auto &scenes = SceneRegistry::instance();
      declare_family(prm, "Scene", scenes, scenes.has("wave bar") ? "wave bar" : scenes.all().begin()->first,
                     "The scene to run.");
      declare_family(prm, "Material model", MaterialRegistry<2>::instance(), "linear elastic",
                     "Constitutive model of the continuum.");
      declare_family(prm, "Time integrator", TimeIntegratorRegistry<2>::instance(),
                     "explicit central difference", "How the continuum problem is advanced.");
      SolidProblem<2>::declare_parameters(prm);
      prm.enter_subsection("Output");
      prm.declare_entry("Directory", "output", Patterns::Anything(),
                        "Output directory (created; --output-dir overrides).");
      prm.declare_entry("VTU frames", "10", Patterns::Integer(0),
                        "Number of output frames over the run, for every writer (0: none).");
      prm.declare_entry("Writers", "vtu",
                        Patterns::MultipleSelection(OutputWriterRegistry<2>::instance().selection()),
                        "Output writers called at each frame (comma-separated; empty: none).");
      OutputWriterRegistry<2>::instance().declare_all(prm);
      prm.declare_entry("History interval", "1", Patterns::Integer(1),
                        "Write a history.csv row every this many steps.");
      prm.declare_entry("Progress interval", "10", Patterns::Double(0.),
                        "Wall-clock seconds between progress lines.");
      prm.leave_subsection();
    }

  namespace
  {
    /** The message of a deal.II exception without its file/line/backtrace decoration. */
    std::string clean_message(const ExceptionBase &e)
    {
      std::ostringstream o;
      e.print_info(o);
      std::string s = o.str();
      // print_info of ParameterHandler exceptions begins with the line and file.
      std::string out;
      bool        space = false;
      for (char c : s)
        {
          if (c == '\n' || c == '\t' || c == ' ')
            {
              space = !out.empty();
              continue;
            }
          if (space)
            out += ' ';
          space = false;
          out += c;
        }
      return out;
    }

    void print_help()
    {
      std::cout
        << "fracas: FRActure And Scale coupling (regularized damage, discrete-continuum "
           "coupling)\n\n"
           "usage: fracas FILE.prm [--set \"Section/Sub/Name=value\" ...] [--output-dir DIR]\n"
           "       fracas --print-parameters   every parameter with documentation, pattern "
           "and default\n"
           "       fracas --help\n\n"
           "exit status: 0 success, 2 input error (nothing written), 3 numerical failure "
           "(last good output kept)\n\n"
           "scenes:\n";
      for (const auto &[name, e] : SceneRegistry::instance().all())
        std::cout << "  " << name << ": " << e.description << "\n";
      std::cout << "materials:\n";
      for (const auto &[name, e] : MaterialRegistry<2>::instance().all())
        std::cout << "  " << name << ": " << e.description << "\n";
      std::cout << "time integrators:\n";
      for (const auto &[name, e] : TimeIntegratorRegistry<2>::instance().all())
        std::cout << "  " << name << ": " << e.description << "\n";
    }

    /** --set "A/B/Name=value": enter A, B, set Name. */
    void apply_override(ParameterHandler &prm, const std::string &assignment)
    {
      const auto eq = assignment.find('=');
      require(eq != std::string::npos, "--set", "expected \"Section/Name=value\", got \"" + assignment + "\"");
      const std::string path  = Utilities::trim(assignment.substr(0, eq));
      const std::string value = Utilities::trim(assignment.substr(eq + 1));
      const auto        parts = Utilities::split_string_list(path, '/');
      require(!parts.empty(), "--set", "empty parameter path");
      unsigned int depth = 0;
      try
        {
          for (unsigned int i = 0; i + 1 < parts.size(); ++i, ++depth)
            prm.enter_subsection(parts[i]);
          prm.set(parts.back(), value);
        }
      catch (const ExceptionBase &e)
        {
          for (; depth > 0; --depth)
            prm.leave_subsection();
          throw InputError(path, clean_message(e));
        }
      for (; depth > 0; --depth)
        prm.leave_subsection();
    }
  } // namespace

  int run_main(int argc, char **argv)
  {
    Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    deal_II_exceptions::disable_abort_on_exception();
    MPI_Comm   comm = MPI_COMM_WORLD;
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;

    std::string              prm_file, output_dir;
    std::vector<std::string> overrides;
    bool                     print_parameters = false;
    for (int i = 1; i < argc; ++i)
      {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h")
          {
            if (root)
              print_help();
            return exit_ok;
          }
        else if (a == "--print-parameters")
          print_parameters = true;
        else if ((a == "--set" || a == "--output-dir") && i + 1 < argc)
          (a == "--set" ? overrides.emplace_back(argv[++i]) : output_dir = argv[++i]);
        else if (!a.empty() && a[0] != '-' && prm_file.empty())
          prm_file = a;
        else
          {
            if (root)
              std::cerr << "fracas: unknown or incomplete argument '" << a << "' (see --help)\n";
            return exit_input;
          }
      }

    ParameterHandler prm;
    declare_parameters(prm);
    if (print_parameters)
      {
        if (root)
          prm.print_parameters(std::cout, ParameterHandler::PRM);
        return exit_ok;
      }
    if (prm_file.empty())
      {
        if (root)
          std::cerr << "fracas: no parameter file given (see --help)\n";
        return exit_input;
      }

    // ---- Input phase: everything that can be wrong with the input fails here, exit 2,
    //      before the output directory is touched.
    std::unique_ptr<Scene> scene;
    Json                   summary;
    RunContext             ctx;
    ctx.comm     = comm;
    ctx.prm_file = prm_file;
    ctx.prm      = &prm;
    ctx.summary  = &summary;
    const auto input_error = [&](const std::string &what) {
      if (root)
        std::cerr << "fracas: input error in " << prm_file << ": " << what << std::endl;
      return exit_input;
    };
    try
      {
        if (!std::ifstream(prm_file))
          throw InputError(prm_file, "cannot open the parameter file");
        prm.parse_input(prm_file);
        for (const auto &o : overrides)
          apply_override(prm, o);
        prm.enter_subsection("Output");
        ctx.output_directory = output_dir.empty() ? prm.get("Directory") : output_dir;
        prm.leave_subsection();
        prm.enter_subsection("Scene");
        const std::string name = prm.get("Model name");
        scene                  = SceneRegistry::instance().create(name, "Scene/Model name");
        prm.enter_subsection(SceneRegistry::subsection_name(name));
        scene->parse_parameters(prm);
        prm.leave_subsection();
        prm.leave_subsection();
        scene->check_consistency(ctx);
      }
    catch (const InputError &e)
      {
        return input_error(e.what());
      }
    catch (const ExceptionBase &e)
      {
        return input_error(clean_message(e));
      }

    // ---- Output directory and run.
    const auto start = std::chrono::steady_clock::now();
    if (root)
      {
        std::error_code ec;
        std::filesystem::create_directories(ctx.output_directory, ec);
        if (ec)
          return input_error("Output/Directory: cannot create '" + ctx.output_directory +
                             "': " + ec.message());
        std::ofstream used(ctx.output_directory + "/parameters.prm");
        prm.print_parameters(used, ParameterHandler::ShortPRM);
      }
    MPI_Barrier(comm);
    int status = exit_ok;
    try
      {
        scene->run(ctx);
        summary.set("status", "ok");
      }
    catch (const NumericalFailure &e)
      {
        if (root)
          std::cerr << "fracas: numerical failure at step " << e.step() << " (t = " << e.time()
                    << " s): " << e.what() << "\nfracas: output up to the last good step is kept in "
                    << ctx.output_directory << std::endl;
        summary.set("status", "numerical failure");
        summary.set("failure", e.what());
        summary.set("failure_step", e.step());
        summary.set("failure_time", e.time());
        status = exit_numerical;
      }
    catch (const InputError &e)
      {
        // Found only while running (e.g. a law that snaps back at an eroded element size).
        if (root)
          std::cerr << "fracas: input error in " << prm_file << ": " << e.what() << std::endl;
        summary.set("status", "input error");
        summary.set("failure", e.what());
        status = exit_input;
      }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.set("wall_time_s", Utilities::MPI::max(wall, comm));
    summary.set("prm_file", prm_file);
    if (root)
      write_file_atomically(ctx.output_directory + "/summary.json", summary.dump() + "\n");
    return status;
  }
} // namespace fracas
