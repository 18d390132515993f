// Calibration of the Dafalias-Manzari constants (seed §3.2.4): eqs. 3.18-3.20 objective,
// Ceres Solver's bounded trust-region Levenberg-Marquardt with central differences (eq. 3.23),
// eq. 3.24 stopping, multi-step strategy, standard errors from J^T W J.
#include <fracas/dafalias_manzari/calibration.h>

#include <ceres/ceres.h>

#include <Eigen/SVD>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace fracas
{
  namespace dafalias_manzari
  {
    namespace
    {
      bool triaxial_abscissa(const TestType t)
      {
        return t != TestType::undrained_simple_shear && t != TestType::drained_simple_shear &&
               t != TestType::cyclic_undrained_simple_shear;
      }
      double abscissa(const Record &r, const TestType t) { return triaxial_abscissa(t) ? r.eps_a : r.gamma; }

      /** Linear interpolation of a model curve at abscissa x (monotonic tests); holds the ends. */
      Record interpolate(const LabResult &m, const TestType t, const double x)
      {
        const auto &R = m.records;
        if (R.size() == 1)
          return R[0];
        const double sign = abscissa(R.back(), t) >= abscissa(R.front(), t) ? 1. : -1.;
        if (sign * x <= sign * abscissa(R.front(), t))
          return R.front();
        if (sign * x >= sign * abscissa(R.back(), t))
          return R.back();
        std::size_t lo = 0, hi = R.size() - 1;
        while (hi - lo > 1)
          {
            const std::size_t mid = (lo + hi) / 2;
            (sign * abscissa(R[mid], t) <= sign * x ? lo : hi) = mid;
          }
        const double x0 = abscissa(R[lo], t), x1 = abscissa(R[hi], t);
        const double w  = (x1 == x0) ? 0. : (x - x0) / (x1 - x0);
        Record       r  = R[lo];
        r.q             = (1 - w) * R[lo].q + w * R[hi].q;
        r.p             = (1 - w) * R[lo].p + w * R[hi].p;
        r.e             = (1 - w) * R[lo].e + w * R[hi].e;
        return r;
      }

      /** The two target quantities of eq. 3.20 at a record. */
      std::array<double, 2> targets(const Record &r, const DatabaseEntry &e)
      {
        if (is_drained(e.test.type))
          return {{r.q / e.test.p0, r.e}};
        return {{r.q / e.test.p0, r.p / e.test.p0}};
      }

      void append_residuals(const DatabaseEntry &e, const LabResult &model, std::vector<double> &r)
      {
        // Eq. 3.19: data set k of test i carries weight w_i / (y_k^T y_k).
        std::array<double, 2> yy = {{0, 0}};
        for (const auto &d : e.data.records)
          {
            const auto y = targets(d, e);
            yy[0] += y[0] * y[0];
            yy[1] += y[1] * y[1];
          }
        for (int k = 0; k < 2; ++k)
          {
            const double sw = std::sqrt(e.weight / std::max(yy[k], 1e-300));
            for (const auto &d : e.data.records)
              {
                const Record m = interpolate(model, e.test.type, abscissa(d, e.test.type));
                r.push_back(sw * (targets(m, e)[k] - targets(d, e)[k]));
              }
          }
      }

      Parameters with(const Parameters &base, const std::vector<unsigned int> &idx, const double *const *x)
      {
        Parameters p = base;
        for (unsigned int k = 0; k < idx.size(); ++k)
          p[idx[k]] = x[k][0];
        return p;
      }

      /** The residual of eqs. 3.18-3.20 as a Ceres functor over the free constants. */
      struct Objective
      {
        const Parameters                 *base;
        const IntegratorSettings         *settings;
        const std::vector<DatabaseEntry> *db;
        std::vector<unsigned int>         free;
        unsigned int                     *simulations;
        // The simulations are deterministic, and Ceres evaluates the central-difference Jacobian
        // at a point twice per accepted LM step (observed: 2(2P + 1) + 1 functor calls per
        // iteration); a memo of the latest evaluations, keyed by the exact parameter vector,
        // returns the same numbers without rerunning the tests.
        mutable std::vector<std::pair<std::vector<double>, std::vector<double>>> memo;
        mutable unsigned int                                                    memo_hits = 0;

        bool operator()(double const *const *x, double *res) const
        {
          std::vector<double> key(free.size());
          for (unsigned int k = 0; k < free.size(); ++k)
            key[k] = x[k][0];
          for (const auto &m : memo)
            if (m.first == key)
              {
                ++memo_hits;
                std::copy(m.second.begin(), m.second.end(), res);
                return true;
              }
          const Parameters p = with(*base, free, x);
          if (!p.check().empty())
            return false;
          std::vector<double> r;
          ++*simulations;
          if (!residuals(p, *settings, *db, "training", r))
            return false;
          std::copy(r.begin(), r.end(), res);
          if (memo.size() >= 4 * free.size() + 4)
            memo.erase(memo.begin());
          memo.emplace_back(key, r);
          return true;
        }
      };

      /** Eq. 3.24 C1: stop once f <= c1. */
      struct CostStop : public ceres::IterationCallback
      {
        double                      c1;
        ceres::CallbackReturnType operator()(const ceres::IterationSummary &s) override
        {
          return (c1 > 0 && s.cost <= c1) ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
        }
      };

      /** Progress line per LM iteration (so that a run cut short still tells something). */
      struct ProgressLog : public ceres::IterationCallback
      {
        std::ostream                         *out;
        unsigned int                          step;
        const std::vector<std::string>       *names;
        const std::vector<double>            *x;
        const unsigned int                   *simulations;
        std::chrono::steady_clock::time_point t0;
        ceres::CallbackReturnType operator()(const ceres::IterationSummary &s) override
        {
          if (out)
            {
              *out << "step " << step << " iteration " << s.iteration << " f " << s.cost << " |g| "
                   << s.gradient_max_norm << (s.step_is_successful ? "" : " (rejected)") << " evaluations "
                   << *simulations << " wall "
                   << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s:";
              for (unsigned int k = 0; k < names->size(); ++k)
                *out << ' ' << (*names)[k] << '=' << (*x)[k];
              *out << std::endl;
            }
          return ceres::SOLVER_CONTINUE;
        }
      };

      double half_norm2(const std::vector<double> &r)
      {
        double f = 0;
        for (double v : r)
          f += v * v;
        return 0.5 * f;
      }
    } // namespace

    bool residuals(const Parameters &theta, const IntegratorSettings &settings, const std::vector<DatabaseEntry> &db,
                   const std::string &set, std::vector<double> &r)
    {
      r.clear();
      for (const auto &e : db)
        {
          if (!set.empty() && e.set != set)
            continue;
          const LabResult model = run_lab_test(theta, settings, e.test);
          append_residuals(e, model, r);
        }
      for (double v : r)
        if (!std::isfinite(v))
          return false;
      return true;
    }

    std::vector<LabResult> predictions(const Parameters &theta, const IntegratorSettings &settings,
                                       const std::vector<DatabaseEntry> &db)
    {
      std::vector<LabResult> out;
      for (const auto &e : db)
        {
          const LabResult model = run_lab_test(theta, settings, e.test);
          LabResult       sampled;
          sampled.completed = model.completed;
          sampled.message   = model.message;
          for (const auto &d : e.data.records)
            sampled.records.push_back(interpolate(model, e.test.type, abscissa(d, e.test.type)));
          out.push_back(sampled);
        }
      return out;
    }

    CalibrationOptions default_options()
    {
      CalibrationOptions o;
      // G0, nu, M, c, lambda_c, e0_c, xi, m, h0, c_h, n_b, A0, n_d, z_max, c_z
      o.lower = {{20, 0.0, 0.8, 0.7, 0.01, 0.6, 0.05, 0.005, 1, 0.5, 0.2, 0.1, 0.2, 1, 50}};
      o.upper = {{400, 0.3, 1.8, 1.0, 0.5, 1.2, 1.0, 0.05, 30, 1.22, 5, 2, 8, 20, 2000}};
      o.steps = {{{"G0", "M", "lambda_c", "e0_c", "xi"}},
                 {{"h0", "c_h", "n_b", "A0", "n_d"}},
                 {{"G0", "nu", "M", "c", "lambda_c", "e0_c", "xi", "h0", "c_h", "n_b", "A0", "n_d"}}};
      return o;
    }

    std::array<double, Parameters::n_constants> standard_errors(const Parameters &theta, const IntegratorSettings &settings,
                                                                const std::vector<DatabaseEntry> &db,
                                                                const std::vector<unsigned int> &free,
                                                                const double relative_step, double *smallest_sv,
                                                                std::vector<std::vector<double>> *correlation)
    {
      std::array<double, Parameters::n_constants> se;
      se.fill(std::numeric_limits<double>::quiet_NaN());
      std::vector<double> r0;
      residuals(theta, settings, db, "training", r0);
      const unsigned int n = r0.size(), P = free.size();
      Eigen::MatrixXd    J(n, P);
      for (unsigned int k = 0; k < P; ++k)
        {
          // Eq. 3.23: central difference.
          const double h = relative_step * std::abs(theta[free[k]]);
          Parameters   a = theta, b = theta;
          a[free[k]] += h;
          b[free[k]] -= h;
          std::vector<double> ra, rb;
          residuals(a, settings, db, "training", ra);
          residuals(b, settings, db, "training", rb);
          for (unsigned int i = 0; i < n; ++i)
            J(i, k) = (ra[i] - rb[i]) / (2 * h);
        }
      // Columns with no influence (e.g. fabric constants under monotonic loading) are not
      // identifiable: NaN. The rest: Cov = s² (J^T W J)^-1, s² = 2 f / (n - P).
      std::vector<unsigned int> keep;
      const double              cmax = J.colwise().norm().maxCoeff();
      for (unsigned int k = 0; k < P; ++k)
        if (J.col(k).norm() > 1e-8 * cmax)
          keep.push_back(k);
      if (correlation)
        correlation->assign(P, std::vector<double>(P, std::numeric_limits<double>::quiet_NaN()));
      if (keep.empty()) // no free constant influences the data
        {
          if (smallest_sv)
            *smallest_sv = 0.;
          return se;
        }
      Eigen::MatrixXd Jk(n, keep.size());
      for (unsigned int k = 0; k < keep.size(); ++k)
        Jk.col(k) = J.col(keep[k]);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jk);
      if (smallest_sv)
        *smallest_sv = svd.singularValues().size() ? svd.singularValues().minCoeff() : 0.;
      const double    s2  = 2 * half_norm2(r0) / std::max<int>(int(n) - int(keep.size()), 1);
      Eigen::MatrixXd JTJ = Jk.transpose() * Jk;
      Eigen::MatrixXd cov = s2 * JTJ.inverse();
      for (unsigned int k = 0; k < keep.size(); ++k)
        se[free[keep[k]]] = std::sqrt(std::max(cov(k, k), 0.));
      if (correlation)
        {
          for (unsigned int a = 0; a < keep.size(); ++a)
            for (unsigned int b = 0; b < keep.size(); ++b)
              (*correlation)[keep[a]][keep[b]] = cov(a, b) / std::sqrt(std::max(cov(a, a) * cov(b, b), 1e-300));
        }
      return se;
    }

    CalibrationReport calibrate(const Parameters &start, const IntegratorSettings &settings,
                                const std::vector<DatabaseEntry> &db, const CalibrationOptions &options)
    {
      CalibrationReport rep;
      rep.start      = start;
      rep.calibrated = start;
      rep.calibrated_flag.fill(false);
      std::vector<double> r;
      residuals(start, settings, db, "training", r);
      rep.f_start     = half_norm2(r);
      rep.n_residuals = r.size();
      residuals(start, settings, db, "verification", r);
      rep.f_verification_start = half_norm2(r);

      std::vector<unsigned int> all_free;
      for (const auto &step : options.steps)
        {
          std::vector<unsigned int> free;
          for (const auto &n : step.free)
            {
              free.push_back(Parameters::index(n));
              rep.calibrated_flag[free.back()] = true;
              if (std::find(all_free.begin(), all_free.end(), free.back()) == all_free.end())
                all_free.push_back(free.back());
            }
          std::vector<double> x(free.size());
          for (unsigned int k = 0; k < free.size(); ++k)
            x[k] = rep.calibrated[free[k]];

          auto *obj = new Objective{&rep.calibrated, &settings, &db, free, &rep.simulations};
          ceres::NumericDiffOptions nd;
          nd.relative_step_size = options.relative_fd_step;
          auto *cost = new ceres::DynamicNumericDiffCostFunction<Objective, ceres::CENTRAL>(obj, ceres::TAKE_OWNERSHIP, nd);
          for (unsigned int k = 0; k < free.size(); ++k)
            cost->AddParameterBlock(1);
          cost->SetNumResiduals(rep.n_residuals);
          ceres::Problem      problem;
          std::vector<double *> blocks;
          for (auto &v : x)
            blocks.push_back(&v);
          problem.AddResidualBlock(cost, nullptr, blocks);
          for (unsigned int k = 0; k < free.size(); ++k)
            {
              problem.SetParameterLowerBound(blocks[k], 0, options.lower[free[k]]);
              problem.SetParameterUpperBound(blocks[k], 0, options.upper[free[k]]);
            }
          ceres::Solver::Options so;
          so.trust_region_strategy_type   = ceres::LEVENBERG_MARQUARDT;
          so.linear_solver_type           = ceres::DENSE_QR;
          so.max_num_iterations           = options.max_iterations;
          so.initial_trust_region_radius  = options.initial_trust_region_radius;
          so.gradient_tolerance           = options.c2; // eq. 3.24 C2
          so.function_tolerance           = 1e-10;
          so.parameter_tolerance          = 1e-10;
          so.minimizer_progress_to_stdout = options.verbose;
          so.num_threads                  = 1;
          // Plain bounded LM: candidates are projected onto the bounds. Ceres's default projected
          // line search for bounded problems evaluates the central-difference gradient at every
          // trial step (observed: ~100 simulations for one rejected LM step with 5 free
          // constants), which the simulation cost cannot afford.
          so.max_num_line_search_step_size_iterations = 0;
          CostStop stop;
          stop.c1 = options.c1;
          so.callbacks.push_back(&stop);
          ProgressLog progress;
          progress.out         = options.log;
          progress.step        = rep.cost_per_step.size() + 1;
          progress.names       = &step.free;
          progress.x           = &x;
          progress.simulations = &rep.simulations;
          progress.t0          = std::chrono::steady_clock::now();
          so.update_state_every_iteration = true; // x is current in the progress callback
          so.callbacks.push_back(&progress);
          ceres::Solver::Summary summary;
          // The functor reads rep.calibrated for the fixed constants; x holds the free ones.
          ceres::Solve(so, &problem, &summary);
          for (unsigned int k = 0; k < free.size(); ++k)
            rep.calibrated[free[k]] = x[k];
          rep.iterations += summary.iterations.size();
          rep.cost_per_step.push_back(summary.final_cost);
          rep.hit_iteration_cap.push_back(summary.termination_type == ceres::NO_CONVERGENCE);
          std::ostringstream o;
          o << "step " << rep.cost_per_step.size() << " (";
          for (unsigned int k = 0; k < step.free.size(); ++k)
            o << (k ? " " : "") << step.free[k];
          o << "): f " << summary.initial_cost << " -> " << summary.final_cost << ", " << summary.iterations.size()
            << " iterations, " << summary.message << ", " << obj->memo_hits << " repeated evaluations from the memo"
            << (rep.hit_iteration_cap.back() ? " [ITERATION CAP HIT: not converged]" : "") << "; result:";
          for (unsigned int k = 0; k < free.size(); ++k)
            o << ' ' << step.free[k] << '=' << x[k];
          rep.step_summaries.push_back(o.str());
          if (options.log)
            *options.log << o.str() << std::endl;
        }
      residuals(rep.calibrated, settings, db, "training", r);
      rep.f_final = half_norm2(r);
      residuals(rep.calibrated, settings, db, "verification", r);
      rep.f_verification_final = half_norm2(r);
      rep.std_error = standard_errors(rep.calibrated, settings, db, all_free, options.relative_fd_step,
                                      &rep.smallest_singular_value);
      return rep;
    }
  } // namespace dafalias_manzari
} // namespace fracas
