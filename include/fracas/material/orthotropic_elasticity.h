#pragma once
// Small-strain tensor algebra for the orthotropic damage model in Mandel notation (plain Eigen).
//
// A symmetric 3x3 tensor A is the 6-vector (A11, A22, A33, sqrt2 A23, sqrt2 A13, sqrt2 A12)
// (Voigt order 11, 22, 33, 23, 13, 12 of seed eq. 4.13); a fourth-order tensor with minor
// symmetries is a 6x6 matrix, and double contractions are matrix products: the damaged
// stiffness W L W of eq. 4.16 is a product of matrices, and changes of basis (eq. 4.11) are
// orthogonal 6x6 matrices.
#include <Eigen/Dense>

namespace fracas
{
  namespace damage
  {
    using Vector6 = Eigen::Matrix<double, 6, 1>;
    using Matrix6 = Eigen::Matrix<double, 6, 6>;

    Vector6         to_mandel(const Eigen::Matrix3d &A);
    Eigen::Matrix3d from_mandel(const Vector6 &v);

    /** T(Q) with to_mandel(Q^T A Q) = T(Q) to_mandel(A): components in the basis formed by the
        columns of Q (eq. 4.11). T is orthogonal for orthogonal Q, and L_new = T L T^T. */
    Matrix6 mandel_change_of_basis(const Eigen::Matrix3d &Q);

    /** Orthotropic stiffness in its material axes from engineering constants: E = (E1, E2, E3),
        nu = (nu12, nu13, nu23) with nu_ji / E_j = nu_ij / E_i, G = (G23, G13, G12). Throws
        std::invalid_argument with the reason unless the compliance is positive definite. */
    Matrix6 orthotropic_stiffness_mandel(const Eigen::Vector3d &E, const Eigen::Vector3d &nu,
                                         const Eigen::Vector3d &G);
  } // namespace damage
} // namespace fracas
