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
//       'spreader' (on a boundary of exactly two pieces, e.g. 'load: y = -5e-4, spreader'): the
//       two plates hang from a rigid spreader beam pinned between their hinges x_1 < x_2, as in
//       a test rig's four-point fixture: the prescribed value is the pivot's, (1 - b) a_1 + b a_2
//       = a, and the plates' difference is free, so they carry the forces F_1 / F_2 = (1 - b) / b
//       instead of equal displacements (one crack can localize). 'spreader b' puts the pivot at
//       x_1 + b (x_2 - x_1), 0 < b < 1 (default 0.5, equal forces; b != 0.5 is a deterministic
//       imperfection of the rig). Masters: the +x node of plate 1 and the two end nodes of
//       plate 2; the history gains
//       hinge_<boundary>_k_force and _displacement (its mean a_k) per plate.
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
    bool                       spreader      = false; // Hinged plate 'spreader': see the file comment
    double                     spreader_pivot = 0.5;  // 'spreader b': the pivot at x_1 + b (x_2 - x_1)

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
