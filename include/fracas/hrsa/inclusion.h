#pragma once
// Inclusion shapes of seed §5.2.1/§5.2.4: spheres, ellipsoids (semi-axes a, b, c; in-plane angle
// phi and out-of-plane angle theta, §5.2.4.3), straight chopped fibres as cylinders and
// spherocylinders (§5.2.4.1). Each inclusion carries its exact geometry (for volumes, voxel maps
// and the exact reference check) and a convex polyhedral envelope (for levels 2 and 3 of the
// overlap hierarchy).
#include <fracas/hrsa/polyhedron.h>

#include <memory>
#include <string>

namespace fracas::hrsa
{
  enum class Shape
  {
    sphere,
    ellipsoid,
    cylinder,       // local x is the axis; a = half length, b = c = radius
    spherocylinder  // segment of half length a along local x, radius b = c
  };

  std::string shape_name(Shape s);
  Shape       shape_from_name(const std::string &name); // throws std::invalid_argument

  /** How the polyhedral envelope is built. */
  struct EnvelopeOptions
  {
    bool circumscribed = true; // conservative envelope (contains the exact shape)
    int  prism_sides   = 12;   // sides of a fibre's prism
  };

  struct Inclusion
  {
    Shape shape = Shape::sphere;
    int   phase = 1; // 1 inclusion/fibre, 2 binder (FiberForm)
    Vec3  center = Vec3::Zero();
    Mat3  rotation = Mat3::Identity(); // columns: local axes in the cell frame
    Vec3  semi_axes = Vec3::Ones();    // (a, b, c); see Shape for fibres
    /** Radius of a ball about the centre that contains the envelope (level 1's R). */
    double bounding_radius = 1.;
    /** Radius of a ball about the centre that the exact shape contains. */
    double inscribed_radius = 1.;
    /** Envelope in the cell frame (null for spheres, built on demand). */
    std::shared_ptr<const ConvexPolyhedron> envelope;

    double volume() const;
    /** Exact point membership (closed set). */
    bool contains(const Vec3 &x) const;
    /** Support point of the exact shape in direction d (for the exact GJK reference). */
    Vec3 support(const Vec3 &d) const;
    /** Fibre axis end points (cylinders/spherocylinders): center -/+ a * axis. */
    Vec3 axis() const { return rotation.col(0); }
    /** Aspect ratio: length/diameter for fibres, a/c for ellipsoids, 1 for spheres. */
    double aspect_ratio() const;
    /** Translate (envelope too). */
    void translate(const Vec3 &t);
  };

  /** Build an inclusion; fills radii and (for non-spheres, or if force_envelope) the envelope. */
  Inclusion make_inclusion(Shape shape, const Vec3 &center, const Mat3 &rotation,
                           const Vec3 &semi_axes, const EnvelopeOptions &options = {},
                           bool force_envelope = false);

  /** Rotation taking local x to the direction (phi in-plane, theta out-of-plane from z), with
   *  spin psi about that axis: R = Rz(phi) Ry(theta - pi/2) Rx(psi). */
  Mat3 rotation_from_angles(double phi, double theta, double psi = 0.);
} // namespace fracas::hrsa
