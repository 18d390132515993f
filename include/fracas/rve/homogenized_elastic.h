#pragma once
// The `homogenized elastic` RVE: a quadrature point served by the effective stiffness of a
// periodic unit cell, computed once per distinct cell by direct homogenization (seed §4.2,
// eqs. 4.1-4.9; periodic_homogenization.h) and shared by every point and every RVE object that
// names the same cell. Stress = C_eff : strain (total-strain driven) or
// stress_n + C_eff : strain increment (increment driven, as a DEM cell will be); tangent C_eff.
// Phase-average stresses follow from the influence functions M^beta (eq. 4.4).
#include <fracas/rve/periodic_homogenization.h>
#include <fracas/rve/rve.h>
#include <fracas/rve/unit_cell.h>

#include <memory>

namespace fracas
{
  namespace rve
  {
    template <int dim>
    class HomogenizedElasticState : public RVEPointState<dim>
    {
    public:
      std::unique_ptr<RVEPointState<dim>> clone() const override
      {
        return std::make_unique<HomogenizedElasticState<dim>>(*this);
      }
      std::vector<double> save() const override;
      void                restore(const std::vector<double> &data) override;
    };

    template <int dim>
    class HomogenizedElastic : public RVE<dim>
    {
    public:
      static void declare_parameters(dealii::ParameterHandler &prm);
      void        parse_parameters(dealii::ParameterHandler &prm) override;
      void        initialize(const MaterialContext &context) override;

      std::unique_ptr<RVEPointState<dim>> create_state(const dealii::Point<dim> &x) const override;
      std::unique_ptr<RVEPointState<dim>> adopt(const dealii::Point<dim>              &x,
                                                const dealii::SymmetricTensor<2, dim> &strain,
                                                const dealii::SymmetricTensor<2, dim> &stress) const override;
      void update(const RVEInput<dim> &in, const RVEPointState<dim> &committed, RVEPointState<dim> &updated,
                  RVEOutput<dim> &out) const override;
      dealii::SymmetricTensor<4, dim> elastic_stiffness() const override { return C; }
      double                          density() const override { return result->density; }

      /** Phase beta's average stress (components of C_full: 3D 11,22,33,23,13,12; 2D 11,22,33,12)
          at a macroscopic strain, <sigma>_beta = M^beta C_full E (eq. 4.4; 2D: plane strain). */
      Eigen::VectorXd phase_average_stress(unsigned int beta, const dealii::SymmetricTensor<2, dim> &strain) const;
      const HomogenizationResult &homogenization() const { return *result; }
      const UnitCellDescription  &unit_cell() const { return cell; }

      /** Build from a description in code (no parameter file). */
      void set_unit_cell(const UnitCellDescription &c, bool increment_driven = false);

    private:
      UnitCellDescription                         cell;
      bool                                        increment_driven = false;
      std::shared_ptr<const HomogenizationResult> result;
      dealii::SymmetricTensor<4, dim>             C;
    };
  } // namespace rve
} // namespace fracas
