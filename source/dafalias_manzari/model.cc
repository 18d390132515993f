// Dafalias-Manzari (2004) constitutive relations: elasticity, surfaces and rates
// (seed eqs. 3.5-3.17; DM2004 eqs. for the loading index and the Lode-dependent flow direction).
#include <fracas/dafalias_manzari/model.h>

#include <algorithm>
#include <cmath>

namespace fracas
{
  namespace dafalias_manzari
  {
    namespace
    {
      const double sqrt23 = std::sqrt(2. / 3.);
      const double sqrt6  = std::sqrt(6.);
      inline double macaulay(const double x) { return x > 0 ? x : 0.; }
    } // namespace

    double trace(const Tensor &t) { return t.trace(); }
    Tensor deviator(const Tensor &t) { return t - (t.trace() / 3.) * Tensor::Identity(); }
    double ddot(const Tensor &a, const Tensor &b) { return (a.array() * b.array()).sum(); }
    double norm(const Tensor &t) { return std::sqrt(ddot(t, t)); }

    State State::isotropic(const double p0, const double e0)
    {
      State s;
      s.sigma = p0 * Tensor::Identity();
      s.e     = e0;
      return s;
    }

    // Eq. 3.5: G = G0 p_at (2.97 - e)^2 / (1 + e) (p / p_at)^(1/2), K = 2(1 + ν) / (3(1 - 2ν)) G.
    void elastic_moduli(const Parameters &prm, const double p, const double e, const double p_floor, double &G, double &K)
    {
      const double pp = std::max(p, p_floor);
      G = prm.G0 * prm.p_at * (2.97 - e) * (2.97 - e) / (1. + e) * std::sqrt(pp / prm.p_at);
      K = 2. * (1. + prm.nu) / (3. * (1. - 2. * prm.nu)) * G;
    }

    // Eq. 3.8 (Li-Wang form, seed_notes item 13): e_c = e0_c - λ_c (p_c / p_at)^ξ.
    double critical_void_ratio(const Parameters &prm, const double p)
    {
      return prm.e0_c - prm.lambda_c * std::pow(std::max(p, 0.) / prm.p_at, prm.xi);
    }

    // Eq. 3.13: g(θ, c) = 2c / ((1 + c) - (1 - c) cos 3θ).
    double lode_g(const double cos3theta, const double c) { return 2. * c / ((1. + c) - (1. - c) * cos3theta); }

    // Eq. 3.6 in DM2004's form: f = ||s - p α|| - sqrt(2/3) m p.
    double yield_function(const Parameters &prm, const State &s)
    {
      const double p = s.sigma.trace() / 3.;
      const Tensor sd = deviator(s.sigma);
      return norm(sd - p * s.alpha) - sqrt23 * prm.m * p;
    }

    Derived derive(const Parameters &prm, const IntegratorSettings &set, const State &s)
    {
      Derived d;
      d.p = s.sigma.trace() / 3.;
      const Tensor sd = deviator(s.sigma);
      d.q = std::sqrt(1.5 * ddot(sd, sd));
      const double pp = std::max(d.p, set.p_floor);
      d.r = sd / pp;
      const Tensor ra = d.r - s.alpha;
      const double nra = norm(ra);
      if (nra > 1e-14)
        d.n = ra / nra;
      else
        {
          // At the yield-surface centre n is undefined; take the direction of α, else compression.
          const double na = norm(s.alpha);
          if (na > 1e-14)
            d.n = s.alpha / na;
          else
            d.n = Tensor(Eigen::Vector3d(2., -1., -1.).asDiagonal()) / sqrt6;
        }
      // Lode angle of n: cos 3θ = sqrt(6) tr n³ (θ = 0 compression, π/3 extension).
      d.cos3theta = std::clamp(sqrt6 * (d.n * d.n * d.n).trace(), -1., 1.);
      d.g         = lode_g(d.cos3theta, prm.c);
      d.e_c       = critical_void_ratio(prm, pp);
      d.psi       = s.e - d.e_c;
      // Eqs. 3.10-3.12.
      d.alpha_b = d.g * prm.M * std::exp(-prm.n_b * d.psi) - prm.m;
      d.alpha_d = d.g * prm.M * std::exp(prm.n_d * d.psi) - prm.m;
      d.alpha_c = d.g * prm.M - prm.m;
      d.f       = nra * pp - sqrt23 * prm.m * pp;
      if (d.p < set.p_floor)
        d.f = norm(sd - d.p * s.alpha) - sqrt23 * prm.m * d.p;
      elastic_moduli(prm, d.p, s.e, set.p_floor, d.G, d.K);
      return d;
    }

    namespace
    {
      /** Everything the plastic rates need at a state, independent of the strain increment. */
      struct Plastic
      {
        Derived d;
        Tensor  ab, ad, Rdev, n;
        double  h = 0, Kp = 0, D = 0, N = 0, den = 0;
      };

