// Convex polyhedra for levels 2 and 3 of the hierarchy (seed §5.2.3.2-3, Fig. 5.7).
#include <fracas/hrsa/polyhedron.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace fracas::hrsa
{
  namespace
  {
    // Add direction d (unit) to list unless it is parallel (or anti-parallel) to one there.
    void add_unique_direction(std::vector<Vec3> &list, const Vec3 &d)
    {
      for (const auto &e : list)
        if (e.cross(d).squaredNorm() < 1e-18)
          return;
      list.push_back(d);
    }

    void finish(ConvexPolyhedron &P, const std::vector<std::vector<int>> &polygons)
    {
      P.faces.clear();
      P.edge_directions.clear();
      P.face_axes.clear();
      std::map<std::pair<int, int>, bool> seen;
      for (const auto &poly : polygons)
        {
          const Vec3 &A = P.vertices[poly[0]], &B = P.vertices[poly[1]], &C = P.vertices[poly[2]];
          const Vec3  n = (B - A).cross(C - A);
          Face        f{poly[0], poly[1], poly[2], n.normalized(), n.norm()};
          P.faces.push_back(f);
          add_unique_direction(P.face_axes, f.normal);
          for (std::size_t k = 0; k < poly.size(); ++k)
            {
              int i = poly[k], j = poly[(k + 1) % poly.size()];
              if (i > j)
                std::swap(i, j);
              if (seen.count({i, j}))
                continue;
              seen[{i, j}] = true;
              add_unique_direction(P.edge_directions, (P.vertices[j] - P.vertices[i]).normalized());
            }
        }
    }
  } // namespace

  ConvexPolyhedron make_polyhedron(const std::vector<Vec3> &vertices,
                                   const std::vector<std::vector<int>> &polygons)
  {
    ConvexPolyhedron P;
    P.vertices = vertices;
    // Keep the polygon lists for transformed copies: stored implicitly through faces would lose
    // quads' fourth node for edges, so transformed() re-derives edges from the reference edges.
    finish(P, polygons);
    return P;
  }

  ConvexPolyhedron ConvexPolyhedron::transformed(const Mat3 &M, const Vec3 &center) const
  {
    ConvexPolyhedron P;
    P.vertices.reserve(vertices.size());
    for (const auto &v : vertices)
      P.vertices.push_back(center + M * v);
    const Mat3 N = M.inverse().transpose(); // normals map with the inverse transpose
    P.faces = faces;
    for (auto &f : P.faces)
      {
        const Vec3 n = (P.vertices[f.b] - P.vertices[f.a]).cross(P.vertices[f.c] - P.vertices[f.a]);
        f.area2      = n.norm();
        f.normal     = n / f.area2;
      }
    for (const auto &n : face_axes)
      P.face_axes.push_back((N * n).normalized());
    for (const auto &e : edge_directions)
      P.edge_directions.push_back((M * e).normalized());
    return P;
  }

  void ConvexPolyhedron::translate(const Vec3 &t)
  {
    for (auto &v : vertices)
      v += t;
  }

  double ConvexPolyhedron::volume() const
  {
    // Faces are triangles' planes of possibly larger polygons; use the divergence theorem on a
    // fan about the centroid of the nodes for triangle faces only (all our faces are triangles or
    // planar polygons; volume() is only used in tests on triangulated polyhedra).
    Vec3 c = Vec3::Zero();
    for (const auto &v : vertices)
      c += v;
    c /= double(vertices.size());
    double V = 0.;
    for (const auto &f : faces)
      V += (vertices[f.a] - c).dot((vertices[f.b] - c).cross(vertices[f.c] - c)) / 6.;
    return V;
  }

  double ConvexPolyhedron::max_vertex_distance(const Vec3 &from) const
  {
    double r = 0.;
    for (const auto &v : vertices)
      r = std::max(r, (v - from).norm());
    return r;
  }

  ConvexPolyhedron unit_sphere_48(const bool circumscribed)
  {
    // Fig. 5.7: 8 meridians x 4 latitude bands -> 2 poles + 3 rings of 8 nodes = 26 nodes,
    // 8 + 8 polar triangles + 2 x 8 quads (each split in two) = 48 triangular faces.
    const int           nm = 8;
    std::vector<Vec3>   v;
    v.push_back(Vec3(0, 0, 1)); // north pole 0
    for (int ring = 1; ring <= 3; ++ring)
      {
        const double th = ring * M_PI / 4.;
        for (int k = 0; k < nm; ++k)
          {
            const double ph = 2. * M_PI * k / nm + (ring % 2 == 0 ? M_PI / nm : 0.);
            v.push_back(Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
          }
      }
    v.push_back(Vec3(0, 0, -1)); // south pole 25
    auto id = [&](int ring, int k) { return 1 + (ring - 1) * nm + ((k % nm) + nm) % nm; };
    std::vector<std::vector<int>> tri;
    for (int k = 0; k < nm; ++k)
      tri.push_back({0, id(1, k), id(1, k + 1)});
    // Rings are staggered by half a step on ring 2, so bands are naturally triangulated.
    for (int k = 0; k < nm; ++k)
      {
        // band ring1-ring2: ring2 node k sits between ring1 nodes k and k+1
        tri.push_back({id(1, k), id(2, k), id(1, k + 1)});
        tri.push_back({id(1, k + 1), id(2, k), id(2, k + 1)});
        // band ring2-ring3: ring2 node k sits between ring3 nodes k and k+1
        tri.push_back({id(2, k), id(3, k), id(3, k + 1)});
        tri.push_back({id(2, k), id(3, k + 1), id(2, k + 1)});
      }
    for (int k = 0; k < nm; ++k)
      tri.push_back({25, id(3, k + 1), id(3, k)});
    // Orient every triangle outward (robust to the index order above).
    for (auto &t : tri)
      {
        const Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
        if (n.dot(v[t[0]] + v[t[1]] + v[t[2]]) < 0)
          std::swap(t[1], t[2]);
      }
    if (circumscribed)
      {
        double dmin = std::numeric_limits<double>::max();
        for (const auto &t : tri)
          {
            const Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
            dmin         = std::min(dmin, n.dot(v[t[0]]));
          }
        for (auto &x : v)
          x /= dmin;
      }
    return make_polyhedron(v, tri);
  }

  ConvexPolyhedron unit_prism(const int n, const bool circumscribed)
  {
    const double      rho = circumscribed ? 1. / std::cos(M_PI / n) : 1.;
    std::vector<Vec3> v;
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k < n; ++k)
        {
          const double al = (2 * k + 1) * M_PI / n;
          v.push_back(Vec3(side == 0 ? -1. : 1., rho * std::cos(al), rho * std::sin(al)));
        }
    std::vector<std::vector<int>> polys;
    std::vector<int>              cap0, cap1;
    for (int k = 0; k < n; ++k)
      {
        cap0.push_back(n - 1 - k); // x = -1, seen from -x: reversed order
        cap1.push_back(n + k);
      }
    polys.push_back(cap0);
    polys.push_back(cap1);
    for (int k = 0; k < n; ++k)
      {
        const int k1 = (k + 1) % n;
        polys.push_back({k, k1, n + k1, n + k});
      }
    for (auto &p : polys)
      {
        const Vec3 n3 = (v[p[1]] - v[p[0]]).cross(v[p[2]] - v[p[0]]);
        Vec3       c  = Vec3::Zero();
        for (int i : p)
          c += v[i];
        if (n3.dot(c) < 0)
          std::reverse(p.begin(), p.end());
      }
    return make_polyhedron(v, polys);
  }
} // namespace fracas::hrsa
