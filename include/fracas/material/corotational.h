#pragma once
// Material plugin "corotational" (issue 6; seed Ch. 2, Box 2.1, eqs. 2.60-2.62): a decorator that
// runs any registered small-strain material (its "Base model", parsed in the base model's own
// subsection, like ASPECT's wrapper models) in the corotational frame of the polar rotation.
//
// For each point, given F_{n+1}, F_{n+1/2} and the spatial mid-step strain increment
// Delta eps_{n+1/2} = sym(grad_{x_{n+1/2}} (u_{n+1} - u_n)) (Box 2.1 steps 1 and 3, computed by
// the solver from the B matrix of the mid-step configuration):
//   step 2   F_{n+1/2} = R_{n+1/2} U_{n+1/2},  F_{n+1} = R_{n+1} U_{n+1}      (polar_decomposition.h)
//   eq. 2.60 Delta eps^R = R_{n+1/2}^T Delta eps_{n+1/2} R_{n+1/2}
//            (a staggered nonlocal base model averages its own state, see below)
//   step 4   eps^R_{n+1} = eps^R_n + Delta eps^R; the base model is evaluated with strain
//            eps^R_{n+1} and increment Delta eps^R: sigma^R_{n+1}
//   eq. 2.62 sigma_{n+1} = R_{n+1} sigma^R_{n+1} R_{n+1}^T   (transpose restored, seed_notes #8)
// Everything the base model keeps (material axes, the damage coordinate system, damage) lives in
// the corotational frame, so it follows the rotation of the body. For a linear-elastic base this
// is the hypoelastic law with the Green-Naghdi (polar) stress rate, integrated with the
// Hughes-Winget mid-point rule, which is exact for rigid rotations (incrementally objective).
// The internal force is assembled on the current configuration by the solver (Material::
// finite_strain() is true); the geometric stiffness is in include/fracas/fe/geometric_stiffness.h.
//
// State: the base model's variables first (so that its NonlocalRequest indices stay valid),
// then the dim (dim + 1) / 2 components of eps^R. With a staggered nonlocal base the neighbours'
// variables are averaged as the base model stores them, i.e. each in its own corotational frame
// (an approximation when neighbouring rotations differ much; Box 2.1 step 4 averages the global
// increment instead).
// Tangent (inputs.need_tangent): the base tangent rotated to the global frame,
// C_ijkl = R_ia R_jb R_kc R_ld C^R_abcd (material part only; the geometric part is separate).
#include <fracas/material/interface.h>
#include <fracas/material/polar_decomposition.h>

#include <memory>

namespace fracas
{
  template <int dim>
  class Corotational : public Material<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    /** prm inside "Material model/Corotational": reads Base model and its own subsection. */
    void parse_parameters(dealii::ParameterHandler &prm) override;
    void initialize(const MaterialContext &context) override;

    /** Wrap an already parsed base model (the "Finite elements/Kinematics = corotational"
        switch and point-level tests). */
    void set_base(std::unique_ptr<Material<dim>> base, const std::string &base_name,
                  double minimum_jacobian = 1e-3);

    unsigned int             n_state_variables() const override;
    std::vector<std::string> state_variable_names() const override;
    void                     initialize_state(dealii::ArrayView<double> state) const override;
    void   evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;
    double density() const override { return base->density(); }
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override
    {
      return base->elastic_stiffness();
    }
    NonlocalRequest nonlocal_request() const override { return base->nonlocal_request(); }
    std::string     elastic_constants_source() const override
    {
      return base->elastic_constants_source();
    }
    bool            point_failed(dealii::ArrayView<const double> state) const override;
    bool            finite_strain() const override { return true; }

    const Material<dim> &base_model() const { return *base; }
    const std::string   &base_model_name() const { return base_name; }
    /** The corotational strain eps^R stored in a state vector of this material. */
    dealii::SymmetricTensor<2, dim> corotational_strain(dealii::ArrayView<const double> state) const;

  private:
    std::unique_ptr<Material<dim>> base;
    std::string                    base_name;
    double                         minimum_jacobian = 1e-3;
    unsigned int                   n_base           = 0;
  };

  /** The Box 2.1 step-3 increment for a homogeneous deformation F_n -> F_{n+1}:
      sym((F_{n+1} - F_n) F_{n+1/2}^-1), F_{n+1/2} = (F_n + F_{n+1}) / 2 (what the solver's
      mid-step B matrix gives when the displacement gradient is uniform). */
  template <int dim>
  dealii::SymmetricTensor<2, dim> midpoint_strain_increment(const dealii::Tensor<2, dim> &F_n,
                                                            const dealii::Tensor<2, dim> &F_n1);

  /** The consistent linearization of Corotational::evaluate for the Newton integrator:
      D_abcd = d sigma_ab / d F_cd, F = F_{n+1}, at fixed F_n (so F_{n+1/2} = (F_n + F_{n+1})/2
      moves by half of dF) and fixed committed state. Inputs are those of one point of
      evaluate(): F_{n+1}, F_{n+1/2}, the step-3 increment Delta eps = sym(Delta H F_{n+1/2}^-1)
      (Delta H = 2 (F_{n+1} - F_{n+1/2})), and its outputs: sigma_{n+1} and the rotated base
      tangent C = R R R R : C^R (need_tangent). With sigma^R = R^T sigma R and, for a direction
      dF,
        d(Delta eps)  = sym(dF Fh^-1 - Delta H Fh^-1 (dF / 2) Fh^-1)
        d(eps^R)      = R_h^T d(Delta eps) R_h + dR_h^T Delta eps R_h + R_h^T Delta eps dR_h
        d sigma       = dR sigma^R R^T + R sigma^R dR^T + C : (R d(eps^R) R^T)
      exactly (C^R = d sigma^R / d eps^R the base model's consistent tangent), with the
      derivatives dR, dR_h of the polar rotations of F_{n+1} and F_{n+1/2} by central
      differences of polar_decomposition (relative step 1e-6; R is smooth in F for det F > 0,
      so the truncation error is ~1e-12). */
  template <int dim>
  dealii::Tensor<4, dim> corotational_stress_derivative(const dealii::Tensor<2, dim>          &F_n1,
                                                        const dealii::Tensor<2, dim>          &F_mid,
                                                        const dealii::SymmetricTensor<2, dim> &strain_increment,
                                                        const dealii::SymmetricTensor<2, dim> &sigma,
                                                        const dealii::SymmetricTensor<4, dim> &C_rotated);
} // namespace fracas
