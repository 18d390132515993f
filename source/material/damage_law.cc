// Damage laws G (seed eqs. 4.19-4.22, Table 4.2); see damage_law.h for the normalized form.
#include <fracas/material/damage_law.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fracas
{
  namespace damage
  {
    double DamageLaw::shape(const double s) const
    {
      if (s <= 0.)
        return phi.front();
      if (s >= 1.)
        return phi.back();
      const auto   it = std::upper_bound(xi.begin(), xi.end(), s);
      const size_t j  = static_cast<size_t>(it - xi.begin()); // xi[j-1] <= s < xi[j]
      const double t  = (s - xi[j - 1]) / (xi[j] - xi[j - 1]);
      return phi[j - 1] + t * (phi[j] - phi[j - 1]);
    }

    double DamageLaw::peak_ratio(const double x, const double k0, const double k1) const
    {
      const double a = std::abs(x);
      if (a <= k0)
        return 1.;
      if (a >= k1)
        return 0.;
      return shape((a - k0) / (k1 - k0));
    }

    double DamageLaw::stress_ratio(const double x, const double k0, const double k1) const
    {
      const double a = std::abs(x);
      return a <= k0 ? a / k0 : peak_ratio(a, k0, k1);
    }

    // eqs. 4.19-4.20: w = 0 below the onset, G between, 1 beyond failure; G = 1 - f/(E k).
    double DamageLaw::damage(const double kappa, const double k0, const double k1) const
    {
      const double a = std::abs(kappa);
      if (a <= k0)
        return 0.;
      if (a >= k1)
        return 1.;
      return 1. - k0 * peak_ratio(a, k0, k1) / a;
    }

    double DamageLaw::max_softening_slope_ratio(const double k0, const double k1) const
    {
      double m = 0.;
      for (size_t j = 1; j < xi.size(); ++j)
        m = std::max(m, (phi[j - 1] - phi[j]) / (xi[j] - xi[j - 1]));
      return k0 * m / (k1 - k0);
    }

    double DamageLaw::normalized_energy(const double k0, const double k1) const
    {
      double area = 0.; // int_0^1 phi dxi (trapezoids are exact for a piecewise-linear phi)
      for (size_t j = 1; j < xi.size(); ++j)
        area += 0.5 * (phi[j - 1] + phi[j]) * (xi[j] - xi[j - 1]);
      return 0.5 + (k1 / k0 - 1.) * area;
    }

    BilinearDamageLaw::BilinearDamageLaw()
    {
      xi  = {0., 1.};
      phi = {1., 0.};
    }

    // eqs. 4.21-4.22 as printed (consistent, seed_notes item 2).
    double BilinearDamageLaw::damage(const double kappa, const double k0, const double k1) const
    {
      const double k = std::abs(kappa);
      if (k <= k0)
        return 0.;
      if (k >= k1)
        return 1.;
      const double a = 1. / (1. / k1 - 1. / k0);
      const double b = -a / k0;
      return a / k + b;
    }

    PiecewiseLinearDamageLaw::PiecewiseLinearDamageLaw(
      const std::vector<std::pair<double, double>> &points)
    {
      if (points.size() < 2)
        throw std::invalid_argument("needs at least two (strain, stress) points: the peak and "
                                    "the fully damaged point");
      for (size_t j = 0; j < points.size(); ++j)
        {
          if (!(std::isfinite(points[j].first) && std::isfinite(points[j].second)))
            throw std::invalid_argument("non-finite point");
          if (j > 0 && !(points[j].first > points[j - 1].first))
            throw std::invalid_argument("strains must increase strictly from point to point");
          if (j > 0 && points[j].second > points[j - 1].second)
            throw std::invalid_argument("stresses must not increase after the peak (the first "
                                        "point is the onset of damage, eq. 4.19)");
        }
      if (!(points.front().first > 0. && points.front().second > 0.))
        throw std::invalid_argument("the first point (the peak) needs positive strain and stress");
      if (points.back().second != 0.)
        throw std::invalid_argument("the last point must have zero stress (fully damaged)");
      eps0 = points.front().first;
      eps1 = points.back().first;
      for (const auto &p : points)
        {
          xi.push_back((p.first - eps0) / (eps1 - eps0));
          phi.push_back(p.second / points.front().second);
        }
      xi.back() = 1.;
    }
  } // namespace damage
} // namespace fracas
