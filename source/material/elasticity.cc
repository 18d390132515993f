#include <deal.II/base/numbers.h>

#include <fracas/material/elasticity.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace fracas
{
  namespace
  {
    // Voigt index pairs: 11, 22, 33, 23, 13, 12.
    constexpr unsigned int voigt_i[6] = {0, 1, 2, 1, 0, 0};
    constexpr unsigned int voigt_j[6] = {0, 1, 2, 2, 2, 1};

    /** Voigt matrix (engineering shear strains) to a symmetric tensor. */
    dealii::SymmetricTensor<4, 3> from_voigt(const Eigen::Matrix<double, 6, 6> &V)
    {
      dealii::SymmetricTensor<4, 3> C;
      for (unsigned int a = 0; a < 6; ++a)
        for (unsigned int b = 0; b < 6; ++b)
          C[voigt_i[a]][voigt_j[a]][voigt_i[b]][voigt_j[b]] = V(a, b);
      return C;
    }
    Eigen::Matrix<double, 6, 6> to_voigt(const dealii::SymmetricTensor<4, 3> &C)
    {
      Eigen::Matrix<double, 6, 6> V;
      for (unsigned int a = 0; a < 6; ++a)
        for (unsigned int b = 0; b < 6; ++b)
          V(a, b) = C[voigt_i[a]][voigt_j[a]][voigt_i[b]][voigt_j[b]];
      return V;
    }
  } // namespace

  dealii::SymmetricTensor<4, 3> isotropic_stiffness(const double E, const double nu)
  {
    const double lambda = E * nu / ((1. + nu) * (1. - 2. * nu));
    const double mu     = E / (2. * (1. + nu));
    dealii::SymmetricTensor<4, 3> C;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = k; l < 3; ++l)
            C[i][j][k][l] = lambda * (i == j) * (k == l) +
                            mu * ((i == k) * (j == l) + (i == l) * (j == k));
    return C;
  }

  dealii::SymmetricTensor<4, 3> orthotropic_stiffness(const double E1, const double E2,
                                                      const double E3, const double nu12,
                                                      const double nu13, const double nu23,
                                                      const double G12, const double G13,
                                                      const double G23)
  {
    if (!(E1 > 0 && E2 > 0 && E3 > 0 && G12 > 0 && G13 > 0 && G23 > 0))
      throw std::invalid_argument("moduli must be positive");
    Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
    S(0, 0) = 1. / E1;
    S(1, 1) = 1. / E2;
    S(2, 2) = 1. / E3;
    S(0, 1) = S(1, 0) = -nu12 / E1;
    S(0, 2) = S(2, 0) = -nu13 / E1;
    S(1, 2) = S(2, 1) = -nu23 / E2;
    S(3, 3) = 1. / G23;
    S(4, 4) = 1. / G13;
    S(5, 5) = 1. / G12;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(S);
    if (eig.eigenvalues().minCoeff() <= 0.)
      throw std::invalid_argument(
        "the Poisson ratios give a compliance that is not positive definite "
        "(need |nu12| < sqrt(E1/E2), |nu13| < sqrt(E1/E3), |nu23| < sqrt(E2/E3) and "
        "1 - nu12 nu21 - nu23 nu32 - nu13 nu31 - 2 nu21 nu32 nu13 > 0)");
    return from_voigt(S.inverse());
  }

  dealii::SymmetricTensor<4, 3> rotate(const dealii::SymmetricTensor<4, 3> &C,
                                       const dealii::Tensor<2, 3>            &Q)
  {
    dealii::SymmetricTensor<4, 3> R;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = k; l < 3; ++l)
            {
              double s = 0;
              for (unsigned int a = 0; a < 3; ++a)
                for (unsigned int b = 0; b < 3; ++b)
                  for (unsigned int c = 0; c < 3; ++c)
                    for (unsigned int d = 0; d < 3; ++d)
                      s += Q[i][a] * Q[j][b] * Q[k][c] * Q[l][d] * C[a][b][c][d];
              R[i][j][k][l] = s;
            }
    return R;
  }

  dealii::Tensor<2, 3> in_plane_rotation(const double angle)
  {
    dealii::Tensor<2, 3> Q;
    Q[0][0] = std::cos(angle);
    Q[1][0] = std::sin(angle);
    Q[0][1] = -std::sin(angle);
    Q[1][1] = std::cos(angle);
    Q[2][2] = 1.;
    return Q;
  }

  template <int dim>
  dealii::SymmetricTensor<4, dim> reduce_stiffness(const dealii::SymmetricTensor<4, 3> &C,
                                                   const PlaneCondition                 plane)
  {
    dealii::SymmetricTensor<4, dim> r;
    if constexpr (dim == 3)
      return C;
    else
      {
        dealii::SymmetricTensor<4, 3> Cp = C;
        if (plane == PlaneCondition::plane_stress)
          {
            // Static condensation of sigma_33 = sigma_23 = sigma_13 = 0 (Voigt 2, 3, 4).
            const Eigen::Matrix<double, 6, 6> V = to_voigt(C);
            const int                         p[3] = {0, 1, 5}, o[3] = {2, 3, 4};
            Eigen::Matrix3d                   Cpp, Cpo, Coo;
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b)
                {
                  Cpp(a, b) = V(p[a], p[b]);
                  Cpo(a, b) = V(p[a], o[b]);
                  Coo(a, b) = V(o[a], o[b]);
                }
            const Eigen::Matrix3d       red = Cpp - Cpo * Coo.inverse() * Cpo.transpose();
            Eigen::Matrix<double, 6, 6> W   = Eigen::Matrix<double, 6, 6>::Zero();
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b)
                W(p[a], p[b]) = red(a, b);
            Cp = from_voigt(W);
          }
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int l = k; l < dim; ++l)
                r[i][j][k][l] = Cp[i][j][k][l];
        return r;
      }
  }

  template <int dim>
  double dilatational_wave_speed(const dealii::SymmetricTensor<4, dim> &C, const double rho)
  {
    // Largest eigenvalue of the acoustic tensor A_ik = C_ijkl n_j n_l over sampled directions.
    double     amax = 0;
    const auto consider = [&](const dealii::Tensor<1, dim> &n) {
      Eigen::Matrix<double, dim, dim> A = Eigen::Matrix<double, dim, dim>::Zero();
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int j = 0; j < dim; ++j)
            for (unsigned int l = 0; l < dim; ++l)
              A(i, k) += C[i][j][k][l] * n[j] * n[l];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, dim, dim>> e(A);
      amax = std::max(amax, e.eigenvalues().maxCoeff());
    };
    const double pi = dealii::numbers::PI;
    if constexpr (dim == 2)
      for (unsigned int a = 0; a < 360; ++a)
        consider(dealii::Tensor<1, 2>({std::cos(a * pi / 360.), std::sin(a * pi / 360.)}));
    else
      for (unsigned int a = 0; a <= 60; ++a)
        for (unsigned int b = 0; b < 120; ++b)
          {
            const double th = a * pi / 60., ph = b * pi / 60.;
            consider(dealii::Tensor<1, 3>(
              {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}));
          }
    return std::sqrt(amax / rho);
  }

  template dealii::SymmetricTensor<4, 2> reduce_stiffness<2>(const dealii::SymmetricTensor<4, 3> &,
                                                             PlaneCondition);
  template dealii::SymmetricTensor<4, 3> reduce_stiffness<3>(const dealii::SymmetricTensor<4, 3> &,
                                                             PlaneCondition);
  template double dilatational_wave_speed<2>(const dealii::SymmetricTensor<4, 2> &, double);
  template double dilatational_wave_speed<3>(const dealii::SymmetricTensor<4, 3> &, double);
} // namespace fracas
