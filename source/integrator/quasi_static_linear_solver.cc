// The quasi-static integrator's linear solves (see the header).
#include <deal.II/lac/solver_gmres.h>

#include <fracas/core/input_error.h>
#include <fracas/integrator/quasi_static_linear_solver.h>

namespace fracas
{
  using namespace dealii;

  void QuasiStaticLinearSolver::Parameters::declare(ParameterHandler &prm)
  {
    prm.declare_entry("Linear solver", "direct", Patterns::Selection("direct|cg|gmres"),
                      "direct: Trilinos Amesos KLU; cg (symmetric tangents, e.g. secant) or "
                      "gmres: Krylov with ML algebraic multigrid.");
    prm.declare_entry("Direct solver package", "klu", Patterns::Selection("klu|mumps|cholmod"),
                      "Linear solver = direct: the Amesos package. klu (the default): KLU, "
                      "the matrix gathered on one rank; the factorization is the same on any "
                      "number of ranks. mumps: the multifrontal MUMPS (BLAS-3 fronts, "
                      "distributed over the ranks): the same solution to round-off; on the "
                      "four-point beam (9k and 35k dofs) no faster than KLU "
                      "(benchmarks/quasi_static_linear_solvers.sh). cholmod: SuiteSparse's "
                      "supernodal sparse Cholesky, the matrix gathered on one rank (so the "
                      "same factorization on any number of ranks), its ordering analysed once; "
                      "for symmetric positive definite tangents only (IMPL-EX's secant, the "
                      "secant Tangent, elastic problems): a tangent that is not symmetric or "
                      "not positive definite fails the step with a message naming the reason.");
    prm.declare_entry("Reuse factorization", "false", Patterns::Bool(),
                      "Linear solver = direct: when the tangent has been assembled again, first "
                      "solve with GMRES (right preconditioned, to the Linear tolerance) "
                      "preconditioned by the factorization of an earlier tangent, and factorize "
                      "the new one only when that takes more than 'Reuse iterations' (or took "
                      "more than half of them in the last solve). Between the load steps of a "
                      "damage run only the points near the crack change their stiffness, so the "
                      "old factors are nearly the inverse and a few triangular solves replace a "
                      "factorization. The solution is the direct one to the Linear tolerance, "
                      "not bit for bit (false, the default: a factorization per tangent).");
    prm.declare_entry("Reuse iterations", "20", Patterns::Integer(1, 500),
                      "Reuse factorization = true: the GMRES iteration limit with the old "
                      "factors before the tangent is factorized.");
    prm.declare_entry("Linear tolerance", "1e-10", Patterns::Double(0.),
                      "Krylov solvers, and the GMRES of Reuse factorization: relative "
                      "residual reduction.");
    prm.declare_entry("Maximum linear iterations", "2000", Patterns::Integer(1),
                      "Krylov solvers: iteration limit (a failure cuts the step back).");
  }

  void QuasiStaticLinearSolver::Parameters::parse(ParameterHandler &prm, const std::string &section)
  {
    solver_name    = prm.get("Linear solver");
    direct_package = prm.get("Direct solver package") == "mumps"   ? "Amesos_Mumps" :
                     prm.get("Direct solver package") == "cholmod" ? "cholmod" :
                                                                     "Amesos_Klu";
    linear_tol          = prm.get_double("Linear tolerance");
    max_linear          = prm.get_integer("Maximum linear iterations");
    reuse_factorization = prm.get_bool("Reuse factorization");
    reuse_iterations    = prm.get_integer("Reuse iterations");
    if (reuse_factorization)
      require(solver_name == "direct", section + "Reuse factorization",
              "reuses a direct factorization; needs Linear solver = direct");
  }

  QuasiStaticLinearSolver::QuasiStaticLinearSolver(const Parameters &prm,
                                                   const std::vector<std::vector<bool>> &constant_modes)
    : prm(prm)
    , constant_modes(constant_modes)
  {}

  void QuasiStaticLinearSolver::factor_solve(VectorType &x, const VectorType &b)
  {
    if (cholmod)
      cholmod->solve(x, b);
    else
      direct->solve(x, b);
  }

  unsigned int QuasiStaticLinearSolver::solve(const TrilinosWrappers::SparseMatrix &K, VectorType &du,
                                              const VectorType &r, const AffineConstraints<double> &constraints)
  {
    du = 0.;
    if (prm.solver_name == "direct")
      {
        // Reuse factorization: GMRES on the new tangent, preconditioned by the old factors.
        if (!factorization_current && prm.reuse_factorization && (direct || cholmod) && !refactor_next)
          {
            const double r_norm = r.l2_norm();
            if (r_norm == 0.)
              return 0;
            struct OldFactors // x = K_old^-1 b
            {
              QuasiStaticLinearSolver &s;
              void vmult(VectorType &x, const VectorType &b) const { s.factor_solve(x, b); }
            };
            SolverControl           control(prm.reuse_iterations, prm.linear_tol * r_norm, false, false);
            SolverGMRES<VectorType> gmres(control,
                                          SolverGMRES<VectorType>::AdditionalData(prm.reuse_iterations + 2, true));
            try
              {
                gmres.solve(K, du, r, OldFactors{*this});
                constraints.distribute(du);
                ++reused_solves;
                refactor_next = 2 * control.last_step() > prm.reuse_iterations;
                return control.last_step();
              }
            catch (const SolverControl::NoConvergence &)
              {
                ++reuse_fallbacks;
                du = 0.;
              }
          }
        if (!factorization_current)
          {
            refactor_next = false;
            if (prm.direct_package == "cholmod")
              {
                if (!cholmod)
                  cholmod = std::make_unique<CholmodDirect>();
                cholmod->factorize(K);
              }
            else
              {
                direct = std::make_unique<TrilinosWrappers::SolverDirect>(
                  direct_control, TrilinosWrappers::SolverDirect::AdditionalData(false, prm.direct_package));
                direct->initialize(K);
              }
            factorization_current = true;
            ++n_factorizations;
          }
        factor_solve(du, r);
        constraints.distribute(du);
        return 1;
      }
    // A zero right-hand side (opening control's first solve from a state at rest) has the
    // solution du = 0; AztecOO would report it as a breakdown.
    const double r_norm = r.l2_norm();
    if (r_norm == 0.)
      return 0;
    if (!factorization_current)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = false;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        data.constant_modes        = constant_modes;
        amg.initialize(K, data);
        factorization_current = true;
        ++n_factorizations;
      }
    SolverControl control(prm.max_linear, prm.linear_tol * r_norm);
    if (prm.solver_name == "cg")
      {
        TrilinosWrappers::SolverCG cg(control);
        cg.solve(K, du, r, amg);
      }
    else
      {
        TrilinosWrappers::SolverGMRES gmres(control);
        gmres.solve(K, du, r, amg);
      }
    constraints.distribute(du);
    return control.last_step();
  }

  void QuasiStaticLinearSolver::write_summary(Json &summary) const
  {
    summary.set("linear_solver", prm.solver_name);
    if (prm.solver_name == "direct")
      {
        summary.set("direct_solver_package", prm.direct_package);
        if (cholmod)
          summary.set("cholmod_factor_nonzeros", cholmod->factor_nonzeros());
      }
    if (prm.reuse_factorization)
      {
        // linear_reused_solves: GMRES solves with an earlier tangent's factors;
        // linear_reuse_fallbacks: those that did not converge (the tangent was then factorized).
        summary.set("linear_reused_solves", reused_solves);
        summary.set("linear_reuse_fallbacks", reuse_fallbacks);
      }
  }
} // namespace fracas
