// Inclusion shapes (seed §5.2.1, §5.2.4.1, §5.2.4.3) and their polyhedral envelopes.
#include <fracas/hrsa/inclusion.h>

#include <cmath>
#include <stdexcept>

namespace fracas::hrsa
{
  std::string shape_name(const Shape s)
  {
    switch (s)
      {
        case Shape::sphere: return "sphere";
        case Shape::ellipsoid: return "ellipsoid";
        case Shape::cylinder: return "cylinder";
        case Shape::spherocylinder: return "spherocylinder";
      }
    return "?";
  }

  Shape shape_from_name(const std::string &n)
  {
    if (n == "sphere") return Shape::sphere;
    if (n == "ellipsoid") return Shape::ellipsoid;
    if (n == "cylinder") return Shape::cylinder;
    if (n == "spherocylinder") return Shape::spherocylinder;
    throw std::invalid_argument("unknown shape '" + n + "' (sphere|ellipsoid|cylinder|spherocylinder)");
  }

  Mat3 rotation_from_angles(const double phi, const double theta, const double psi)
  {
    const Mat3 Rz = Eigen::AngleAxisd(phi, Vec3::UnitZ()).toRotationMatrix();
    const Mat3 Ry = Eigen::AngleAxisd(theta - M_PI / 2., Vec3::UnitY()).toRotationMatrix();
    const Mat3 Rx = Eigen::AngleAxisd(psi, Vec3::UnitX()).toRotationMatrix();
    return Rz * Ry * Rx;
  }

  double Inclusion::volume() const
  {
    const double a = semi_axes[0], b = semi_axes[1], c = semi_axes[2];
    switch (shape)
      {
        case Shape::sphere:
        case Shape::ellipsoid: return 4. / 3. * M_PI * a * b * c;
        case Shape::cylinder: return M_PI * b * b * 2. * a;
        case Shape::spherocylinder: return M_PI * b * b * 2. * a + 4. / 3. * M_PI * b * b * b;
      }
    return 0.;
  }

  double Inclusion::aspect_ratio() const
  {
    switch (shape)
      {
        case Shape::sphere: return 1.;
        case Shape::ellipsoid: return semi_axes.maxCoeff() / semi_axes.minCoeff();
        case Shape::cylinder: return semi_axes[0] / semi_axes[1];
        case Shape::spherocylinder: return (semi_axes[0] + semi_axes[1]) / semi_axes[1];
      }
    return 1.;
  }

  bool Inclusion::contains(const Vec3 &x) const
  {
    const Vec3 l = rotation.transpose() * (x - center);
    switch (shape)
      {
        case Shape::sphere: return l.squaredNorm() <= semi_axes[0] * semi_axes[0];
        case Shape::ellipsoid: return l.cwiseQuotient(semi_axes).squaredNorm() <= 1.;
        case Shape::cylinder:
          return std::abs(l[0]) <= semi_axes[0] && l[1] * l[1] + l[2] * l[2] <= semi_axes[1] * semi_axes[1];
        case Shape::spherocylinder:
          {
            const double s = std::max(-semi_axes[0], std::min(semi_axes[0], l[0]));
            return (l - Vec3(s, 0, 0)).squaredNorm() <= semi_axes[1] * semi_axes[1];
          }
      }
    return false;
  }

  Vec3 Inclusion::support(const Vec3 &d) const
  {
    const Vec3 l = rotation.transpose() * d;
    Vec3       p = Vec3::Zero();
    switch (shape)
      {
        case Shape::sphere:
        case Shape::ellipsoid:
          {
            const Vec3 q = semi_axes.cwiseProduct(l); // D R^T d
            const double nq = q.norm();
            if (nq > 0)
              p = semi_axes.cwiseProduct(q) / nq;
            break;
          }
        case Shape::cylinder:
          {
            p[0]            = l[0] >= 0 ? semi_axes[0] : -semi_axes[0];
            const double nr = std::hypot(l[1], l[2]);
            if (nr > 0)
              {
                p[1] = semi_axes[1] * l[1] / nr;
                p[2] = semi_axes[1] * l[2] / nr;
              }
            break;
          }
        case Shape::spherocylinder:
          {
            const double nl = l.norm();
            p[0]            = l[0] >= 0 ? semi_axes[0] : -semi_axes[0];
            if (nl > 0)
              p += semi_axes[1] * l / nl;
            break;
          }
      }
    return center + rotation * p;
  }

