#pragma once
// Frictional Hertz–Mindlin contact with viscous damping (seed §2.2.3.1, eqs. 2.53–2.56).
//
//   k_n = √2 G √R^e δ^{1/2} / (1 − ν)        (2.53)  ⇒  f_n = (2√2/3) G √R^e δ^{3/2} / (1 − ν)
//   k_t = 2√2 G √R^e δ^{1/2} / (2 − ν)       (2.54; exponent +1/2, seed_notes item 9)
//   R^e = 2 R1 R2 / (R1 + R2)                (2.55)
//   f_t,vis = C ṡ                            (2.56)
// The normal force is the closed-form integral of (2.53) (path independent, equal to the classical
// Hertz force (4/3) E* √R* δ^{3/2} with E* = G/(1−ν), R* = R^e/2). The tangential force is
// incremental, df_t = −k_t ds, stored per contact, rotated with the contact plane and capped by
// Coulomb |f_t| ≤ μ f_n. Viscous damping is a fraction β of the critical damping 2√(m* k) of the
// contact, separately for normal and tangential directions (seed Table 2.1 "contact damping 0.12").
#include <cmath>

namespace fracas::dem
{
  struct ContactParameters
  {
    double shear_modulus   = 29.0e9; // G of the grain material, Pa (Table 2.1)
    double poisson_ratio   = 0.15;   // ν (Table 2.1)
    double friction        = 0.50;   // μ (Table 2.1)
    double normal_damping  = 0.12;   // β_n, fraction of critical contact damping
    double tangent_damping = 0.12;   // β_t, fraction of critical contact damping (eq. 2.56)
    // Rolling resistance: none in the seed (§2.2.3.1); a rolling-resistance coefficient would
    // go here and act on the relative spin in UnitCell::compute_forces().
  };

  /** Effective radius R^e of eq. (2.55). */
  inline double effective_radius(const double r1, const double r2) { return 2.0 * r1 * r2 / (r1 + r2); }

  /** Normal stiffness k_n(δ) of eq. (2.53). */
  inline double hertz_normal_stiffness(const ContactParameters &p, const double Re, const double delta)
  {
    return std::sqrt(2.0) * p.shear_modulus * std::sqrt(Re * delta) / (1.0 - p.poisson_ratio);
  }

  /** Normal force f_n(δ) = ∫ k_n dδ of eq. (2.53). */
  inline double hertz_normal_force(const ContactParameters &p, const double Re, const double delta)
  {
    return 2.0 * std::sqrt(2.0) / 3.0 * p.shear_modulus * std::sqrt(Re) * delta * std::sqrt(delta) /
           (1.0 - p.poisson_ratio);
  }

  /** Tangential stiffness k_t(δ) of eq. (2.54). */
  inline double mindlin_tangential_stiffness(const ContactParameters &p, const double Re, const double delta)
  {
    return 2.0 * std::sqrt(2.0) * p.shear_modulus * std::sqrt(Re * delta) / (2.0 - p.poisson_ratio);
  }

  /** Elastic normal energy ∫ f_n dδ = (2/5) f_n δ. */
  inline double hertz_normal_energy(const ContactParameters &p, const double Re, const double delta)
  {
    return 0.4 * hertz_normal_force(p, Re, delta) * delta;
  }

  /** Critical DEM time step, eqs. (2.63)–(2.64): Δt_cr = 2/ω_max (√(1+ξ²) − ξ),
   *  ω_max = max(√(k_n/m), √(5 k_t / (2 m))). */
  inline double critical_time_step(const double kn, const double kt, const double m, const double xi)
  {
    const double wn = std::sqrt(kn / m);
    const double wr = std::sqrt(2.5 * kt / m);
    const double w  = wn > wr ? wn : wr;
    return 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi);
  }
} // namespace fracas::dem
