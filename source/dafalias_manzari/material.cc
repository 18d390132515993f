// Material plugin "dafalias manzari": the Dafalias-Manzari (2004) sand model (seed §3.2.3) behind
// fracas::Material<dim>. 3D, and 2D in plane strain (the 3D point with ε_zz = 0).
//
// Sign and units: the finite-element side uses tension-positive stress in Pa; the model core is
// compression-positive in kPa (DM2004). This file converts: σ_fe = -1000 σ_model (with "Stress
// unit" = 1000 Pa per kPa), ε_model = -ε_fe. Stresses are effective stresses (drained skeleton,
// or undrained where the mesh constrains volume).
#include <fracas/dafalias_manzari/model.h>
#include <fracas/dafalias_manzari/prm_io.h>
#include <fracas/material/interface.h>

#include <deal.II/base/symmetric_tensor.h>

#include <cmath>

namespace fracas
{
  namespace dafalias_manzari
  {
    template <int dim>
    class DafaliasManzariMaterial : public Material<dim>
    {
    public:
      static void declare_parameters(dealii::ParameterHandler &prm);
      void        parse_parameters(dealii::ParameterHandler &prm) override;
      void        initialize(const MaterialContext &context) override;

      // State layout: σ (6), α (6), z (6), α_in (6), e, plastic ε_v, floor hits, dissipated energy.
      static constexpr unsigned int n_state = 28;
      unsigned int                  n_state_variables() const override { return n_state; }
      std::vector<std::string>      state_variable_names() const override;
      void                          initialize_state(dealii::ArrayView<double> state) const override;
      void   evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;
      double density() const override { return rho; }
      dealii::SymmetricTensor<4, dim> elastic_stiffness() const override;

      const Parameters &constants() const { return prm_; }

    private:
      Parameters         prm_;
      IntegratorSettings set_;
      double             rho = 1650., e0 = 0.7, p0 = 100., unit = 1000.;

      static void  pack(const State &s, double dissipated, dealii::ArrayView<double> v);
      static State unpack(dealii::ArrayView<const double> v, double &dissipated);
      static Tensor                           to_model_strain(const dealii::SymmetricTensor<2, dim> &e);
      dealii::SymmetricTensor<2, dim>         to_fe_stress(const Tensor &sigma) const;
    };

    namespace
    {
      const int vi[6] = {0, 1, 2, 0, 0, 1};
      const int vj[6] = {0, 1, 2, 1, 2, 2};
    } // namespace

    template <int dim>
    void DafaliasManzariMaterial<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Double;
      declare_model_parameters(prm);
      prm.declare_entry("Initial void ratio", "0.7", Double(0), "e0 of every point.");
      prm.declare_entry("Initial mean effective stress", "100", Double(0), "p'0 (kPa), isotropic.");
      prm.declare_entry("Density", "1650", Double(0), "Mass density (kg/m^3).");
      prm.declare_entry("Stress unit", "1000", Double(0), "Pa per model stress unit (the model works in kPa).");
    }

