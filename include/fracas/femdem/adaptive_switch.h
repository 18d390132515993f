#pragma once
// Adaptive fidelity (issue 11 item 4): the rule that moves a point, once, from its cheap RVE slot
// (`dem elastic`, the stiffness probed from its own DEM cell) to a DEM slot. Shared by the
// quasi-static `fem dem` scene (footing) and the explicit `fem dem simple shear` scene (example c),
// which declare the same four parameters in their own subsections:
//   Adaptive criterion  none | strain invariant (sqrt(2/3 e':e') > threshold) | stress ratio (q/p > threshold)
//   Adaptive threshold  of the criterion
//   Neighbour radius    > 0: a point within this distance of a point that meets the criterion is switched
//                       too (not of one switched as a neighbour: the rule does not cascade)
//   Adaptive target RVE the rve-driven slot (1-based) the points switch to
// The decision is made on committed states and acts at the next evaluation (RveDriven::request_switch),
// where the target RVE adopts the point's state (a DEM cell is first driven along the point's strain).
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>

#include <fracas/rve/rve_driven.h>

#include <string>
#include <vector>

namespace fracas::femdem
{
  struct AdaptiveSwitch
  {
    std::string  criterion        = "none";
    double       threshold        = 1e300;
    double       neighbour_radius = 0.;
    unsigned int target_slot      = 2;

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm);
    bool        active() const { return criterion != "none"; }
    /** Refuses (exit 2, naming where + the entry) an active rule without an rve-driven material or
        with a target slot the material does not have. */
    void check(const rve::RveDriven<3> *rd, const std::string &where) const;
    /** The criterion's measure of a point (strain: total small strain; stress: tension positive). */
    double measure(const dealii::SymmetricTensor<2, 3> &stress, const dealii::SymmetricTensor<2, 3> &strain) const;
    /** Which points to switch now: not yet switched, and measure > threshold or (Neighbour radius > 0)
        within the radius of a point whose measure is > threshold. Every argument is indexed by point. */
    std::vector<bool> requests(const std::vector<bool> &switched, const std::vector<double> &measures,
                               const std::vector<dealii::Point<3>> &centres) const;
  };
} // namespace fracas::femdem
