// .prm entries of the Dafalias-Manzari constants and integrator settings.
#include <fracas/core/input_error.h>
#include <fracas/dafalias_manzari/prm_io.h>

namespace fracas
{
  namespace dafalias_manzari
  {
    namespace
    {
      const char *constant_descriptions[Parameters::n_constants] = {
        "eq. 3.5 elastic shear modulus constant G0 (-)", "eq. 3.5 Poisson ratio", "critical stress ratio in compression M",
        "eq. 3.13 c = M_e/M_c", "eq. 3.8 CSL constant lambda_c", "eq. 3.8 CSL void ratio at p = 0", "eq. 3.8 CSL exponent xi",
        "eq. 3.6 yield surface size m", "eq. 3.16 h0", "eq. 3.16 c_h", "eq. 3.10 n^b", "eq. 3.17 A0", "eq. 3.11 n^d",
        "eq. 3.17 z_max", "eq. 3.17 c_z"};
    }

    void declare_model_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Bool;
      using dealii::Patterns::Double;
      using dealii::Patterns::Selection;
      std::string sel = "custom";
      for (const auto &c : table_3_3_columns())
        sel += "|" + c;
      prm.declare_entry("Parameter set", "case 12b", Selection(sel),
                        "A column of seed Table 3.3, or 'custom' for the 15 constants below.");
      prm.declare_entry("Literal Table 3.3", "false", Bool(),
                        "Use lambda_c as printed (1.13 in Cases 1b/2b/12b, 0.8 in 2a*#) instead of the decimal "
                        "reading (0.113, 0.08).");
      const Parameters def = table_3_3("case 12b");
      for (unsigned int i = 0; i < Parameters::n_constants; ++i)
        prm.declare_entry(Parameters::names()[i], std::to_string(def[i]), Double(), constant_descriptions[i]);
      prm.declare_entry("Atmospheric pressure", "101.325", Double(0), "p_at (kPa).");
      prm.declare_entry("Substep tolerance", "1e-5", Double(0), "Relative local error per modified-Euler substep.");
      prm.declare_entry("Yield tolerance", "1e-9", Double(0), "Drift tolerance on f/p.");
      prm.declare_entry("Pressure floor", "0.05", Double(0), "Floor on p (kPa) as p -> 0 (liquefaction).");
      prm.declare_entry("Lode dependent flow", "true", Bool(), "DM2004 B, C terms of the deviatoric flow direction.");
      prm.declare_entry("Hardening denominator floor", "1e-7", Double(0),
                        "Floor of (alpha - alpha_in):n in h = b0 / ((alpha - alpha_in):n) (eq. 3.16). Right after a "
                        "reversal h is huge; on the bounding surface of a dilating point the plastic modulus then "
                        "swings between huge positive and negative values and the explicit substepping stalls (more "
                        "than 200000 substeps in one increment). 1e-4 or more bounds h and lets it through.");
    }

    void parse_model_parameters(dealii::ParameterHandler &prm, const std::string &where, Parameters &constants,
                                IntegratorSettings &settings)
    {
      const std::string set = prm.get("Parameter set");
      if (set == "custom")
        for (unsigned int i = 0; i < Parameters::n_constants; ++i)
          constants[i] = prm.get_double(Parameters::names()[i]);
      else
        constants = table_3_3(set, prm.get_bool("Literal Table 3.3"));
      constants.p_at        = prm.get_double("Atmospheric pressure");
      const std::string bad = constants.check();
      require(bad.empty(), where + (set == "custom" ? bad.substr(0, bad.find(' ')) : std::string("Parameter set")), bad);
      settings.stol                = prm.get_double("Substep tolerance");
      settings.ftol                = prm.get_double("Yield tolerance");
      settings.p_floor             = prm.get_double("Pressure floor");
      settings.lode_dependent_flow = prm.get_bool("Lode dependent flow");
      settings.h_denominator_floor = prm.get_double("Hardening denominator floor");
      require(settings.stol > 0 && settings.stol < 1, where + "Substep tolerance", "must lie in (0, 1)");
      require(settings.ftol > 0 && settings.ftol < 1e-2, where + "Yield tolerance", "must lie in (0, 1e-2)");
      require(settings.p_floor > 0, where + "Pressure floor", "must be > 0");
      require(settings.h_denominator_floor > 0 && settings.h_denominator_floor < 1, where + "Hardening denominator floor",
              "must lie in (0, 1)");
    }
  } // namespace dafalias_manzari
} // namespace fracas
