#pragma once
// The material interface (after ASPECT's material models): one object per run, evaluated for all
// quadrature points of a cell at once, inputs struct in, outputs struct out. A material knows
// nothing of meshes: its update is callable at one material point (n_points = 1) for unit tests.
//
// State. Each point has a flat vector of internal variables. `committed` is the state at the
// last converged step (read only); the material writes the updated state into `state`. An
// explicit step commits every step; a Newton iteration re-evaluates from the same committed
// state until the load step converges. Staggered nonlocal operators read neighbours' committed
// values (seed eq. 4.44).
#include <deal.II/base/array_view.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>

#include <fracas/core/plugin_registry.h>

#include <string>
#include <vector>

namespace fracas
{
  /** How a 2D problem treats the third direction. 3D problems use `three_d`. */
  enum class PlaneCondition
  {
    plane_strain,
    plane_stress,
    three_d
  };

  /** Per-run facts a material may need, set before initialize(). */
  struct MaterialContext
  {
    unsigned int   dim   = 3;
    PlaneCondition plane = PlaneCondition::three_d;
  };

  /** What a material asks of the mesh-level staggered nonlocal operator
      (include/fracas/fe/staggered_nonlocal.h, seed eqs. 4.41-4.45). Default: nothing, and the
      operator is not built. When enabled, before each step the operator writes, for every point
      I, committed[self_weight] = alpha*_II and committed[share + i] = sum_{J != I} alpha*_IJ
      committed_J[field[i]] for each index i of field (a scalar or the components of a tensor). */
  struct NonlocalRequest
  {
    bool                      enabled = false;
    double                    radius  = 0.; ///< R of the bell kernel (m), eq. 4.41
    std::vector<unsigned int> field;        ///< state indices averaged over the neighbours
    unsigned int              self_weight = 0; ///< state index receiving alpha*_II
    unsigned int              share       = 0; ///< first of field.size() state indices receiving the shares
    /** Ch. 2 (eq. 2.58): the field is the small-strain increment of the current step, which the
        solver computes at every point and writes into the field slots before the pre-pass, so
        the neighbours' values are those of the current step (not of the last converged one). */
    bool current_strain_increment = false;
    /** 0: the bell kernel of eq. 4.41. > 0: a Gaussian exp(-r^2 / l^2) with this l, cut off at
        R (positive definite weights; the bell kernel's are not, see nonlocal_strain_increment.h). */
    double gaussian_length = 0.;
    /** false: the seed's discrete weights alpha(r_IJ) over the quadrature points (eq. 4.42).
        true: alpha(r_IJ) V_J, V_J the point's integration volume (JxW), the quadrature of the
        integral of eqs. 4.39-4.40; the two agree on a uniform mesh. Not in the seed. */
    bool volume_weights = false;
    /** The share m of the average in the strain the material sees, (1 - m) own + m averaged
        (NonlocalStrainIncrement's 'Nonlocal fraction'; 1: eq. 2.58). Only the eigenvalue check of
        the weights reads it: the mixed strain's modes have 1 - m + m lambda. */
    double average_fraction = 1.;
  };

  template <int dim>
  struct MaterialInputs
  {
    explicit MaterialInputs(const unsigned int n = 0) { resize(n); }
    void resize(const unsigned int n)
    {
      strain.resize(n);
      strain_increment.resize(n);
      position.resize(n);
      committed.resize(n);
      state.resize(n);
      // Finite-strain kinematics (issue 6): filled only for a material whose finite_strain()
      // is true; sized here so that a point-level caller can set them.
      F.resize(n);
      F_mid.resize(n);
    }
    unsigned int n_points() const { return strain.size(); }

    /** Small strain at the end of the step (or at the current Newton iterate). */
    std::vector<dealii::SymmetricTensor<2, dim>> strain;
    /** Strain increment over the step (Ch. 2 drives hypoelastic and DEM points with it). */
    std::vector<dealii::SymmetricTensor<2, dim>> strain_increment;
    std::vector<dealii::Point<dim>>              position;
    /** Internal variables at the last converged step. */
    std::vector<dealii::ArrayView<const double>> committed;
    /** Where the updated internal variables are written (same length as committed). */
    std::vector<dealii::ArrayView<double>> state;
    /** Element size h_e: sqrt(area) in 2D, cbrt(volume) in 3D (seed eq. 4.52). */
    double element_size = 1.0;
    double time         = 0.0;
    double time_step    = 0.0;
    /** Whether outputs.tangent must be filled (implicit integrators). */
    bool need_tangent = false;

