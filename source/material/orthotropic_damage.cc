// Material plugin "orthotropic damage": parameters, 2D/3D reduction and registration.
// The stress update itself is damage::OrthotropicDamageModel (orthotropic_damage_model.cc).
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/material/elastic_constants_source.h>
#include <fracas/material/orthotropic_damage.h>

#include <cmath>
#include <stdexcept>

namespace fracas
{
  namespace
  {
    const std::string path = "Material model/Orthotropic damage/";

    Eigen::Vector3d read3(dealii::ParameterHandler &prm, const std::string &name)
    {
      const auto v = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get(name)));
      require(v.size() == 3, path + name, "needs three values");
      return Eigen::Vector3d(v[0], v[1], v[2]);
    }

    unsigned int mandel_index(const unsigned int i, const unsigned int j)
    {
      if (i == j)
        return i;
      if (i + j == 3) // (1,2)
        return 3;
      if (i + j == 2) // (0,2)
        return 4;
      return 5; // (0,1)
    }
  } // namespace

  template <int dim>
  dealii::SymmetricTensor<4, dim> mandel_to_tensor(const damage::Matrix6 &C)
  {
    dealii::SymmetricTensor<4, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int l = k; l < dim; ++l)
            t[i][j][k][l] = C(mandel_index(i, j), mandel_index(k, l)) / ((i == j ? 1. : std::sqrt(2.)) *
                                                                          (k == l ? 1. : std::sqrt(2.)));
    return t;
  }

  template <int dim>
  dealii::SymmetricTensor<2, dim> mandel_to_tensor(const damage::Vector6 &v)
  {
    const Eigen::Matrix3d           A = damage::from_mandel(v);
    dealii::SymmetricTensor<2, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        t[i][j] = A(i, j);
    return t;
  }

  template <int dim>
  void OrthotropicDamage<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::List;
    using dealii::Patterns::Map;
    using dealii::Patterns::Selection;
    prm.declare_entry("Density", "2500", Double(0.), "Mass density (kg/m^3).");
    prm.declare_entry("Young's moduli", "30e9, 30e9, 30e9", List(Double(0.), 3, 3),
                      "E1, E2, E3 along the material axes (Pa).");
    prm.declare_entry("Poisson's ratios", "0.2, 0.2, 0.2", List(Double(-1., 5.), 3, 3),
                      "nu12, nu13, nu23 (nu_ji / E_j = nu_ij / E_i); dimensionless.");
    prm.declare_entry("Shear moduli", "12.5e9, 12.5e9, 12.5e9", List(Double(0.), 3, 3),
                      "G23, G13, G12 (Pa).");
    {
      // Seed §4.2: L from direct homogenization of a unit cell instead of typed constants.
      const auto       &sources = ElasticConstantsRegistry::instance();
      const std::string names   = sources.selection();
      prm.declare_entry("Elastic constants", "typed",
                        Selection(names.empty() ? std::string("typed") : "typed|" + names),
                        "'typed': Young's moduli, Poisson's ratios and Shear moduli above. "
                        "Otherwise the name of a source (e.g. 'unit cell': periodic "
                        "homogenization of the cell described in the subsection of that name, "
                        "whose axes are the material axes); the typed constants are then "
                        "ignored. Available: " + (names.empty() ? std::string("none linked in") : names));
      sources.declare_all(prm);
    }
    prm.declare_entry("Material axis angle", "0", Double(-360., 360.),
                      "2D: angle of material axis 1 from the global x axis, counter-clockwise "
                      "(degrees). Material axis 3 is the global z axis.");
    prm.declare_entry("Material axis 1", "1, 0, 0", List(Double(-1e6, 1e6), 3, 3),
                      "3D: direction of material axis 1 in global coordinates (normalized).");
    prm.declare_entry("Material axis 2", "0, 1, 0", List(Double(-1e6, 1e6), 3, 3),
                      "3D: a direction in the plane of material axes 1 and 2; axis 2 is its part "
                      "orthogonal to axis 1, axis 3 = axis 1 x axis 2.");
    prm.declare_entry("Effective strain", "weighted components",
                      Selection("weighted components|principal strains|principal stresses"),
                      "'weighted components': kappa'_ij = D'_ij eps'_ij in the MCS (seed eq. 4.17) "
                      "with the tension or compression weight by the sign of eps'_ii. 'principal "
                      "strains': kappa' = sum_a d_a lambda_a n_a n_a over the principal strains "
                      "(in-plane ones in 2D), d_a the axis-1 tension weight for lambda_a >= 0 and "
                      "the axis-1 compression weight otherwise. 'principal stresses' (not in the seed): "
                      "the same sum over the principal values of the undamaged stress L' eps' "
                      "divided by E'_1 (a Rankine-type drive; in 2D the in-plane ones). With orthotropic "
                      "elastic constants the onset and failure strains are then in units of "
                      "stress / E'_1 along every axis.");
    prm.declare_entry("Tension weights", "1, 1, 1", List(Double(0., 1e3), 3, 3),
                      "D'_11, D'_22, D'_33 for positive normal strain (dimensionless).");
    prm.declare_entry("Compression weights", "1, 1, 1", List(Double(0., 1e3), 3, 3),
                      "D'_11, D'_22, D'_33 for negative normal strain (dimensionless).");
    prm.declare_entry("Shear weights", "1, 1, 1", List(Double(0., 1e3), 3, 3),
                      "D'_23, D'_13, D'_12 (dimensionless).");
    prm.declare_entry("Onset effective strains", "1e-4, 1e-4, 1e-4", List(Double(0., 1.), 3, 3),
                      "^0kappa'_1..3: radii of the damage-initiation ellipsoid in the MCS "
                      "(seed eq. 4.23), dimensionless. The peak of the law along axis i.");
    prm.declare_entry("Failure effective strains", "1e-3, 1e-3, 1e-3", List(Double(0., 10.), 3, 3),
                      "^1kappa'_1..3: radii of the failure ellipsoid (seed eq. 4.24), "
                      "dimensionless; each larger than its onset strain.");
    prm.declare_entry("Damage law", "bilinear", Selection("bilinear|piecewise linear"),
                      "Damage evolution G: 'bilinear' (seed eqs. 4.21-4.22) or 'piecewise linear' "
                      "through the points of 'Piecewise linear law'.");
    prm.declare_entry("Piecewise linear law", "", Map(Double(0., 10.), Double(0.), 0, 1000),
                      "Effective stress-strain points along material axis 1, 'strain:stress, ...' "
                      "(dimensionless:Pa), e.g. the three-segment law of seed Table 4.2 "
                      "'7.647e-4:6.5e6, 0.0109:2.15e6, 0.144:0'. The first point is the onset "
                      "(must equal the axis-1 onset strain), the last (zero stress) the failure "
                      "(must equal the axis-1 failure strain). Only stress ratios and relative "
                      "positions enter; other directions use the same shape between their own "
                      "onset and failure strains.");
    prm.declare_entry("Isotropic damage", "false", Bool(),
                      "Spherical damage surface of radius max |principal effective strain| "
                      "(seed Remarks 1-2): stiffness (1 - w) L with the axis-1 law.");
    prm.declare_entry("Regularization", "none",
                      Selection("none|rescaling|staggered nonlocal|staggered nonlocal strain"),
                      "Operator on the effective softening strain (seed eq. 4.38): 'none' (local), "
                      "'rescaling' (eq. 4.53, factor h_e / h_ref), 'staggered nonlocal' (eq. 4.45; "
                      "the weights and neighbours' share are written into the committed state by "
                      "the mesh-level operator). 'staggered nonlocal strain' (not in the seed): "
                      "integral-type nonlocal damage (Pijaudier-Cabot & Bazant 1987), the damage "
                      "driven by the bell-kernel average of the strain tensor within 'Nonlocal "
                      "radius' (the point's own current strain and its neighbours' converged ones, "
                      "the staggering of eq. 4.44) with the local law; the stress from the point's "
                      "own strain.");
    prm.declare_entry("Reference element size", "1e-3", Double(0.),
                      "h_ref (m): element size the damage law was calibrated on (seed eq. 4.52); "
                      "used by 'rescaling'.");
    prm.declare_entry("Nonlocal radius", "0", Double(0.),
                      "R (m) of the bell kernel (seed eq. 4.41) of 'staggered nonlocal' (the "
                      "softening strains of the quadrature points within R are averaged) and of "
                      "'staggered nonlocal strain' (their strains); must be positive with either.");
    prm.declare_entry("Nonlocal volume weights", "false", Bool(),
                      "'staggered nonlocal': false = the seed's weights alpha(r) over the "
                      "quadrature points (eq. 4.42); true = alpha(r) times each point's "
                      "integration volume (JxW), the quadrature of the averaging integral "
                      "(eqs. 4.39-4.40). The two agree on a uniform mesh; on a graded one the "
                      "seed's form weighs the finer cells more per unit area. Not in the seed.");
    prm.declare_entry("Over-nonlocal factor", "1", Double(),
                      "m of the over-nonlocal mixture (Vermeer & Brinkgreve 1994; Jirasek & "
                      "Rolshoven 2003) for 'staggered nonlocal': the law is driven by ]k_s[ = "
                      "(1 - m) k_s + m <k_s> (k_s the point's own softening strain, <k_s> its "
                      "nonlocal average, eq. 4.45) instead of <k_s>. 1 (the default): the seed's "
                      "operator. A deviation from the seed for m > 1 (at most 10); dimensionless.");
    prm.declare_entry("Averaged softening strain cap", "none", Selection("none|failure strain"),
                      "For 'staggered nonlocal': 'failure strain' caps the softening strain a "
                      "point passes on to its neighbours' averages at the failure strain of the "
                      "axis (its own update keeps its uncapped value), so that the straining of a "
                      "failed, stress-free point no longer damages its neighbours. 'none' (the "
                      "default): the seed's field. A deviation from the seed.");
    prm.declare_entry("Damage surface expansion", "seed", Selection("seed|minimal volume|overflow weighted"),
                      "How the ellipsoidal damage surface grows to a trial effective strain outside "
                      "it (Box 4.1 step 5): 'seed' (the default), eq. 4.30, every radius scaled by "
                      "1 + s |Q'_#|; 'minimal volume', the expansion of least volume that puts the "
                      "trial strain on the surface (the seed's stated aim, 'as little as "
                      "possible'). Eq. 4.30 can stretch a radius without bound when a trial strain "
                      "nearly along that axis overflows a short axis. A deviation from the seed; "
                      "no effect with 'Isotropic damage = true'. The radii are only continuous in "
                      "the strain (the active axes switch): meant for 'Stress integration = "
                      "impl-ex'; implicit Newton may fail to converge with it. 'overflow "
                      "weighted', its smooth variant: eq. 4.30's form with each radius scaled by "
                      "1 + s t_# / sum t (t_# = x_#^2 / r_#^2, the axis's share of the trial "
                      "strain's level) instead of 1 + s |Q'_#|; also a deviation from the seed.");
    prm.declare_entry("Tangent", "secant", Selection("secant|numerical consistent"),
                      "Tangent for implicit solvers: 'secant' (the damaged stiffness W W L of eq. "
                      "4.16, consistent only while undamaged or with isotropic damage inside the "
                      "surface) or 'numerical consistent' (central differences of the whole update "
                      "from the committed state: 7 updates per point in 2D, 13 in 3D).");
    prm.declare_entry("Stress integration", "implicit", Selection("implicit|impl-ex"),
                      "'implicit': Box 4.1 at the current strain (the seed's algorithm). 'impl-ex' "
                      "(Oliver, Huespe & Cante 2008; for implicit solvers on softening branches): "
                      "the stress of a step uses the damage variables extrapolated linearly in "
                      "the pseudo time from the last two converged steps (in the damage frame of "
                      "the last one), so each load step is a linear problem whose exact tangent is "
                      "the secant stiffness at the extrapolated damage ('Tangent' is then "
                      "ignored); the implicit update is still done and committed after "
                      "convergence. Its error is first order in the step size: choose the load "
                      "steps small (7 more state variables).");
    prm.declare_entry("Residual stiffness", "0", Double(0., 0.5),
                      "Fraction of the undamaged stiffness that a fully damaged direction keeps "
                      "(damage capped at 1 - this value), so that an implicit tangent stays "
                      "regular; dimensionless. 0: the seed's model (full loss of stiffness).");
    prm.declare_entry("Erosion threshold", "0.95", Double(0., 1.),
                      "A point has failed (element erosion) once the regularized effective strain "
                      "along a principal direction has reached this fraction of the failure strain "
                      "along that direction (seed eq. 4.26), dimensionless.");
  }

  template <int dim>
  void OrthotropicDamage<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    damage::OrthotropicDamageParameters &p = parameters;
    p.density = prm.get_double("Density");
    p.young   = read3(prm, "Young's moduli");
    p.poisson = read3(prm, "Poisson's ratios");
    p.shear   = read3(prm, "Shear moduli");
    if (const std::string source = prm.get("Elastic constants"); source != "typed")
      {
        const auto &sources = ElasticConstantsRegistry::instance();
        auto        s       = sources.create(source, path + "Elastic constants");
        const std::string sub = ElasticConstantsRegistry::subsection_name(source);
        prm.enter_subsection(sub);
        const OrthotropicConstants c = s->constants(prm, path + sub, dim);
        prm.leave_subsection();
        p.young   = Eigen::Vector3d(c.E[0], c.E[1], c.E[2]);
        p.poisson = Eigen::Vector3d(c.nu[0], c.nu[1], c.nu[2]);
        p.shear   = Eigen::Vector3d(c.G[0], c.G[1], c.G[2]);
        elastic_constants_provenance = c.provenance;
      }
    try
      {
        damage::orthotropic_stiffness_mandel(p.young, p.poisson, p.shear);
      }
    catch (const std::invalid_argument &e)
      {
        throw InputError(path + "Poisson's ratios", e.what());
      }

    if (dim == 2)
      {
        const double t = prm.get_double("Material axis angle") * M_PI / 180.;
        p.axes << std::cos(t), -std::sin(t), 0., std::sin(t), std::cos(t), 0., 0., 0., 1.;
      }
    else
      {
        Eigen::Vector3d a1 = read3(prm, "Material axis 1"), a2 = read3(prm, "Material axis 2");
        require(a1.norm() > 0., path + "Material axis 1", "must not be the zero vector");
        a1.normalize();
        a2 -= a2.dot(a1) * a1;
        require(a2.norm() > 1e-8 * read3(prm, "Material axis 2").norm() && a2.norm() > 0.,
                path + "Material axis 2", "must not be parallel to material axis 1");
        a2.normalize();
        p.axes.col(0) = a1;
        p.axes.col(1) = a2;
        p.axes.col(2) = a1.cross(a2);
      }

    {
      const std::string mode = prm.get("Effective strain");
      p.effective_strain     = mode == "principal strains" ?
                                 damage::EffectiveStrainMode::principal_strains :
                               mode == "principal stresses" ?
                                 damage::EffectiveStrainMode::principal_stresses :
                                 damage::EffectiveStrainMode::weighted_components;
    }
    p.tension_weights     = read3(prm, "Tension weights");
    p.compression_weights = read3(prm, "Compression weights");
    p.shear_weights       = read3(prm, "Shear weights");
    p.onset               = read3(prm, "Onset effective strains");
    p.failure             = read3(prm, "Failure effective strains");
    for (int i = 0; i < 3; ++i)
      {
        require(p.onset[i] > 0., path + "Onset effective strains", "must be positive");
        require(p.failure[i] > p.onset[i], path + "Failure effective strains",
                "each failure strain must exceed its onset strain (axis " + std::to_string(i + 1) +
                  ": " + std::to_string(p.failure[i]) + " <= " + std::to_string(p.onset[i]) + ")");
      }

    if (prm.get("Damage law") == "bilinear")
      p.law = std::make_shared<damage::BilinearDamageLaw>();
    else
      {
        std::vector<std::pair<double, double>> pts;
        for (const auto &entry : dealii::Utilities::split_string_list(prm.get("Piecewise linear law")))
          {
            const auto kv = dealii::Utilities::split_string_list(entry, ':');
            require(kv.size() == 2, path + "Piecewise linear law", "entry '" + entry + "' is not strain:stress");
            pts.emplace_back(dealii::Utilities::string_to_double(kv[0]),
                             dealii::Utilities::string_to_double(kv[1]));
          }
        std::shared_ptr<damage::PiecewiseLinearDamageLaw> law;
        try
          {
            law = std::make_shared<damage::PiecewiseLinearDamageLaw>(pts);
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(path + "Piecewise linear law", e.what());
          }
        const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
        require(close(law->onset_strain(), p.onset[0]), path + "Piecewise linear law",
                "the first point's strain " + std::to_string(law->onset_strain()) +
                  " must equal the axis-1 onset strain " + std::to_string(p.onset[0]));
        require(close(law->failure_strain(), p.failure[0]), path + "Piecewise linear law",
                "the last point's strain " + std::to_string(law->failure_strain()) +
                  " must equal the axis-1 failure strain " + std::to_string(p.failure[0]));
        p.law = law;
      }

    p.isotropic = prm.get_bool("Isotropic damage");
    const std::string reg = prm.get("Regularization");
    p.regularization      = reg == "none"               ? damage::Regularization::none :
                            reg == "rescaling"          ? damage::Regularization::rescaling :
                            reg == "staggered nonlocal" ? damage::Regularization::staggered_nonlocal :
                                                          damage::Regularization::staggered_nonlocal_strain;
    p.reference_element_size = prm.get_double("Reference element size");
    if (p.regularization == damage::Regularization::rescaling)
      require(p.reference_element_size > 0., path + "Reference element size",
              "must be positive with rescaling");
    // Checked in nonlocal_request(), i.e. when a mesh asks for the operator: a material point
    // alone (unit tests) may run the nonlocal hook without a radius.
    nonlocal_radius         = prm.get_double("Nonlocal radius");
    nonlocal_volume_weights = prm.get_bool("Nonlocal volume weights");
    p.over_nonlocal_factor = prm.get_double("Over-nonlocal factor");
    require(std::isfinite(p.over_nonlocal_factor) && p.over_nonlocal_factor >= 1. &&
              p.over_nonlocal_factor <= 10.,
            path + "Over-nonlocal factor",
            "must lie in [1, 10] (1: the seed's nonlocal average; m > 1 mixes (1 - m) of the "
            "point's own softening strain with m of the average), got " +
              prm.get("Over-nonlocal factor"));
    require(p.over_nonlocal_factor == 1. ||
              p.regularization == damage::Regularization::staggered_nonlocal,
            path + "Over-nonlocal factor",
            "acts only with Regularization = staggered nonlocal (got Regularization = " + reg +
              "); leave it at 1");
    p.cap_averaged_softening = prm.get("Averaged softening strain cap") == "failure strain";
    require(!p.cap_averaged_softening || p.regularization == damage::Regularization::staggered_nonlocal,
            path + "Averaged softening strain cap",
            "acts only with Regularization = staggered nonlocal (got Regularization = " + reg +
              "); leave it at none");
    {
      using E                   = damage::OrthotropicDamageParameters::SurfaceExpansion;
      const std::string rule    = prm.get("Damage surface expansion");
      p.surface_expansion       = rule == "minimal volume"    ? E::minimal_volume :
                                  rule == "overflow weighted" ? E::overflow_weighted :
                                                                E::seed;
    }
    p.numerical_tangent = prm.get("Tangent") == "numerical consistent";
    p.residual_stiffness = prm.get_double("Residual stiffness");
    p.implex             = prm.get("Stress integration") == "impl-ex";
    p.erosion_threshold = prm.get_double("Erosion threshold");
    require(p.erosion_threshold > 0., path + "Erosion threshold", "must be positive");
  }

  template <int dim>
  void OrthotropicDamage<dim>::initialize(const MaterialContext &context)
  {
    Material<dim>::initialize(context);
    damage::PlaneMode mode = damage::PlaneMode::three_d;
    if (dim == 2)
      {
        require(context.plane != PlaneCondition::three_d, "Material model/Orthotropic damage",
                "a two-dimensional run needs plane strain or plane stress");
        mode = context.plane == PlaneCondition::plane_stress ? damage::PlaneMode::plane_stress :
                                                               damage::PlaneMode::plane_strain;
      }
    engine = std::make_unique<damage::OrthotropicDamageModel>(parameters, mode);
  }

  template <int dim>
  const damage::OrthotropicDamageModel &OrthotropicDamage<dim>::model() const
  {
    if (!engine)
      throw std::logic_error("orthotropic damage: initialize() was not called");
    return *engine;
  }

  template <int dim>
  unsigned int OrthotropicDamage<dim>::n_state_variables() const
  {
    return damage::OrthotropicDamageModel::state_size(parameters);
  }

  template <int dim>
  std::vector<std::string> OrthotropicDamage<dim>::state_variable_names() const
  {
    return engine ? engine->state_names_of_model() : damage::OrthotropicDamageModel::state_names();
  }

  template <int dim>
  void OrthotropicDamage<dim>::initialize_state(dealii::ArrayView<double> state) const
  {
    if (state.size() != n_state_variables())
      throw std::logic_error("orthotropic damage: state has the wrong size");
    model().initialize_state(state.data());
  }

  template <int dim>
  void OrthotropicDamage<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
  {
    const auto &m = model();
    for (unsigned int q = 0; q < in.n_points(); ++q)
      {
        if (in.state[q].size() != n_state_variables() || in.committed[q].size() != n_state_variables())
          throw std::logic_error("orthotropic damage: state has the wrong size");
        Eigen::Matrix3d eps = Eigen::Matrix3d::Zero();
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            eps(i, j) = in.strain[q][i][j];
        const auto r =
          m.update(eps, in.committed[q].data(), in.state[q].data(), in.element_size, in.time_step);
        if (!r.stress.allFinite())
          throw NumericalFailure("orthotropic damage: non-finite stress", 0, in.time);
        out.stress[q] = mandel_to_tensor<dim>(r.stress);
        if (in.need_tangent)
          out.tangent[q] = mandel_to_tensor<dim>(
            parameters.numerical_tangent && !parameters.implex ?
              m.numerical_tangent(eps, in.committed[q].data(), in.element_size, in.time_step) :
              r.stiffness); // IMPL-EX: the stress is linear in eps, r.stiffness is exact
        out.stored_energy_density[q]     = r.stored_energy;
        out.dissipated_energy_density[q] = r.dissipated_energy;
      }
  }

  template <int dim>
  dealii::SymmetricTensor<4, dim> OrthotropicDamage<dim>::elastic_stiffness() const
  {
    return mandel_to_tensor<dim>(model().elastic_stiffness());
  }

  template <int dim>
  bool OrthotropicDamage<dim>::point_failed(dealii::ArrayView<const double> state) const
  {
    return model().point_failed(state.data());
  }

  template <int dim>
  NonlocalRequest OrthotropicDamage<dim>::nonlocal_request() const
  {
    // The hook of OrthotropicDamageModel (eq. 4.45): the neighbours' softening strains k_s#
    // (state softening + #) averaged into nonlocal_neighbour_share + #, alpha*_II into
    // nonlocal_self_weight.
    // staggered nonlocal strain: the neighbours' converged strains (state strain + k, Mandel
    // GCS; in 2D the in-plane components 0, 1, 5) into strain_share_index() + #.
    using S = damage::OrthotropicDamageModel;
    NonlocalRequest r;
    const bool strain_field = parameters.regularization == damage::Regularization::staggered_nonlocal_strain;
    if (parameters.regularization != damage::Regularization::staggered_nonlocal && !strain_field)
      return r;
    require(nonlocal_radius > 0., path + "Nonlocal radius",
            std::string("must be positive with Regularization = staggered nonlocal") +
              (strain_field ? " strain" : ""));
    r.enabled        = true;
    r.radius         = nonlocal_radius;
    r.volume_weights = nonlocal_volume_weights;
    r.self_weight    = S::nonlocal_self_weight;
    if (!strain_field)
      {
        r.field = {S::softening, S::softening + 1, S::softening + 2};
        r.share = S::nonlocal_neighbour_share;
      }
    else
      {
        r.field.clear();
        for (unsigned int k = 0; k < (dim == 3 ? 6u : 3u); ++k)
          r.field.push_back(S::strain + (dim == 3 ? k : S::in_plane_components[k]));
        r.share = S::strain_share_index(parameters);
      }
    return r;
  }

  template class OrthotropicDamage<2>;
  template class OrthotropicDamage<3>;
  template dealii::SymmetricTensor<4, 2> mandel_to_tensor<2>(const damage::Matrix6 &);
  template dealii::SymmetricTensor<4, 3> mandel_to_tensor<3>(const damage::Matrix6 &);
  template dealii::SymmetricTensor<2, 2> mandel_to_tensor<2>(const damage::Vector6 &);
  template dealii::SymmetricTensor<2, 3> mandel_to_tensor<3>(const damage::Vector6 &);
} // namespace fracas

FRACAS_REGISTER_MATERIAL(fracas::OrthotropicDamage, "orthotropic damage",
                         "Orthotropic continuum damage (seed Ch. 4, Box 4.1): ellipsoidal damage "
                         "surface in the material axes, Chow-Wang damage tensor, bilinear or "
                         "piecewise-linear laws, regularization none/rescaling/staggered nonlocal "
                         "through the effective softening strain (eqs. 4.33-4.38), or the staggered "
                         "nonlocal strain (not in the seed). Tangent: damaged "
                         "secant stiffness (consistent only while undamaged, or for isotropic damage "
                         "inside the surface), or optionally a consistent tangent by central "
                         "differences of the update.")
