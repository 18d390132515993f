#pragma once
// The linear solves of the quasi-static Newton integrator (issue 5): its parameters (Linear solver,
// Direct solver package, Reuse factorization, Reuse iterations, Linear tolerance, Maximum linear
// iterations, declared in the integrator's section), the factorization (direct: Amesos KLU / MUMPS
// or CHOLMOD) or AMG hierarchy (CG / GMRES) of the tangent, kept until the tangent is assembled
// again, the reuse of old factors as a GMRES preconditioner, and the counters in summary.json.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <fracas/core/json.h>
#include <fracas/integrator/cholmod_direct.h>

#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  class QuasiStaticLinearSolver
  {
  public:
    using VectorType = dealii::TrilinosWrappers::MPI::Vector;

    /** The parameters, kept by the integrator; the solver itself (with its factorizations) lives
     * only as long as one run: Amesos MUMPS frees MPI resources when it is destroyed, which must
     * happen before MPI_Finalize. */
    struct Parameters
    {
      static void declare(dealii::ParameterHandler &prm);
      /** section: the integrator's section path, for the messages of refused values. */
      void parse(dealii::ParameterHandler &prm, const std::string &section);

      std::string  solver_name = "direct", direct_package = "Amesos_Klu";
      double       linear_tol = 1e-10;
      unsigned int max_linear = 2000, reuse_iterations = 20;
      bool         reuse_factorization = false;
    };

    /** constant_modes: the near-null space of the AMG preconditioner (per component). */
    QuasiStaticLinearSolver(const Parameters &prm, const std::vector<std::vector<bool>> &constant_modes);
    /** The tangent has been assembled again: its factorization / AMG hierarchy is stale. */
    void matrix_changed() { factorization_current = false; }
    /** du = K^-1 r (du zeroed first), then constraints.distribute(du). Returns the iterations
     * (1 for a direct solve, 0 for r = 0). Throws CholmodDirect::Unsuitable, or a solver error
     * (which the integrator treats as a failed step). */
    unsigned int solve(const dealii::TrilinosWrappers::SparseMatrix &K, VectorType &du, const VectorType &r,
                       const dealii::AffineConstraints<double> &constraints);
    /** Direct: numeric factorizations; Krylov: AMG set-ups. */
    unsigned long factorizations() const { return n_factorizations; }
    /** linear_solver, direct_solver_package, cholmod_factor_nonzeros, linear_reused_solves,
     * linear_reuse_fallbacks (as far as they apply). */
    void write_summary(Json &summary) const;

  private:
    /** x = K_old^-1 b with the last factorization (Amesos or CHOLMOD). */
    void factor_solve(VectorType &x, const VectorType &b);

    const Parameters prm;
    std::vector<std::vector<bool>>                           constant_modes;
    bool                                                     factorization_current = false;
    bool                                                     refactor_next         = false;
    unsigned long                                            n_factorizations = 0, reused_solves = 0,
                                                             reuse_fallbacks = 0;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect>  direct;
    std::unique_ptr<CholmodDirect>                           cholmod;
    dealii::SolverControl                                    direct_control{1, 0};
    dealii::TrilinosWrappers::PreconditionAMG                amg;
  };
} // namespace fracas
