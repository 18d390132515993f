#pragma once
// Material plugin "nonlocal strain increment" (seed Ch. 2, eqs. 2.58-2.59, Box 2.1 step 4;
// seed_notes item 11): a decorator that drives its "Base model" with the nonlocal average of the
// strain increment instead of the point's own increment,
//   <Delta eps>_I = sum_{J : |x_I - x_J| < R} alpha*_IJ Delta eps_J
// with the bell kernel and the normalization of Ch. 4 (eqs. 4.41-4.42), computed by the
// foundation's nonlocal operator (SolidProblem builds it from nonlocal_request(), only when a .prm
// asks for this model).
//
// Which step's neighbour increments. Eq. 2.58 allows either ("alpha = +-1/2: previous or current
// step, whichever has been computed"). The increment is kinematic: on the explicit path every
// point's increment of the current step is known before any stress is evaluated, so SolidProblem
// writes them all into the field slots before the pre-pass (NonlocalRequest::
// current_strain_increment) and the average uses the current step everywhere. The staggered
// choice (neighbours from the last converged step, as for the softening strains of Ch. 4) was
// tried and is unconditionally unstable in undamped central-difference dynamics: for a uniform
// mode it gives s_{n+1} = alpha*_II u_{n+1} + (1 - alpha*_II) u_n = u_{n+1} - (1 - alpha*_II) dt v,
// an anti-damping force; a wave bar blew up at every safety factor from 0.9 down to 0.2.
// The quasi-static Newton integrator runs the pre-pass once per load step, before the solver
// writes the increments: there the neighbours' increments are those of the last converged step.
//
// The base model sees strain increment = <Delta eps>_I and strain = the sum of its nonlocal
// increments so far (what a DEM cell driven by the averaged increments experiences; a DEM /
// hypoelastic base uses the increment, a total-strain base the sum, which is then the nonlocal
// strain W eps).
// Kernel. The bell kernel of eq. 4.41 (which Ch. 2 names) does not work here: its normalized
// weight matrix W has negative eigenvalues (-0.040 on the wave bar's points, h = 2.5 mm,
// R = 5 mm; the kernel's Fourier transform dips to -0.041 of its value at 0), so the averaged
// strain W eps has negative-stiffness modes, and the wave bar grows at any time step (numerical
// failure at step 71). `Kernel = gaussian` (the default) uses exp(-r^2 / l^2), l = R / 3 (or the
// `Gaussian length`), cut off at R: its W has eigenvalues >= 0.023 there (scripts/nonlocal_kernel_spectrum.py). For the softening strains of Ch. 4 the bell kernel
// stays (there the average feeds a damage law, not the stiffness directly).
// Kinematics = corotational is refused with it: the corotational decorator would average
// increments of different frames (Box 2.1 averages the global increment, then rotates it).
//
// State: the base model's variables first, then the point's own increment Delta eps_I (the
// field the neighbours read), then alpha*_II and the neighbours' share (written by the
// operator's pre-pass), then the accumulated nonlocal strain. alpha*_II starts at 1 and the
// share at 0, so a point-level evaluation without a mesh (no pre-pass) is the base model itself.
// Tangent: alpha*_II times the base tangent (the neighbours' coupling is left out).
#include <fracas/material/interface.h>

#include <memory>

namespace fracas
{
  template <int dim>
  class NonlocalStrainIncrement : public Material<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    /** prm inside "Material model/Nonlocal strain increment": Base model, Nonlocal radius. */
    void parse_parameters(dealii::ParameterHandler &prm) override;
    void initialize(const MaterialContext &context) override;
    /** Wrap an already parsed base model (point-level tests). */
    void set_base(std::unique_ptr<Material<dim>> base, const std::string &base_name, double radius);

    unsigned int             n_state_variables() const override;
    std::vector<std::string> state_variable_names() const override;
    void                     initialize_state(dealii::ArrayView<double> state) const override;
    void   evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;
    double density() const override { return base->density(); }
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override
    {
      return base->elastic_stiffness();
    }
    NonlocalRequest nonlocal_request() const override;
    std::string     elastic_constants_source() const override
    {
      return base->elastic_constants_source();
    }
    bool point_failed(dealii::ArrayView<const double> state) const override;

    const Material<dim> &base_model() const { return *base; }
    /** State indices: the point's own increment (first component), alpha*_II, the share. */
    unsigned int increment_index() const { return n_base; }
    unsigned int self_weight_index() const { return n_base + n_sym; }
    unsigned int share_index() const { return n_base + n_sym + 1; }
    /** The accumulated nonlocal strain the base model sees (first component). */
    unsigned int strain_index() const { return n_base + 2 * n_sym + 1; }

  private:
    static constexpr unsigned int n_sym = dim * (dim + 1) / 2;
    std::unique_ptr<Material<dim>> base;
    std::string                    base_name;
    double                         radius = 0.;
    bool                           gaussian = true; // Kernel = gaussian (l = R / 3), else bell
    double                         gaussian_length = 0.; // Gaussian length (0 before parsing: R / 3)
    double                         fraction = 1.;        // Nonlocal fraction m (1: eq. 2.58)
    unsigned int                   n_base = 0;
  };
} // namespace fracas
