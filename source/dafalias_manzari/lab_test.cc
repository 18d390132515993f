// Laboratory-test drivers at one Dafalias-Manzari material point (seed §3.3.3 loading paths).
#include <fracas/dafalias_manzari/lab_test.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace fracas
{
  namespace dafalias_manzari
  {
    namespace
    {
      using Vec6 = Eigen::Matrix<double, 6, 1>;
      using Mat6 = Eigen::Matrix<double, 6, 6>;
      const int ii[6] = {0, 1, 2, 0, 0, 1};
      const int jj[6] = {0, 1, 2, 1, 2, 2};

      Tensor to_tensor(const Vec6 &v)
      {
        Tensor t;
        for (int k = 0; k < 6; ++k)
          {
            t(ii[k], jj[k]) = v[k];
            t(jj[k], ii[k]) = v[k];
          }
        return t;
      }
      Vec6 to_vec(const Tensor &t)
      {
        Vec6 v;
        for (int k = 0; k < 6; ++k)
          v[k] = t(ii[k], jj[k]);
        return v;
      }

      /** Row k: strain row c·Δε = t (increment) or stress row c·σ_new = t (absolute). */
      struct Control
      {
        Mat6 c = Mat6::Zero();
        Vec6 t = Vec6::Zero();
        bool stress[6] = {false, false, false, false, false, false};
      };

      Mat6 tangent(const Parameters &prm, const IntegratorSettings &set, const State &s, const bool plastic)
      {
        Mat6 D;
        for (int k = 0; k < 6; ++k)
          {
            Vec6 u = Vec6::Zero();
            u[k]   = 1.;
            D.col(k) = to_vec(tangent_apply(prm, set, s, to_tensor(u), plastic));
          }
        return D;
      }

      /** One controlled step by Newton; false if it does not converge or integration fails. */
      bool controlled_step(const Parameters &prm, const IntegratorSettings &set, State &s, const Control &ctl,
                           LabResult &res, std::string &why, Tensor &deps_out)
      {
        // kPa: the integrated stress is only smooth in Δε to about stol (adaptive substeps).
        const double tol = 100 * std::max(set.stol, 1e-9) * std::max(s.sigma.trace() / 3., 1.);
        bool         all_strain = true;
        for (bool b : ctl.stress)
          all_strain = all_strain && !b;
        // Initial guess from the tangent at the start state (plastic if on the yield surface).
        const bool on_surface = yield_function(prm, s) > -1e-6 * std::max(s.sigma.trace() / 3., set.p_floor);
        Mat6       D          = tangent(prm, set, s, on_surface);
        Mat6       J;
        Vec6       rhs;
        const Vec6 sig0 = to_vec(s.sigma);
        for (int k = 0; k < 6; ++k)
          if (ctl.stress[k])
            {
              J.row(k)  = ctl.c.row(k) * D;
              rhs[k]    = ctl.t[k] - ctl.c.row(k).dot(sig0);
            }
          else
            {
              J.row(k) = ctl.c.row(k);
              rhs[k]   = ctl.t[k];
            }
        Vec6 x = J.fullPivLu().solve(rhs);
        for (unsigned int it = 0; it < 40; ++it)
          {
            State             trial = s;
            IntegratorStats   st;
            const auto        status = integrate(prm, set, trial, to_tensor(x), &st);
            ++res.newton_iterations;
            if (status != IntegrationStatus::ok)
              {
                why = "integrator: " + to_string(status);
                return false;
              }
            const Vec6 sig = to_vec(trial.sigma);
            Vec6       r   = Vec6::Zero();
            double     rmax = 0;
            for (int k = 0; k < 6; ++k)
              if (ctl.stress[k])
                {
                  r[k] = ctl.c.row(k).dot(sig) - ctl.t[k];
                  rmax = std::max(rmax, std::abs(r[k]));
                }
            if (all_strain || rmax <= tol)
              {
                res.stats.add(st);
                res.max_control_residual = std::max(res.max_control_residual, rmax);
                s        = trial;
                deps_out = to_tensor(x);
                return true;
              }
            // Tangent at the end state of the iterate.
            const bool plastic_end = yield_function(prm, trial) > -1e-6 * std::max(trial.sigma.trace() / 3., set.p_floor);
            D = tangent(prm, set, trial, plastic_end);
            for (int k = 0; k < 6; ++k)
              J.row(k) = ctl.stress[k] ? Vec6(ctl.c.row(k) * D) : Vec6(ctl.c.row(k).transpose());
            x -= J.fullPivLu().solve(r);
            if (!x.allFinite())
              break;
          }
        why = "mixed control did not converge";
        return false;
      }

      /** A step, split in halves (up to 2^10) when Newton or the integrator fails. */
      bool robust_step(const Parameters &prm, const IntegratorSettings &set, State &s, const Control &ctl,
                       LabResult &res, std::string &why, Tensor &eps, const unsigned int depth = 0)
      {
        State  trial = s;
        Tensor d;
        if (controlled_step(prm, set, trial, ctl, res, why, d))
          {
            s = trial;
            eps += d;
            return true;
          }
        if (depth >= 10)
          return false;
        Control half = ctl;
        for (int k = 0; k < 6; ++k)
          if (!ctl.stress[k])
            half.t[k] *= 0.5;
        // Stress rows are absolute targets; halve their change.
        const Vec6 sig0 = to_vec(s.sigma);
        for (int k = 0; k < 6; ++k)
          if (ctl.stress[k])
            half.t[k] = 0.5 * (ctl.t[k] + ctl.c.row(k).dot(sig0));
        State  mid  = s;
        Tensor emid = eps;
        if (!robust_step(prm, set, mid, half, res, why, emid, depth + 1))
          return false;
        Control rest = half;
        for (int k = 0; k < 6; ++k)
          if (ctl.stress[k])
            rest.t[k] = ctl.t[k];
        if (!robust_step(prm, set, mid, rest, res, why, emid, depth + 1))
          return false;
        s   = mid;
        eps = emid;
        return true;
      }

      bool triaxial(TestType t)
      {
        return t == TestType::drained_triaxial_compression || t == TestType::drained_triaxial_compression_constant_p ||
               t == TestType::undrained_triaxial_compression || t == TestType::undrained_triaxial_extension ||
               t == TestType::true_triaxial_constant_p;
      }

      /** Control rows of one step of size delta (axial strain or γ increment). */
      Control make_control(const LabTest &test, const double delta)
      {
        Control c;
        auto    strain_row = [&](int k, int comp, double value) {
          c.c(k, comp) = 1.;
          c.t[k]       = value;
        };
        auto stress_row = [&](int k, Vec6 coef, double target) {
          c.c.row(k)  = coef.transpose();
          c.t[k]      = target;
          c.stress[k] = true;
        };
        const double p0 = test.p0;
        switch (test.type)
          {
            case TestType::drained_triaxial_compression:
              strain_row(0, 0, delta);
              stress_row(1, (Vec6() << 0, 1, 0, 0, 0, 0).finished(), p0);
              stress_row(2, (Vec6() << 0, 0, 1, 0, 0, 0).finished(), p0);
              break;
            case TestType::drained_triaxial_compression_constant_p:
              strain_row(0, 0, delta);
              stress_row(1, (Vec6() << 0, 1, -1, 0, 0, 0).finished(), 0.);
              stress_row(2, (Vec6() << 1, 1, 1, 0, 0, 0).finished(), 3. * p0);
              break;
            case TestType::undrained_triaxial_compression:
            case TestType::undrained_triaxial_extension:
              strain_row(0, 0, delta);
              strain_row(1, 1, -0.5 * delta);
              strain_row(2, 2, -0.5 * delta);
              break;
            case TestType::true_triaxial_constant_p:
              strain_row(0, 0, delta);
              stress_row(1, (Vec6() << -test.b, 1, test.b - 1., 0, 0, 0).finished(), 0.);
              stress_row(2, (Vec6() << 1, 1, 1, 0, 0, 0).finished(), 3. * p0);
              break;
            case TestType::undrained_simple_shear:
            case TestType::cyclic_undrained_simple_shear:
              strain_row(0, 0, 0.);
              strain_row(1, 1, 0.);
              strain_row(2, 2, 0.);
              break;
            case TestType::drained_simple_shear:
              strain_row(0, 0, 0.);
              stress_row(1, (Vec6() << 0, 1, 0, 0, 0, 0).finished(), p0);
              strain_row(2, 2, 0.);
              break;
          }
        strain_row(3, 3, triaxial(test.type) ? 0. : 0.5 * delta); // ε_xy = γ/2
        strain_row(4, 4, 0.);
        strain_row(5, 5, 0.);
        return c;
      }

      Record record(const Parameters &prm, const IntegratorSettings &set, const LabTest &test, const State &s,
                    const Tensor &eps, const double cycle)
      {
        Record        r;
        const Derived d = derive(prm, set, s);
        r.eps_a         = eps(0, 0);
        r.eps_v         = eps.trace();
        r.gamma         = 2. * eps(0, 1);
        r.p             = d.p;
        r.q             = d.q;
        if (triaxial(test.type) && s.sigma(0, 0) < s.sigma(2, 2))
          r.q = -d.q;
        r.eta     = r.q / std::max(d.p, set.p_floor);
        r.e       = s.e;
        r.psi     = d.psi;
        r.tau     = s.sigma(0, 1);
        r.sigma_v = s.sigma(1, 1);
        r.f_rel   = d.f / std::max(d.p, set.p_floor);
        r.cycle   = cycle;
        r.p_floor = s.floor_active;
        switch (test.type)
          {
            case TestType::undrained_triaxial_compression:
            case TestType::undrained_triaxial_extension:
              // Constant cell pressure: Δu = Δp_total - Δp' = (σ11 - σ33)/3 - (p' - p'0).
              r.du = (s.sigma(0, 0) - s.sigma(2, 2)) / 3. - (d.p - test.p0);
              break;
            case TestType::undrained_simple_shear:
            case TestType::cyclic_undrained_simple_shear:
              // Constant total vertical stress: Δu = σ'_v0 - σ'_v.
              r.du = test.p0 - s.sigma(1, 1);
              break;
            default:
              r.du = 0.;
          }
        return r;
      }
    } // namespace

    std::vector<std::string> test_type_names()
    {
      return {"drained triaxial compression", "drained triaxial compression constant p", "undrained triaxial compression",
              "undrained triaxial extension", "true triaxial constant p", "undrained simple shear", "drained simple shear",
              "cyclic undrained simple shear"};
    }

    std::string to_string(const TestType t) { return test_type_names()[static_cast<int>(t)]; }

    TestType test_type_from_string(const std::string &s)
    {
      const auto n = test_type_names();
      for (unsigned int i = 0; i < n.size(); ++i)
        if (n[i] == s)
          return static_cast<TestType>(i);
      throw std::invalid_argument("unknown laboratory test '" + s + "'");
    }

    bool is_drained(const TestType t)
    {
      return t == TestType::drained_triaxial_compression || t == TestType::drained_triaxial_compression_constant_p ||
             t == TestType::true_triaxial_constant_p || t == TestType::drained_simple_shear;
    }

    LabResult run_lab_test(const Parameters &prm, const IntegratorSettings &set, const LabTest &test)
    {
      LabResult res;
      State     s   = State::isotropic(test.p0, test.e0);
      Tensor    eps = Tensor::Zero();
      res.records.push_back(record(prm, set, test, s, eps, 0.));
      std::string why;
      auto        advance = [&](const double delta) -> bool {
        if (!robust_step(prm, set, s, make_control(test, delta), res, why, eps))
          {
            res.completed = false;
            res.message   = why;
            return false;
          }
        return true;
      };

      if (test.type != TestType::cyclic_undrained_simple_shear)
        {
          const double sign  = test.type == TestType::undrained_triaxial_extension ? -1. : 1.;
          const double delta = sign * test.max_strain / test.n_steps;
          for (unsigned int k = 0; k < test.n_steps; ++k)
            {
              if (!advance(delta))
                break;
              res.records.push_back(record(prm, set, test, s, eps, 0.));
            }
          return res;
        }

      // Cyclic undrained simple shear under load control: γ advances by ±gamma_step and the
      // direction reverses when τ reaches ±τ_amplitude (the last step of each half cycle is
      // scaled by secant so that τ lands on the amplitude).
      double       dir         = 1.;
      unsigned int half_cycles = 0;
      const double amp         = test.tau_amplitude;
      unsigned long guard      = 0;
      while (half_cycles < 2 * test.n_cycles)
        {
          if (++guard > 50000000ul)
            {
              res.completed = false;
              res.message   = "cyclic test: step limit";
              break;
            }
          const State  s0   = s;
          const Tensor eps0 = eps;
          if (!advance(dir * test.gamma_step))
            break;
          const double tau0 = s0.sigma(0, 1), tau1 = s.sigma(0, 1); // before and after the step
          if (dir * tau1 >= amp)
            {
              // Secant to land on τ = dir·amp (one or two corrections).
              for (int it = 0; it < 4 && std::abs(s.sigma(0, 1) - dir * amp) > 1e-6 * amp; ++it)
                {
                  const double t1  = s.sigma(0, 1);
                  const double g1  = 2. * (eps(0, 1) - eps0(0, 1));
                  const double gl  = g1 * (dir * amp - tau0) / (t1 - tau0);
                  if (!(std::abs(gl) > 0) || !std::isfinite(gl))
                    break;
                  s   = s0;
                  eps = eps0;
                  if (!advance(gl))
                    break;
                }
              ++half_cycles;
              dir = -dir;
            }
          res.records.push_back(record(prm, set, test, s, eps, 0.5 * half_cycles));
          if (std::abs(2. * eps(0, 1)) > test.gamma_stop)
            {
              res.message = "stopped: |gamma| > gamma_stop (liquefaction)";
              break;
            }
        }
      return res;
    }

    std::string csv_header() { return "eps_a,eps_v,gamma,p,q,eta,e,psi,du,tau,sigma_v,f_rel,cycle,p_floor"; }

    void write_csv(const std::string &path, const LabResult &result, const unsigned int every)
    {
      std::ofstream o(path);
      if (!o)
        throw std::runtime_error("cannot write " + path);
      o.precision(10);
      o << csv_header() << "\n";
      for (std::size_t k = 0; k < result.records.size(); ++k)
        {
          if (k % std::max(every, 1u) != 0 && k + 1 != result.records.size())
            continue;
          const Record &r = result.records[k];
          o << r.eps_a << ',' << r.eps_v << ',' << r.gamma << ',' << r.p << ',' << r.q << ',' << r.eta << ',' << r.e
          << ',' << r.psi << ',' << r.du << ',' << r.tau << ',' << r.sigma_v << ',' << r.f_rel << ',' << r.cycle << ','
          << (r.p_floor ? 1 : 0) << "\n";
        }
    }
  } // namespace dafalias_manzari
} // namespace fracas
