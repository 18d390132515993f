// Scene "dm lab test": Dafalias-Manzari laboratory tests at one material point (seed §3.3.3,
// §3.5) for a list of tests and initial states; one CSV per run plus metrics in summary.json.
#include <fracas/core/input_error.h>
#include <fracas/core/scene.h>
#include <fracas/dafalias_manzari/lab_test.h>
#include <fracas/dafalias_manzari/prm_io.h>

#include <deal.II/base/utilities.h>

#include <chrono>
#include <cstdio>
#include <sstream>

namespace fracas
{
  namespace dafalias_manzari
  {
    class LabTestScene : public Scene
    {
    public:
      static void declare_parameters(dealii::ParameterHandler &prm)
      {
        using namespace dealii::Patterns;
        std::string sel;
        for (const auto &n : test_type_names())
          sel += (sel.empty() ? "" : "|") + n;
        prm.declare_entry("Tests", "undrained triaxial compression", List(Selection(sel), 1),
                          "Comma-separated laboratory tests to run.");
        prm.declare_entry("Initial void ratios", "0.7", List(Double(0), 1), "e0 of each run.");
        prm.declare_entry("Initial mean effective stresses", "100", List(Double(0), 1),
                          "p'0 (kPa) of each run; every test runs at every (e0, p'0) pair.");
        prm.declare_entry("Maximum strain", "0.2", Double(0), "|axial strain| (triaxial) or |gamma| (simple shear).");
        prm.declare_entry("Number of steps", "2000", Integer(1), "Strain steps of a monotonic test.");
        prm.declare_entry("b", "0.5", Double(0, 1), "True triaxial: b = (s2 - s3)/(s1 - s3).");
        prm.declare_entry("Cyclic shear stress amplitude", "7.4", Double(0), "kPa (seed §3.5: 7.4 at p'0 = 80 kPa).");
        prm.declare_entry("Number of cycles", "20", Integer(1), "Cyclic simple shear: full cycles at most.");
        prm.declare_entry("Cyclic shear strain step", "2e-5", Double(0), "Cyclic simple shear: gamma increment per step.");
        prm.declare_entry("Cyclic stop shear strain", "0.05", Double(0), "Cyclic simple shear stops beyond |gamma|.");
        prm.declare_entry("Output every", "1", Integer(1), "Write every n-th step to the CSV (and the last).");
        declare_model_parameters(prm);
      }

      void parse_parameters(dealii::ParameterHandler &prm) override
      {
        const std::string where = "Scene/Dm lab test/";
        for (const auto &t : dealii::Utilities::split_string_list(prm.get("Tests")))
          tests.push_back(test_type_from_string(t));
        e0s = dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(prm.get("Initial void ratios")));
        p0s = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("Initial mean effective stresses")));
        for (double e : e0s)
          require(e > 0, where + "Initial void ratios", "every e0 must be > 0");
        for (double p : p0s)
          require(p > 0, where + "Initial mean effective stresses", "every p'0 must be > 0");
        base.max_strain    = prm.get_double("Maximum strain");
        base.n_steps       = prm.get_integer("Number of steps");
        base.b             = prm.get_double("b");
        base.tau_amplitude = prm.get_double("Cyclic shear stress amplitude");
        base.n_cycles      = prm.get_integer("Number of cycles");
        base.gamma_step    = prm.get_double("Cyclic shear strain step");
        base.gamma_stop    = prm.get_double("Cyclic stop shear strain");
        require(base.max_strain > 0 && base.max_strain < 1, where + "Maximum strain", "must lie in (0, 1)");
        require(base.gamma_step > 0 && base.gamma_step < 1e-2, where + "Cyclic shear strain step", "must lie in (0, 0.01)");
        output_every = prm.get_integer("Output every");
        parse_model_parameters(prm, where, constants, settings);
        for (double p : p0s)
          require(settings.p_floor < p, where + "Pressure floor", "must be below every initial mean effective stress");
      }

      void run(RunContext &ctx) override
      {
        Json &metrics = ctx.summary->object("metrics");
        Json &timers  = ctx.summary->object("timers");
        const auto t0 = std::chrono::steady_clock::now();
        unsigned int k = 0;
        for (const auto type : tests)
          for (const double e0 : e0s)
            for (const double p0 : p0s)
              {
                LabTest t = base;
                t.type    = type;
                t.e0      = e0;
                t.p0      = p0;
                const LabResult r = run_lab_test(constants, settings, t);
                std::string name  = to_string(type);
                for (auto &c : name)
                  if (c == ' ')
                    c = '_';
                char buf[64];
                std::snprintf(buf, sizeof buf, "_e0_%.3f_p0_%.0f", e0, p0);
                name += buf;
                write_csv(ctx.output_directory + "/" + name + ".csv", r, output_every);
                Json &m          = metrics.object(name);
                const Record &b  = r.records.back();
                m.set("completed", r.completed);
                m.set("message", r.message);
                m.set("final eta", b.eta);
                m.set("final psi", b.psi);
                m.set("final p", b.p);
                m.set("final q", b.q);
                m.set("final e", b.e);
                m.set("final du", b.du);
                m.set("cycles", b.cycle);
                m.set("substeps", r.stats.substeps);
                m.set("rejected substeps", r.stats.rejected);
                m.set("max drift after correction", r.stats.max_drift_after);
                ++k;
              }
        metrics.set("runs", k);
        timers.set("wall seconds",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }

    private:
      std::vector<TestType> tests;
      std::vector<double>   e0s, p0s;
      LabTest               base;
      Parameters            constants;
      IntegratorSettings    settings;
      unsigned int          output_every = 1;
    };
  } // namespace dafalias_manzari
} // namespace fracas

FRACAS_REGISTER_SCENE(fracas::dafalias_manzari::LabTestScene, "dm lab test",
                      "Dafalias-Manzari laboratory tests at one material point: drained CTC (constant sigma3 or p'), "
                      "undrained TC/TE, true triaxial (constant p', b), simple shear, cyclic undrained simple shear.")
