#pragma once
// Dafalias-Manzari (2004) sand model: the 15 material constants (seed §3.2.3, Table 3.3) and the
// numerical settings of the integrator. Plain C++ (no deal.II): the model core, the laboratory
// drivers and the calibration use it directly.
//
// Units: stresses in kPa, p_at in kPa (G0, h0 dimensionless as in eqs. 3.5 and 3.16).
#include <array>
#include <string>
#include <vector>

namespace fracas
{
  namespace dafalias_manzari
  {
    /** The 15 constants of the seed's parameter vector θ (§3.2.4), in the seed's order. */
    struct Parameters
    {
      double G0    = 150.;  // eq. 3.5 elastic shear modulus constant
      double nu    = 0.05;  // eq. 3.5 Poisson ratio
      double M     = 1.34;  // critical stress ratio in compression (q/p at critical state)
      double c     = 0.78;  // eq. 3.13 c = M_e / M_c
      double lambda_c = 0.113; // eq. 3.8 CSL constant (see case_12b for the reading of 1.13)
      double e0_c  = 0.912; // eq. 3.8 void ratio of the CSL at p_c = 0
      double xi    = 0.12;  // eq. 3.8 CSL exponent
      double m     = 0.02;  // eq. 3.6 yield surface opening
      double h0    = 9.402; // eq. 3.16
      double c_h   = 1.21;  // eq. 3.16
      double n_b   = 1.307; // eq. 3.10
      double A0    = 0.85;  // eq. 3.17
      double n_d   = 1.78;  // eq. 3.11
      double z_max = 5.;    // eq. 3.17
      double c_z   = 800.;  // eq. 3.17

      double p_at = 101.325; // atmospheric pressure, kPa

      static constexpr unsigned int n_constants = 15;
      static const std::array<const char *, n_constants> &names();
      /** θ in the seed's order (G0, nu, M, c, lambda_c, e0_c, xi, m, h0, c_h, n_b, A0, n_d, z_max, c_z). */
      std::array<double, n_constants> to_vector() const;
      static Parameters from_vector(const std::array<double, n_constants> &v, double p_at = 101.325);
      double &operator[](unsigned int i);
      double  operator[](unsigned int i) const;
      /** Index of a constant by name; throws std::invalid_argument if unknown. */
      static unsigned int index(const std::string &name);

      /** Empty string if physically admissible, else what is wrong (names the constant). */
      std::string check() const;
    };

    /**
     * Table 3.3 columns. Reading (stated, see results/dafalias_manzari.md): Cases 1b, 2b, 12b print
     * λ_c = 1.13 and Case 2a*# prints 0.8; with eq. 3.8 these give e_c < 0 at p = p_at for every
     * tested pressure, so every sample of Table 3.1 would be extremely loose. A misplaced decimal
     * (0.113, 0.08) gives CSLs through e ≈ 0.80 (12b) and 0.67 (2a*#) at 100 kPa, inside the
     * Nevada sand range e_min..e_max = 0.511..0.887. The presets use the corrected values; `literal`
     * gives the printed ones.
     */
    Parameters table_3_3(const std::string &column, bool literal = false);
    /** Column names accepted by table_3_3. */
    std::vector<std::string> table_3_3_columns();

    /** Settings of the explicit integrator (Sloan-type modified Euler with error control). */
    struct IntegratorSettings
    {
      double stol         = 1e-5;  // relative local error tolerance per substep
      double ftol         = 1e-9;  // yield surface tolerance on f / p
      double ltol         = 1e-6;  // cosine tolerance for elastic unloading from the surface
      double dt_min       = 1e-9;  // smallest pseudo-time substep (fraction of the increment)
      unsigned int max_substeps = 200000;
      double p_floor      = 0.05;  // kPa: floor on p (liquefaction); hitting it sets a flag
      double h_denominator_floor = 1e-7; // floor of (α - α_in):n in eq. 3.16
      bool   lode_dependent_flow = true;  // DM2004 B, C terms of R' (false: R' = n)
      bool   drift_correction    = true;
    };
  } // namespace dafalias_manzari
} // namespace fracas
