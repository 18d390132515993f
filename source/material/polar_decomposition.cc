// Polar decomposition F = R U (seed Box 2.1 step 2); see include/fracas/material/polar_decomposition.h.
#include <fracas/core/input_error.h>
#include <fracas/material/polar_decomposition.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    std::string describe(const Tensor<2, dim> &F)
    {
      std::ostringstream s;
      s.precision(6);
      s << "F = [";
      for (unsigned int i = 0; i < dim; ++i)
        {
          for (unsigned int j = 0; j < dim; ++j)
            s << (j ? " " : "") << F[i][j];
          s << (i + 1 < dim ? "; " : "]");
        }
      return s.str();
    }

    template <int dim>
    [[noreturn]] void fail(const std::string &why, const Tensor<2, dim> &F, const std::string &where,
                           const double time)
    {
      throw NumericalFailure("corotational kinematics: " + why + (where.empty() ? "" : " at " + where) +
                               " (" + describe(F) + "); the element is inverted or nearly "
                               "singular, or the solution has blown up",
                             0, time);
    }

    Tensor<2, 2> rotation_2d(const Tensor<2, 2> &F)
    {
      // R proportional to F + J F^-T = [[a, -b], [b, a]], a = F11 + F22, b = F21 - F12.
      const double a = F[0][0] + F[1][1], b = F[1][0] - F[0][1];
      const double r = std::hypot(a, b);
      Tensor<2, 2> R;
      R[0][0] = a / r;
      R[0][1] = -b / r;
      R[1][0] = b / r;
      R[1][1] = a / r;
      return R;
    }

    bool rotation_3d(const Tensor<2, 3> &F, Tensor<2, 3> &X)
    {
      X            = F;
      bool scaling = true;
      for (unsigned int k = 0; k < 100; ++k)
        {
          const Tensor<2, 3> Xit = transpose(invert(X));
          double             g   = 1.;
          if (scaling)
            g = std::sqrt(std::sqrt(Xit.norm_square() / X.norm_square()));
          const Tensor<2, 3> Xn    = 0.5 * (g * X + Xit / g);
          const double       delta = (Xn - X).norm() / Xn.norm();
          X                        = Xn;
          if (delta < 1e-2)
            scaling = false;
          if (delta < 1e-15)
            return true;
          if (!scaling && k > 3 && delta < 1e-13)
            {
              // One more unscaled step reaches round-off (quadratic convergence).
              X = 0.5 * (X + transpose(invert(X)));
              return true;
            }
        }
      return false;
    }
  } // namespace

  template <int dim>
  PolarDecomposition<dim> polar_decomposition(const Tensor<2, dim> &F, const double minimum_jacobian,
                                              const std::string &where, const double time)
  {
    PolarDecomposition<dim> p;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        if (!std::isfinite(F[i][j]))
          fail<dim>("non-finite deformation gradient", F, where, time);
    p.J = determinant(F);
    if (!(p.J > minimum_jacobian))
      {
        char msg[160];
        std::snprintf(msg, sizeof(msg), "det F = %.6g is not above the minimum Jacobian %.3g",
                      p.J, minimum_jacobian);
        fail<dim>(msg, F, where, time);
      }
    if constexpr (dim == 2)
      p.R = rotation_2d(F);
    else
      {
        if (!rotation_3d(F, p.R))
          fail<dim>("Higham's polar iteration did not converge in 100 iterations", F, where, time);
      }
    p.U = symmetrize(transpose(p.R) * F);
    return p;
  }

  template PolarDecomposition<2> polar_decomposition<2>(const Tensor<2, 2> &, double,
                                                        const std::string &, double);
  template PolarDecomposition<3> polar_decomposition<3>(const Tensor<2, 3> &, double,
                                                        const std::string &, double);
} // namespace fracas
