#pragma once
// Convex polyhedra for the overlap hierarchy of seed §5.2.3: the 48-face ellipsoid of Fig. 5.7
// and the N-sided prism of a straight chopped fibre (§5.2.4.1). Plain C++/Eigen.
#include <Eigen/Dense>

#include <vector>

namespace fracas::hrsa
{
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;

  /** A face: its first three nodes A, B, C (counter-clockwise seen from outside, as eq. 5.2
   *  assumes), its outward unit normal and the norm of (B-A)x(C-A) (to turn the determinant of
   *  eq. 5.2 into a signed distance). */
  struct Face
  {
    int    a, b, c;
    Vec3   normal;
    double area2;
  };

  struct ConvexPolyhedron
  {
    std::vector<Vec3> vertices;
    std::vector<Face> faces;
    /** Unit directions of the edges, parallel ones merged (the edge set E of §5.2.3.3). */
    std::vector<Vec3> edge_directions;
    /** Unique face-normal directions (parallel faces merged), for the separating-axis test. */
    std::vector<Vec3> face_axes;

    /** Apply x -> center + M x to a reference polyhedron and recompute normals/edges. */
    ConvexPolyhedron transformed(const Mat3 &M, const Vec3 &center) const;
    /** Shift every vertex by t (normals and edges unchanged). */
    void translate(const Vec3 &t);
    double volume() const;
    double max_vertex_distance(const Vec3 &from) const;
  };

  /** Build faces/normals/edge and face axes from vertices and polygon index lists (CCW outside). */
  ConvexPolyhedron make_polyhedron(const std::vector<Vec3> &vertices,
                                   const std::vector<std::vector<int>> &polygons);

  /**
   * Fig. 5.7: the unit sphere as a 48-face polyhedron (8 meridians, 4 latitude bands: 16 polar
   * triangles + 16 quads split into 32 triangles; 26 nodes). circumscribed = true scales it so
   * that every face plane lies at distance >= 1 from the centre: the polyhedron then CONTAINS the
   * ball, and after the affine map diag(a,b,c) it contains the ellipsoid (a conservative
   * envelope). circumscribed = false keeps the nodes on the sphere (inscribed, as drawn in the
   * seed; a "no overlap" of inscribed polyhedra does not prove the ellipsoids are apart).
   */
  ConvexPolyhedron unit_sphere_48(bool circumscribed);

  /** Regular n-gon prism along local x, |x| <= 1, circumscribing (flats tangent to) the unit
   *  circle in the y-z plane when circumscribed, else nodes on the circle. One flat faces +y. */
  ConvexPolyhedron unit_prism(int n_sides, bool circumscribed);
} // namespace fracas::hrsa
