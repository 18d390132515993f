// Explicit integration of the Dafalias-Manzari model over one strain increment: elastic trial,
// Pegasus intersection with the yield surface (eq. 3.6), modified Euler substepping with local
// error control and drift correction (Sloan, Abbo & Sheng 2001, Eng. Comput. 18), p floor.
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

      bool finite(const State &s)
      {
        return s.sigma.allFinite() && s.alpha.allFinite() && s.z.allFinite() && std::isfinite(s.e);
      }

      void apply(State &s, const Rates &r1, const Rates &r2)
      {
        s.sigma += 0.5 * (r1.dsigma + r2.dsigma);
        s.alpha += 0.5 * (r1.dalpha + r2.dalpha);
        s.z += 0.5 * (r1.dz + r2.dz);
        s.e += 0.5 * (r1.de + r2.de);
        s.eps_v_plastic += 0.5 * (r1.deps_v_p + r2.deps_v_p);
      }

      void apply(State &s, const Rates &r)
      {
        s.sigma += r.dsigma;
        s.alpha += r.dalpha;
        s.z += r.dz;
        s.e += r.de;
        s.eps_v_plastic += r.deps_v_p;
      }

      double rel_f(const Parameters &prm, const IntegratorSettings &set, const State &s)
      {
        return yield_function(prm, s) / std::max(s.sigma.trace() / 3., set.p_floor);
      }

      /** Liquefaction guard: p below the floor is raised to the floor at fixed stress ratio. */
      void apply_floor(const IntegratorSettings &set, State &s)
      {
        const double p = s.sigma.trace() / 3.;
        if (p >= set.p_floor)
          return;
        const Tensor sd = deviator(s.sigma);
        Tensor       r  = (p > 0) ? Tensor(sd / p) : s.alpha; // p <= 0: to the yield-surface centre
        s.sigma         = set.p_floor * (Tensor::Identity() + r);
        ++s.p_floor_hits;
        s.floor_active = true;
      }

      /**
       * Drift correction after an accepted plastic substep: consistent correction (σ -= δλ E:R,
       * α += δλ (2/3) h (α^b - α), δλ = f / den), at most three times; if it does not reduce |f|
       * or leaves |f|/p > ftol, the exact projection s = p (α + sqrt(2/3) m n) at fixed p, α.
       */
      void correct_drift(const Parameters &prm, const IntegratorSettings &set, State &s, IntegratorStats &st)
      {
        double f0 = rel_f(prm, set, s);
        st.max_drift_before = std::max(st.max_drift_before, std::abs(f0));
        if (std::abs(f0) <= set.ftol || !set.drift_correction)
          {
            st.max_drift_after = std::max(st.max_drift_after, std::abs(f0));
            return;
          }
        for (unsigned int it = 0; it < 3 && std::abs(f0) > set.ftol; ++it)
          {
            const Derived d = derive(prm, set, s);
            const double pp = std::max(d.p, set.p_floor);
            const double f  = yield_function(prm, s);
            // E:R and hardening direction.
            double B = 1., C = 0.;
            if (set.lode_dependent_flow)
              {
                B = 1. + 1.5 * (1. - prm.c) / prm.c * d.g * d.cos3theta;
                C = 3. * std::sqrt(1.5) * (1. - prm.c) / prm.c * d.g;
              }
            const Tensor Rdev = B * d.n - C * (d.n * d.n - Tensor::Identity() / 3.);
            const double b0   = prm.G0 * prm.h0 * std::max(1. - prm.c_h * s.e, 0.01) / std::sqrt(pp / prm.p_at);
            const double h    = b0 / std::max(ddot(s.alpha - s.alpha_in, d.n), set.h_denominator_floor);
            const Tensor ab   = sqrt23 * d.alpha_b * d.n;
            const Tensor ad   = sqrt23 * d.alpha_d * d.n;
            const double Kp   = 2. / 3. * pp * h * ddot(ab - s.alpha, d.n);
            const double Ad   = prm.A0 * (1. + std::max(ddot(s.z, d.n), 0.));
            const double D    = Ad * ddot(ad - s.alpha, d.n);
            const double N    = ddot(s.alpha, d.n) + sqrt23 * prm.m;
            const double den  = Kp + 2. * d.G * ddot(d.n, Rdev) - d.K * D * N;
            if (!(den > 1e-6 * d.G))
              break;
            const double dl = f / den;
            State        c  = s;
            c.sigma -= dl * (2. * d.G * Rdev + d.K * D * Tensor::Identity());
            c.alpha += dl * 2. / 3. * h * (ab - s.alpha);
            const double f1 = rel_f(prm, set, c);
            if (!(std::abs(f1) < std::abs(f0)) || !finite(c))
              break;
            s  = c;
            f0 = f1;
            ++st.drift_corrections;
          }
        if (std::abs(f0) > set.ftol)
          {
            const double p = s.sigma.trace() / 3.;
            if (p > 0)
              {
                const Derived d = derive(prm, set, s);
                s.sigma         = p * Tensor::Identity() + p * (s.alpha + sqrt23 * prm.m * d.n);
                ++st.projections;
                f0 = rel_f(prm, set, s);
              }
          }
        st.max_drift_after = std::max(st.max_drift_after, std::abs(f0));
      }

      /**
       * Modified Euler over deps with adaptive substeps. plastic = false integrates the
       * hypo-elastic law only (elastic trial, intersection); plastic = true the full model.
       */
      IntegrationStatus substep(const Parameters &prm, const IntegratorSettings &set, State &s,
                                const Tensor &deps, const bool plastic, IntegratorStats &st)
      {
        double T = 0., dT = 1.;
        // Start with a substep that keeps the strain per substep moderate for plastic flow.
        if (plastic)
          dT = std::min(1., 1e-4 / std::max(norm(deps), 1e-300));
        unsigned long n = 0;
        bool          last_failed = false;
        while (T < 1. - 1e-14)
          {
            if (++n > set.max_substeps)
              return IntegrationStatus::too_many_substeps;
            dT = std::min(dT, 1. - T);
            const Tensor d = dT * deps;
            if (plastic)
              {
                // DM2004: a new loading process starts when (α - α_in):n < 0.
                const Derived dv = derive(prm, set, s);
                if (ddot(s.alpha - s.alpha_in, dv.n) < 0)
                  s.alpha_in = s.alpha;
              }
            const Rates r1 = rates(prm, set, s, d, plastic);
            State       s1 = s;
            apply(s1, r1);
            const Rates r2 = rates(prm, set, s1, d, plastic);
            st.rhs_evaluations += 2;
            State s2 = s;
            apply(s2, r1, r2);
            if (!finite(s2))
              {
                if (dT <= set.dt_min)
                  return IntegrationStatus::non_finite;
                dT = std::max(0.1 * dT, set.dt_min);
                ++st.rejected;
                last_failed = true;
                continue;
              }
            // Local error of modified Euler relative to the updated state (stress and α).
            const double es = 0.5 * norm(r2.dsigma - r1.dsigma) / std::max(norm(s2.sigma), set.p_floor);
            const double ea = 0.5 * norm(r2.dalpha - r1.dalpha) / std::max(norm(s2.alpha), prm.m);
            const double R  = std::max({es, ea, 1e-16});
            if (R > set.stol && dT > set.dt_min)
              {
                dT = std::max(dT * std::max(0.9 * std::sqrt(set.stol / R), 0.1), set.dt_min);
                ++st.rejected;
                last_failed = true;
                continue;
              }
            s = s2;
            T += dT;
            ++st.substeps;
            s.floor_active = false;
            if (plastic && r1.L > 0)
              correct_drift(prm, set, s, st);
            apply_floor(set, s); // f/p is unchanged by the floor (f is homogeneous in σ)
            // Next substep: q = 0.9 sqrt(STOL/R), in [0.1, 2], not growing right after a rejection.
            const double q = std::clamp(0.9 * std::sqrt(set.stol / R), 0.1, last_failed ? 1. : 2.);
            dT *= q;
            last_failed = false;
          }
        return IntegrationStatus::ok;
      }

      /** f/p after an elastic step of beta * deps from s. */
      double f_elastic(const Parameters &prm, const IntegratorSettings &set, const State &s, const Tensor &deps,
                       const double beta, State &out, IntegratorStats &st)
      {
        out = s;
        substep(prm, set, out, beta * deps, false, st);
        return rel_f(prm, set, out);
      }

      /** Pegasus: β in (b0, b1) with f(β) = 0, f(b0) < 0 < f(b1). */
      double pegasus(const Parameters &prm, const IntegratorSettings &set, const State &s, const Tensor &deps,
                     double b0, double b1, double f0, double f1, IntegratorStats &st)
      {
        State  tmp;
        double beta = b1;
        for (unsigned int it = 0; it < 60; ++it)
          {
            beta            = b1 - f1 * (b1 - b0) / (f1 - f0);
            const double fb = f_elastic(prm, set, s, deps, beta, tmp, st);
            if (std::abs(fb) <= set.ftol)
              return beta;
            if (fb * f1 < 0)
              {
                b0 = b1;
                f0 = f1;
              }
            else
              f0 = f0 * f1 / (f1 + fb);
            b1 = beta;
            f1 = fb;
          }
        return beta;
      }
    } // namespace

    IntegrationStatus integrate(const Parameters &prm, const IntegratorSettings &set, State &s, const Tensor &deps_in,
                                IntegratorStats *stats)
    {
      IntegratorStats st;
      st.increments = 1;
      const Tensor deps  = 0.5 * (deps_in + deps_in.transpose());
      const State  start = s;
      auto         finish = [&](const IntegrationStatus status) {
        if (status != IntegrationStatus::ok)
          s = start;
        if (stats)
          stats->add(st);
        return status;
      };
      if (!finite(s) || !deps.allFinite())
        return finish(IntegrationStatus::non_finite);
      if (deps.norm() == 0.)
        return finish(IntegrationStatus::ok);

      const double f0 = rel_f(prm, set, s);
      State        trial;
      const double fe = f_elastic(prm, set, s, deps, 1., trial, st);
      if (fe <= set.ftol)
        {
          s = trial; // purely elastic increment
          return finish(finite(s) ? IntegrationStatus::ok : IntegrationStatus::non_finite);
        }

      double beta = 0.; // elastic fraction of the increment
      if (f0 < -set.ftol)
        beta = pegasus(prm, set, s, deps, 0., 1., f0, fe, st);
      else
        {
          // On the surface: elastic unloading then reloading if the elastic trial points inwards.
          const Derived d  = derive(prm, set, s);
          const Tensor  a  = d.n - (ddot(s.alpha, d.n) + sqrt23 * prm.m) / 3. * Tensor::Identity();
          const Tensor  ds = trial.sigma - s.sigma;
          const double  cs = ddot(a, ds) / std::max(norm(a) * norm(ds), 1e-300);
          if (cs < -set.ltol)
            {
              State tmp;
              for (const unsigned int nsub : {10u, 100u, 1000u})
                {
                  double b_prev = 0., f_prev = f0;
                  bool   found  = false;
                  bool   seen_negative = false;
                  for (unsigned int k = 1; k <= nsub; ++k)
                    {
                      const double bk = double(k) / nsub;
                      const double fk = f_elastic(prm, set, s, deps, bk, tmp, st);
                      if (fk < -set.ftol)
                        seen_negative = true;
                      if (seen_negative && fk > set.ftol)
                        {
                          beta  = pegasus(prm, set, s, deps, b_prev, bk, f_prev, fk, st);
                          found = true;
                          break;
                        }
                      b_prev = bk;
                      f_prev = fk;
                    }
                  if (found)
                    break;
                }
            }
        }

      if (beta > 0.)
        {
          const IntegrationStatus e = substep(prm, set, s, beta * deps, false, st);
          if (e != IntegrationStatus::ok)
            return finish(e);
        }
      const IntegrationStatus p = substep(prm, set, s, (1. - beta) * deps, true, st);
      if (p == IntegrationStatus::ok && !finite(s))
        return finish(IntegrationStatus::non_finite);
      return finish(p);
    }
  } // namespace dafalias_manzari
} // namespace fracas
