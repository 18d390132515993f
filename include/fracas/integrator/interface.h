#pragma once
// Time integrators drive a SolidProblem: "Time integrator/Model name" selects one; each declares
// its parameters in "Time integrator/<Its name>".
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/json.h>
#include <fracas/core/plugin_registry.h>

#include <string>

namespace fracas
{
  template <int dim>
  class SolidProblem;
  template <int dim>
  class MeshScene;

  /** Output options shared by all integrators ("Output" section). */
  struct OutputOptions
  {
    std::string  directory;
    unsigned int vtu_frames       = 10;
    unsigned int history_interval = 1;
    double       progress_interval = 10.;
    bool         quiet             = false;
  };

  template <int dim>
  class TimeIntegrator
  {
  public:
    virtual ~TimeIntegrator() = default;
    /** Called with prm inside "Time integrator/<Name>". */
    virtual void parse_parameters(dealii::ParameterHandler &prm) = 0;
    /** Checks against the set-up problem (e.g. time step versus critical step); throws
        InputError. Called before any output is written. */
    virtual void check(const SolidProblem<dim> &problem, const MeshScene<dim> &scene) = 0;
    /** Runs; fills summary (steps, time step, energy error, timers). Throws NumericalFailure
        after writing the last good output. */
    virtual void run(SolidProblem<dim> &problem, const MeshScene<dim> &scene,
                     const OutputOptions &output, Json &summary) = 0;
  };

  template <int dim>
  using TimeIntegratorRegistry = PluginRegistry<TimeIntegrator<dim>>;
} // namespace fracas

#define FRACAS_REGISTER_TIME_INTEGRATOR(Class, name, description)                        \
  FRACAS_REGISTER_PLUGIN(::fracas::TimeIntegrator<2>, Class<2>, name, description)       \
  FRACAS_REGISTER_PLUGIN(::fracas::TimeIntegrator<3>, Class<3>, name, description)
