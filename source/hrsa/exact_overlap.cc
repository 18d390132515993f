// Exact reference checks for the tests: GJK on support functions, Perram-Wertheim for ellipsoids.
#include <fracas/hrsa/exact_overlap.h>

#include <array>
#include <cmath>
#include <functional>

namespace fracas::hrsa
{
  namespace
  {
    using Support = std::function<Vec3(const Vec3 &)>;

    // Reduce the simplex (newest point last) to the feature nearest the origin and set the new
    // search direction; true if the origin is enclosed.
    bool line_case(std::array<Vec3, 4> &s, int &n, Vec3 &d)
    {
      const Vec3 a = s[1], b = s[0], ab = b - a, ao = -a;
      if (ab.dot(ao) > 0)
        {
          d = ab.cross(ao).cross(ab);
          if (d.squaredNorm() < 1e-30 * ab.squaredNorm() * ao.squaredNorm())
            return true; // origin on the segment
        }
      else
        {
          s[0] = a;
          n    = 1;
          d    = ao;
        }
      return false;
    }

    bool triangle_case(std::array<Vec3, 4> &s, int &n, Vec3 &d)
    {
      const Vec3 a = s[2], b = s[1], c = s[0];
      const Vec3 ab = b - a, ac = c - a, ao = -a, abc = ab.cross(ac);
      if (abc.cross(ac).dot(ao) > 0)
        {
          if (ac.dot(ao) > 0)
            {
              s[0] = c, s[1] = a, n = 2;
              d = ac.cross(ao).cross(ac);
              return false;
            }
          s[0] = b, s[1] = a, n = 2;
          return line_case(s, n, d);
        }
      if (ab.cross(abc).dot(ao) > 0)
        {
          s[0] = b, s[1] = a, n = 2;
          return line_case(s, n, d);
        }
      const double side = abc.dot(ao);
      if (std::abs(side) < 1e-15 * abc.norm() * (a.norm() + 1e-300))
        return true; // origin in the triangle
      if (side > 0)
        d = abc;
      else
        {
          s[0] = b, s[1] = c, s[2] = a;
          d = -abc;
        }
      return false;
    }

    bool tetra_case(std::array<Vec3, 4> &s, int &n, Vec3 &d)
    {
      const Vec3 a = s[3];
      const int faces[3][2] = {{2, 1}, {1, 0}, {0, 2}};
      // the three faces that contain the newest point a = s[3]
      for (int f = 0; f < 3; ++f)
        {
          const Vec3 &p = s[faces[f][0]], &q = s[faces[f][1]];
          int         o = 0; // the vertex opposite this face
          while (o == faces[f][0] || o == faces[f][1] || o == 3)
            ++o;
          Vec3 nrm = (p - a).cross(q - a);
          if (nrm.dot(s[o] - a) > 0)
            nrm = -nrm;
          if (nrm.dot(-a) > 0)
            {
              const Vec3 P = p, Q = q;
              s[0] = P, s[1] = Q, s[2] = a, n = 3;
              return triangle_case(s, n, d);
            }
        }
      return true;
    }

    bool gjk(const Support &SA, const Support &SB, Vec3 d)
    {
      if (d.squaredNorm() < 1e-30)
        d = Vec3::UnitX();
      auto S = [&](const Vec3 &dir) { return Vec3(SA(dir) - SB(-dir)); };
      std::array<Vec3, 4> s;
      int                 n = 1;
      s[0]                  = S(d);
      d                     = -s[0];
      for (int it = 0; it < 200; ++it)
        {
          if (d.squaredNorm() < 1e-30)
            return true;
          const Vec3 a = S(d);
          if (a.dot(d) < 0)
            return false; // a separating direction: the Minkowski difference misses the origin
          s[n++] = a;
          bool enclosed = false;
          if (n == 2)
            enclosed = line_case(s, n, d);
          else if (n == 3)
            enclosed = triangle_case(s, n, d);
          else
            enclosed = tetra_case(s, n, d);
          if (enclosed)
            return true;
        }
      return true; // not converged: treat as overlap (conservative)
    }
  } // namespace

  bool gjk_overlap(const Inclusion &A, const Inclusion &B, const double gap)
  {
    const Support SA = [&](const Vec3 &d) {
      const double nd = d.norm();
      return Vec3(A.support(d) + (nd > 0 ? gap / nd : 0.) * d);
    };
    const Support SB = [&](const Vec3 &d) { return B.support(d); };
    return gjk(SA, SB, B.center - A.center);
  }

  bool gjk_overlap(const ConvexPolyhedron &A, const ConvexPolyhedron &B)
  {
    auto sup = [](const ConvexPolyhedron &P) {
      return [&P](const Vec3 &d) {
        int    best = 0;
        double m    = d.dot(P.vertices[0]);
        for (std::size_t k = 1; k < P.vertices.size(); ++k)
          if (const double x = d.dot(P.vertices[k]); x > m)
            m = x, best = int(k);
        return P.vertices[best];
      };
    };
    return gjk(sup(A), sup(B), B.vertices[0] - A.vertices[0]);
  }

  double perram_wertheim(const Inclusion &A, const Inclusion &B)
  {
    // A^-1 = R D^2 R^T for x^T A x <= 1.
    const Mat3 Ai = A.rotation * A.semi_axes.cwiseAbs2().asDiagonal() * A.rotation.transpose();
    const Mat3 Bi = B.rotation * B.semi_axes.cwiseAbs2().asDiagonal() * B.rotation.transpose();
    const Vec3 r  = B.center - A.center;
    auto       F  = [&](const double l) {
      const Mat3 C = (1. - l) * Ai + l * Bi;
      return l * (1. - l) * r.dot(C.ldlt().solve(r));
    };
    // F is concave in lambda: golden-section search finds its maximum.
    double       lo = 0., hi = 1.;
    const double g  = 0.5 * (std::sqrt(5.) - 1.);
    double       x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = F(x1), f2 = F(x2);
    for (int it = 0; it < 80; ++it)
      {
        if (f1 < f2)
          lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = F(x2);
        else
          hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = F(x1);
      }
    return std::max(f1, f2);
  }
} // namespace fracas::hrsa
