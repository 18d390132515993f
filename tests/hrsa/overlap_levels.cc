// Analytic cases for each level of the overlap hierarchy (seed §5.2.3): touching, separated,
// interpenetrating, rotated ellipsoids, crossed fibres.
#define BOOST_TEST_MODULE hrsa overlap levels
#include <boost/test/unit_test.hpp>

#include <fracas/hrsa/exact_overlap.h>
#include <fracas/hrsa/overlap.h>

#include <cmath>

using namespace fracas::hrsa;

namespace
{
  Inclusion sphere(const Vec3 &c, double r) { return make_inclusion(Shape::sphere, c, Mat3::Identity(), Vec3::Constant(r)); }
  ConvexPolyhedron cube(const Mat3 &R, const Vec3 &c, double h = 1.)
  {
    std::vector<Vec3> v;
    for (int i = 0; i < 8; ++i)
      v.push_back(Vec3(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h));
    std::vector<std::vector<int>> f = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    return make_polyhedron(v, f).transformed(R, c);
  }
  Mat3 rot(const Vec3 &axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }
} // namespace

BOOST_AUTO_TEST_CASE(polyhedra_are_convex_and_envelopes_contain_the_shapes)
{
  for (bool circ : {true, false})
    {
      const auto P = unit_sphere_48(circ);
      BOOST_TEST(P.faces.size() == 48u);
      BOOST_TEST(P.vertices.size() == 26u);
      // Centrally symmetric: 72 edges in 32 directions, 48 faces in 24 normal directions.
      BOOST_TEST(P.edge_directions.size() == 32u);
      BOOST_TEST(P.face_axes.size() == 24u);
      for (const auto &f : P.faces)
        for (const auto &v : P.vertices)
          BOOST_TEST(eq52_delta(P.vertices[f.a], P.vertices[f.b], P.vertices[f.c], v) <= 1e-12);
      double dmin = 1e9;
      for (const auto &f : P.faces)
        dmin = std::min(dmin, f.normal.dot(P.vertices[f.a]));
      if (circ)
        BOOST_TEST(dmin == 1., boost::test_tools::tolerance(1e-12)); // contains the unit ball
      else
        BOOST_TEST(P.max_vertex_distance(Vec3::Zero()) == 1., boost::test_tools::tolerance(1e-12));
    }
  const auto Q = unit_prism(12, true);
  BOOST_TEST(Q.faces.size() == 14u);
  BOOST_TEST(Q.edge_directions.size() == 7u); // axis + 6 cap directions
  for (const auto &f : Q.faces)
    {
      BOOST_TEST(f.normal.dot(Q.vertices[f.a]) >= 1. - 1e-12); // every plane at >= 1 from the axis
      for (const auto &v : Q.vertices)
        BOOST_TEST(eq52_delta(Q.vertices[f.a], Q.vertices[f.b], Q.vertices[f.c], v) <= 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(eq52_sign)
{
  // Triangle in z = 0, counter-clockwise seen from +z: +z is the outer side.
  const Vec3 A(0, 0, 0), B(1, 0, 0), C(0, 1, 0);
  BOOST_TEST(eq52_delta(A, B, C, Vec3(0.2, 0.2, 0.5)) > 0);
  BOOST_TEST(eq52_delta(A, B, C, Vec3(0.2, 0.2, -0.5)) < 0);
  BOOST_TEST(eq52_delta(A, B, C, Vec3(3, 4, 0)) == 0.);
  BOOST_TEST(eq52_delta(A, B, C, Vec3(0, 0, 2)) == 2.); // = twice the area times the height
}

BOOST_AUTO_TEST_CASE(level1_spheres_touching_separated_interpenetrating)
{
  const double eps = 1e-9;
  const auto   A   = sphere(Vec3::Zero(), 1.0);
  BOOST_TEST((level1_radial(A, sphere(Vec3(3.0 + eps, 0, 0), 2.0), 0.) == Verdict::separated));
  BOOST_TEST((level1_radial(A, sphere(Vec3(3.0 - eps, 0, 0), 2.0), 0.) == Verdict::overlap));
  BOOST_TEST((level1_radial(A, sphere(Vec3(0, 2.5, 0), 2.0), 0.) == Verdict::overlap));
  BOOST_TEST((level1_radial(A, sphere(Vec3(0, 0, 10), 2.0), 0.) == Verdict::separated));
  // Minimum gap 0.5: apart by 0.4 is too close, by 0.6 is fine.
  BOOST_TEST((level1_radial(A, sphere(Vec3(3.4, 0, 0), 2.0), 0.5) == Verdict::overlap));
  BOOST_TEST((level1_radial(A, sphere(Vec3(3.6, 0, 0), 2.0), 0.5) == Verdict::separated));
  // Non-spheres: far = separated, inscribed balls overlapping = overlap, between = undecided.
  const auto E1 = make_inclusion(Shape::ellipsoid, Vec3::Zero(), Mat3::Identity(), Vec3(3, 1, 1));
  BOOST_TEST((level1_radial(E1, make_inclusion(Shape::ellipsoid, Vec3(0, 20, 0), Mat3::Identity(), Vec3(3, 1, 1)), 0.) == Verdict::separated));
  BOOST_TEST((level1_radial(E1, make_inclusion(Shape::ellipsoid, Vec3(0, 0.5, 0), Mat3::Identity(), Vec3(3, 1, 1)), 0.) == Verdict::overlap));
  BOOST_TEST((level1_radial(E1, make_inclusion(Shape::ellipsoid, Vec3(0, 3, 0), Mat3::Identity(), Vec3(3, 1, 1)), 0.) == Verdict::undecided));
}

BOOST_AUTO_TEST_CASE(level2_node_inside_and_separating_plane)
{
  const Mat3 I = Mat3::Identity();
  const auto A = cube(I, Vec3::Zero());
  // A corner of the second cube pokes into the first: node-inside test says overlap.
  const Mat3 R = rot(Vec3(1, 1, 0), 0.3);
  BOOST_TEST((level2_separating_planes(A, cube(R, Vec3(1.7, 1.7, 1.7)), 0.) == Verdict::overlap));
  // Face-to-face, 0.1 apart: the face plane x = 1 separates.
  BOOST_TEST((level2_separating_planes(A, cube(I, Vec3(2.1, 0, 0)), 0.) == Verdict::separated));
  BOOST_TEST((level2_separating_planes(A, cube(I, Vec3(2.1, 0, 0)), 0.05) == Verdict::separated));
  BOOST_TEST((level2_separating_planes(A, cube(I, Vec3(2.1, 0, 0)), 0.15) != Verdict::separated));
  // Touching faces: the node-inside test counts "on the plane" as inside (Delta <= 0): overlap.
  BOOST_TEST((level2_separating_planes(A, cube(I, Vec3(2.0, 0.3, 0.2)), 0.) == Verdict::overlap));
  // Edge-edge crossing: no node inside, no face plane separates -> undecided (needs level 3).
  const Mat3 Rx = rot(Vec3::UnitX(), M_PI / 4), Ry = rot(Vec3::UnitY(), M_PI / 4);
  const double s2 = std::sqrt(2.);
  // Two cubes with edges along x and y, ridges facing each other along z.
  const auto Cx = cube(Rx, Vec3::Zero()), Cy_sep = cube(Ry, Vec3(0, 0, 2 * s2 + 0.05)),
             Cy_ov = cube(Ry, Vec3(0, 0, 2 * s2 - 0.05));
  BOOST_TEST((level2_separating_planes(Cx, Cy_sep, 0.) == Verdict::undecided));
  BOOST_TEST((level2_separating_planes(Cx, Cy_ov, 0.) == Verdict::undecided));
}

BOOST_AUTO_TEST_CASE(level3_edge_edge_axes_decide_crossed_ridges)
{
  const Mat3   Rx = rot(Vec3::UnitX(), M_PI / 4), Ry = rot(Vec3::UnitY(), M_PI / 4);
  const double s2 = std::sqrt(2.);
  const auto   Cx = cube(Rx, Vec3::Zero());
  BOOST_TEST((level3_separating_axes(Cx, cube(Ry, Vec3(0, 0, 2 * s2 + 0.05)), 0.) == Verdict::separated));
  BOOST_TEST((level3_separating_axes(Cx, cube(Ry, Vec3(0, 0, 2 * s2 - 0.05)), 0.) == Verdict::overlap));
  BOOST_TEST((level3_separating_axes(Cx, cube(Ry, Vec3(0, 0, 2 * s2 + 0.05)), 0.04) == Verdict::separated));
  BOOST_TEST((level3_separating_axes(Cx, cube(Ry, Vec3(0, 0, 2 * s2 + 0.05)), 0.06) == Verdict::overlap));
  // Without the edge-edge axes the face normals alone would not separate them:
  BOOST_TEST((level2_separating_planes(Cx, cube(Ry, Vec3(0, 0, 2 * s2 + 0.05)), 0.) == Verdict::undecided));
  // GJK on the polyhedra agrees.
  BOOST_TEST(!gjk_overlap(Cx, cube(Ry, Vec3(0, 0, 2 * s2 + 0.05))));
  BOOST_TEST(gjk_overlap(Cx, cube(Ry, Vec3(0, 0, 2 * s2 - 0.05))));
}

BOOST_AUTO_TEST_CASE(crossed_fibres)
{
  // Cylinders of radius 0.5, half length 5, along x and along y, offset along z. The 12-prism
  // envelope has a flat tangent to the circle facing +-z after the rotation below, so it is
  // exact in this direction: touching at dz = 1.
  OverlapChecker h(0.);
  const Mat3     Ry = rotation_from_angles(M_PI / 2, M_PI / 2, M_PI / 2); // local x -> y, local y -> z? checked below
  const Mat3     Rx = rotation_from_angles(0, M_PI / 2, M_PI / 2);
  BOOST_TEST((Rx.col(0) - Vec3::UnitX()).norm() < 1e-12);
  BOOST_TEST((Ry.col(0) - Vec3::UnitY()).norm() < 1e-12);
  BOOST_TEST(std::abs(std::abs(Rx.col(1)[2]) - 1.) < 1e-12); // a flat normal along z
  BOOST_TEST(std::abs(std::abs(Ry.col(1)[2]) - 1.) < 1e-12);
  for (Shape s : {Shape::cylinder, Shape::spherocylinder})
    {
      const auto A   = make_inclusion(s, Vec3::Zero(), Rx, Vec3(5, 0.5, 0.5));
      const auto Bap = make_inclusion(s, Vec3(0, 0, 1.0 + 1e-6), Ry, Vec3(5, 0.5, 0.5));
      const auto Bov = make_inclusion(s, Vec3(0, 0, 1.0 - 1e-6), Ry, Vec3(5, 0.5, 0.5));
      BOOST_TEST(!h.overlap(A, Bap));
      BOOST_TEST(h.overlap(A, Bov));
      BOOST_TEST(!gjk_overlap(A, Bap));
      BOOST_TEST(gjk_overlap(A, Bov));
      // Crossed at 60 degrees in parallel planes, and beyond the ends.
      const auto C = make_inclusion(s, Vec3(0, 0, 0.99), rotation_from_angles(M_PI / 3, M_PI / 2, M_PI / 2), Vec3(5, 0.5, 0.5));
      BOOST_TEST(h.overlap(A, C));
      const auto D = make_inclusion(s, Vec3(12.0, 0, 0.0), Ry, Vec3(5, 0.5, 0.5));
      BOOST_TEST(!h.overlap(A, D));
    }
  // Parallel fibres side by side along y: the prism's vertex radius exceeds r, so the envelope is
  // conservative: apart by 1.0e-6 the exact check says "apart", the hierarchy may say "overlap",
  // never the other way round; apart by 0.1 both say "apart".
  const auto A = make_inclusion(Shape::cylinder, Vec3::Zero(), Rx, Vec3(5, 0.5, 0.5));
  const auto B = make_inclusion(Shape::cylinder, Vec3(0, 1.1, 0), Rx, Vec3(5, 0.5, 0.5));
  BOOST_TEST(!h.overlap(A, B));
  BOOST_TEST(h.counters().pairs > 0u);
}

BOOST_AUTO_TEST_CASE(rotated_ellipsoids)
{
  OverlapChecker h(0.);
  const Vec3     ax(3, 1, 1);
  const auto     A = make_inclusion(Shape::ellipsoid, Vec3::Zero(), Mat3::Identity(), ax);
  // B along y (rotated 90 degrees about z): tip at y0 - 3, A's side at y = 1 -> contact at y0 = 4.
  const Mat3 Rz = rot(Vec3::UnitZ(), M_PI / 2);
  for (double y0 : {3.9, 3.99})
    {
      const auto B = make_inclusion(Shape::ellipsoid, Vec3(0, y0, 0), Rz, ax);
      BOOST_TEST(perram_wertheim(A, B) < 1.);
      BOOST_TEST(gjk_overlap(A, B));
      BOOST_TEST(h.overlap(A, B)); // must never say "apart" here
    }
  for (double y0 : {4.01, 4.1})
    {
      const auto B = make_inclusion(Shape::ellipsoid, Vec3(0, y0, 0), Rz, ax);
      BOOST_TEST(perram_wertheim(A, B) > 1.);
      BOOST_TEST(!gjk_overlap(A, B));
    }
  // Far enough for the conservative 48-face envelope (its planes are at most 1/cos^2 away).
  BOOST_TEST(!h.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, 6.0, 0), Rz, ax)));
  // Rotated by 45 degrees about z, side by side: Perram-Wertheim and GJK agree on both sides of
  // the contact distance found by bisection on PW.
  const Mat3 R45 = rot(Vec3::UnitZ(), M_PI / 4);
  double     lo = 0.5, hi = 8.;
  for (int k = 0; k < 60; ++k)
    {
      const double m = 0.5 * (lo + hi);
      (perram_wertheim(A, make_inclusion(Shape::ellipsoid, Vec3(0, m, 0), R45, ax)) < 1. ? lo : hi) = m;
    }
  BOOST_TEST(gjk_overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, lo * (1 - 1e-6), 0), R45, ax)));
  BOOST_TEST(!gjk_overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, hi * (1 + 1e-6), 0), R45, ax)));
  BOOST_TEST(h.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, lo * (1 - 1e-6), 0), R45, ax)));
  // Spheres as ellipsoids: PW contact exactly at the sum of radii.
  const auto S1 = make_inclusion(Shape::ellipsoid, Vec3::Zero(), Mat3::Identity(), Vec3(1, 1, 1));
  const auto S2 = make_inclusion(Shape::ellipsoid, Vec3(2.5, 0, 0), Mat3::Identity(), Vec3(1.5, 1.5, 1.5));
  BOOST_TEST(perram_wertheim(S1, S2) == 1., boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(counters_name_the_level_that_settled)
{
  OverlapChecker h(0.);
  const auto     A = make_inclusion(Shape::ellipsoid, Vec3::Zero(), Mat3::Identity(), Vec3(3, 1, 1));
  h.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, 30, 0), Mat3::Identity(), Vec3(3, 1, 1)));
  BOOST_TEST(h.counters().level1_separated == 1u);
  h.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, 0.1, 0), Mat3::Identity(), Vec3(3, 1, 1)));
  BOOST_TEST(h.counters().level1_overlap == 1u);
  h.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, 3.5, 0), Mat3::Identity(), Vec3(3, 1, 1)));
  BOOST_TEST(h.counters().level2_separated == 1u);
  h.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(5.0, 0, 0), Mat3::Identity(), Vec3(3, 1, 1)));
  BOOST_TEST(h.counters().level2_overlap == 1u);
  BOOST_TEST(h.counters().pairs == 4u);
  OverlapChecker s(0., CheckMode::sat_only);
  s.overlap(A, make_inclusion(Shape::ellipsoid, Vec3(0, 30, 0), Mat3::Identity(), Vec3(3, 1, 1)));
  BOOST_TEST(s.counters().level3_separated == 1u);
  BOOST_TEST(s.counters().level1_separated == 0u);
}
