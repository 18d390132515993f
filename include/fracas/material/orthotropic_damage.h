#pragma once
// Material plugin "orthotropic damage" (seed Ch. 4, Box 4.1, §4.3): the deal.II-facing wrapper
// of damage::OrthotropicDamageModel. Parameters in "Material model/Orthotropic damage".
//
// Tangent ("Tangent" parameter). 'secant': the damaged stiffness L~ = W W L rotated to the
// global frame (eq. 4.16). It is the consistent tangent only while the point is undamaged, and
// for isotropic damage inside the surface; with orthotropic damage it is not consistent even
// inside the surface, because a non-proportional strain change rotates the DCS (eq. 4.18) and
// W with it, and on a softening branch it omits dL~/d eps : eps. 'numerical consistent':
// central differences of the whole update (Box 4.1) from the committed state.
#include <fracas/material/interface.h>
#include <fracas/material/orthotropic_damage_model.h>

#include <memory>

namespace fracas
{
  template <int dim>
  class OrthotropicDamage : public Material<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    void        initialize(const MaterialContext &context) override;

    unsigned int             n_state_variables() const override;
    std::vector<std::string> state_variable_names() const override;
    void                     initialize_state(dealii::ArrayView<double> state) const override;
    void   evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;
    double density() const override { return parameters.density; }
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override;
    bool point_failed(dealii::ArrayView<const double> state) const override;
    /** With Regularization = staggered nonlocal: radius "Nonlocal radius", field softening + #
        (3 components), self weight and shares at the hook of OrthotropicDamageModel. */
    NonlocalRequest nonlocal_request() const override;

    /** The point-level engine (after initialize()). */
    const damage::OrthotropicDamageModel &model() const;
    const damage::OrthotropicDamageParameters &get_parameters() const { return parameters; }

    /** Largest element size the rescaled law admits (infinite unless Regularization = rescaling);
        a solver can check all cells with it before the first step. */
    double largest_admissible_element_size() const { return model().largest_admissible_element_size(); }

    /** Where the elastic constants came from ("typed", or the source's one-line account). */
    std::string elastic_constants_source() const override { return elastic_constants_provenance; }

  private:
    damage::OrthotropicDamageParameters             parameters;
    double                                          nonlocal_radius = 0.;
    bool                                            nonlocal_volume_weights = false;
    std::string                                     elastic_constants_provenance = "typed";
    std::unique_ptr<damage::OrthotropicDamageModel> engine;
  };

  /** Mandel 6x6 (3D) restricted to the components of dim as a SymmetricTensor<4, dim>. */
  template <int dim>
  dealii::SymmetricTensor<4, dim> mandel_to_tensor(const damage::Matrix6 &C);
  template <int dim>
  dealii::SymmetricTensor<2, dim> mandel_to_tensor(const damage::Vector6 &v);
} // namespace fracas
