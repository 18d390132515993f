#pragma once
// The effective softening strain of the unified regularization (seed Ch. 4, eqs. 4.33-4.38).
//
// Reading used (seed_notes item 4). With a damage model the unloading branch from the peak S0
// goes back to the origin, E* = S0 / k0 (eq. 4.35), so the hardening part of an effective strain
// on the softening branch is the elastic strain at the current stress, k_h = k0 f/S0, and the
// softening part is k_s = k - k_h (eq. 4.34). The history variables are the damage-surface radii
// along the material axes; for each axis the point's own radius rho (a strain of *this* point)
// splits as rho = k_h + k_s, and the damage law is evaluated at the regularized strain
//     x = k_h + ]k_s[                                              (eqs. 4.37, 4.38, 4.53)
// where ]k_s[ = a k_s + c is an affine regularization operator:
//     none:               a = 1,            c = 0      (x = rho, the local law)
//     rescaling:          a = h_e / h_ref,  c = 0      (eq. 4.53, seed_notes item 3)
//     staggered nonlocal: a = alpha*_II,    c = sum_{J != I} alpha*_IJ  _n k_s(J)  (eq. 4.45)
// Because the stress must follow the law at x, k_h = k0 psi(x) (psi: damage_law.h, capped at
// rho below the peak) depends on x: the split is the root of
//     g(x) = x - (1 - a) min(rho, k0 psi(x)) - a rho - c = 0,
// which is piecewise linear in x and is solved exactly segment by segment. It is unique when g
// increases, always for a <= 1 and for a > 1 when the rescaled law does not snap back
// (rescaling.h). The damage of the point along that axis is then w = 1 - k_h / rho: its stress is
// E k_h, the stress of the reference law at x.
//
// Gate (seed §4.3, before eq. 4.38: the local approach "as long as there is no softening
// response"). While rho <= k0 (the point's own surface has not left the onset surface along the
// axis) the operator is not applied: x = rho, k_s = 0, whatever a and c. Consequence for the
// staggered nonlocal operator: neighbours' softening cannot damage a point before its own
// strain reaches the onset; once it does, x jumps from k0 to about k0 + c (a staggered scheme
// accepts this jump; the neighbours' share c is from the last converged step). Plain C++.
#include <fracas/material/damage_law.h>

namespace fracas
{
  namespace damage
  {
    struct SofteningSplit
    {
      double hardening   = 0.; ///< k_h, eq. 4.35 (elastic strain at the current stress)
      double softening   = 0.; ///< k_s = rho - k_h, eq. 4.34 (the point's own)
      double regularized = 0.; ///< x = k_h + a k_s + c, where the law is evaluated (eq. 4.38)
    };

    /** Split the point's own effective strain rho (> 0) along one axis with onset k0 and
        failure k1 under the operator ]k_s[ = a k_s + c (c >= 0; a > 0, or a <= 0 for the
        over-nonlocal operator, where a k_s + c <= 0 gives x = k0, the peak, and otherwise the
        root past the peak, g being increasing there for every a <= 1). */
    SofteningSplit split_effective_strain(const DamageLaw &law, double rho, double k0, double k1,
                                          double a, double c);
  } // namespace damage
} // namespace fracas
