#pragma once
// Boundary conditions on named boundaries, from the .prm section "Boundary conditions":
//   set Fixed                  = left: x y           (components set to zero)
//   set Symmetry               = bottom             (normal component zero; axis-aligned faces)
//   set Prescribed velocity    = left: x = 16.5     (m/s, ramped, seed eq. 4.54)
//   set Prescribed displacement= right: x = 1e-4    (m, ramped)
//   set Traction               = top: 0, -1e6       (Pa, ramped)
//   set Ramp time              = 1e-7               (s; linear ramp 0 -> 1 over [0, Ramp time])
//   set Hinged plate           = load: y = -5e-4; support_left: y = 0, pin x; support_right: y = 0
//       (m, ramped as a prescribed displacement; quasi-static newton integrator only, one MPI
//       rank, 2D). Each connected piece of the named boundary is a rigid plate on a hinge at
//       its centre x_c (the middle of its extent along the other axis): the given component of
//       its nodes is affine along that axis, u_y(x) = a + b (x - x_c), with the mean a prescribed
//       and the rotation b free (a linear multi-point constraint: the node farthest from x_c on
//       the +x side is the master, every other node j follows u_j = s_j u_m + (1 - s_j) a with
//       s_j = (x_j - x_c) / (x_m - x_c)), so the plate carries no moment. 'pin x' fixes the
//       other component at the node nearest x_c (no rigid-body drift). The reaction of the
//       boundary sums the force over all its plate nodes; the history gains
//       hinge_<boundary>[_k]_rotation (b) and _moment (sum_j f_j (x_j - x_c)) per plate.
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
      traction,
      hinged // Hinged plate: see the file comment (issue 5)
    };
    Type                       type;
    std::string                boundary; // a name of MeshScene::boundary_names()
    std::array<bool, 3>        components{{false, false, false}};
    std::array<double, 3>      value{{0., 0., 0.}};
    double                     ramp_time = 0.; // linear ramp, seed eq. (4.54)
    int                        pin_component = -1; // Hinged plate 'pin x': that component, else -1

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
