// Quasi-static Newton-Raphson integrator (issue 5): equilibrium f_int(u) = f_ext(t) at a
// sequence of load levels t (a pseudo time in [0, End time]) under displacement control.
//
// Load. A prescribed displacement of the "Boundary conditions" section is applied as
// value * ramp(t) when its Ramp time is set, else as value * t / End time (linear in the pseudo
// time); a prescribed velocity as value * integral of its ramp (t is then a real time); fixed
// and symmetry components stay zero; tractions are f_ext(t) as in the explicit integrator.
// Hinged plates (Boundary conditions/Hinged plate) are linear multi-point constraints: the
// slaves of a plate are set from its master and the ramped mean (as a prescribed displacement;
// under opening control at the load factor), the increment obeys du_j = s_j du_m, and the
// residual of the master collects the slaves' (the plate's moment).
//
// Step. From the converged state (u_n, the points' committed state): the staggered nonlocal
// pre-pass runs once (neighbours' values of the last converged step, seed eq. 4.44); the
// predictor sets the prescribed values at t_{n+1} and (optionally) extrapolates the free dofs
// linearly from the last two converged steps; Newton iterates
//   K(u^k) du = f_ext - f_int(u^k)   (du = 0 on constrained dofs),  u^{k+1} = u^k + s du
// with the material's tangent (Material model/.../Tangent: secant or consistent), s from a
// backtracking line search on the residual norm, until
//   |r|_free <= Residual tolerance * max(|f_int|_constrained, |f_ext|) + Absolute tolerance.
// Every iterate re-evaluates the points from their committed state (path independent within
// the step). With corotational kinematics (Finite elements/Kinematics = corotational) the
// mid-step strain increment is taken between the last converged u_n and the iterate u^k, so
// each iterate redoes the whole Box 2.1 update of the step from the committed state. A step that does not converge (iteration limit, non-finite residual, a material
// failure, a linear solver failure) is cut back (halved) and retried; fast steps grow the step
// again. Below the Minimum step the run stops with NumericalFailure (exit 3) after writing the
// last converged state (history row and VTU frame).
//
// Linear solvers (QuasiStaticLinearSolver): direct (Amesos KLU or MUMPS, or CHOLMOD), optionally
// reusing old factors as a GMRES preconditioner, or CG / GMRES preconditioned with ML algebraic
// multigrid (elasticity near-null space from the constant modes); iterations per solve are counted
// in history.csv and summary.json. A factorization (or AMG hierarchy) serves every solve until the
// matrix is assembled again.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/fe/staggered_nonlocal.h>
#include <fracas/integrator/cholmod_direct.h>
#include <fracas/integrator/interface.h>
#include <fracas/integrator/quasi_static_linear_solver.h>
#include <fracas/material/corotational.h>
#include <fracas/output/history_writer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  class QuasiStaticNewton : public TimeIntegrator<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("End time", "1", Patterns::Double(0.),
                        "End of the pseudo time t; prescribed displacements without a Ramp time "
                        "reach their value at t = End time. 0: the scene's default end time.");
      prm.declare_entry("Initial step", "0.02", Patterns::Double(0.),
                        "First load step as a fraction of the End time.");
      prm.declare_entry("Maximum step", "0.05", Patterns::Double(0.),
                        "Largest load step as a fraction of the End time.");
      prm.declare_entry("Minimum step", "1e-5", Patterns::Double(0.),
                        "Cut-backs below this fraction of the End time stop the run (exit 3).");
      prm.declare_entry("Maximum iterations", "25", Patterns::Integer(1),
                        "Newton iterations per load step before it is cut back.");
      prm.declare_entry("Growth iterations", "6", Patterns::Integer(0),
                        "A step converged in at most this many iterations lets the next step "
                        "grow by the factor 1.5 (up to the Maximum step).");
      prm.declare_entry("Residual tolerance", "1e-6", Patterns::Double(0.),
                        "Relative residual norm on the free dofs, relative to the largest of the "
                        "reaction-force and external-force norms of this iterate and of all "
                        "converged steps (so that a fully cracked, unloaded structure keeps the "
                        "force scale of its peak).");
      prm.declare_entry("Absolute tolerance", "1e-10", Patterns::Double(0.),
                        "Absolute residual norm (N, per unit thickness in 2D) always accepted.");
      prm.declare_entry("Line search steps", "0", Patterns::Integer(0, 30),
                        "Backtracking halvings of the Newton step while the residual norm does "
                        "not decrease sufficiently (Armijo on |r|); 0: full Newton steps. Off by "
                        "default: at the kinks of a damage law (onset, loading/unloading) the "
                        "full step often raises |r| once and then converges, while backtracking "
                        "stalls (measured on the crack-band bar).");
      prm.declare_entry("Extrapolate predictor", "true", Patterns::Bool(),
                        "Start each step from the linear extrapolation of the last two converged "
                        "displacements (else from the last one).");
      QuasiStaticLinearSolver::Parameters::declare(prm);
      prm.declare_entry("Eroded cell stiffness", "1e-6", Patterns::Double(0., 1.),
                        "Eroded cells add this fraction of their undamaged stiffness to the "
                        "tangent only (no force), so that the system stays regular.");
      prm.declare_entry("Verbose", "false", Patterns::Bool(),
                        "Print the residual norm of every Newton iteration.");
      prm.declare_entry("Maximum steps", "100000", Patterns::Integer(1),
                        "Stop with exit 3 after this many load-step attempts.");
      prm.declare_entry("IMPL-EX error tolerance", "0", Patterns::Double(0.),
                        "Adaptive load steps on the IMPL-EX error (Oliver, Huespe & Cante 2008): "
                        "after a converged step, e = the largest difference over all points and "
                        "damage directions between the implicitly updated damage and the "
                        "extrapolated damage the stress of the step used (state variables "
                        "'damage I..III' and 'implex stress damage I..III', Stress integration = "
                        "impl-ex). A step with e > this tolerance is rejected and retried with "
                        "h * max(0.1, 0.7 tol / e) (never below the Minimum step, where it is "
                        "accepted and counted as forced); an accepted one sets the next step to "
                        "h * min(1.5, 0.7 tol / e), within [Minimum step, Maximum step]. 0 (the default): off, "
                        "steps grow by the iteration count as without IMPL-EX.");
      prm.declare_entry("Nonlocal iterations", "0", Patterns::Integer(0, 1000),
                        "Staggered nonlocal operator (not in the seed): 0 (the default, seed eq. "
                        "4.44) evaluates the neighbours' share once per load step from the last "
                        "converged values. N > 0: after the step has converged with it, the share "
                        "is recomputed from the neighbours' values of the step itself and the step "
                        "re-solved, up to N more passes, until the share changes by less than "
                        "'Nonlocal tolerance' (relative to its largest value): the converged "
                        "(non-staggered) nonlocal model at this step. With IMPL-EX the stress of a "
                        "step does not depend on the share (it uses the extrapolated damage), so a "
                        "pass only re-evaluates the points (no linear solve). N > 0 needs a "
                        "nonlocal material.");
      prm.declare_entry("Nonlocal tolerance", "1e-4", Patterns::Double(0.),
                        "Nonlocal iterations > 0: the passes stop when max |share change| / "
                        "max |share| over all points is at most this.");
      prm.declare_entry("Control", "prescribed displacement",
                        Patterns::Selection("prescribed displacement|opening"),
                        "prescribed displacement: the pseudo time drives the prescribed "
                        "displacements (value * t / End time). opening (indirect displacement "
                        "control, for snap-backs; needs Stress integration = impl-ex): the pseudo "
                        "time drives the opening u_c(b) - u_c(a) of two probes of the scene "
                        "('Opening probes', component 'Opening component') to Opening end * t / "
                        "End time, and the load factor lambda of the prescribed displacements "
                        "(value * lambda) is the unknown of the step. With IMPL-EX a step is linear "
                        "in (u, lambda), so two solves with the same tangent give the equilibrium "
                        "at two load factors and lambda follows exactly from the opening (the "
                        "bordered update without iteration); lambda may fall (snap-back). The run "
                        "ends when lambda reaches 1 (the prescribed values, that step clipped to "
                        "lambda = 1) or the opening reaches Opening end.");
      prm.declare_entry("Opening probes", "", Patterns::Anything(),
                        "Control = opening: the two probe names 'a, b' (scene probes).");
      prm.declare_entry("Opening component", "x", Patterns::Selection("x|y|z"),
                        "Control = opening: the displacement component of the opening.");
      prm.declare_entry("Opening end", "0", Patterns::Double(0.),
                        "Control = opening: the opening (m) at t = End time.");
    }

    void parse_parameters(ParameterHandler &prm) override
    {
      end_time        = prm.get_double("End time");
      initial_step    = prm.get_double("Initial step");
      max_step        = prm.get_double("Maximum step");
      min_step        = prm.get_double("Minimum step");
      max_iterations  = prm.get_integer("Maximum iterations");
      growth_iters    = prm.get_integer("Growth iterations");
      rtol            = prm.get_double("Residual tolerance");
      atol            = prm.get_double("Absolute tolerance");
      line_search     = prm.get_integer("Line search steps");
      extrapolate     = prm.get_bool("Extrapolate predictor");
      linear_prm.parse(prm, base);
      eroded_stiffness = prm.get_double("Eroded cell stiffness");
      max_attempts    = prm.get_integer("Maximum steps");
      verbose         = prm.get_bool("Verbose");
      implex_tol      = prm.get_double("IMPL-EX error tolerance");
      nonlocal_iterations = prm.get_integer("Nonlocal iterations");
      nonlocal_tol        = prm.get_double("Nonlocal tolerance");
      opening_control = prm.get("Control") == "opening";
      opening_probes  = Utilities::split_string_list(prm.get("Opening probes"));
      opening_comp    = prm.get("Opening component");
      opening_end     = prm.get_double("Opening end");
      if (opening_control)
        {
          require(opening_probes.size() == 2, base + "Opening probes",
                  "Control = opening needs two probe names 'a, b'");
          require(opening_end > 0., base + "Opening end", "Control = opening needs a positive end opening");
        }
      require(initial_step > 0. && initial_step <= 1., base + "Initial step", "must be in (0, 1]");
      require(max_step >= initial_step && max_step <= 1., base + "Maximum step",
              "must be in [Initial step, 1]");
      require(min_step > 0. && min_step <= initial_step, base + "Minimum step",
              "must be in (0, Initial step]");
      require(rtol > 0. || atol > 0., base + "Residual tolerance",
              "a positive relative or absolute tolerance is needed");
    }

    void check(const SolidProblem<dim> &P, const MeshScene<dim> &scene) override
    {
      if (end_time == 0.)
        end_time = scene.default_end_time();
      require(end_time > 0., base + "End time", "must be positive (this scene has no default)");
      // Finite strain (issue 6): SolidProblem::assemble_implicit assembles the corotational
      // residual (current configuration) and its consistent tangent (material part + geometric
      // stiffness) from corotational_stress_derivative(), which linearizes the corotational
      // decorator's Box 2.1 update; another finite-strain material would need its own.
      if (P.material->finite_strain() && !dynamic_cast<const Corotational<dim> *>(P.material.get()))
        throw InputError("Material model/Model name",
                         "the quasi-static newton integrator linearizes only the 'corotational' "
                         "finite-strain material");
      if (nonlocal_iterations > 0 && !P.nonlocal)
        throw InputError(base + "Nonlocal iterations",
                         "iterates the staggered nonlocal share, but the material has no nonlocal "
                         "operator (Material model/Orthotropic damage/Regularization = staggered "
                         "nonlocal); set 0");
      // The IMPL-EX error control reads the implicit and the extrapolated damage by name.
      implex_index.clear();
      if (implex_tol > 0. || opening_control)
        {
          const auto names = P.material->state_variable_names();
          for (const char *d : {"I", "II", "III"})
            {
              const auto find = [&](const std::string &n) -> int {
                for (unsigned int k = 0; k < names.size(); ++k)
                  if (names[k] == n)
                    return int(k);
                return -1;
              };
              const int a = find(std::string("damage ") + d),
                        b = find(std::string("implex stress damage ") + d);
              if (a < 0 || b < 0)
                throw InputError(base + (implex_tol > 0. ? "IMPL-EX error tolerance" : "Control"),
                                 "needs a material with IMPL-EX stress integration (state "
                                 "variables 'damage I..III' and 'implex stress damage I..III'; "
                                 "Material model/Orthotropic damage/Stress integration = impl-ex), "
                                 "or 0 to switch the control off");
              implex_index.emplace_back(a, b);
            }
        }
      opening_index.clear();
      if (opening_control)
        {
          const auto cols = P.probe_columns();
          for (const auto &name : opening_probes)
            {
              const auto it = std::find(cols.begin(), cols.end(), name + "_u" + opening_comp);
              if (it == cols.end())
                throw InputError(base + "Opening probes",
                                 "'" + name + "' (component " + opening_comp +
                                   ") is not a probe of this scene");
              opening_index.push_back(it - cols.begin());
            }
        }
    }

    void run(SolidProblem<dim> &P, const MeshScene<dim> &scene, const OutputOptions &output,
             Json &summary) override;

  private:
    const std::string base = "Time integrator/Quasi-static newton/";
    double            end_time = 1, initial_step = 0.02, max_step = 0.05, min_step = 1e-5,
                      rtol = 1e-6, atol = 1e-10, eroded_stiffness = 1e-6;
    double            implex_tol = 0.; // 0: no IMPL-EX error control
    unsigned int      nonlocal_iterations = 0; // 0: the seed's staggered operator
    double            nonlocal_tol        = 1e-4;
    bool              opening_control = false;
    std::vector<std::string> opening_probes;
    std::string       opening_comp = "x";
    double            opening_end  = 0.;
    std::vector<std::size_t> opening_index; // probe_values() entries of u_c(a), u_c(b)
    std::vector<std::pair<int, int>> implex_index; // (implicit, extrapolated) damage per direction
    unsigned int      max_iterations = 25, growth_iters = 6, line_search = 6;
    long              max_attempts = 100000;
    bool              extrapolate  = true, verbose = false;
    QuasiStaticLinearSolver::Parameters linear_prm; // Linear solver, Direct solver package, ...
  };

  namespace
  {
    /** The prescribed value of a constrained dof at pseudo time t (see the file comment). */
    template <int dim>
    double prescribed(const typename SolidProblem<dim>::Constraint &c, const BoundaryCondition &bc,
                      const double t, const double end_time)
    {
      using K = typename SolidProblem<dim>::DofKind;
      switch (c.kind)
        {
          case K::displacement:
            return c.value * (bc.ramp_time > 0. ? bc.ramp(t) : t / end_time);
          case K::velocity: return c.value * bc.ramp_integral(t);
          default: return 0.;
        }
    }

    struct StepFailure
    {
      std::string why;
    };
  } // namespace

  template <int dim>
  void QuasiStaticNewton<dim>::run(SolidProblem<dim> &P, const MeshScene<dim> &,
                                   const OutputOptions &output, Json &summary)
  {
    MPI_Comm           comm = P.comm;
    ConditionalOStream pout(std::cout, !output.quiet && Utilities::MPI::this_mpi_process(comm) == 0);
    TimerOutput       &timer = P.timer;

    TrilinosWrappers::SparseMatrix K;
    {
      TimerOutput::Scope s(timer, "setup tangent");
      P.setup_tangent(K);
    }
    const auto constraints = P.constraints();

    VectorType u(P.owned_dofs, comm), u_conv(P.owned_dofs, comm), u_prev(P.owned_dofs, comm),
      du(P.owned_dofs, comm), f_int(P.owned_dofs, comm), f_ext(P.owned_dofs, comm),
      r(P.owned_dofs, comm), f_conv(P.owned_dofs, comm), zero(P.owned_dofs, comm),
      u_trial(P.owned_dofs, comm), u_A(P.owned_dofs, comm), u_B(P.owned_dofs, comm);
    VectorType u_g(P.owned_dofs, P.relevant_dofs, comm), u_old_g(P.owned_dofs, P.relevant_dofs, comm),
      zero_g(P.owned_dofs, P.relevant_dofs, comm);

    // Near-null space for ML: the constant modes of each displacement component.
    std::vector<std::vector<bool>> constant_modes;
    DoFTools::extract_constant_modes(P.dof_handler, ComponentMask(dim, true), constant_modes);

    std::vector<std::string> columns = {"time",        "step",      "load_factor", "newton_iterations",
                                        "linear_iterations", "residual", "internal", "dissipated",
                                        "external", "energy_error", "cutbacks"};
    const auto reaction_cols = P.reaction_columns();
    const auto probe_cols    = P.probe_columns();
    columns.insert(columns.end(), reaction_cols.begin(), reaction_cols.end());
    columns.insert(columns.end(), probe_cols.begin(), probe_cols.end());
    columns.push_back("eroded_cells");
    const auto hinge_cols = P.hinged_plate_columns(); // rotation and moment per hinged plate
    columns.insert(columns.end(), hinge_cols.begin(), hinge_cols.end());
    HistoryWriter history(output.directory + "/history.csv", columns, comm);

    // Residual r = f_ext - f_int with the constrained entries zeroed; returns |r| and the
    // reference force max(|f_int|_constrained, |f_ext|).
    const auto residual = [&](double &reference) {
      r = f_ext;
      r -= f_int;
      double  rc = 0;
      double *rp = r.begin();
      for (const auto &c : constraints)
        {
          rc += f_int.begin()[c.local] * f_int.begin()[c.local];
          rp[c.local] = 0.;
        }
      rc = Utilities::MPI::sum(rc, comm);
      // Hinged plates: the plate forces are reactions too; the slaves' residual goes to the
      // master (r_m + sum_j s_j r_j: the plate's moment), the slaves' entries are zeroed.
      if (!P.hinged_plates.empty())
        {
          rc += P.hinged_plate_force_squares(f_int);
          P.condense_hinged_plates(r);
        }
      reference = std::max(std::sqrt(rc), f_ext.l2_norm());
      return r.l2_norm();
    };
    // The factorization (direct) or the AMG hierarchy (Krylov) of K is kept until K is assembled
    // again (QuasiStaticLinearSolver::matrix_changed).
    QuasiStaticLinearSolver linear(linear_prm, constant_modes);
    bool stop_now = false; // a failure no smaller step can mend (CholmodDirect::Unsuitable)
    const auto evaluate = [&](const VectorType &x, const double t, const double dt, const bool matrix) {
      TimerOutput::Scope s(timer, matrix ? "assemble tangent" : "residual");
      if (matrix)
        linear.matrix_changed();
      u_g = x;
      return P.assemble_implicit(u_g, u_old_g, f_int, matrix ? &K : nullptr, t, dt, eroded_stiffness);
    };

    // Opening control: constrained dofs at load factor lambda, and the opening of the probes.
    double lambda_conv = 0., lambda_step = 0.;
    if (opening_control)
      for (const auto &c : constraints)
        if (c.kind == SolidProblem<dim>::DofKind::velocity)
          throw InputError(base + "Control", "opening control scales prescribed displacements, "
                                             "not prescribed velocities");
    const auto set_constrained = [&](VectorType &x, const double lambda) {
      double *xp = x.begin();
      for (const auto &c : constraints)
        xp[c.local] = c.kind == SolidProblem<dim>::DofKind::displacement ? c.value * lambda : 0.;
      P.apply_hinged_plates(x, [&](const BoundaryCondition &) { return lambda; });
      x.compress(VectorOperation::insert);
    };
    const auto opening = [&](const VectorType &x) {
      const auto v = P.probe_values(x, zero);
      return v[opening_index[1]] - v[opening_index[0]];
    };

    unsigned long linear_total = 0, newton_total = 0, solves = 0, cutbacks_total = 0,
                  qp_updates = 0, n_steps = 0, attempts = 0, nonlocal_passes = 0,
                  nonlocal_extra_passes = 0, nonlocal_unconverged_steps = 0;
    double        nonlocal_change_max = 0.; // the largest final share change of a step
    unsigned int  max_iters_step = 0;
    unsigned long implex_rejections = 0, implex_forced = 0;
    double        max_implex_error  = 0.;
    const auto    solve = [&]() -> unsigned int {
      TimerOutput::Scope s(timer, "linear solve");
      return linear.solve(K, du, r, P.implicit_constraints);
    };
    // The run's counters in summary.json, also where it stops with exit 3.
    const auto set_counters = [&]() {
      summary.set("integrator", "quasi-static newton");
      summary.set("steps", n_steps);
      summary.set("newton_iterations", newton_total);
      summary.set("linear_iterations", linear_total);
      summary.set("linear_solves", solves);
      summary.set("linear_factorizations", linear.factorizations());
      summary.set("cutbacks", cutbacks_total);
    };

    // Initial state: zero displacement, committed; history row 0.
    double W_ext = 0, energy_error = 0, max_energy_error = 0;
    ForceTotals totals;
    {
      u_old_g = u;
      P.external_force(0., f_ext);
      totals = evaluate(u, 0., 0., false);
      P.commit_state();
      f_conv = f_int;
    }
    unsigned int frame = 0;
    const auto   write_row = [&](const double t, const unsigned int iters, const unsigned int lin,
                               const double res, const unsigned int cuts) {
      TimerOutput::Scope  s(timer, "history");
      const double        E  = Utilities::MPI::sum(totals.stored_energy, comm);
      const double        D  = Utilities::MPI::sum(totals.dissipated_energy, comm);
      const double        sc = std::max({std::abs(W_ext), E + D, 1e-300});
      energy_error           = std::abs(W_ext - E - D) / sc;
      if (t > 0 && W_ext > 0)
        max_energy_error = std::max(max_energy_error, energy_error);
      std::vector<double> row = {t, double(n_steps), opening_control ? lambda_conv : t / end_time,
                                 double(iters), double(lin), res, E, D,
                                 W_ext, energy_error, double(cuts)};
      // Reactions: the support forces f_int - f_ext on the constrained dofs.
      VectorType rf(f_conv);
      rf -= f_ext;
      const auto rv = P.reaction_values(rf);
      row.insert(row.end(), rv.begin(), rv.end());
      const auto pv = P.probe_values(u_conv, zero);
      row.insert(row.end(), pv.begin(), pv.end());
      row.push_back(double(P.n_eroded_cells()));
      const auto hv = P.hinged_plate_values(u_conv, rf);
      row.insert(row.end(), hv.begin(), hv.end());
      history.write(row);
    };
    const auto write_frame = [&](const double t) {
      if (P.writers.empty())
        return;
      u_g = u_conv;
      for (auto &w : P.writers)
        w->write(P, output.directory, frame, t, u_g, zero_g);
      ++frame;
    };
    write_row(0., 0, 0, 0., 0);
    if (output.vtu_frames > 0)
      write_frame(0.);

    const auto wall_start    = std::chrono::steady_clock::now();
    auto       last_progress = wall_start;
    double     t             = 0.;
    double     ref_history   = 0.; // largest force scale of the converged steps
    double     dt            = initial_step * end_time;
    double     dt_prev       = 0.;
    unsigned int cuts_this_step = 0;
    double       next_frame_t   = output.vtu_frames > 0 ? end_time / output.vtu_frames : 2 * end_time;

    while (t < end_time * (1. - 1e-12))
      {
        if (++attempts > static_cast<unsigned long>(max_attempts))
          {
            set_counters();
            summary.set("end_time_reached", t);
            throw NumericalFailure("quasi-static newton: more than 'Maximum steps' load-step attempts",
                                   n_steps, t);
          }
        const double t_new = std::min(end_time, t + dt);
        const double h     = t_new - t;
        // Staggered nonlocal pre-pass: once per load step, from the converged neighbours.
        if (P.nonlocal)
          {
            TimerOutput::Scope s(timer, "nonlocal pre-pass");
            P.nonlocal->update();
            ++nonlocal_passes;
          }
        P.external_force(t_new, f_ext);
        // Predictor (opening control: the last converged state, constrained dofs at lambda_n).
        u = u_conv;
        if (extrapolate && dt_prev > 0. && !opening_control)
          u.add(h / dt_prev, u_conv, -h / dt_prev, u_prev);
        if (!opening_control)
          {
            double *up = u.begin();
            for (const auto &c : constraints)
              up[c.local] = prescribed<dim>(c, P.boundary_conditions[c.bc], t_new, end_time);
            // Hinged plates: slaves from the (predicted) master and the mean at t_new.
            P.apply_hinged_plates(u, [&](const BoundaryCondition &bc) {
              return bc.ramp_time > 0. ? bc.ramp(t_new) : t_new / end_time;
            });
          }
        u.compress(VectorOperation::insert);
        u_old_g = u_conv;

        unsigned int iters = 0, lin = 0;
        double       res = 0, ref = 0;
        bool         converged = false;
        std::string  why;
        unsigned int nl_pass   = 0;
        double       nl_change = 0.;
        lambda_step        = lambda_conv;
        bool lambda_final  = false;
        try
          {
            if (opening_control)
              {
                // Indirect displacement control (see 'Control'). With IMPL-EX the step is linear:
                // f_int(u) = K u with the secant K at the extrapolated damage of this step. Solve
                // 1: equilibrium u_A at lambda_n; solve 2 (same K): u_B at lambda_n + dl. The
                // equilibrium at lambda is u_A + (lambda - lambda_n) / dl (u_B - u_A), and lambda
                // follows from the target opening.
                totals = evaluate(u, t_new, h, true);
                qp_updates += totals.qp_updates;
                res = residual(ref);
                lin += solve();
                ++iters;
                ++solves;
                u_A = u;
                u_A.add(1., du);
                const double dl = 0.01;
                u_B = u_A;
                set_constrained(u_B, lambda_conv + dl);
                totals = evaluate(u_B, t_new, h, false);
                qp_updates += totals.qp_updates;
                res = residual(ref);
                lin += solve();
                ++solves;
                u_B.add(1., du);
                const double o_A = opening(u_A), o_B = opening(u_B), slope = (o_B - o_A) / dl;
                if (!(std::isfinite(slope) && slope > 0.))
                  throw StepFailure{"the opening does not grow with the load factor"};
                lambda_step = lambda_conv + (opening_end * t_new / end_time - o_A) / slope;
                if (!std::isfinite(lambda_step))
                  throw StepFailure{"non-finite load factor"};
                if (lambda_step >= 1.)
                  {
                    lambda_step  = 1.;
                    lambda_final = true;
                  }
                const double a = (lambda_step - lambda_conv) / dl;
                u = u_A;
                u.sadd(1. - a, a, u_B);
                set_constrained(u, lambda_step);
                totals = evaluate(u, t_new, h, false);
              }
            else
              totals = evaluate(u, t_new, h, true);
            qp_updates += totals.qp_updates;
            res = residual(ref);
            for (;;)
              {
                if (verbose)
                  pout << "    t = " << t_new << " iteration " << iters << " |r| = " << res
                       << " reference " << ref << std::endl;
                if (!std::isfinite(res))
                  throw StepFailure{"non-finite residual"};
                if (res <= rtol * std::max(ref, ref_history) + atol)
                  {
                    // Nonlocal iterations: the share from this step's own values, and again.
                    if (P.nonlocal && nl_pass < nonlocal_iterations)
                      {
                        {
                          TimerOutput::Scope s(timer, "nonlocal pre-pass");
                          nl_change = P.nonlocal->refresh();
                        }
                        ++nl_pass;
                        ++nonlocal_extra_passes;
                        if (nl_change > nonlocal_tol)
                          {
                            totals = evaluate(u, t_new, h, false);
                            qp_updates += totals.qp_updates;
                            res = residual(ref);
                            if (!(res <= rtol * std::max(ref, ref_history) + atol))
                              {
                                totals = evaluate(u, t_new, h, true);
                                qp_updates += totals.qp_updates;
                              }
                            continue;
                          }
                      }
                    converged = true;
                    break;
                  }
                if (iters >= max_iterations)
                  throw StepFailure{"no convergence in " + std::to_string(max_iterations) + " iterations"};
                lin += solve();
                ++iters;
                ++solves;
                // Backtracking line search on |r|: the full step is evaluated with the matrix
                // (usually accepted); shorter ones without it, and the accepted one again with it.
                double s = 1., best_s = 1., best = std::numeric_limits<double>::infinity(), rt = 0;
                bool   accepted = false;
                for (unsigned int ls = 0; ls <= line_search; ++ls, s *= 0.5)
                  {
                    u_trial = u;
                    u_trial.add(s, du);
                    totals = evaluate(u_trial, t_new, h, ls == 0);
                    qp_updates += totals.qp_updates;
                    double ref_trial = 0;
                    rt               = residual(ref_trial);
                    if (std::isfinite(rt) && rt < best)
                      {
                        best   = rt;
                        best_s = s;
                      }
                    if (line_search == 0 || (std::isfinite(rt) && rt <= (1. - 1e-4 * s) * res))
                      {
                        accepted = true;
                        break;
                      }
                  }
                if (!accepted)
                  {
                    if (!std::isfinite(best))
                      throw StepFailure{"non-finite residual in the line search"};
                    s = best_s; // no sufficient decrease: the best step tried
                  }
                if (!(accepted && s == 1.))
                  {
                    u_trial = u;
                    u_trial.add(s, du);
                    totals = evaluate(u_trial, t_new, h, true);
                    qp_updates += totals.qp_updates;
                  }
                u   = u_trial;
                res = residual(ref);
              }
          }
        catch (const StepFailure &e)
          {
            why = e.why;
          }
        catch (const NumericalFailure &e)
          {
            why = std::string("material: ") + e.what();
          }
        catch (const SolverControl::NoConvergence &e)
          {
            why = "linear solver did not converge";
          }
        catch (const CholmodDirect::Unsuitable &e)
          {
            // No cut-back makes the tangent symmetric positive definite: stop at once.
            why       = std::string("linear solver: ") + e.what();
            stop_now  = true;
          }
        catch (const std::exception &e)
          {
            // Amesos/ML report singular systems as ExcTrilinosError (a deal.II ExceptionBase).
            if (dynamic_cast<const InputError *>(&e))
              throw;
            why = std::string("linear solver: ") + e.what();
          }
        // All ranks agree on convergence (the residual norms are global; exceptions may not be).
        converged = Utilities::MPI::min(converged ? 1 : 0, comm) == 1;
        newton_total += iters;
        linear_total += lin;

        if (!converged)
          {
            ++cuts_this_step;
            ++cutbacks_total;
            dt *= 0.5;
            if (why.empty())
              why = "another rank failed";
            pout << "  step at t = " << t_new << " failed (" << why << ")";
            if (!stop_now)
              pout << "; cut back to " << dt / end_time;
            pout << std::endl;
            if (dt < min_step * end_time || stop_now)
              {
                // Restore the last converged state's point fields and write it.
                u_old_g = u_conv;
                totals  = evaluate(u_conv, t, 0., false);
                write_frame(t);
                set_counters();
                summary.set("end_time_reached", t);
                std::ostringstream m;
                m << "quasi-static newton: the load step from t = " << t;
                if (stop_now)
                  m << " cannot be solved (the tangent does not suit the linear solver; not retried "
                       "with a smaller step)";
                else
                  m << " cannot be converged with the minimum step " << min_step * end_time;
                m
                  << " (last reason: " << why << "); the last converged state (t = " << t
                  << ", load factor " << t / end_time << ") is written";
                throw NumericalFailure(m.str(), n_steps, t);
              }
            continue;
          }

        if (nonlocal_iterations > 0 && P.nonlocal)
          {
            if (nl_change > nonlocal_tol)
              ++nonlocal_unconverged_steps;
            nonlocal_change_max = std::max(nonlocal_change_max, nl_change);
          }

        // IMPL-EX error control: the largest |w - w~| of the step's trial state (collective).
        double implex_error = 0.;
        if (implex_tol > 0.)
          {
            // Eroded cells are not evaluated any more (their trial state is stale): skipped.
            P.for_each_cell([&](const Point<dim> &, double, const bool eroded,
                                const std::vector<QuadraturePointState<dim> *> &points) {
              if (!eroded)
                for (const auto *q : points)
                  for (const auto &ab : implex_index)
                    implex_error =
                      std::max(implex_error, std::abs(q->state[ab.first] - q->state[ab.second]));
            });
            implex_error     = Utilities::MPI::max(implex_error, comm);
            max_implex_error = std::max(max_implex_error, implex_error);
            if (implex_error > implex_tol)
              {
                if (h > min_step * end_time * (1. + 1e-9))
                  {
                    ++implex_rejections;
                    dt = std::max(min_step * end_time, h * std::max(0.1, 0.7 * implex_tol / implex_error));
                    if (verbose)
                      pout << "  step at t = " << t_new << " rejected: IMPL-EX error " << implex_error
                           << " > " << implex_tol << "; retried with " << dt / end_time << std::endl;
                    continue;
                  }
                ++implex_forced;
              }
          }

        // Converged: external work by the trapezoidal rule, commit.
        {
          VectorType dU(u);
          dU -= u_conv;
          W_ext += 0.5 * (f_int * dU + f_conv * dU);
        }
        P.commit_state();
        ref_history = std::max(ref_history, ref);
        ++n_steps;
        max_iters_step = std::max(max_iters_step, iters);
        u_prev  = u_conv;
        u_conv  = u;
        f_conv  = f_int;
        dt_prev = h;
        t       = t_new;
        lambda_conv = lambda_step;
        write_row(t, iters, lin, res, cuts_this_step);
        cuts_this_step = 0;
        if (lambda_final)
          t = end_time; // the prescribed displacements are reached: the run ends
        if (t >= next_frame_t * (1. - 1e-9) || t >= end_time * (1. - 1e-12))
          {
            write_frame(t);
            while (next_frame_t <= t * (1. + 1e-9))
              next_frame_t += end_time / std::max(1u, output.vtu_frames);
          }
        if (implex_tol > 0.)
          dt = std::max(min_step * end_time,
                        std::min(max_step * end_time,
                                 h * (implex_error > 0. ? std::min(1.5, 0.7 * implex_tol / implex_error) : 1.5)));
        else if (iters <= growth_iters)
          dt = std::min(max_step * end_time, 1.5 * dt);

        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() > output.progress_interval ||
            t >= end_time * (1. - 1e-12))
          {
            last_progress = now;
            char line[256];
            std::snprintf(line, sizeof(line),
                          "step %6lu  t = %.5e  %5.1f %%  newton %2u  linear %4u  |r| %.2e  wall %.1f s",
                          n_steps, t, 100. * t / end_time, iters, lin, res,
                          std::chrono::duration<double>(now - wall_start).count());
            pout << line << std::endl;
          }
      }

    // linear_factorizations: direct, numeric factorizations; Krylov, AMG set-ups. Fewer than
    // linear_solves where solves share a matrix (opening control: two per step).
    set_counters();
    linear.write_summary(summary);
    summary.set("newton_iterations_per_step", n_steps > 0 ? double(newton_total) / n_steps : 0.);
    summary.set("linear_iterations_per_solve", solves > 0 ? double(linear_total) / solves : 0.);
    summary.set("max_newton_iterations_in_a_step", max_iters_step);
    summary.set("nonlocal_pre_passes", nonlocal_passes);
    if (nonlocal_iterations > 0 && P.nonlocal)
      {
        summary.set("nonlocal_iterations", nonlocal_iterations);
        summary.set("nonlocal_tolerance", nonlocal_tol);
        summary.set("nonlocal_extra_passes", nonlocal_extra_passes);
        summary.set("nonlocal_extra_passes_per_step", n_steps > 0 ? double(nonlocal_extra_passes) / n_steps : 0.);
        summary.set("nonlocal_steps_not_converged", nonlocal_unconverged_steps);
        summary.set("nonlocal_final_change_max", nonlocal_change_max);
      }
    if (implex_tol > 0.)
      {
        summary.set("implex_error_tolerance", implex_tol);
        summary.set("implex_rejections", implex_rejections);
        summary.set("implex_forced_accepts", implex_forced);
        summary.set("implex_error_max", max_implex_error);
      }
    summary.set("end_time", end_time);
    if (opening_control)
      {
        summary.set("control", "opening");
        summary.set("load_factor_reached", lambda_conv);
        summary.set("opening_reached", opening(u_conv));
      }
    summary.set("qp_updates", Utilities::MPI::sum(qp_updates, comm));
    summary.set("eroded_cells", P.n_eroded_cells());
    summary.set("energy_balance_error", energy_error);
    summary.set("energy_balance_error_max", max_energy_error);
    summary.set("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    Json &energy = summary.object("energy");
    energy.set("internal", Utilities::MPI::sum(totals.stored_energy, comm));
    energy.set("dissipated", Utilities::MPI::sum(totals.dissipated_energy, comm));
    energy.set("external", W_ext);
    energy.set("hourglass", Utilities::MPI::sum(totals.hourglass_energy, comm));
  }
} // namespace fracas

FRACAS_REGISTER_TIME_INTEGRATOR(fracas::QuasiStaticNewton, "quasi-static newton",
                                "Quasi-static Newton-Raphson under displacement control with the "
                                "material's tangent, line search, adaptive load steps (cut back "
                                "and retry, exit 3 below the minimum step) and a direct (KLU) or "
                                "AMG-preconditioned CG/GMRES linear solver.")
