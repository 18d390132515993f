#pragma once
// Output writers: "Output/Writers" selects any number of registered writers, each called at
// the output frames of the run. "vtu" writes the ParaView series; "cell csv" writes cell
// centres with cell-averaged stress, strain and internal variables (one file per rank and
// frame) for plots without ParaView.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <fracas/core/plugin_registry.h>

#include <string>

namespace fracas
{
  template <int dim>
  class SolidProblem;

  template <int dim>
  class OutputWriter
  {
  public:
    virtual ~OutputWriter() = default;
    /** Called with prm inside "Output/<Name>". */
    virtual void parse_parameters(dealii::ParameterHandler &) {}
    /** Collective. u and v are ghosted. */
    virtual void write(SolidProblem<dim> &problem, const std::string &directory,
                       unsigned int frame, double time,
                       const dealii::TrilinosWrappers::MPI::Vector &u,
                       const dealii::TrilinosWrappers::MPI::Vector &v) = 0;
  };

  template <int dim>
  using OutputWriterRegistry = PluginRegistry<OutputWriter<dim>>;
} // namespace fracas

#define FRACAS_REGISTER_OUTPUT_WRITER(Class, name, description)                      \
  FRACAS_REGISTER_PLUGIN(::fracas::OutputWriter<2>, Class<2>, name, description)     \
  FRACAS_REGISTER_PLUGIN(::fracas::OutputWriter<3>, Class<3>, name, description)