    /** Finite strain only (Material::finite_strain() true; seed Box 2.1 step 1): deformation
        gradients F_{n+1} and F_{n+1/2} = (F_n + F_{n+1}) / 2. strain_increment is then the
        spatial increment sym(grad_{x_{n+1/2}} (u_{n+1} - u_n)) of Box 2.1 step 3, in the global
        frame. Left at their default (zero) on the small-strain path. */
    std::vector<dealii::Tensor<2, dim>> F;
    std::vector<dealii::Tensor<2, dim>> F_mid;
  };

  template <int dim>
  struct MaterialOutputs
  {
    explicit MaterialOutputs(const unsigned int n = 0) { resize(n); }
    void resize(const unsigned int n)
    {
      stress.resize(n);
      tangent.resize(n);
      stored_energy_density.assign(n, 0.0);
      dissipated_energy_density.assign(n, 0.0);
    }
    std::vector<dealii::SymmetricTensor<2, dim>> stress;
    /** d stress / d strain, filled only when inputs.need_tangent. Say in the plugin's
        description whether it is consistent or secant. */
    std::vector<dealii::SymmetricTensor<4, dim>> tangent;
    /** Recoverable (elastic) energy per unit volume at the updated state. */
    std::vector<double> stored_energy_density;
    /** Cumulative dissipated energy per unit volume at the updated state. */
    std::vector<double> dissipated_energy_density;
  };

  template <int dim>
  class Material
  {
  public:
    virtual ~Material() = default;

    /** Called with prm inside "Material model/<Name>". Throw InputError on bad values. */
    virtual void parse_parameters(dealii::ParameterHandler &prm) = 0;
    /** Called once after parse_parameters, before any evaluate(). */
    virtual void initialize(const MaterialContext &context) { this->context = context; }

    virtual unsigned int             n_state_variables() const { return 0; }
    virtual std::vector<std::string> state_variable_names() const { return {}; }
    /** Initial internal variables of one point (size n_state_variables()). */
    virtual void initialize_state(dealii::ArrayView<double> state) const
    {
      for (auto &s : state)
        s = 0.;
    }

    /** The update for all points of inputs (a cell's quadrature points, or one point). */
    virtual void evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const = 0;

    /** Mass density (kg/m^3). */
    virtual double density() const = 0;
    /** Undamaged elastic stiffness in the global frame (for time steps and hourglass control). */
    virtual dealii::SymmetricTensor<4, dim> elastic_stiffness() const = 0;

    /** Whether (and on which state variables) the material needs the staggered nonlocal
        operator; the default asks for none, so a run pays only for what its .prm asks for. */
    virtual NonlocalRequest nonlocal_request() const { return {}; }

    /** Whether the solver must pass deformation gradients (MaterialInputs::F, F_mid), the
        mid-step strain increment, and assemble the internal force on the current configuration
        (the corotational decorator, issue 6). Default false: small strain, unchanged. */
    virtual bool finite_strain() const { return false; }

    /** Where the elastic constants came from, for summary.json ("typed", or a source's
        one-line account such as the unit cell it homogenized); empty when there is nothing to
        say. */
    virtual std::string elastic_constants_source() const { return {}; }

    /** Whether a point with these internal variables has failed (element erosion). */
    virtual bool point_failed(dealii::ArrayView<const double> /*state*/) const { return false; }

    const MaterialContext &get_context() const { return context; }

  protected:
    MaterialContext context;
  };

  template <int dim>
  using MaterialRegistry = PluginRegistry<Material<dim>>;

  /** Largest dilatational wave speed of a stiffness tensor and density: the square root of the
      largest acoustic-tensor eigenvalue over directions (sampled), divided by rho. */
  template <int dim>
  double dilatational_wave_speed(const dealii::SymmetricTensor<4, dim> &C, double rho);
} // namespace fracas

/** Register a material for dim = 2 and 3: the class template MaterialClass<dim>. */
#define FRACAS_REGISTER_MATERIAL(MaterialClass, name, description)                       \
  FRACAS_REGISTER_PLUGIN(::fracas::Material<2>, MaterialClass<2>, name, description)     \
  FRACAS_REGISTER_PLUGIN(::fracas::Material<3>, MaterialClass<3>, name, description)