      Plastic plastic_terms(const Parameters &prm, const IntegratorSettings &set, const State &s)
      {
        Plastic P;
        P.d = derive(prm, set, s);
        const Derived &d = P.d;
        const Tensor  &n = d.n;
        P.n              = n;
        const double pp  = std::max(d.p, set.p_floor);
        // Eq. 3.9: image back-stress ratios on the bounding and dilatancy surfaces.
        P.ab = sqrt23 * d.alpha_b * n;
        P.ad = sqrt23 * d.alpha_d * n;
        // Eq. 3.16 (DM2004): h = b0 / ((α - α_in):n), b0 = G0 h0 (1 - c_h e) (p/p_at)^(-1/2).
        // 1 - c_h e is floored at 0.01 (loose states with e > 1/c_h would give b0 <= 0).
        const double b0    = prm.G0 * prm.h0 * std::max(1. - prm.c_h * s.e, 0.01) / std::sqrt(pp / prm.p_at);
        const double denom = std::max(ddot(s.alpha - s.alpha_in, n), set.h_denominator_floor);
        P.h                = b0 / denom;
        // Eq. 3.14: K_p = (2/3) p h (α^b_θ - α):n.
        P.Kp = 2. / 3. * pp * P.h * ddot(P.ab - s.alpha, n);
        // Eq. 3.17: A_d = A0 (1 + <z:n>); eq. 3.15: D = A_d (α^d_θ - α):n.
        const double Ad = prm.A0 * (1. + macaulay(ddot(s.z, n)));
        P.D             = Ad * ddot(P.ad - s.alpha, n);
        // DM2004 deviatoric flow direction R' = B n - C (n² - I/3).
        double B = 1., C = 0.;
        if (set.lode_dependent_flow)
          {
            B = 1. + 1.5 * (1. - prm.c) / prm.c * d.g * d.cos3theta;
            C = 3. * std::sqrt(1.5) * (1. - prm.c) / prm.c * d.g;
          }
        P.Rdev = B * n - C * (n * n - Tensor::Identity() / 3.);
        P.N    = ddot(s.alpha, n) + sqrt23 * prm.m;
        // Denominator of L: K_p + 2G n:R' - K D N (n:R' = B - C tr n³).
        P.den = P.Kp + 2. * d.G * ddot(n, P.Rdev) - d.K * P.D * P.N;
        // A limit point (den <= 0) is not admissible under strain control; keep L finite.
        P.den = std::max(P.den, 1e-6 * d.G);
        return P;
      }
    } // namespace

    Rates rates(const Parameters &prm, const IntegratorSettings &set, const State &s, const Tensor &deps, const bool plastic)
    {
      Rates        R;
      const double dev_v = deps.trace();
      const Tensor de    = deps - dev_v / 3. * Tensor::Identity();
      R.de               = -(1. + s.e) * dev_v; // void ratio follows the volumetric strain
      if (!plastic)
        {
          double G, K;
          elastic_moduli(prm, s.sigma.trace() / 3., s.e, set.p_floor, G, K);
          R.dsigma = 2. * G * de + K * dev_v * Tensor::Identity();
          R.dalpha.setZero();
          R.dz.setZero();
          return R;
        }
      const Plastic P = plastic_terms(prm, set, s);
      const double  G = P.d.G, K = P.d.K;
      R.Kp            = P.Kp;
      R.D             = P.D;
      R.denominator   = P.den;
      // DM2004 loading index L = (2G n:de - N K dε_v) / den.
      const double L = (2. * G * ddot(P.n, de) - P.N * K * dev_v) / P.den;
      if (L <= 0)
        {
          R.dsigma = 2. * G * de + K * dev_v * Tensor::Identity();
          R.dalpha.setZero();
          R.dz.setZero();
          return R;
        }
      R.L        = L;
      R.dsigma   = 2. * G * (de - L * P.Rdev) + K * (dev_v - L * P.D) * Tensor::Identity();
      R.dalpha   = L * 2. / 3. * P.h * (P.ab - s.alpha);                  // hardening rule
      R.deps_v_p = L * P.D;
      R.dz       = -prm.c_z * macaulay(-L * P.D) * (prm.z_max * P.n + s.z); // eq. 3.17
      return R;
    }

    Tensor tangent_apply(const Parameters &prm, const IntegratorSettings &set, const State &s, const Tensor &deps, const bool plastic)
    {
      const double dev_v = deps.trace();
      const Tensor de    = deps - dev_v / 3. * Tensor::Identity();
      if (!plastic)
        {
          double G, K;
          elastic_moduli(prm, s.sigma.trace() / 3., s.e, set.p_floor, G, K);
          return 2. * G * de + K * dev_v * Tensor::Identity();
        }
      const Plastic P = plastic_terms(prm, set, s);
      const double  G = P.d.G, K = P.d.K;
      const double  L = (2. * G * ddot(P.n, de) - P.N * K * dev_v) / P.den;
      return 2. * G * (de - L * P.Rdev) + K * (dev_v - L * P.D) * Tensor::Identity();
    }

    void IntegratorStats::add(const IntegratorStats &o)
    {
      substeps += o.substeps;
      rejected += o.rejected;
      rhs_evaluations += o.rhs_evaluations;
      drift_corrections += o.drift_corrections;
      projections += o.projections;
      increments += o.increments;
      max_drift_before = std::max(max_drift_before, o.max_drift_before);
      max_drift_after  = std::max(max_drift_after, o.max_drift_after);
    }

    std::string to_string(const IntegrationStatus st)
    {
      switch (st)
        {
          case IntegrationStatus::ok:
            return "ok";
          case IntegrationStatus::too_many_substeps:
            return "too many substeps (more than the integrator's cap in one increment: a stiff state; a larger "
                   "Hardening denominator floor bounds h after a reversal)";
          case IntegrationStatus::non_finite:
            return "non-finite state";
        }
      return "?";
    }
  } // namespace dafalias_manzari
} // namespace fracas
