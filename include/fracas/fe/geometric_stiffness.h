#pragma once
// The geometric (initial-stress) stiffness of a cell (issue 6, for the implicit integrator with
// corotational kinematics):
//   K^geo_{(I a)(J b)} = delta_ab int_{Omega_e} grad_x N_I . sigma . grad_x N_J dv
//                      = delta_ab int_{Omega_0e} grad_X N_I . S . grad_X N_J dV,
// S = J F^-1 sigma F^-T the second Piola-Kirchhoff stress. It is the derivative of the internal
// force f_I = int F S grad_X N_I dV with respect to the nodal displacements at fixed S; the
// material part (the rotated base tangent, Corotational::evaluate with need_tangent) is added
// separately. Header only, no mesh: the caller gives the reference shape-function gradients of
// one quadrature point, F, sigma and the reference weight dV (JxW), and the map of cell dofs to
// (vertex, component) as in SolidProblem (fe.system_to_component_index).
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>

#include <vector>

namespace fracas
{
  /** K += the geometric stiffness of one quadrature point. grad_X[v] = grad_X N_v (reference),
      F the deformation gradient, sigma the Cauchy stress, dV the reference weight;
      dof_vertex[i], dof_component[i] the vertex and component of cell dof i. */
  template <int dim>
  void add_geometric_stiffness(const std::vector<dealii::Tensor<1, dim>> &grad_X,
                               const dealii::Tensor<2, dim>              &F,
                               const dealii::SymmetricTensor<2, dim>     &sigma,
                               const double                               dV,
                               const std::vector<unsigned int>           &dof_vertex,
                               const std::vector<unsigned int>           &dof_component,
                               dealii::FullMatrix<double>                &K)
  {
    // grad_x N = F^-T grad_X N, dv = J dV.
    const dealii::Tensor<2, dim> Finv_T = dealii::transpose(dealii::invert(F));
    const double                 dv     = dealii::determinant(F) * dV;
    std::vector<dealii::Tensor<1, dim>> gx(grad_X.size());
    for (unsigned int v = 0; v < grad_X.size(); ++v)
      gx[v] = Finv_T * grad_X[v];
    const unsigned int nd = dof_vertex.size();
    for (unsigned int i = 0; i < nd; ++i)
      {
        const dealii::Tensor<1, dim> sg = sigma * gx[dof_vertex[i]];
        for (unsigned int j = 0; j < nd; ++j)
          if (dof_component[i] == dof_component[j])
            K(i, j) += (sg * gx[dof_vertex[j]]) * dv;
      }
  }
} // namespace fracas
