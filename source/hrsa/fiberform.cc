// FiberForm binders, seed §5.2.4.2 step 2.
#include <fracas/hrsa/fiberform.h>

#include <cmath>

namespace fracas::hrsa
{
  FiberFormReport add_binders(UnitCell &cell, const FiberFormOptions &opt)
  {
    FiberFormReport   rep;
    std::vector<int>  fibres;
    for (std::size_t i = 0; i < cell.inclusions.size(); ++i)
      if (cell.inclusions[i].phase == 1 &&
          (cell.inclusions[i].shape == Shape::cylinder || cell.inclusions[i].shape == Shape::spherocylinder))
        fibres.push_back(int(i));
    rep.fibres = long(fibres.size());
    std::vector<int>       bonds(cell.inclusions.size(), 0);
    std::vector<Inclusion> binders;
    const double           L = cell.L;
    // "For each fibre, loop over all the other fibres and calculate the nearest distances."
    for (std::size_t p = 0; p < fibres.size(); ++p)
      for (std::size_t q = p + 1; q < fibres.size(); ++q)
        {
          const Inclusion &A = cell.inclusions[fibres[p]], &B = cell.inclusions[fibres[q]];
          Vec3             shift = Vec3::Zero();
          if (cell.periodic)
            for (int i = 0; i < 3; ++i)
              {
                const double d = B.center[i] - A.center[i];
                shift[i]       = d > 0.5 * L ? -L : (d < -0.5 * L ? L : 0.);
              }
          const Vec3   cb = B.center + shift;
          if ((cb - A.center).norm() > A.bounding_radius + B.bounding_radius + opt.binder_length)
            continue;
          const Vec3   ua = A.semi_axes[0] * A.axis(), ub = B.semi_axes[0] * B.axis();
          double       s, t;
          const double d = segment_distance(A.center - ua, A.center + ua, cb - ub, cb + ub, s, t);
          if (d - A.semi_axes[1] - B.semi_axes[1] >= opt.binder_length)
            continue;
          const Vec3 pa = A.center - ua + 2. * s * ua, pb = cb - ub + 2. * t * ub;
          const Vec3 mid = 0.5 * (pa + pb), dir = pb - pa;
          const double len = dir.norm();
          if (len < 1e-12)
            continue;
          // A binder cylinder from pa to pb (its ends inside the fibres); orient local x along it.
          const Vec3 x = dir / len;
          Vec3       y = x.cross(std::abs(x[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized();
          Mat3       R;
          R.col(0) = x, R.col(1) = y, R.col(2) = x.cross(y);
          Inclusion b = make_inclusion(Shape::cylinder, mid, R, Vec3(0.5 * len, opt.binder_radius, opt.binder_radius));
          b.phase     = 2;
          if (cell.periodic)
            for (int i = 0; i < 3; ++i)
              b.center[i] -= L * std::floor(b.center[i] / L); // envelope unused for binders
          b.envelope.reset();
          binders.push_back(b);
          ++bonds[fibres[p]];
          ++bonds[fibres[q]];
        }
    for (int f : fibres)
      if (bonds[f] >= 2)
        ++rep.fibres_with_two_or_more_bonds;
    rep.binders = long(binders.size());
    cell.inclusions.insert(cell.inclusions.end(), binders.begin(), binders.end());
    return rep;
  }
} // namespace fracas::hrsa
