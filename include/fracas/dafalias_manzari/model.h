#pragma once
// Dafalias-Manzari (2004) critical-state two-surface sand model, multiaxial, small strain
// (seed §3.2.3, eqs. 3.5-3.17, checked against Dafalias & Manzari 2004, J. Eng. Mech. 130(6)).
//
// Conventions (those of DM2004): compression positive for stress and strain; σ is the effective
// stress in kPa; p = tr σ / 3, s = σ - p I, r = s / p. α (back-stress ratio) and z (fabric) are
// deviatoric and dimensionless. The seed's eq. 3.7 writes r = s - α; DM2004's yield surface
// f = ||s - p α|| - sqrt(2/3) m p is used, with n = (r - α)/||r - α|| (eq. 3.9).
// Lode angle: cos 3θ = sqrt(6) tr n³, so θ = 0 in triaxial compression and θ = π/3 in
// extension; g(0) = 1, g(π/3) = c (eq. 3.13).
#include <fracas/dafalias_manzari/parameters.h>

#include <Eigen/Dense>

#include <string>

namespace fracas
{
  namespace dafalias_manzari
  {
    using Tensor = Eigen::Matrix3d;

    /** The state of one material point. */
    struct State
    {
      Tensor sigma    = Tensor::Zero(); // effective stress (kPa, compression positive)
      Tensor alpha    = Tensor::Zero(); // back-stress ratio (eq. 3.7)
      Tensor z        = Tensor::Zero(); // fabric-dilatancy tensor (eq. 3.17)
      Tensor alpha_in = Tensor::Zero(); // α at the start of the current loading process (eq. 3.16)
      double e        = 0.7;            // void ratio
      double eps_v_plastic = 0.;        // accumulated plastic volumetric strain (output only)
      unsigned long p_floor_hits = 0;   // how often p was clamped to the floor
      bool   floor_active = false;      // p is at the floor at the end of the last increment

      /** Isotropic state at p0 (kPa) and void ratio e0, α = z = 0. */
      static State isotropic(double p0, double e0);
    };

    /** Quantities derived from a state (used by the rates, drivers and tests). */
    struct Derived
    {
      double p = 0, q = 0;            // q = sqrt(3/2 s:s)
      Tensor r, n;                    // stress ratio, unit normal (eq. 3.9)
      double cos3theta = 1, g = 1;    // eq. 3.13
      double e_c = 0, psi = 0;        // eq. 3.8, ψ = e - e_c
      double alpha_b = 0, alpha_d = 0, alpha_c = 0; // eqs. 3.10-3.12 (scalars)
      double f = 0;                   // eq. 3.6
      double G = 0, K = 0;            // eq. 3.5
    };

    double trace(const Tensor &t);
    Tensor deviator(const Tensor &t);
    double norm(const Tensor &t); // sqrt(t:t)
    double ddot(const Tensor &a, const Tensor &b);

    /** Eq. 3.5: hypo-elastic moduli at (p, e), p clamped below at p_floor. */
    void elastic_moduli(const Parameters &prm, double p, double e, double p_floor, double &G, double &K);
    /** Eq. 3.8: e_c = e0_c - λ_c (p/p_at)^ξ. */
    double critical_void_ratio(const Parameters &prm, double p);
    /** Eq. 3.13: g(θ, c) = 2c / ((1 + c) - (1 - c) cos 3θ). */
    double lode_g(double cos3theta, double c);
    /** f of eq. 3.6 with DM2004's form ||s - p α|| - sqrt(2/3) m p (kPa). */
    double yield_function(const Parameters &prm, const State &s);

    Derived derive(const Parameters &prm, const IntegratorSettings &set, const State &s);

    /**
     * Rates for a strain increment dε at state s (eqs. 3.14-3.17 and the DM2004 loading index
     * L = (2G n:de - N K dε_v) / (K_p + 2G(B - C tr n³) - K D N), N = α:n + sqrt(2/3) m).
     * If plastic is false or L <= 0 the rates are elastic (eq. 3.5). dstate holds increments.
     */
    struct Rates
    {
      Tensor dsigma, dalpha, dz;
      double de = 0, deps_v_p = 0;
      double L  = 0;     // loading index (plastic multiplier increment)
      double Kp = 0;     // plastic modulus (eq. 3.14)
      double D  = 0;     // dilatancy (eq. 3.15)
      double denominator = 0;
    };
    Rates rates(const Parameters &prm, const IntegratorSettings &set, const State &s, const Tensor &deps, bool plastic);

    /** Continuum tangent dσ/dε (loading branch if `plastic`), as a map of a strain tensor. */
    Tensor tangent_apply(const Parameters &prm, const IntegratorSettings &set, const State &s, const Tensor &deps, bool plastic);

    /** Statistics of one or many increments. */
    struct IntegratorStats
    {
      unsigned long substeps = 0, rejected = 0, rhs_evaluations = 0, drift_corrections = 0,
                    projections = 0, increments = 0;
      double max_drift_before = 0.; // max |f|/p before correction
      double max_drift_after  = 0.; // max |f|/p after correction
      void add(const IntegratorStats &o);
    };

    enum class IntegrationStatus
    {
      ok,
      too_many_substeps,
      non_finite
    };

    /**
     * Integrate one strain increment (compression positive) from `s` in place: elastic trial with
     * Pegasus intersection of the yield surface (including elastic unloading from the surface and
     * reloading), then the plastic part by modified Euler with adaptive substeps and local error
     * control (Sloan, Abbo & Sheng 2001), with drift correction after each accepted substep
     * (consistent correction, then an exact deviatoric projection onto f = 0 as fallback).
     * On failure the state is left at the start of the increment.
     */
    IntegrationStatus integrate(const Parameters &prm, const IntegratorSettings &set, State &s,
                                const Tensor &deps, IntegratorStats *stats = nullptr);

    std::string to_string(IntegrationStatus st);
  } // namespace dafalias_manzari
} // namespace fracas
