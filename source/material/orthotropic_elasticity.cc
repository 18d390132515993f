// Mandel-notation helpers and the damage-free orthotropic stiffness of the MCS (seed §4.2.1).
#include <fracas/material/orthotropic_elasticity.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace fracas
{
  namespace damage
  {
    namespace
    {
      const double sqrt2 = std::sqrt(2.);
      const int    row[6] = {0, 1, 2, 1, 0, 0};
      const int    col[6] = {0, 1, 2, 2, 2, 1};
    } // namespace

    Vector6 to_mandel(const Eigen::Matrix3d &A)
    {
      Vector6 v;
      v << A(0, 0), A(1, 1), A(2, 2), sqrt2 * A(1, 2), sqrt2 * A(0, 2), sqrt2 * A(0, 1);
      return v;
    }

    Eigen::Matrix3d from_mandel(const Vector6 &v)
    {
      Eigen::Matrix3d A;
      A(0, 0) = v[0];
      A(1, 1) = v[1];
      A(2, 2) = v[2];
      A(1, 2) = A(2, 1) = v[3] / sqrt2;
      A(0, 2) = A(2, 0) = v[4] / sqrt2;
      A(0, 1) = A(1, 0) = v[5] / sqrt2;
      return A;
    }

    Matrix6 mandel_change_of_basis(const Eigen::Matrix3d &Q)
    {
      Matrix6 T;
      for (int l = 0; l < 6; ++l)
        {
          Eigen::Matrix3d B = Eigen::Matrix3d::Zero(); // orthonormal Mandel basis tensor l
          if (l < 3)
            B(row[l], col[l]) = 1.;
          else
            B(row[l], col[l]) = B(col[l], row[l]) = 1. / sqrt2;
          T.col(l) = to_mandel(Q.transpose() * B * Q);
        }
      return T;
    }

    Matrix6 orthotropic_stiffness_mandel(const Eigen::Vector3d &E, const Eigen::Vector3d &nu,
                                         const Eigen::Vector3d &G)
    {
      for (int i = 0; i < 3; ++i)
        {
          if (!(E[i] > 0.))
            throw std::invalid_argument("Young's moduli must be positive");
          if (!(G[i] > 0.))
            throw std::invalid_argument("shear moduli must be positive");
        }
      Eigen::Matrix3d S; // normal block of the compliance
      S << 1. / E[0], -nu[0] / E[0], -nu[1] / E[0], //
        -nu[0] / E[0], 1. / E[1], -nu[2] / E[1],    //
        -nu[1] / E[0], -nu[2] / E[1], 1. / E[2];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
      if (!(es.eigenvalues().minCoeff() > 0.))
        throw std::invalid_argument("the engineering constants give a compliance that is not "
                                    "positive definite (check the Poisson's ratios: "
                                    "nu_ij^2 < E_i / E_j and det > 0)");
      Matrix6 C = Matrix6::Zero();
      C.topLeftCorner<3, 3>() = S.inverse();
      // Mandel shear: sigma_M = sqrt2 sigma_23 = sqrt2 G23 gamma_23 = 2 G23 eps_M.
      for (int k = 0; k < 3; ++k)
        C(3 + k, 3 + k) = 2. * G[k];
      return C;
    }
  } // namespace damage
} // namespace fracas
