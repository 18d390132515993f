#pragma once
// Boundary conditions on named boundaries, from the .prm section "Boundary conditions":
//   set Fixed                  = left: x y           (components set to zero)
//   set Symmetry               = bottom             (normal component zero; axis-aligned faces)
//   set Prescribed velocity    = left: x = 16.5     (m/s, ramped, seed eq. 4.54)
//   set Prescribed displacement= right: x = 1e-4    (m, ramped)
//   set Traction               = top: 0, -1e6       (Pa, ramped)
//   set Ramp time              = 1e-7               (s; linear ramp 0 -> 1 over [0, Ramp time])
// Several boundaries are separated by ';'.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace fracas
{
  struct BoundaryCondition
  {
    enum class Type
    {
      fixed,
      symmetry,
      velocity,
      displacement,
      traction
    };
    Type                       type;
    std::string                boundary; // a name of MeshScene::boundary_names()
    std::array<bool, 3>        components{{false, false, false}};
    std::array<double, 3>      value{{0., 0., 0.}};
    double                     ramp_time = 0.; // linear ramp, seed eq. (4.54)

    /** Ramp factor at time t: t / ramp_time for t < ramp_time, 1 after. */
    double ramp(const double t) const
    {
      return (ramp_time > 0. && t < ramp_time) ? t / ramp_time : 1.;
    }
    /** Integral of ramp(s) ds from 0 to t (for displacements under a velocity ramp). */
    double ramp_integral(const double t) const
    {
      if (ramp_time > 0. && t < ramp_time)
        return 0.5 * t * t / ramp_time;
      return t - 0.5 * ramp_time;
    }
  };

  void declare_boundary_condition_parameters(dealii::ParameterHandler &prm);
  /** prm at top level; names are checked against the scene's boundary names. */
  std::vector<BoundaryCondition>
  parse_boundary_conditions(dealii::ParameterHandler &prm,
                            const std::map<std::string, dealii::types::boundary_id> &names,
                            unsigned int dim);
} // namespace fracas
