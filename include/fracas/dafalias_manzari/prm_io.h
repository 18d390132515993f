#pragma once
// .prm entries shared by the "dafalias manzari" material and the "dm lab test" / "dm calibration"
// scenes: the 15 constants (or a Table 3.3 column) and the integrator settings.
#include <fracas/dafalias_manzari/parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace fracas
{
  namespace dafalias_manzari
  {
    void declare_model_parameters(dealii::ParameterHandler &prm);
    /** `where` prefixes the parameter names in InputError messages (e.g. "Scene/Dm lab test/"). */
    void parse_model_parameters(dealii::ParameterHandler &prm, const std::string &where, Parameters &constants,
                                IntegratorSettings &settings);
  } // namespace dafalias_manzari
} // namespace fracas
