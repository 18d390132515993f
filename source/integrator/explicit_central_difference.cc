// Explicit central-difference dynamics with lumped mass (seed Ch. 2, §2.2.5):
//   a_n = M^-1 (f_ext(t_n) - f_int(u_n) - alpha M v_{n-1/2}),
//   v_{n+1/2} = v_{n-1/2} + dt a_n,   u_{n+1} = u_n + dt v_{n+1/2}.
// Kinematic constraints set v_{n+1/2} directly; their reactions r = M a_n - (f_ext - f_int - d)
// enter the external work. The energy balance
//   |W_ext + E_0 - (K + W_int + W_diss + W_damp)| / max(W_ext + E_0, K, W_int)
// is checked every step from step 10 on: a value above "Energy error limit" (growth of an unstable step) or a
// non-finite energy stops the run with exit status 3, keeping the last good output.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/integrator/interface.h>
#include <fracas/output/history_writer.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  class ExplicitCentralDifference : public TimeIntegrator<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("End time", "0", Patterns::Double(0.),
                        "Simulated time (s); 0: the scene's default.");
      prm.declare_entry("Time step", "0", Patterns::Double(0.),
                        "Time step (s); 0: Safety factor times the critical step.");
      prm.declare_entry("Safety factor", "0.9", Patterns::Double(0., 10.),
                        "Fraction of the critical step used when Time step = 0.");
      prm.declare_entry("Force time step", "false", Patterns::Bool(),
                        "Allow a time step above the critical one (for stability tests).");
      prm.declare_entry("Mass damping", "0", Patterns::Double(0.),
                        "Mass-proportional Rayleigh damping coefficient alpha (1/s).");
      prm.declare_entry("Stiffness damping", "0", Patterns::Double(0.),
                        "Stiffness-proportional Rayleigh damping coefficient beta (s), applied "
                        "with the undamaged elastic stiffness; the critical step is reduced to "
                        "dt_c (sqrt(1 + xi^2) - xi), xi = beta / dt_c.");
      prm.declare_entry("Energy error limit", "0.5", Patterns::Double(0.),
                        "Relative energy-balance error above which the run is stopped as "
                        "unstable (exit 3).");
      prm.declare_entry("Maximum steps", "100000000", Patterns::Integer(1),
                        "Refuse runs that would need more steps.");
      // Dynamic relaxation (issue 5): mass damping plus mass scaling as a quasi-static solver,
      // stopping once the out-of-balance force is small.
      prm.declare_entry("Residual stop tolerance", "0", Patterns::Double(0.),
                        "Dynamic relaxation: if > 0, stop (successfully) at the first history row "
                        "at or after 'Residual stop time' where |f_ext - f_int - damping|_free "
                        "<= tolerance * max(|reactions|, |f_ext|); 0: run to the End time.");
      prm.declare_entry("Residual stop time", "0", Patterns::Double(0.),
                        "Dynamic relaxation: the residual criterion is checked from this time (s) "
                        "on, e.g. the end of the loading ramp.");
    }

    void parse_parameters(ParameterHandler &prm) override
    {
      end_time      = prm.get_double("End time");
      requested_dt  = prm.get_double("Time step");
      safety        = prm.get_double("Safety factor");
      force         = prm.get_bool("Force time step");
      alpha         = prm.get_double("Mass damping");
      beta          = prm.get_double("Stiffness damping");
      error_limit   = prm.get_double("Energy error limit");
      max_steps     = prm.get_integer("Maximum steps");
      residual_stop      = prm.get_double("Residual stop tolerance");
      residual_stop_time = prm.get_double("Residual stop time");
      require(safety > 0., base + "Safety factor", "must be positive");
    }

    void check(const SolidProblem<dim> &problem, const MeshScene<dim> &scene) override
    {
      if (end_time == 0.)
        end_time = scene.default_end_time();
      require(end_time > 0., base + "End time", "must be positive (this scene has no default)");
      // Stiffness-proportional damping lowers the stability limit of the highest mode
      // (omega_max = 2 / dt_c, damping ratio xi = beta omega_max / 2).
      const double xi   = beta / problem.critical_time_step();
      const double crit = problem.critical_time_step() * (std::sqrt(1. + xi * xi) - xi);
      critical          = crit;
      dt                = requested_dt > 0. ? requested_dt : safety * crit;
      if (dt > crit && !force)
        {
          char msg[256];
          std::snprintf(msg, sizeof(msg),
                        "time step %.4g s exceeds the critical step %.4g s of this mesh "
                        "(ratio %.3f); set 'Force time step = true' to run it anyway",
                        dt, crit, dt / crit);
          throw InputError(base + (requested_dt > 0. ? "Time step" : "Safety factor"), msg);
        }
      const double n = std::ceil(end_time / dt - 1e-9);
      require(n <= max_steps, base + "Maximum steps",
              "the run needs " + std::to_string(static_cast<long>(n)) + " steps");
      n_steps = static_cast<unsigned long>(n);
      dt      = end_time / n_steps; // land exactly on the end time
      if (dt > crit && !force)
        dt = end_time / (++n_steps);
    }

    void run(SolidProblem<dim> &P, const MeshScene<dim> &scene, const OutputOptions &output,
             Json &summary) override;

  private:
    const std::string base = "Time integrator/Explicit central difference/";
    double            end_time = 0, requested_dt = 0, safety = 0.9, alpha = 0, beta = 0,
                      error_limit = 0.5, critical = 0;
    bool              force = false;
    long              max_steps = 0;
    double            residual_stop = 0, residual_stop_time = 0; // dynamic relaxation
    double            dt        = 0;
    unsigned long     n_steps   = 0;
    static constexpr unsigned long startup_steps = 10;
  };

  template <int dim>
  void ExplicitCentralDifference<dim>::run(SolidProblem<dim> &P, const MeshScene<dim> &scene,
                                           const OutputOptions &output, Json &summary)
  {
    MPI_Comm           comm = P.comm;
    ConditionalOStream pout(std::cout, !output.quiet && Utilities::MPI::this_mpi_process(comm) == 0);
    TimerOutput       &timer = P.timer;

    VectorType u(P.owned_dofs, comm), u_prev(P.owned_dofs, comm), v(P.owned_dofs, comm),
      v_new(P.owned_dofs, comm), f_int(P.owned_dofs, comm), f_ext(P.owned_dofs, comm),
      r(P.owned_dofs, comm), F_prev(P.owned_dofs, comm), v_mid(P.owned_dofs, comm),
      f_beta(P.owned_dofs, comm);
    VectorType u_g(P.owned_dofs, P.relevant_dofs, comm), u_old_g(P.owned_dofs, P.relevant_dofs, comm),
      v_g(P.owned_dofs, P.relevant_dofs, comm);
    const unsigned int n_local = u.locally_owned_size();
    const double      *m       = P.lumped_mass.begin();

    P.interpolate_nodal([&](const Point<dim> &x) { return scene.initial_velocity(x); }, v);

    // History columns.
    std::vector<std::string> columns = {"time", "step", "kinetic", "internal", "dissipated",
                                        "external", "damping", "hourglass", "energy_error"};
    const auto reaction_cols = P.reaction_columns();
    const auto probe_cols    = P.probe_columns();
    columns.insert(columns.end(), reaction_cols.begin(), reaction_cols.end());
    columns.insert(columns.end(), probe_cols.begin(), probe_cols.end());
    columns.push_back("eroded_cells");
    HistoryWriter history(output.directory + "/history.csv", columns, comm);

    ForceTotals totals;
    {
      TimerOutput::Scope s(timer, "internal force");
      u_g     = u;
      u_old_g = u;
      totals  = P.internal_force(u_g, u_old_g, f_int, 0., dt);
      P.commit_state();
    }
    unsigned long qp_updates = totals.qp_updates;

    double W_ext = 0, W_damp = 0, E0 = 0, max_error = 0, error = 0, max_scale = 0;
    double K = 0, W_int = 0, W_diss = 0, W_hg = 0;
    {
      double k0 = 0;
      for (unsigned int i = 0; i < n_local; ++i)
        k0 += 0.5 * m[i] * v.begin()[i] * v.begin()[i];
      E0 = Utilities::MPI::sum(k0, comm) + Utilities::MPI::sum(totals.stored_energy, comm);
    }
    unsigned int next_frame = 0;
    const auto   wall_start = std::chrono::steady_clock::now();
    auto         last_progress = wall_start;
    const auto   constraints   = P.constraints();

    for (unsigned long n = 0;; ++n)
      {
        const double t = n * dt;
        {
          TimerOutput::Scope s(timer, "update");
          P.external_force(t, f_ext);
          if (beta > 0.)
            {
              v_g = v;
              P.elastic_force(v_g, f_beta);
              f_beta *= beta;
            }
          const double *fb = f_beta.begin();
          double       *vo = v.begin(), *vn = v_new.begin(), *rr = r.begin(), *Fp = F_prev.begin();
          const double *fi = f_int.begin(), *fe = f_ext.begin(), *uu = u.begin(), *up = u_prev.begin();
          double        dW_ext = 0, dW_damp = 0, k = 0;
          for (unsigned int i = 0; i < n_local; ++i)
            {
              const double damping = alpha * m[i] * vo[i] + fb[i];
              const double force   = fe[i] - fi[i] - damping;
              vn[i]                = vo[i] + dt * force / m[i];
              rr[i]                = 0.;
              dW_damp += (uu[i] - up[i]) * damping;
            }
          const double t_half = t + 0.5 * dt;
          for (const auto &c : constraints)
            {
              const unsigned int i  = c.local;
              const auto        &bc = P.boundary_conditions[c.bc];
              switch (c.kind)
                {
                  case SolidProblem<dim>::DofKind::zero: vn[i] = 0.; break;
                  case SolidProblem<dim>::DofKind::velocity: vn[i] = c.value * bc.ramp(t_half); break;
                  case SolidProblem<dim>::DofKind::displacement:
                    vn[i] = (c.value * bc.ramp(t + dt) - uu[i]) / dt;
                    break;
                  default: break;
                }
              // Reaction: the force the support adds so that M a = f + r.
              rr[i] = m[i] * (vn[i] - vo[i]) / dt - (fe[i] - fi[i] - alpha * m[i] * vo[i] - fb[i]);
            }
          // External work over [t_{n-1}, t_n] by the trapezoidal rule with F = f_ext + r.
          for (unsigned int i = 0; i < n_local; ++i)
            {
              const double F = fe[i] + rr[i];
              dW_ext += 0.5 * (uu[i] - up[i]) * (Fp[i] + F);
              Fp[i] = F;
              const double vm = 0.5 * (vo[i] + vn[i]);
              k += 0.5 * m[i] * vm * vm;
            }
          double sums[7] = {dW_ext, dW_damp, k, totals.stored_energy, totals.dissipated_energy,
                            totals.hourglass_energy, 0.};
          MPI_Allreduce(MPI_IN_PLACE, sums, 6, MPI_DOUBLE, MPI_SUM, comm);
          W_ext += sums[0];
          W_damp += n > 0 ? sums[1] : 0.;
          K      = sums[2];
          W_int  = sums[3]; // stored (recoverable) energy, hourglass springs included
          W_diss = sums[4];
          W_hg   = sums[5];
          const double supplied = W_ext + E0;
          const double present  = K + W_int + W_diss + W_damp;
          max_scale             = std::max({max_scale, std::abs(supplied), present});
          error                 = max_scale > 0 ? std::abs(supplied - present) / max_scale : 0.;
          if (!std::isfinite(error) || !std::isfinite(present))
            error = std::numeric_limits<double>::infinity();
          // The first steps carry the start-up mismatch of the half-step velocities (v_{-1/2}
          // is the initial velocity, not v(-dt/2)), which is large relative to the tiny
          // energies then; an unstable mode grows by > 2x per step, so skipping them delays
          // detection by a few steps only.
          if (n < startup_steps)
            error = 0.;
          max_error = std::max(max_error, error);
        }

        bool last = (n == n_steps);
        // Dynamic relaxation stop: out-of-balance force on the free dofs (f_ext - f_int -
        // damping at t_n) relative to the reactions and external forces.
        double relax_residual = -1;
        if (residual_stop > 0. && t >= residual_stop_time && n % output.history_interval == 0)
          {
            std::vector<bool> fixed(n_local, false);
            for (const auto &c : constraints)
              fixed[c.local] = true;
            const double *fi = f_int.begin(), *fe = f_ext.begin(), *rr = r.begin(), *vo = v.begin();
            double        sums[3] = {0, 0, 0};
            for (unsigned int i = 0; i < n_local; ++i)
              if (fixed[i])
                sums[1] += rr[i] * rr[i];
              else
                {
                  const double res = fe[i] - fi[i] - alpha * m[i] * vo[i];
                  sums[0] += res * res;
                  sums[2] += fe[i] * fe[i];
                }
            MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_DOUBLE, MPI_SUM, comm);
            relax_residual = std::sqrt(sums[0]) / std::max(std::sqrt(std::max(sums[1], sums[2])), 1e-300);
            if (relax_residual <= residual_stop && !last)
              {
                last    = true;
                n_steps = n;
                summary.set("stopped_on_residual", true);
                summary.set("relaxation_residual", relax_residual);
                summary.set("relaxation_stop_time", t);
              }
          }
        if (error > error_limit)
          {
            char msg[320];
            std::snprintf(msg, sizeof(msg),
                          "energy-balance error %.3g exceeds the limit %.3g at step %lu "
                          "(t = %.6g s): the solution is growing (time step %.4g s = %.3f x the "
                          "critical %.4g s) or has become non-finite",
                          error, error_limit, n, t, dt, dt / critical, critical);
            summary.set("steps", n);
            summary.set("energy_balance_error_max", max_error);
            throw NumericalFailure(msg, n, t);
          }

        if (n % output.history_interval == 0 || last)
          {
            TimerOutput::Scope s(timer, "history");
            std::vector<double> row = {t, double(n), K, W_int, W_diss, W_ext, W_damp, W_hg, error};
            const auto          rv  = P.reaction_values(r);
            row.insert(row.end(), rv.begin(), rv.end());
            // Probe velocities at t_n: the average of the two half steps.
            v_mid = v;
            v_mid.add(1., v_new);
            v_mid *= 0.5;
            const auto pv = P.probe_values(u, v_mid);
            row.insert(row.end(), pv.begin(), pv.end());
            row.push_back(double(P.n_eroded_cells()));
            history.write(row);
            scene.monitor(P, t); // the state of step n is committed
          }
        if (output.vtu_frames > 0 && !P.writers.empty() && (t >= next_frame * end_time / output.vtu_frames - 0.5 * dt || last))
          {
            v_mid = v;
            v_mid.add(1., v_new);
            v_mid *= 0.5;
            u_g = u;
            v_g = v_mid;
            for (auto &w : P.writers)
              w->write(P, output.directory, next_frame, t, u_g, v_g);
            ++next_frame;
          }
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() > output.progress_interval || last)
          {
            last_progress     = now;
            const double wall = std::chrono::duration<double>(now - wall_start).count();
            const double done = double(n) / n_steps;
            char         line[256];
            std::snprintf(line, sizeof(line),
                          "step %8lu  t = %.5e s  %5.1f %%  ETA %7.1f s  energy error %.2e", n, t,
                          100. * done, done > 0 ? wall * (1. - done) / done : 0., error);
            pout << line << std::endl;
          }
        if (last)
          break;

        {
          TimerOutput::Scope s(timer, "update");
          u_prev = u;
          v      = v_new;
          u.add(dt, v);
        }
        {
          TimerOutput::Scope s(timer, "internal force");
          u_old_g = u_prev;
          u_g     = u;
          totals  = P.internal_force(u_g, u_old_g, f_int, t + dt, dt);
          P.commit_state();
          qp_updates += totals.qp_updates;
        }
      }

    const double force_time = timer.get_summary_data(TimerOutput::total_wall_time).at("internal force");
    const unsigned long qp_global = Utilities::MPI::sum(qp_updates, comm);
    summary.set("integrator", "explicit central difference");
    summary.set("steps", n_steps);
    summary.set("time_step", dt);
    summary.set("time_step_critical_damped", critical);
    summary.set("end_time", end_time);
    summary.set("energy_balance_error", error);
    summary.set("energy_balance_error_max", max_error);
    summary.set("qp_updates", qp_global);
    summary.set("eroded_cells", P.n_eroded_cells());
    summary.set("qp_updates_per_s", force_time > 0 ? qp_global / force_time : 0.);
    Json &energy = summary.object("energy");
    energy.set("kinetic", K);
    energy.set("internal", W_int);
    energy.set("dissipated", W_diss);
    energy.set("external", W_ext);
    energy.set("damping", W_damp);
    energy.set("hourglass", W_hg);
    energy.set("initial", E0);
  }
} // namespace fracas

FRACAS_REGISTER_TIME_INTEGRATOR(fracas::ExplicitCentralDifference, "explicit central difference",
                                "Explicit central-difference dynamics with lumped mass; stable "
                                "step L_e / c_d (minimum over the cells) times a safety factor.")