    template <int dim>
    void DafaliasManzariMaterial<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string where = "Material model/Dafalias manzari/";
      parse_model_parameters(prm, where, prm_, set_);
      e0   = prm.get_double("Initial void ratio");
      p0   = prm.get_double("Initial mean effective stress");
      rho  = prm.get_double("Density");
      unit = prm.get_double("Stress unit");
      require(e0 > 0, where + "Initial void ratio", "must be > 0");
      require(p0 > 0, where + "Initial mean effective stress", "must be > 0 (a sand without confinement has no stiffness)");
      require(rho > 0, where + "Density", "must be > 0");
      require(unit > 0, where + "Stress unit", "must be > 0");
      require(set_.p_floor < p0, where + "Pressure floor", "must be below the initial mean effective stress");
    }

    template <int dim>
    void DafaliasManzariMaterial<dim>::initialize(const MaterialContext &context)
    {
      this->context = context;
      if (dim == 2 && context.plane == PlaneCondition::plane_stress)
        throw InputError("Material model/Model name", "dafalias manzari supports plane strain only in 2D");
    }

    template <int dim>
    std::vector<std::string> DafaliasManzariMaterial<dim>::state_variable_names() const
    {
      std::vector<std::string> n;
      const char              *c[6] = {"11", "22", "33", "12", "13", "23"};
      for (const char *base : {"sigma_", "alpha_", "z_", "alpha_in_"})
        for (const char *k : c)
          n.push_back(std::string(base) + k);
      n.insert(n.end(), {"void_ratio", "plastic_volumetric_strain", "p_floor_hits", "dissipated_energy"});
      return n;
    }

    template <int dim>
    void DafaliasManzariMaterial<dim>::pack(const State &s, const double dissipated, dealii::ArrayView<double> v)
    {
      for (int k = 0; k < 6; ++k)
        {
          v[k]      = s.sigma(vi[k], vj[k]);
          v[6 + k]  = s.alpha(vi[k], vj[k]);
          v[12 + k] = s.z(vi[k], vj[k]);
          v[18 + k] = s.alpha_in(vi[k], vj[k]);
        }
      v[24] = s.e;
      v[25] = s.eps_v_plastic;
      v[26] = static_cast<double>(s.p_floor_hits);
      v[27] = dissipated;
    }

    template <int dim>
    State DafaliasManzariMaterial<dim>::unpack(dealii::ArrayView<const double> v, double &dissipated)
    {
      State s;
      for (int k = 0; k < 6; ++k)
        {
          s.sigma(vi[k], vj[k]) = s.sigma(vj[k], vi[k]) = v[k];
          s.alpha(vi[k], vj[k]) = s.alpha(vj[k], vi[k]) = v[6 + k];
          s.z(vi[k], vj[k]) = s.z(vj[k], vi[k]) = v[12 + k];
          s.alpha_in(vi[k], vj[k]) = s.alpha_in(vj[k], vi[k]) = v[18 + k];
        }
      s.e             = v[24];
      s.eps_v_plastic = v[25];
      s.p_floor_hits  = static_cast<unsigned long>(v[26]);
      dissipated      = v[27];
      return s;
    }

    template <int dim>
    void DafaliasManzariMaterial<dim>::initialize_state(dealii::ArrayView<double> state) const
    {
      pack(State::isotropic(p0, e0), 0., state);
    }

    template <int dim>
    Tensor DafaliasManzariMaterial<dim>::to_model_strain(const dealii::SymmetricTensor<2, dim> &e)
    {
      Tensor t = Tensor::Zero(); // plane strain: ε_zz = ε_xz = ε_yz = 0
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          t(i, j) = -e[i][j];
      return t;
    }

    template <int dim>
    dealii::SymmetricTensor<2, dim> DafaliasManzariMaterial<dim>::to_fe_stress(const Tensor &sigma) const
    {
      dealii::SymmetricTensor<2, dim> s;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          s[i][j] = -unit * sigma(i, j);
      return s;
    }

    template <int dim>
    void DafaliasManzariMaterial<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
    {
      for (unsigned int q = 0; q < in.n_points(); ++q)
        {
          double       dissipated = 0;
          State        s          = unpack(in.committed[q], dissipated);
          const State  s0         = s;
          const Tensor deps       = to_model_strain(in.strain_increment[q]);
          const auto   status     = integrate(prm_, set_, s, deps);
          if (status != IntegrationStatus::ok)
            throw NumericalFailure("dafalias manzari: " + to_string(status) + " at point " + std::to_string(q) +
                                     " (p = " + std::to_string(s0.sigma.trace() / 3.) + " kPa, e = " +
                                     std::to_string(s0.e) + ")",
                                   0, in.time);
          // Energies (per unit volume, J/m^3 = Pa): stored = p²/(2K) + q²/(6G) with the current
          // hypo-elastic moduli (a measure, hypo-elasticity has no exact potential); dissipated
          // = work σ_mid:Δε minus the change of stored energy, accumulated.
          auto stored = [&](const State &st) {
            const Derived d = derive(prm_, set_, st);
            return unit * (d.p * d.p / (2 * d.K) + d.q * d.q / (6 * d.G));
          };
          const double work = unit * ddot(0.5 * (s.sigma + s0.sigma), deps);
          dissipated += work - (stored(s) - stored(s0));
          pack(s, dissipated, in.state[q]);
          out.stress[q]                    = to_fe_stress(s.sigma);
          out.stored_energy_density[q]     = stored(s);
          out.dissipated_energy_density[q] = dissipated;
          if (in.need_tangent)
            {
              // Continuum tangent at the updated state (loading branch if on the yield surface).
              const bool plastic = yield_function(prm_, s) > -10 * set_.ftol * s.sigma.trace() / 3.;
              dealii::SymmetricTensor<4, dim> C;
              for (unsigned int k = 0; k < dim; ++k)
                for (unsigned int l = k; l < dim; ++l)
                  {
                    Tensor u = Tensor::Zero();
                    u(k, l) = u(l, k) = 1.; // symmetric unit strain
                    const Tensor ds = tangent_apply(prm_, set_, s, u, plastic);
                    const double w  = (k == l) ? 1. : 0.5; // C_ijkl = C_ijlk share the pair
                    for (unsigned int i = 0; i < dim; ++i)
                      for (unsigned int j = i; j < dim; ++j)
                        C[i][j][k][l] = unit * ds(i, j) * w;
                  }
              out.tangent[q] = C;
            }
        }
    }

    template <int dim>
    dealii::SymmetricTensor<4, dim> DafaliasManzariMaterial<dim>::elastic_stiffness() const
    {
      double G, K;
      elastic_moduli(prm_, p0, e0, set_.p_floor, G, K);
      G *= unit;
      K *= unit;
      dealii::SymmetricTensor<4, dim> C;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = k; l < dim; ++l)
              C[i][j][k][l] = (K - 2. * G / 3.) * (i == j) * (k == l) + G * ((i == k) * (j == l) + (i == l) * (j == k));
      return C;
    }

    template class DafaliasManzariMaterial<2>;
    template class DafaliasManzariMaterial<3>;
  } // namespace dafalias_manzari
} // namespace fracas

FRACAS_REGISTER_MATERIAL(fracas::dafalias_manzari::DafaliasManzariMaterial, "dafalias manzari",
                         "Dafalias-Manzari (2004) critical-state two-surface sand model (seed Ch. 3), small strain, "
                         "explicit Sloan-type substepping with drift correction; 3D and 2D plane strain. Tangent: "
                         "continuum elastoplastic (not consistent). Parameters in kPa; stresses out in Pa.")
