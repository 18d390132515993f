#pragma once
// Reference checks used by the tests to judge the hierarchy: GJK on the EXACT shapes (support
// functions of the true ellipsoid, cylinder, spherocylinder), and the Perram-Wertheim contact
// function for two ellipsoids. Not part of the seed; they are the "exact check" of issue #9.
#include <fracas/hrsa/inclusion.h>

namespace fracas::hrsa
{
  /** GJK boolean test on exact shapes, A inflated by gap. If GJK does not terminate within its
   *  iteration cap (near-touching) it returns true (overlap). */
  bool gjk_overlap(const Inclusion &A, const Inclusion &B, double gap = 0.);
  /** GJK on two polyhedra (exact for polyhedra). */
  bool gjk_overlap(const ConvexPolyhedron &A, const ConvexPolyhedron &B);

  /** Perram & Wertheim (1985): max over lambda in [0,1] of
   *  F = lambda (1-lambda) r^T [(1-lambda) A^-1 + lambda B^-1]^-1 r; ellipsoids overlap iff max F < 1.
   *  Returns max F. Spheres count as ellipsoids. */
  double perram_wertheim(const Inclusion &A, const Inclusion &B);
} // namespace fracas::hrsa
