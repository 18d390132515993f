#pragma once
// Linear elasticity helpers shared by the elastic and damage materials: stiffness tensors from
// engineering constants, rotation into the global frame, plane-strain / plane-stress reduction.
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <fracas/material/interface.h>

namespace fracas
{
  /** 3D isotropic stiffness from Young's modulus E (Pa) and Poisson's ratio nu. */
  dealii::SymmetricTensor<4, 3> isotropic_stiffness(double E, double nu);

  /** 3D orthotropic stiffness in its material axes. Throws std::invalid_argument (with the
      reason) if the constants do not give a positive definite compliance. */
  dealii::SymmetricTensor<4, 3> orthotropic_stiffness(double E1, double E2, double E3,
                                                      double nu12, double nu13, double nu23,
                                                      double G12, double G13, double G23);

  /** C'_ijkl = Q_ia Q_jb Q_kc Q_ld C_abcd. With the material axes as the columns of Q (in
      global coordinates), this takes a stiffness given in material axes to the global frame. */
  dealii::SymmetricTensor<4, 3> rotate(const dealii::SymmetricTensor<4, 3> &C,
                                       const dealii::Tensor<2, 3>            &Q);

  /** Rotation whose first column is the in-plane axis at angle (rad) from global x. */
  dealii::Tensor<2, 3> in_plane_rotation(double angle);

  /** Restrict a 3D stiffness to dim: plane strain takes the in-plane block; plane stress
      condenses out sigma_33 = sigma_13 = sigma_23 = 0; dim = 3 returns C. */
  template <int dim>
  dealii::SymmetricTensor<4, dim> reduce_stiffness(const dealii::SymmetricTensor<4, 3> &C,
                                                   PlaneCondition plane);
} // namespace fracas
