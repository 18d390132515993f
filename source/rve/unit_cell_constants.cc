// Elastic-constants source "unit cell" (seed §4.2, eqs. 4.1-4.9): the orthotropic damage
// material's undamaged L from periodic homogenization of a unit cell, read as orthotropic
// engineering constants in the cell axes (= the material axes). Registered here, in the RVE
// library, because the homogenization depends on the core and not the other way round
// (include/fracas/material/elastic_constants_source.h).
#include <fracas/core/input_error.h>
#include <fracas/material/elastic_constants_source.h>
#include <fracas/rve/periodic_homogenization.h>
#include <fracas/rve/unit_cell.h>

#include <cmath>
#include <sstream>

namespace fracas
{
  namespace rve
  {
    namespace
    {
      class UnitCellConstants : public ElasticConstantsSource
      {
      public:
        static void declare_parameters(dealii::ParameterHandler &prm)
        {
          UnitCellDescription::declare_parameters(prm);
        }

        OrthotropicConstants constants(dealii::ParameterHandler &prm, const std::string &path,
                                       const unsigned int dim) override
        {
          UnitCellDescription cell;
          cell.parse_parameters(prm, dim, path);
          const auto r = homogenize(cell);
          const Eigen::MatrixXd &C = r->C_full;
          const unsigned int     n = C.rows(); // 6 (3D) or 4 (2D: 11, 22, 33, 12)
          const unsigned int     n_normal = 3;
          double                 coupling = 0.;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              if (i != j && (i >= n_normal || j >= n_normal))
                coupling = std::max(coupling, std::abs(C(i, j)));
          OrthotropicConstants c;
          c.non_orthotropy = coupling / C.cwiseAbs().maxCoeff();
          if (c.non_orthotropy > 1e-3)
            throw InputError(path + "/Cell type",
                             "the homogenized tensor of this cell is not orthotropic in the cell "
                             "axes (normal-shear or shear-shear coupling " +
                               std::to_string(c.non_orthotropy) +
                               " of its largest entry > 1e-3); orthotropic damage cannot use it");
          const EngineeringConstants &e = r->constants;
          c.E  = {{e.E[0], e.E[1], e.E[2]}};
          c.nu = {{e.nu[0][1], e.nu[0][2], e.nu[1][2]}};
          // 2D homogenizes no out-of-plane shear; a plane problem never uses G23, G13, so G12
          // stands in for them (it keeps the 3D stiffness positive definite).
          c.G = {{std::isfinite(e.G23) ? e.G23 : e.G12, std::isfinite(e.G13) ? e.G13 : e.G12, e.G12}};
          std::ostringstream s;
          s << "unit cell (" << dim << "D periodic homogenization, " << r->n_cells << " cells, "
            << r->n_dofs << " dofs): E = " << c.E[0] << ", " << c.E[1] << ", " << c.E[2]
            << " Pa; nu12 nu13 nu23 = " << c.nu[0] << ", " << c.nu[1] << ", " << c.nu[2]
            << "; G23 G13 G12 = " << c.G[0] << ", " << c.G[1] << ", " << c.G[2] << " Pa";
          c.provenance = s.str();
          return c;
        }
      };
    } // namespace
  } // namespace rve
} // namespace fracas

FRACAS_REGISTER_PLUGIN(::fracas::ElasticConstantsSource, ::fracas::rve::UnitCellConstants, "unit cell",
                       "Orthotropic constants from periodic homogenization of a unit cell (seed §4.2).")
