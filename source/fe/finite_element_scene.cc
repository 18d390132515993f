// The Scene that runs a MeshScene<dim> with the chosen material and time integrator.
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/core/scene.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/fe/staggered_nonlocal.h>
#include <fracas/integrator/interface.h>
#include <fracas/output/writer.h>

#include <fstream>

namespace fracas
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    struct Run
    {
      std::unique_ptr<MeshScene<dim>>      scene;
      std::unique_ptr<SolidProblem<dim>>   problem;
      std::unique_ptr<TimeIntegrator<dim>> integrator;
      std::string                          integrator_name;
    };

    PlaneCondition plane_condition(ParameterHandler &prm, const unsigned int dim)
    {
      const std::string p = prm.get("Plane condition");
      if (dim == 3)
        {
          require(p == "auto", "Plane condition",
                  "'" + p + "' makes no sense with Dimension = 3 (use auto)");
          return PlaneCondition::three_d;
        }
      return p == "plane stress" ? PlaneCondition::plane_stress : PlaneCondition::plane_strain;
    }

    const char *plane_name(const PlaneCondition p)
    {
      return p == PlaneCondition::plane_stress ? "plane stress" :
             p == PlaneCondition::plane_strain ? "plane strain" :
                                                  "3d";
    }
  } // namespace

  class FiniteElementScene : public Scene
  {
  public:
    explicit FiniteElementScene(const std::string &name)
      : name(name)
    {}

    /** The scene's own parameters are parsed in check_consistency, once Dimension is known. */
    void parse_parameters(ParameterHandler &) override {}

    void check_consistency(const RunContext &ctx) const override
    {
      ParameterHandler &prm = *ctx.prm;
      dim                   = prm.get_integer("Dimension");
      plane                 = plane_condition(prm, dim);
      if (dim == 2)
        setup(r2, ctx);
      else
        setup(r3, ctx);
    }

    void run(RunContext &ctx) override
    {
      if (dim == 2)
        run(r2, ctx);
      else
        run(r3, ctx);
    }

  private:
    std::string         name;
    mutable unsigned int dim = 2;
    mutable PlaneCondition plane = PlaneCondition::plane_strain;
    mutable Run<2>      r2;
    mutable Run<3>      r3;
    mutable OutputOptions output;

    template <int d>
    void setup(Run<d> &r, const RunContext &ctx) const
    {
      ParameterHandler &prm = *ctx.prm;
      r.scene = MeshSceneRegistry<d>::instance().create(name, "Scene/Model name");
      prm.enter_subsection("Scene");
      prm.enter_subsection(MeshSceneRegistry<d>::subsection_name(name));
      r.scene->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.enter_subsection("Output");
      output.directory         = ctx.output_directory;
      output.vtu_frames        = prm.get_integer("VTU frames");
      output.history_interval  = prm.get_integer("History interval");
      output.progress_interval = prm.get_double("Progress interval");
      std::vector<std::unique_ptr<OutputWriter<d>>> writers;
      for (const auto &w : Utilities::split_string_list(prm.get("Writers")))
        {
          writers.push_back(OutputWriterRegistry<d>::instance().create(w, "Output/Writers"));
          prm.enter_subsection(OutputWriterRegistry<d>::subsection_name(w));
          writers.back()->parse_parameters(prm);
          prm.leave_subsection();
        }
      prm.leave_subsection();

      r.problem = std::make_unique<SolidProblem<d>>(ctx.comm);
      r.problem->output_directory = ctx.output_directory;
      r.problem->writers          = std::move(writers);
      r.problem->setup(prm, *r.scene, plane);

      prm.enter_subsection("Time integrator");
      r.integrator_name = prm.get("Model name");
      r.integrator = TimeIntegratorRegistry<d>::instance().create(r.integrator_name,
                                                                  "Time integrator/Model name");
      prm.enter_subsection(TimeIntegratorRegistry<d>::subsection_name(r.integrator_name));
      r.integrator->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      r.integrator->check(*r.problem, *r.scene);
      // Hinged plates are multi-point constraints of the quasi-static Newton path only; refuse
      // any other integrator here, before the output directory is made.
      if (!r.problem->hinged_plates.empty() && r.integrator_name != "quasi-static newton")
        throw InputError("Boundary conditions/Hinged plate",
                         "hinged plates are applied by the quasi-static newton integrator only (the "
                         "explicit and dynamic-relaxation paths of '" + r.integrator_name +
                           "' do not impose multi-point constraints); use Fixed / Prescribed "
                           "displacement here");
    }

    template <int d>
    void run(Run<d> &r, RunContext &ctx) const
    {
      Json             &s = *ctx.summary;
      SolidProblem<d>  &P = *r.problem;
      s.set("scene", name);
      s.set("dim", d);
      s.set("plane_condition", plane_name(plane));
      s.set("material", P.material_name);
      if (const std::string src = P.material->elastic_constants_source(); !src.empty())
        s.set("elastic_constants_source", src);
      s.set("quadrature", P.one_point ? "one point" : "full");
      s.set("cells", static_cast<unsigned long>(P.n_cells_global()));
      s.set("dofs", static_cast<unsigned long>(P.dof_handler.n_dofs()));
      s.set("ranks", Utilities::MPI::n_mpi_processes(ctx.comm));
      s.set("time_step_critical", P.critical_time_step());
      s.set("time_step_critical_h_over_cd", P.critical_time_step_estimate());
      s.set("min_element_size", P.min_element_size);
      s.set("dilatational_wave_speed", P.wave_speed);
      if (P.mass_scaling_dt > 0)
        s.set("added_mass_fraction", P.added_mass_fraction);
      try
        {
          r.integrator->run(P, *r.scene, output, s);
        }
      catch (...)
        {
          add_timers(P, s);
          throw;
        }
      r.scene->postprocess(P, s.object("metrics"));
      add_timers(P, s);
      P.pcout << std::endl;
      P.timer.print_summary();
    }

    template <int d>
    static void add_timers(SolidProblem<d> &P, Json &s)
    {
      Json &t = s.object("timers");
      for (const auto &[section, time] : P.timer.get_summary_data(TimerOutput::total_wall_time))
        t.set(section, time);
      if (P.nonlocal) // what the staggered nonlocal operator cost: pairs stored, rows summed
        {
          const auto  &op    = P.nonlocal->op();
          const double n     = Utilities::MPI::sum(double(op.n_owned()), P.comm);
          const double pairs = Utilities::MPI::sum(double(op.n_pairs()), P.comm);
          const double rows  = Utilities::MPI::sum(P.nonlocal->rows_visited_total(), P.comm);
          const double ups   = std::max<double>(1., P.nonlocal->n_updates());
          Json        &nl    = s.object("nonlocal");
          nl.set("points", n);
          nl.set("mean_neighbours", n > 0 ? pairs / n : 0.);
          nl.set("pre_passes", double(P.nonlocal->n_updates()));
          nl.set("mean_fraction_of_rows_summed", n > 0 ? rows / (ups * n) : 0.);
          nl.set("self_weight_mean", P.nonlocal_self_mean);
          nl.set("self_weight_min", P.nonlocal_self_min);
          nl.set("self_weight_max", P.nonlocal_self_max);
        }
    }
  };

  bool register_finite_element_scene(const std::string &name, const std::string &description)
  {
    return SceneRegistry::instance().add(
      name, description,
      [name](ParameterHandler &prm) {
        MeshSceneRegistry<2>::instance().all().at(name).declare_parameters(prm);
      },
      [name]() -> std::unique_ptr<Scene> { return std::make_unique<FiniteElementScene>(name); });
  }
} // namespace fracas
