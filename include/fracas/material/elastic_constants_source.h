#pragma once
// Where a material's orthotropic elastic constants come from, when not typed into the .prm.
// Seed §4.2 computes the damage model's undamaged stiffness L "using direct homogenization" of a
// unit cell (eqs. 4.1-4.9). The homogenization lives in the RVE subsystem (source/rve), which
// depends on the core; so the core only defines this interface and a registry, and the RVE
// library registers its source ("unit cell") when it is linked in. A run that types its constants
// pays for no homogenization.
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/plugin_registry.h>

#include <array>
#include <string>

namespace fracas
{
  /** Orthotropic engineering constants in the material axes. */
  struct OrthotropicConstants
  {
    std::array<double, 3> E{};  ///< E1, E2, E3 (Pa)
    std::array<double, 3> nu{}; ///< nu12, nu13, nu23 (nu_ji / E_j = nu_ij / E_i)
    std::array<double, 3> G{};  ///< G23, G13, G12 (Pa)
    /** Largest off-orthotropic coupling of the source tensor, relative to its largest entry
        (0 for an exactly orthotropic tensor): how much the orthotropic reading discards. */
    double      non_orthotropy = 0.;
    std::string provenance; ///< one line for the log and summary.json
  };

  class ElasticConstantsSource
  {
  public:
    virtual ~ElasticConstantsSource() = default;
    /** The constants for a problem of dimension dim, called with prm inside the source's own
        subsection; path names it in errors (2D: constants that the plane problem does not use
        are filled with stated substitutes). Throws InputError. */
    virtual OrthotropicConstants constants(dealii::ParameterHandler &prm, const std::string &path,
                                           unsigned int dim) = 0;
  };

  using ElasticConstantsRegistry = PluginRegistry<ElasticConstantsSource>;
} // namespace fracas
