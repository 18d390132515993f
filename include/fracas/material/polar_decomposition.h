#pragma once
// Polar decomposition F = R U of a deformation gradient (seed Ch. 2, Box 2.1 step 2), with the
// check det F > 0 that the corotational formulation needs (issue 6).
//
// 2D: closed form. For det F > 0 the rotation is R = (F + J F^-T) / |F + J F^-T|, i.e. the
// rotation by atan2(F_21 - F_12, F_11 + F_22); exact to round-off.
// 3D: Higham's scaled Newton iteration X <- (g X + X^-T / g) / 2 with the Frobenius scaling
// g = (|X^-1| / |X|)^(1/2) (N. J. Higham, SIAM J. Sci. Stat. Comput. 7 (1986) 1160), which
// converges quadratically for every nonsingular F; scaling is switched off once the update is
// small, and the iteration ends when it no longer changes X (round-off level).
// U = sym(R^T F). A non-finite F, J = det F <= minimum_jacobian, or (3D) no convergence throws
// fracas::NumericalFailure with a message giving J and F; never returns NaN.
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <string>

namespace fracas
{
  template <int dim>
  struct PolarDecomposition
  {
    dealii::Tensor<2, dim>          R; ///< proper orthogonal rotation
    dealii::SymmetricTensor<2, dim> U; ///< right stretch, symmetric positive definite
    double                          J = 1.; ///< det F
  };

  /** F = R U. Throws NumericalFailure (step 0, time `time`) when F is not finite or
      det F <= minimum_jacobian; `where` is put into the message (e.g. "cell 12, point 3"). */
  template <int dim>
  PolarDecomposition<dim> polar_decomposition(const dealii::Tensor<2, dim> &F,
                                              double minimum_jacobian = 0.,
                                              const std::string &where = "",
                                              double time = 0.);
} // namespace fracas
