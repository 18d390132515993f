#include <fracas/core/input_error.h>
#include <fracas/rve/homogenized_elastic.h>

#include <stdexcept>

namespace fracas
{
  namespace rve
  {
    namespace
    {
      template <int dim>
      constexpr unsigned int n_sym = dim * (dim + 1) / 2;
    }

    template <int dim>
    std::vector<double> HomogenizedElasticState<dim>::save() const
    {
      std::vector<double> v;
      for (unsigned int k = 0; k < n_sym<dim>; ++k)
        v.push_back(this->strain.access_raw_entry(k));
      for (unsigned int k = 0; k < n_sym<dim>; ++k)
        v.push_back(this->stress.access_raw_entry(k));
      return v;
    }

    template <int dim>
    void HomogenizedElasticState<dim>::restore(const std::vector<double> &v)
    {
      if (v.size() != 2 * n_sym<dim>)
        throw std::invalid_argument("homogenized elastic RVE state: expected " + std::to_string(2 * n_sym<dim>) +
                                    " values, got " + std::to_string(v.size()));
      for (unsigned int k = 0; k < n_sym<dim>; ++k)
        {
          this->strain.access_raw_entry(k) = v[k];
          this->stress.access_raw_entry(k) = v[n_sym<dim> + k];
        }
    }

    template <int dim>
    void HomogenizedElastic<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      UnitCellDescription::declare_parameters(prm);
      prm.declare_entry("Driven by", "total strain", dealii::Patterns::Selection("total strain|strain increment"),
                        "total strain: stress = C_eff : strain; strain increment: stress_n + C_eff : "
                        "strain increment (the same answer for an elastic cell; the DEM cell's mode).");
    }

    template <int dim>
    void HomogenizedElastic<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      cell.parse_parameters(prm, dim, this->parameter_path);
      increment_driven = prm.get("Driven by") == "strain increment";
    }

    template <int dim>
    void HomogenizedElastic<dim>::set_unit_cell(const UnitCellDescription &c, const bool inc)
    {
      cell             = c;
      increment_driven = inc;
      require(cell.dim == dim, cell.parameter("Cell type"), "unit cell dimension differs from the problem's");
    }

    template <int dim>
    void HomogenizedElastic<dim>::initialize(const MaterialContext &ctx)
    {
      this->context = ctx;
      result        = homogenize(cell); // cached: once per distinct cell
      C             = effective_stiffness<dim>(*result, dim == 2 ? ctx.plane : PlaneCondition::three_d);
    }

    template <int dim>
    std::unique_ptr<RVEPointState<dim>> HomogenizedElastic<dim>::create_state(const dealii::Point<dim> &) const
    {
      return std::make_unique<HomogenizedElasticState<dim>>();
    }

    template <int dim>
    std::unique_ptr<RVEPointState<dim>>
    HomogenizedElastic<dim>::adopt(const dealii::Point<dim> &, const dealii::SymmetricTensor<2, dim> &strain,
                                   const dealii::SymmetricTensor<2, dim> &) const
    {
      // An elastic cell has no history: its stress at the adopted strain is C_eff : strain.
      auto s    = std::make_unique<HomogenizedElasticState<dim>>();
      s->strain = strain;
      s->stress = C * strain;
      return s;
    }

    template <int dim>
    void HomogenizedElastic<dim>::update(const RVEInput<dim> &in, const RVEPointState<dim> &committed,
                                         RVEPointState<dim> &updated, RVEOutput<dim> &out) const
    {
      if (increment_driven)
        {
          updated.strain = committed.strain + in.strain_increment;
          updated.stress = committed.stress + C * in.strain_increment;
        }
      else
        {
          updated.strain = in.strain;
          updated.stress = C * in.strain;
        }
      out.stress                    = updated.stress;
      out.tangent                   = C;
      out.stored_energy_density     = 0.5 * (updated.stress * updated.strain);
      out.dissipated_energy_density = 0.;
    }

    template <int dim>
    Eigen::VectorXd HomogenizedElastic<dim>::phase_average_stress(const unsigned int beta,
                                                                  const dealii::SymmetricTensor<2, dim> &e) const
    {
      const unsigned int n = result->C_full.rows();
      Eigen::VectorXd    E = Eigen::VectorXd::Zero(n);
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          E(full_index(dim, i, j)) = (i == j ? 1. : 2.) * e[i][j];
      return result->stress_influence.at(beta) * (result->C_full * E);
    }

    template class HomogenizedElasticState<2>;
    template class HomogenizedElasticState<3>;
    template class HomogenizedElastic<2>;
    template class HomogenizedElastic<3>;
  } // namespace rve
} // namespace fracas

FRACAS_REGISTER_RVE(fracas::rve::HomogenizedElastic, "homogenized elastic",
                    "Effective stiffness of a periodic elastic unit cell by direct homogenization (seed "
                    "§4.2), computed once per distinct cell; stress = C_eff : strain, tangent C_eff (exact).")
