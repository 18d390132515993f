// The hierarchy of overlap checks, seed §5.2.3 (Fig. 5.1): radial distance (5.2.3.1), separating
// planes with eq. (5.2) (5.2.3.2), separating axes with eq. (5.3) (5.2.3.3).
#include <fracas/hrsa/overlap.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracas::hrsa
{
  void OverlapCounters::add(const OverlapCounters &o)
  {
    pairs += o.pairs;
    level1_separated += o.level1_separated;
    level1_overlap += o.level1_overlap;
    level2_separated += o.level2_separated;
    level2_overlap += o.level2_overlap;
    level3_separated += o.level3_separated;
    level3_overlap += o.level3_overlap;
  }

  // --- Level 1: §5.2.3.1 ---------------------------------------------------------------------
  Verdict level1_radial(const Inclusion &A, const Inclusion &B, const double gap)
  {
    const double d2 = (A.center - B.center).squaredNorm();
    if (A.shape == Shape::sphere && B.shape == Shape::sphere)
      {
        // Two spheres: level 1 is exact.
        const double s = A.semi_axes[0] + B.semi_axes[0] + gap;
        return d2 >= s * s ? Verdict::separated : Verdict::overlap;
      }
    const double Rs = A.bounding_radius + B.bounding_radius + gap;
    if (d2 >= Rs * Rs)
      return Verdict::separated;
    // Both shapes contain their inscribed balls, so balls closer than gap mean shapes closer than
    // gap.
    const double rg = A.inscribed_radius + B.inscribed_radius + gap;
    if (d2 < rg * rg)
      return Verdict::overlap;
    return Verdict::undecided;
  }

  // --- Level 2: §5.2.3.2, eq. (5.2) ------------------------------------------------------------
  double eq52_delta(const Vec3 &A, const Vec3 &B, const Vec3 &C, const Vec3 &P)
  {
    // | xB-xA yB-yA zB-zA ; xC-xA yC-yA zC-zA ; x-xA y-yA z-zA | = ((B-A) x (C-A)) . (P-A)
    Eigen::Matrix3d M;
    M.row(0) = (B - A).transpose();
    M.row(1) = (C - A).transpose();
    M.row(2) = (P - A).transpose();
    return M.determinant();
  }

  namespace
  {
    // Faces of F against the nodes of N. Returns separated if one face plane of F has every node
    // of N more than gap outside; overlap if a node of N is on/inside every face of F.
    Verdict planes_one_way(const ConvexPolyhedron &F, const ConvexPolyhedron &N, const double gap)
    {
      const std::size_t nn = N.vertices.size();
      // inside[k]: node k of N is on the inner side of all faces of F seen so far
      thread_local std::vector<char> inside;
      inside.assign(nn, 1);
      for (const auto &f : F.faces)
        {
          const Vec3 &A = F.vertices[f.a], &B = F.vertices[f.b], &C = F.vertices[f.c];
          bool        all_out = true;
          for (std::size_t k = 0; k < nn; ++k)
            {
              const double delta = eq52_delta(A, B, C, N.vertices[k]);
              if (delta > 0)
                inside[k] = 0;
              if (!(delta > gap * f.area2)) // signed distance = delta / |(B-A)x(C-A)|
                all_out = false;
            }
          if (all_out)
            return Verdict::separated;
        }
      for (std::size_t k = 0; k < nn; ++k)
        if (inside[k])
          return Verdict::overlap;
      return Verdict::undecided;
    }
  } // namespace

  Verdict level2_separating_planes(const ConvexPolyhedron &A, const ConvexPolyhedron &B, const double gap)
  {
    const Verdict v = planes_one_way(A, B, gap);
    if (v != Verdict::undecided)
      return v;
    return planes_one_way(B, A, gap);
  }

  // --- Level 3: §5.2.3.3, eq. (5.3) ------------------------------------------------------------
  namespace
  {
    inline void project(const ConvexPolyhedron &P, const Vec3 &D, double &lo, double &hi)
    {
      lo = std::numeric_limits<double>::max();
      hi = -lo;
      for (const auto &v : P.vertices)
        {
          const double x = D.dot(v);
          lo             = std::min(lo, x);
          hi             = std::max(hi, x);
        }
    }
    // Intervals I1, I2 of eq. (5.3) on unit axis D more than gap apart?
    inline bool separates(const ConvexPolyhedron &A, const ConvexPolyhedron &B, const Vec3 &D, const double gap)
    {
      double a0, a1, b0, b1;
      project(A, D, a0, a1);
      project(B, D, b0, b1);
      return b0 - a1 > gap || a0 - b1 > gap;
    }
  } // namespace

  Verdict level3_separating_axes(const ConvexPolyhedron &A, const ConvexPolyhedron &B, const double gap)
  {
    for (const auto &n : A.face_axes)
      if (separates(A, B, n, gap))
        return Verdict::separated;
    for (const auto &n : B.face_axes)
      if (separates(A, B, n, gap))
        return Verdict::separated;
    for (const auto &ea : A.edge_directions)
      for (const auto &eb : B.edge_directions)
        {
          const Vec3   D  = ea.cross(eb);
          const double n2 = D.squaredNorm();
          if (n2 < 1e-20) // parallel edges: their axes are covered by the face normals
            continue;
          if (separates(A, B, D / std::sqrt(n2), gap))
            return Verdict::separated;
        }
    return Verdict::overlap;
  }

  // --- Closed forms --------------------------------------------------------------------------
  double segment_distance(const Vec3 &p0, const Vec3 &p1, const Vec3 &q0, const Vec3 &q1,
                          double &s, double &t)
  {
    // Ericson, Real-Time Collision Detection, §5.1.9.
    const Vec3   d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    const double eps = 1e-300;
    if (a <= eps && e <= eps)
      {
        s = t = 0;
        return r.norm();
      }
    if (a <= eps)
      {
        s = 0;
        t = std::clamp(f / e, 0., 1.);
      }
    else
      {
        const double c = d1.dot(r);
        if (e <= eps)
          {
            t = 0;
            s = std::clamp(-c / a, 0., 1.);
          }
        else
          {
            const double b = d1.dot(d2), den = a * e - b * b;
            s = den > 1e-14 * a * e ? std::clamp((b * f - c * e) / den, 0., 1.) : 0.;
            t = (b * s + f) / e;
            if (t < 0)
              {
                t = 0;
                s = std::clamp(-c / a, 0., 1.);
              }
            else if (t > 1)
              {
                t = 1;
                s = std::clamp((b - c) / a, 0., 1.);
              }
          }
      }
    return (p0 + s * d1 - (q0 + t * d2)).norm();
  }

  Verdict spherocylinder_pair(const Inclusion &A, const Inclusion &B, const double gap)
  {
    double     s, t;
    const Vec3 ua = A.semi_axes[0] * A.axis(), ub = B.semi_axes[0] * B.axis();
    const double d = segment_distance(A.center - ua, A.center + ua, B.center - ub, B.center + ub, s, t);
    return d >= A.semi_axes[1] + B.semi_axes[1] + gap ? Verdict::separated : Verdict::overlap;
  }

  // --- The hierarchy -------------------------------------------------------------------------
  bool OverlapChecker::overlap(const Inclusion &A, const Inclusion &B)
  {
    ++counters_.pairs;
    const bool both_sc = A.shape == Shape::spherocylinder && B.shape == Shape::spherocylinder;
    if (mode_ == CheckMode::hierarchy || (A.shape == Shape::sphere && B.shape == Shape::sphere))
      {
        const Verdict v1 = level1_radial(A, B, gap_);
        if (v1 == Verdict::separated)
          return ++counters_.level1_separated, false;
        if (v1 == Verdict::overlap)
          return ++counters_.level1_overlap, true;
      }
    if (both_sc)
      {
        const bool o = spherocylinder_pair(A, B, gap_) == Verdict::overlap;
        o ? ++counters_.level3_overlap : ++counters_.level3_separated;
        return o;
      }
    if (!A.envelope || !B.envelope)
      {
        // A sphere against a polyhedral shape: give the sphere an envelope on the fly.
        const Inclusion A2 = A.envelope ? A : make_inclusion(A.shape, A.center, A.rotation, A.semi_axes, {}, true);
        const Inclusion B2 = B.envelope ? B : make_inclusion(B.shape, B.center, B.rotation, B.semi_axes, {}, true);
        --counters_.pairs;
        return overlap(A2, B2);
      }
    if (mode_ == CheckMode::hierarchy)
      {
        const Verdict v2 = level2_separating_planes(*A.envelope, *B.envelope, gap_);
        if (v2 == Verdict::separated)
          return ++counters_.level2_separated, false;
        if (v2 == Verdict::overlap)
          return ++counters_.level2_overlap, true;
      }
    const Verdict v3 = level3_separating_axes(*A.envelope, *B.envelope, gap_);
    if (v3 == Verdict::separated)
      return ++counters_.level3_separated, false;
    return ++counters_.level3_overlap, true;
  }
} // namespace fracas::hrsa
