// The adaptive-fidelity switching rule shared by the FEM x DEM scenes (see adaptive_switch.h).
#include <fracas/core/input_error.h>
#include <fracas/femdem/adaptive_switch.h>
#include <fracas/femdem/explicit_box.h>

#include <algorithm>
#include <cmath>

namespace fracas::femdem
{
  void AdaptiveSwitch::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Adaptive criterion", "none", dealii::Patterns::Selection("none|strain invariant|stress ratio"),
                      "Switch a point to slot `Adaptive target RVE` of the rve-driven material once (committed "
                      "state): strain invariant: equivalent deviatoric strain sqrt(2/3 e:e) > threshold; stress "
                      "ratio: q/p > threshold.");
    prm.declare_entry("Adaptive threshold", "1e300", dealii::Patterns::Double(0), "Of the criterion.");
    prm.declare_entry("Neighbour radius", "0", dealii::Patterns::Double(0),
                      "If > 0: a point within this distance (m) of a point that meets the criterion is switched too "
                      "(not of one switched as a neighbour: the rule does not cascade).");
    prm.declare_entry("Adaptive target RVE", "2", dealii::Patterns::Integer(1, 3), "The rve-driven slot points switch to.");
  }

  void AdaptiveSwitch::parse_parameters(dealii::ParameterHandler &prm)
  {
    criterion        = prm.get("Adaptive criterion");
    threshold        = prm.get_double("Adaptive threshold");
    neighbour_radius = prm.get_double("Neighbour radius");
    target_slot      = prm.get_integer("Adaptive target RVE");
  }

  void AdaptiveSwitch::check(const rve::RveDriven<3> *rd, const std::string &where) const
  {
    if (!active())
      return;
    require(rd != nullptr, where + "Adaptive criterion", "needs the rve-driven material");
    require_rve_slot(*rd, target_slot, where + "Adaptive target RVE");
  }

  double AdaptiveSwitch::measure(const dealii::SymmetricTensor<2, 3> &stress,
                                 const dealii::SymmetricTensor<2, 3> &strain) const
  {
    if (criterion == "strain invariant")
      return std::sqrt(2. / 3. * (dealii::deviator(strain) * dealii::deviator(strain)));
    if (criterion == "stress ratio")
      {
        const double p = -dealii::trace(stress) / 3.;
        return std::sqrt(1.5 * (dealii::deviator(stress) * dealii::deviator(stress))) / std::max(p, 1e-300);
      }
    return 0.;
  }

  std::vector<bool> AdaptiveSwitch::requests(const std::vector<bool> &switched, const std::vector<double> &measures,
                                             const std::vector<dealii::Point<3>> &centres) const
  {
    const std::size_t n = switched.size();
    std::vector<bool> req(n, false);
    if (!active())
      return req;
    std::vector<bool> meets(n);
    for (std::size_t e = 0; e < n; ++e)
      meets[e] = measures[e] > threshold, req[e] = !switched[e] && meets[e];
    // neighbours of the points that meet the criterion now (not of those switched as neighbours: the
    // rule does not cascade, which in an explicit scene would sweep the mesh one radius per step)
    if (neighbour_radius > 0)
      for (std::size_t e = 0; e < n; ++e)
        if (!switched[e] && !req[e])
          for (std::size_t f = 0; f < n; ++f)
            if (meets[f] && centres[e].distance(centres[f]) <= neighbour_radius)
              {
                req[e] = true;
                break;
              }
    return req;
  }
} // namespace fracas::femdem
