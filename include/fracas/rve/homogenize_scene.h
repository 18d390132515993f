#pragma once
// Scene `homogenize`: solve one periodic unit cell (seed §4.2) and report its effective tensor in
// Voigt notation, engineering constants, the symmetric-positive-definite check, the phase volume
// fractions, the Voigt/Reuss (and for isotropic phases Hashin-Shtrikman) bounds, and the cost.
// Files: homogenization.txt (the report), effective_stiffness.csv (the Voigt matrix) and,
// if asked, influence_functions.csv (M^beta of eq. 4.4).
#include <fracas/core/scene.h>
#include <fracas/rve/periodic_homogenization.h>
#include <fracas/rve/unit_cell.h>

namespace fracas
{
  namespace rve
  {
    class HomogenizeScene : public Scene
    {
    public:
      static void declare_parameters(dealii::ParameterHandler &prm);
      void        parse_parameters(dealii::ParameterHandler &prm) override;
      void        run(RunContext &context) override;

      const HomogenizationResult &result() const { return res; }
      /** The text written to homogenization.txt. */
      const std::string &report() const { return text; }

    private:
      UnitCellDescription  cell;
      bool                 write_influence = false;
      HomogenizationResult res;
      std::string          text;
    };
  } // namespace rve
} // namespace fracas
