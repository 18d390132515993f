// The nonlocal strain-increment decorator (seed eqs. 2.58-2.59); see
// include/fracas/material/nonlocal_strain_increment.h.
#include <fracas/core/input_error.h>
#include <fracas/material/decorator_base.h>
#include <fracas/material/nonlocal_strain_increment.h>

#include <cmath>
#include <string>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  void NonlocalStrainIncrement<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Base model", "rve-driven", Patterns::Anything(),
                      "The material driven by the nonlocal strain increment: the name of any "
                      "registered small-strain material that does not itself use the staggered "
                      "nonlocal operator (e.g. rve-driven with DEM points); its parameters are read "
                      "from its own subsection of 'Material model'.");
    prm.declare_entry("Kernel", "gaussian", Patterns::Selection("gaussian|bell"),
                      "Weights of the average: 'gaussian', exp(-r^2 / l^2) with l = R / 3, cut off "
                      "at R (positive-definite weights: stable in explicit dynamics); 'bell', the "
                      "kernel of eq. 4.41 that Ch. 2 names, whose normalized weight matrix has "
                      "negative eigenvalues (about -0.04 on a uniform 1D row), so the averaged "
                      "strain has negative-stiffness modes and an undamped explicit run grows "
                      "(a wave bar: numerical failure after ~70 steps).");
    prm.declare_entry("Gaussian length", "0", Patterns::Double(0.),
                      "l (m) of the gaussian kernel exp(-r^2 / l^2), cut off at R; 0: l = R / 3 "
                      "(the default). A longer l averages more on meshes whose point spacing is not "
                      "well below R (l = R / 3 gives a neighbour at r = 0.75 R the weight 0.006); "
                      "at most R (the cut kernel's weights lose positive definiteness as l grows: "
                      "scripts/fem_dem_biaxial.py prints their smallest eigenvalue on its meshes). "
                      "Only with Kernel = gaussian.");
    prm.declare_entry("Nonlocal fraction", "1", Patterns::Double(0., 1.),
                      "m: the base model is driven by (1 - m) de + m <de>, the point's own increment and its "
                      "average mixed. 1 (the default): the seed's eq. 2.58, the average alone. Below 1 (not in "
                      "the seed) the strain keeps a local share, so the modes the average does not see (a "
                      "checkerboard of the element strains, once R spans several elements) keep (1 - m) of "
                      "their stiffness: the weights' eigenvalues become 1 - m + m lambda >= 1 - m for a positive "
                      "semi-definite kernel (results/fem_dem_biaxial_dm.md).");
    prm.declare_entry("Nonlocal radius", "0", Patterns::Double(0.),
                      "R (m) of the bell kernel (eqs. 2.59, 4.41): the strain increments of the "
                      "quadrature points within R are averaged (the seed's 2R = 13.5 mm biaxial "
                      "example: R = 6.75e-3). Must be positive.");
  }

  template <int dim>
  void NonlocalStrainIncrement<dim>::parse_parameters(ParameterHandler &prm)
  {
    const std::string p    = "Material model/Nonlocal strain increment/";
    const std::string name = prm.get("Base model");
    const double      R    = prm.get_double("Nonlocal radius");
    gaussian          = prm.get("Kernel") == "gaussian";
    require(name != "nonlocal strain increment" && name != "corotational", p + "Base model",
            "must be a constitutive model, not '" + name + "' (use Finite elements/Kinematics = "
            "corotational for the corotational frame)");
    require(MaterialRegistry<dim>::instance().has(name), p + "Base model",
            "no material named '" + name + "'; known: " + MaterialRegistry<dim>::instance().selection());
    require(R > 0. && std::isfinite(R), p + "Nonlocal radius", "must be positive");
    const double l = prm.get_double("Gaussian length");
    require(l <= R, p + "Gaussian length", "must not exceed the Nonlocal radius (0: R / 3)");
    require(l == 0. || gaussian, p + "Gaussian length", "only with Kernel = gaussian (leave it 0 for bell)");
    gaussian_length = l > 0. ? l : R / 3.;
    fraction        = prm.get_double("Nonlocal fraction");
    require(fraction > 0., p + "Nonlocal fraction", "must be in (0, 1] (0 would be the base model alone)");
    auto m = create_base_material<dim>(prm, "Nonlocal strain increment", name, p + "Base model");
    require(!m->nonlocal_request().enabled, p + "Base model",
            "'" + name + "' already uses the staggered nonlocal operator (its own Regularization); "
            "one nonlocal field per run");
    require(!m->finite_strain(), p + "Base model", "must be a small-strain model");
    set_base(std::move(m), name, R);
  }

  template <int dim>
  void NonlocalStrainIncrement<dim>::set_base(std::unique_ptr<Material<dim>> b, const std::string &name,
                                              const double R)
  {
    base      = std::move(b);
    base_name = name;
    radius    = R;
  }

  template <int dim>
  void NonlocalStrainIncrement<dim>::initialize(const MaterialContext &context)
  {
    Material<dim>::initialize(context);
    base->initialize(context);
    n_base = base->n_state_variables();
  }

  template <int dim>
  unsigned int NonlocalStrainIncrement<dim>::n_state_variables() const
  {
    return base->n_state_variables() + 3 * n_sym + 1;
  }

  template <int dim>
  std::vector<std::string> NonlocalStrainIncrement<dim>::state_variable_names() const
  {
    auto        names = base->state_variable_names();
    const char *xyz   = "xyz";
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        names.push_back(std::string("local_strain_increment_") + xyz[i] + xyz[j]);
    names.push_back("nonlocal_self_weight");
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        names.push_back(std::string("nonlocal_increment_share_") + xyz[i] + xyz[j]);
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        names.push_back(std::string("nonlocal_strain_") + xyz[i] + xyz[j]);
    return names;
  }

  template <int dim>
  void NonlocalStrainIncrement<dim>::initialize_state(ArrayView<double> state) const
  {
    base->initialize_state(ArrayView<double>(state.data(), n_base));
    for (unsigned int k = n_base; k < state.size(); ++k)
      state[k] = 0.;
    state[self_weight_index()] = 1.; // no pre-pass (a point without a mesh): the base itself
  }

  template <int dim>
  NonlocalRequest NonlocalStrainIncrement<dim>::nonlocal_request() const
  {
    NonlocalRequest r;
    r.enabled = true;
    r.radius  = radius;
    for (unsigned int k = 0; k < n_sym; ++k)
      r.field.push_back(increment_index() + k);
    r.self_weight = self_weight_index();
    r.share       = share_index();
    r.current_strain_increment = true; // the solver writes this step's increments first
    r.gaussian_length          = gaussian ? (gaussian_length > 0. ? gaussian_length : radius / 3.) : 0.;
    r.average_fraction         = fraction;
    return r;
  }

  template <int dim>
  bool NonlocalStrainIncrement<dim>::point_failed(ArrayView<const double> state) const
  {
    return base->point_failed(ArrayView<const double>(state.data(), n_base));
  }

  template <int dim>
  void NonlocalStrainIncrement<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
  {
    const unsigned int                        n = in.n_points();
    static thread_local MaterialInputs<dim>  bin;
    static thread_local MaterialOutputs<dim> bout;
    static thread_local std::vector<double>  self;
    bin.resize(n);
    bout.resize(n);
    self.resize(n);
    bin.element_size = in.element_size;
    bin.time         = in.time;
    bin.time_step    = in.time_step;
    bin.need_tangent = in.need_tangent;
    for (unsigned int q = 0; q < n; ++q)
      {
        const auto &c  = in.committed[q];
        auto       &s  = in.state[q];
        const auto &de = in.strain_increment[q];
        self[q]        = c[self_weight_index()];
        SymmetricTensor<2, dim> avg;
        unsigned int            k = 0;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j, ++k)
            {
              // eq. 2.58 (fraction = 1), or mixed with the point's own increment
              avg[i][j] = (1. - fraction + fraction * self[q]) * de[i][j] + fraction * c[share_index() + k];
              s[increment_index() + k] = de[i][j];                   // what the neighbours read
              s[share_index() + k]     = c[share_index() + k];
            }
        s[self_weight_index()] = self[q];
        // The strain the base model sees: the sum of its nonlocal increments.
        k = 0;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j, ++k)
            {
              bin.strain[q][i][j]        = c[strain_index() + k] + avg[i][j];
              s[strain_index() + k]      = bin.strain[q][i][j];
            }
        bin.strain_increment[q] = avg;
        bin.position[q]         = in.position[q];
        bin.committed[q]        = ArrayView<const double>(c.data(), n_base);
        bin.state[q]            = ArrayView<double>(s.data(), n_base);
      }
    base->evaluate(bin, bout);
    for (unsigned int q = 0; q < n; ++q)
      {
        out.stress[q]                    = bout.stress[q];
        out.stored_energy_density[q]     = bout.stored_energy_density[q];
        out.dissipated_energy_density[q] = bout.dissipated_energy_density[q];
        if (in.need_tangent)
          out.tangent[q] = (1. - fraction + fraction * self[q]) * bout.tangent[q];
      }
  }

  template class NonlocalStrainIncrement<2>;
  template class NonlocalStrainIncrement<3>;
} // namespace fracas

FRACAS_REGISTER_MATERIAL(fracas::NonlocalStrainIncrement, "nonlocal strain increment",
                         "Decorator (seed Ch. 2, eqs. 2.58-2.59): drives its 'Base model' with the "
                         "staggered nonlocal average of the strain increment (bell kernel of radius R, "
                         "neighbours' increments from the last converged step). Tangent: the base "
                         "tangent times the self weight.")
