// Calibration of the Dafalias-Manzari constants (seed §3.2.4): eqs. 3.18-3.20 objective,
// Ceres Solver's bounded trust-region Levenberg-Marquardt with central differences (eq. 3.23),
// eq. 3.24 stopping, multi-step strategy, standard errors from J^T W J.
#include <fracas/dafalias_manzari/calibration.h>

#include <ceres/ceres.h>

#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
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

      /** Load-controlled cyclic tests: the records at the stress reversals (τ = ±τ_amplitude),
          one per half cycle, are compared by their half-cycle count (Record::cycle = half
          cycles / 2), since the number of strain steps per half cycle depends on θ. */
      bool is_cyclic(const TestType t) { return t == TestType::cyclic_undrained_simple_shear; }
      std::vector<Record> reversals(const LabResult &m)
      {
        std::vector<Record> out;
        double              last = 0;
        for (const auto &r : m.records)
          if (r.cycle > last)
            {
              out.push_back(r);
              last = r.cycle;
            }
        return out;
      }
      /** The model's reversal record of data record d (by half-cycle count); a model run that
          stopped earlier (liquefaction) holds its last record. */
      Record match_cyclic(const LabResult &m, const std::vector<Record> &rev, const Record &d)
      {
        for (const auto &r : rev)
          if (std::lround(2 * r.cycle) == std::lround(2 * d.cycle))
            return r;
        return m.records.empty() ? d : m.records.back();
      }

      /** The two target quantities of eq. 3.20 at a record; cyclic tests: {γ, p/p0} at the
          reversals (the strain amplitude and the pore-pressure build-up). */
      std::array<double, 2> targets(const Record &r, const DatabaseEntry &e)
      {
        if (is_cyclic(e.test.type))
          return {{r.gamma, r.p / e.test.p0}};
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
        const std::vector<Record> rev = is_cyclic(e.test.type) ? reversals(model) : std::vector<Record>();
        for (int k = 0; k < 2; ++k)
          {
            const double sw = std::sqrt(e.weight / std::max(yy[k], 1e-300));
            for (const auto &d : e.data.records)
              {
                const Record m = is_cyclic(e.test.type) ? match_cyclic(model, rev, d)
                                                        : interpolate(model, e.test.type, abscissa(d, e.test.type));
                r.push_back(sw * (targets(m, e)[k] - targets(d, e)[k]));
              }
          }
      }

      /** The optimizer's variables of one step: free constants of θ, except that with the CSL
          reference variables the slots of e0_c and λ_c hold e_c(p1) and the drop
          Δe_c = e_c(p1) - e_c(p2) > 0. (Δe_c rather than e_c(p2): the central difference of eq.
          3.23 steps each variable by 1 % of its value, which for e_c(p2) ≈ 0.8 is more than the
          drop itself, ≈ 0.016 in Case 12b, and would cross λ_c < 0.) */
      struct Variables
      {
        std::vector<unsigned int> free;
        int                       k_e0c = -1, k_lambda = -1; // positions of e_c(p1), e_c(p2) in x
        CriticalStateLineMap      csl;

        Parameters to_parameters(const Parameters &base, const double *const *x) const
        {
          Parameters p = base;
          for (unsigned int k = 0; k < free.size(); ++k)
            if (int(k) != k_e0c && int(k) != k_lambda)
              p[free[k]] = x[k][0];
          if (k_e0c >= 0) // after ξ, which the map uses
            csl.from_reference(x[k_e0c][0], x[k_e0c][0] - x[k_lambda][0], p);
          return p;
        }
        std::vector<double> from_parameters(const Parameters &p) const
        {
          std::vector<double> x(free.size());
          for (unsigned int k = 0; k < free.size(); ++k)
            x[k] = p[free[k]];
          if (k_e0c >= 0)
            {
              const auto ec = csl.to_reference(p);
              x[k_e0c]      = ec[0];
              x[k_lambda]   = ec[0] - ec[1];
            }
          return x;
        }
        std::string name(const unsigned int k, const std::vector<std::string> &names) const
        {
          if (int(k) == k_e0c)
            return "e_c(" + std::to_string(int(csl.p1)) + "kPa)";
          if (int(k) == k_lambda)
            return "de_c(" + std::to_string(int(csl.p1)) + "-" + std::to_string(int(csl.p2)) + "kPa)";
          return names[k];
        }
      };

      /** The residual of eqs. 3.18-3.20 as a Ceres functor over the free constants. */
      struct Objective
      {
        const Parameters                 *base;
        const IntegratorSettings         *settings;
        const std::vector<DatabaseEntry> *db;
        Variables                         vars;
        unsigned int                     *simulations;
        // The simulations are deterministic, and Ceres evaluates the central-difference Jacobian
        // at a point twice per accepted LM step (observed: 2(2P + 1) + 1 functor calls per
        // iteration); a memo of the latest evaluations, keyed by the exact parameter vector,
        // returns the same numbers without rerunning the tests.
        mutable std::vector<std::pair<std::vector<double>, std::vector<double>>> memo;
        mutable unsigned int                                                    memo_hits = 0;

        bool operator()(double const *const *x, double *res) const
        {
          std::vector<double> key(vars.free.size());
          for (unsigned int k = 0; k < vars.free.size(); ++k)
            key[k] = x[k][0];
          for (const auto &m : memo)
            if (m.first == key)
              {
                ++memo_hits;
                std::copy(m.second.begin(), m.second.end(), res);
                return true;
              }
          const Parameters p = vars.to_parameters(*base, x);
          if (!p.check().empty())
            return false;
          std::vector<double> r;
          ++*simulations;
          if (!residuals(p, *settings, *db, "training", r))
            return false;
          std::copy(r.begin(), r.end(), res);
          if (memo.size() >= 4 * vars.free.size() + 4)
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
        const Variables                      *vars;
        const std::vector<double>            *x;
        const unsigned int                   *simulations;
        std::chrono::steady_clock::time_point t0;
        std::vector<double>                   last_accepted; // x after the latest successful iteration
        ceres::CallbackReturnType operator()(const ceres::IterationSummary &s) override
        {
          if (s.step_is_successful || s.iteration == 0)
            last_accepted = *x;
          if (out)
            {
              *out << "step " << step << " iteration " << s.iteration << " f " << s.cost << " |g| "
                   << s.gradient_max_norm << (s.step_is_successful ? "" : " (rejected)") << " evaluations "
                   << *simulations << " wall "
                   << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s:";
              for (unsigned int k = 0; k < names->size(); ++k)
                *out << ' ' << vars->name(k, *names) << '=' << (*x)[k];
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

    // Eq. 3.8 at the two reference pressures: e_c(p_k) = e0_c - λ_c a_k, a_k = (p_k/p_at)^ξ.
    std::array<double, 2> CriticalStateLineMap::to_reference(const Parameters &t) const
    {
      return {{t.e0_c - t.lambda_c * std::pow(p1 / t.p_at, t.xi), t.e0_c - t.lambda_c * std::pow(p2 / t.p_at, t.xi)}};
    }

    void CriticalStateLineMap::from_reference(const double ec1, const double ec2, Parameters &t) const
    {
      const double a1 = std::pow(p1 / t.p_at, t.xi), a2 = std::pow(p2 / t.p_at, t.xi);
      t.lambda_c      = (ec1 - ec2) / (a2 - a1);
      t.e0_c          = ec1 + t.lambda_c * a1;
    }

    std::array<std::array<double, 3>, 2> CriticalStateLineMap::jacobian(const Parameters &t) const
    {
      std::array<std::array<double, 3>, 2> d;
      const double                         p[2] = {p1, p2};
      for (int k = 0; k < 2; ++k)
        {
          const double a = std::pow(p[k] / t.p_at, t.xi);
          d[k]           = {{1., -a, -t.lambda_c * a * std::log(p[k] / t.p_at)}};
        }
      return d;
    }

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

    void write_fits_csv(const std::string &path, const Parameters &start, const Parameters &calibrated,
                        const IntegratorSettings &settings, const std::vector<DatabaseEntry> &db)
    {
      const auto    p_start = predictions(start, settings, db);
      const auto    p_cal   = predictions(calibrated, settings, db);
      std::ofstream f(path);
      if (!f)
        throw std::runtime_error("cannot write " + path);
      f.precision(8);
      f << "test,set,type,e0,p0,x,q_data,q_start,q_calibrated,y2_name,y2_data,y2_start,y2_calibrated\n";
      for (unsigned int k = 0; k < db.size(); ++k)
        for (unsigned int i = 0; i < db[k].data.records.size(); ++i)
          {
            const auto &d = db[k].data.records[i], &s = p_start[k].records[i], &m = p_cal[k].records[i];
            const bool  dr = is_drained(db[k].test.type);
            const bool  ss = db[k].test.type == TestType::undrained_simple_shear;
            f << db[k].name << ',' << db[k].set << ',' << to_string(db[k].test.type) << ',' << db[k].test.e0 << ','
              << db[k].test.p0 << ',' << (ss ? d.gamma : d.eps_a) << ',' << d.q << ',' << s.q << ',' << m.q << ','
              << (dr ? "e" : "p") << ',' << (dr ? d.e : d.p) << ',' << (dr ? s.e : s.p) << ',' << (dr ? m.e : m.p)
              << "\n";
          }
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
          const std::vector<Record> rev = is_cyclic(e.test.type) ? reversals(model) : std::vector<Record>();
          for (const auto &d : e.data.records)
            sampled.records.push_back(is_cyclic(e.test.type) ? match_cyclic(model, rev, d)
                                                             : interpolate(model, e.test.type, abscissa(d, e.test.type)));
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
          Variables vars;
          vars.free = free;
          vars.csl  = options.csl;
          if (options.csl_reference_variables)
            {
              const auto ie = std::find(free.begin(), free.end(), Parameters::index("e0_c"));
              const auto il = std::find(free.begin(), free.end(), Parameters::index("lambda_c"));
              if (ie != free.end() && il != free.end())
                {
                  vars.k_e0c    = ie - free.begin();
                  vars.k_lambda = il - free.begin();
                }
            }
          std::vector<double> x = vars.from_parameters(rep.calibrated);

          auto *obj = new Objective{&rep.calibrated, &settings, &db, vars, &rep.simulations};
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
              double lo = options.lower[free[k]], hi = options.upper[free[k]];
              if (int(k) == vars.k_e0c)
                lo = options.csl_bounds[0], hi = options.csl_bounds[1];
              else if (int(k) == vars.k_lambda)
                lo = options.csl_drop_bounds[0], hi = options.csl_drop_bounds[1];
              problem.SetParameterLowerBound(blocks[k], 0, lo);
              problem.SetParameterUpperBound(blocks[k], 0, hi);
            }
          ceres::Solver::Options so;
          so.trust_region_strategy_type   = ceres::LEVENBERG_MARQUARDT;
          so.linear_solver_type           = ceres::DENSE_QR;
          so.max_num_iterations           = options.max_iterations;
          so.initial_trust_region_radius  = options.initial_trust_region_radius;
          so.gradient_tolerance           = options.c2; // eq. 3.24 C2
          so.function_tolerance           = options.function_tolerance;
          so.parameter_tolerance          = options.parameter_tolerance;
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
          progress.vars        = &vars;
          progress.x           = &x;
          progress.simulations = &rep.simulations;
          progress.t0          = std::chrono::steady_clock::now();
          so.update_state_every_iteration = true; // x is current in the progress callback
          so.callbacks.push_back(&progress);
          ceres::Solver::Summary summary;
          // The functor reads rep.calibrated for the fixed constants; x holds the free ones.
          ceres::Solve(so, &problem, &summary);
          if (summary.termination_type == ceres::FAILURE && !progress.last_accepted.empty())
            x = progress.last_accepted; // Ceres restores the start on failure; keep the progress made
          {
            std::vector<const double *> xp;
            for (auto &v : x)
              xp.push_back(&v);
            rep.calibrated = vars.to_parameters(rep.calibrated, xp.data());
          }
          rep.iterations += summary.iterations.size();
          rep.cost_per_step.push_back(summary.final_cost);
          rep.hit_iteration_cap.push_back(summary.termination_type == ceres::NO_CONVERGENCE);
          rep.termination.push_back(summary.message);
          std::ostringstream o;
          o << "step " << rep.cost_per_step.size() << " (";
          for (unsigned int k = 0; k < step.free.size(); ++k)
            o << (k ? " " : "") << step.free[k];
          o << "): f " << summary.initial_cost << " -> " << summary.final_cost << ", " << summary.iterations.size()
            << " iterations, " << summary.message << ", " << obj->memo_hits << " repeated evaluations from the memo"
            << (rep.hit_iteration_cap.back() ? " [ITERATION CAP HIT: not converged]" : "") << "; result:";
          for (unsigned int k = 0; k < free.size(); ++k)
            o << ' ' << vars.name(k, step.free) << '=' << x[k];
          if (vars.k_e0c >= 0)
            o << " (e0_c=" << rep.calibrated.e0_c << " lambda_c=" << rep.calibrated.lambda_c << ")";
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
