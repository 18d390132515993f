// Linear isotropic and linear orthotropic elasticity (small strain). No internal variables.
#include <deal.II/base/numbers.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/material/elasticity.h>
#include <fracas/material/interface.h>

#include <cmath>

namespace fracas
{
  /** Shared evaluate(): sigma = C : eps, W = 1/2 sigma : eps. */
  template <int dim>
  class ElasticBase : public Material<dim>
  {
  public:
    void evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override
    {
      for (unsigned int q = 0; q < in.n_points(); ++q)
        {
          out.stress[q]                = C * in.strain[q];
          out.stored_energy_density[q] = 0.5 * (out.stress[q] * in.strain[q]);
          out.dissipated_energy_density[q] = 0.;
          if (in.need_tangent)
            out.tangent[q] = C;
        }
    }
    double                          density() const override { return rho; }
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override { return C; }

  protected:
    double                          rho = 0;
    dealii::SymmetricTensor<4, 3>   C3;
    dealii::SymmetricTensor<4, dim> C;

    void initialize(const MaterialContext &context) override
    {
      Material<dim>::initialize(context);
      C = reduce_stiffness<dim>(C3, context.plane);
    }
  };

  template <int dim>
  class LinearElastic : public ElasticBase<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Density", "8000", dealii::Patterns::Double(0.), "Mass density (kg/m^3).");
      prm.declare_entry("Young's modulus", "190e9", dealii::Patterns::Double(0.),
                        "Young's modulus E (Pa).");
      prm.declare_entry("Poisson's ratio", "0.3", dealii::Patterns::Double(-1., 0.5),
                        "Poisson's ratio nu, -1 < nu < 0.5.");
    }
    void parse_parameters(dealii::ParameterHandler &prm) override
    {
      const std::string p = "Material model/Linear elastic/";
      this->rho           = prm.get_double("Density");
      const double E      = prm.get_double("Young's modulus");
      const double nu     = prm.get_double("Poisson's ratio");
      require(this->rho > 0, p + "Density", "must be positive");
      require(E > 0, p + "Young's modulus", "must be positive");
      require(nu > -1. && nu < 0.5, p + "Poisson's ratio", "must lie in (-1, 0.5)");
      this->C3 = isotropic_stiffness(E, nu);
    }
  };

  template <int dim>
  class LinearOrthotropic : public ElasticBase<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Double;
      prm.declare_entry("Density", "2000", Double(0.), "Mass density (kg/m^3).");
      for (const char *e : {"E1", "E2", "E3"})
        prm.declare_entry(e, "10e9", Double(0.), std::string("Young's modulus ") + e +
                                                   " along material axis (Pa).");
      for (const char *e : {"nu12", "nu13", "nu23"})
        prm.declare_entry(e, "0.2", Double(-1., 1.),
                          std::string("Poisson's ratio ") + e + " (nu_ij = -eps_j/eps_i).");
      for (const char *e : {"G12", "G13", "G23"})
        prm.declare_entry(e, "4e9", Double(0.), std::string("Shear modulus ") + e + " (Pa).");
      prm.declare_entry("Material axis angle", "0", Double(-360., 360.),
                        "2D: angle from global x to material axis 1 (degrees).");
      prm.declare_entry("Material axis 1", "1, 0, 0", dealii::Patterns::List(Double(), 3, 3),
                        "3D: direction of material axis 1 (normalized).");
      prm.declare_entry("Material axis 2", "0, 1, 0", dealii::Patterns::List(Double(), 3, 3),
                        "3D: direction of material axis 2 (orthogonalized against axis 1).");
    }
    void parse_parameters(dealii::ParameterHandler &prm) override
    {
      const std::string p = "Material model/Linear orthotropic/";
      this->rho           = prm.get_double("Density");
      require(this->rho > 0, p + "Density", "must be positive");
      try
        {
          const auto O = orthotropic_stiffness(prm.get_double("E1"), prm.get_double("E2"),
                                               prm.get_double("E3"), prm.get_double("nu12"),
                                               prm.get_double("nu13"), prm.get_double("nu23"),
                                               prm.get_double("G12"), prm.get_double("G13"),
                                               prm.get_double("G23"));
          this->C3 = rotate(O, material_axes(prm, p));
        }
      catch (const std::invalid_argument &e)
        {
          throw InputError(p + "E1..G23", e.what());
        }
    }

    /** Columns are the material axes in global coordinates. */
    static dealii::Tensor<2, 3> material_axes(dealii::ParameterHandler &prm, const std::string &p)
    {
      if (dim == 2)
        return in_plane_rotation(prm.get_double("Material axis angle") * dealii::numbers::PI /
                                 180.);
      const auto read = [&](const char *name) {
        const auto v = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get(name)));
        return dealii::Tensor<1, 3>({v[0], v[1], v[2]});
      };
      dealii::Tensor<1, 3> a1 = read("Material axis 1"), a2 = read("Material axis 2");
      require(a1.norm() > 0, p + "Material axis 1", "must be a nonzero vector");
      a1 /= a1.norm();
      a2 -= (a2 * a1) * a1;
      require(a2.norm() > 1e-12, p + "Material axis 2", "must not be parallel to axis 1");
      a2 /= a2.norm();
      const dealii::Tensor<1, 3> a3 = dealii::cross_product_3d(a1, a2);
      dealii::Tensor<2, 3>       Q;
      for (unsigned int i = 0; i < 3; ++i)
        {
          Q[i][0] = a1[i];
          Q[i][1] = a2[i];
          Q[i][2] = a3[i];
        }
      return Q;
    }
  };
} // namespace fracas

FRACAS_REGISTER_MATERIAL(fracas::LinearElastic, "linear elastic",
                         "Linear isotropic elasticity, small strain (tangent exact).")
FRACAS_REGISTER_MATERIAL(fracas::LinearOrthotropic, "linear orthotropic",
                         "Linear orthotropic elasticity in material axes (angle in 2D, two "
                         "vectors in 3D), small strain (tangent exact).")
