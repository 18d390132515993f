#pragma once
// Sparse Cholesky (SuiteSparse CHOLMOD, supernodal, METIS / AMD ordering chosen by CHOLMOD) for the
// symmetric positive definite tangents of the quasi-static integrator (the secant with the
// extrapolated damage of IMPL-EX, elastic and secant tangents): Quasi-static newton/Direct solver
// package = cholmod. The matrix is gathered on rank 0 (as Amesos KLU does), analysed once for its
// pattern, and factorized numerically per tangent; the solution is scattered back, so any number of
// ranks gives the one-rank factorization.
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace fracas
{
  class CholmodDirect
  {
  public:
    /** The tangent is not symmetric positive definite: CHOLMOD cannot solve it at any load step. */
    struct Unsuitable : std::runtime_error
    {
      using std::runtime_error::runtime_error;
    };

    CholmodDirect();
    ~CholmodDirect();
    CholmodDirect(const CholmodDirect &) = delete;
    CholmodDirect &operator=(const CholmodDirect &) = delete;

    /** Factorizes K (collective). Throws Unsuitable on every rank, naming the reason, when K is not
     * symmetric (an asymmetry above 1e-10 of its largest entry) or not positive definite. */
    void factorize(const dealii::TrilinosWrappers::SparseMatrix &K);
    /** x = K^-1 b with the last factorization (x and b without ghosts, K's row partition). */
    void solve(dealii::TrilinosWrappers::MPI::Vector &x, const dealii::TrilinosWrappers::MPI::Vector &b);
    /** Nonzeros of the factor L (0 before the first factorization; rank 0's value on every rank). */
    double factor_nonzeros() const { return factor_nnz; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl;
    double                factor_nnz = 0.;
  };
} // namespace fracas
