#pragma once
// The three-level overlap hierarchy of seed §5.2.3 (Fig. 5.1, Fig. 5.3), each level its own
// function, plus the checker that chains them and counts which level settled each pair.
//
// Every level answers "separated" (distance >= gap proven), "overlap" (closer than gap, proven
// for the envelopes) or "undecided". A pair is accepted only if some level PROVES separation, so
// a false "no overlap" can only come from a wrong level, which the tests look for.
#include <fracas/hrsa/inclusion.h>

#include <cstdint>

namespace fracas::hrsa
{
  enum class Verdict
  {
    separated,
    overlap,
    undecided
  };

  /** Level 1 (§5.2.3.1): radial distance of bounding spheres. |AB| >= R_A + R_B + gap: separated
   *  (the seed's 2R for equal inclusions); |AB| < r_A + r_B with inscribed radii r: overlap. */
  Verdict level1_radial(const Inclusion &A, const Inclusion &B, double gap);

  /** Level 2 (§5.2.3.2): method of separating planes with the node-inside test of eq. (5.2).
   *  A node of one envelope on or inside every face plane of the other: overlap. All nodes of
   *  one envelope more than gap outside one face plane of the other: separated. */
  Verdict level2_separating_planes(const ConvexPolyhedron &A, const ConvexPolyhedron &B, double gap);

  /** The determinant of eq. (5.2): > 0 when P is on the outer side of triangle ABC. */
  double eq52_delta(const Vec3 &A, const Vec3 &B, const Vec3 &C, const Vec3 &P);

  /** Level 3 (§5.2.3.3, eq. 5.3): separating axis theorem for convex polyhedra. Axes: the face
   *  normals of both and the cross products of one edge of each. Separated if on some axis the
   *  projection intervals are more than gap apart; otherwise overlap (for gap = 0 this is exact
   *  for polyhedra; for gap > 0 it is conservative: it may call "too close" a pair whose
   *  distance is slightly above gap). Never undecided. */
  Verdict level3_separating_axes(const ConvexPolyhedron &A, const ConvexPolyhedron &B, double gap);

  /** Closed form for two spherocylinders: segment-segment distance vs r_A + r_B + gap. */
  Verdict spherocylinder_pair(const Inclusion &A, const Inclusion &B, double gap);

  /** Closest points of segments [p0,p1], [q0,q1]: returns the distance, sets parameters s,t. */
  double segment_distance(const Vec3 &p0, const Vec3 &p1, const Vec3 &q0, const Vec3 &q1,
                          double &s, double &t);

  struct OverlapCounters
  {
    std::uint64_t pairs = 0;
    std::uint64_t level1_separated = 0, level1_overlap = 0;
    std::uint64_t level2_separated = 0, level2_overlap = 0;
    std::uint64_t level3_separated = 0, level3_overlap = 0;
    void          add(const OverlapCounters &o);
  };

  enum class CheckMode
  {
    hierarchy, // level 1 -> level 2 -> level 3
    sat_only   // level 3 alone on every pair (seed Fig. 5.8 (b))
  };

  class OverlapChecker
  {
  public:
    explicit OverlapChecker(double gap = 0., CheckMode mode = CheckMode::hierarchy)
      : gap_(gap), mode_(mode)
    {}
    /** True if A and B are closer than gap (or interpenetrate). */
    bool overlap(const Inclusion &A, const Inclusion &B);
    const OverlapCounters &counters() const { return counters_; }
    void                   reset_counters() { counters_ = OverlapCounters(); }
    double                 gap() const { return gap_; }
    CheckMode              mode() const { return mode_; }

  private:
    double          gap_;
    CheckMode       mode_;
    OverlapCounters counters_;
  };
} // namespace fracas::hrsa