  void Inclusion::translate(const Vec3 &t)
  {
    center += t;
    if (envelope)
      {
        auto e = std::make_shared<ConvexPolyhedron>(*envelope);
        e->translate(t);
        envelope = e;
      }
  }

  namespace
  {
    const ConvexPolyhedron &reference_sphere(const bool circ)
    {
      static const ConvexPolyhedron c = unit_sphere_48(true), i = unit_sphere_48(false);
      return circ ? c : i;
    }
    const ConvexPolyhedron &reference_prism(const int n, const bool circ)
    {
      static thread_local int              cached_n = -1;
      static thread_local ConvexPolyhedron c, i;
      if (n != cached_n)
        {
          c        = unit_prism(n, true);
          i        = unit_prism(n, false);
          cached_n = n;
        }
      return circ ? c : i;
    }
  } // namespace

  Inclusion make_inclusion(const Shape shape, const Vec3 &center, const Mat3 &rotation,
                           const Vec3 &semi_axes, const EnvelopeOptions &options,
                           const bool force_envelope)
  {
    Inclusion I;
    I.shape     = shape;
    I.center    = center;
    I.rotation  = rotation;
    I.semi_axes = semi_axes;
    if (shape == Shape::sphere)
      I.semi_axes = Vec3::Constant(semi_axes[0]);
    if (shape == Shape::cylinder || shape == Shape::spherocylinder)
      I.semi_axes[2] = I.semi_axes[1];
    if (I.semi_axes.minCoeff() <= 0 || !I.semi_axes.allFinite())
      throw std::invalid_argument("inclusion semi-axes must be positive and finite");
    const double a = I.semi_axes[0], b = I.semi_axes[1];
    switch (shape)
      {
        case Shape::sphere:
          I.bounding_radius = I.inscribed_radius = a;
          break;
        case Shape::ellipsoid:
          I.inscribed_radius = I.semi_axes.minCoeff();
          I.bounding_radius  = I.semi_axes.maxCoeff();
          break;
        case Shape::cylinder:
          I.inscribed_radius = std::min(a, b);
          I.bounding_radius  = std::hypot(a, b);
          break;
        case Shape::spherocylinder:
          I.inscribed_radius = b;
          I.bounding_radius  = a + b;
          break;
      }
    const bool need = force_envelope || shape == Shape::ellipsoid || shape == Shape::cylinder ||
                      (shape == Shape::sphere && force_envelope);
    if (need)
      {
        const Mat3 M = rotation * I.semi_axes.asDiagonal();
        if (shape == Shape::cylinder)
          I.envelope = std::make_shared<ConvexPolyhedron>(
            reference_prism(options.prism_sides, options.circumscribed).transformed(M, center));
        else if (shape == Shape::spherocylinder)
          {
            // A prism of the full length 2(a+b) and radius b: a conservative envelope.
            const Mat3 M2 = rotation * Vec3(a + b, b, b).asDiagonal();
            I.envelope    = std::make_shared<ConvexPolyhedron>(
              reference_prism(options.prism_sides, options.circumscribed).transformed(M2, center));
          }
        else
          I.envelope = std::make_shared<ConvexPolyhedron>(
            reference_sphere(options.circumscribed).transformed(M, center));
        // Level 1's R must bound the envelope, not only the exact shape.
        I.bounding_radius = std::max(I.bounding_radius, I.envelope->max_vertex_distance(center));
        // ...and level 1's r must lie inside the envelope as well as inside the exact shape.
        for (const auto &f : I.envelope->faces)
          I.inscribed_radius =
            std::min(I.inscribed_radius, f.normal.dot(I.envelope->vertices[f.a] - center));
      }
    return I;
  }
} // namespace fracas::hrsa
