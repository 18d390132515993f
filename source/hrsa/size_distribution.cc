// Grain-size distributions from a sieve curve, seed §5.2.4.5.
#include <fracas/hrsa/size_distribution.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fracas::hrsa
{
  double SieveCurve::passing_at(const double D) const
  {
    if (D <= size.front())
      return 0.; // nothing finer than the smallest sieve (the curve is cut there)
    if (D >= size.back())
      return 1.;
    const auto   it = std::upper_bound(size.begin(), size.end(), D);
    const auto   i  = std::size_t(it - size.begin());
    const double w  = std::log(D / size[i - 1]) / std::log(size[i] / size[i - 1]);
    return passing[i - 1] + w * (passing[i] - passing[i - 1]);
  }

  double SieveCurve::size_at(const double p) const
  {
    if (p <= passing.front())
      return size.front();
    if (p >= passing.back())
      return size.back();
    const auto   it = std::upper_bound(passing.begin(), passing.end(), p);
    const auto   i  = std::size_t(it - passing.begin());
    const double w  = (p - passing[i - 1]) / (passing[i] - passing[i - 1]);
    return size[i - 1] * std::pow(size[i] / size[i - 1], w);
  }

  SieveCurve lognormal_sieve_curve(const double D50, const double Cu, const int points)
  {
    if (!(D50 > 0) || !(Cu > 1) || points < 3)
      throw std::invalid_argument("sieve curve: need D50 > 0, Cu > 1, >= 3 points");
    // D60/D10 = exp(sigma (z60 - z10)), z60 = 0.2533, z10 = -1.2816.
    const double sigma = std::log(Cu) / (0.253347 + 1.281552);
    const double z0 = -2.326348, z1 = 2.326348; // 1 % and 99 %
    SieveCurve   c;
    for (int k = 0; k < points; ++k)
      {
        const double z = z0 + (z1 - z0) * k / (points - 1);
        c.size.push_back(D50 * std::exp(sigma * z));
        const double P = 0.5 * std::erfc(-z / std::sqrt(2.));
        c.passing.push_back((P - 0.01) / 0.98); // renormalized to the cut range
      }
    return c;
  }

  std::vector<double> draw_grain_diameters(const SieveCurve &curve, const double total_volume, Rng &rng)
  {
    // Volume-weighted draw D ~ curve, converted to a number-weighted draw by accepting with
    // probability (Dmin / D)^3 (a grain of diameter D carries D^3 of volume).
    std::uniform_real_distribution<double> U(0., 1.);
    const double                           Dmin = curve.size.front();
    std::vector<double>                    d;
    double                                 V = 0;
    while (V < total_volume)
      {
        const double D = curve.size_at(U(rng));
        if (U(rng) > std::pow(Dmin / D, 3))
          continue;
        d.push_back(D);
        V += M_PI / 6. * D * D * D;
      }
    std::sort(d.begin(), d.end(), std::greater<double>());
    return d;
  }

  std::vector<double> measured_passing(const SieveCurve &curve, const std::vector<double> &dia)
  {
    std::vector<double> p(curve.size.size(), 0.);
    double              V = 0;
    for (double D : dia)
      V += D * D * D;
    for (std::size_t k = 0; k < curve.size.size(); ++k)
      {
        double v = 0;
        for (double D : dia)
          if (D <= curve.size[k])
            v += D * D * D;
        p[k] = V > 0 ? v / V : 0.;
      }
    return p;
  }

  SievePackReport sieve_pack(Packer &packer, const std::vector<double> &diameters, const RsaOptions &opt, Rng &rng)
  {
    SievePackReport                        rep;
    std::uniform_real_distribution<double> U(0., 1.);
    const double                           L = packer.cell().L;
    long                                   consecutive = 0;
    for (const double D : diameters)
      {
        bool placed = false;
        for (long t = 0; t < opt.trials_per_inclusion && !placed; ++t)
          {
            ++rep.rsa.trials;
            const Inclusion c = make_inclusion(Shape::sphere, Vec3(U(rng) * L, U(rng) * L, U(rng) * L),
                                               Mat3::Identity(), Vec3::Constant(0.5 * D));
            if (packer.fits(c))
              {
                packer.add(c);
                placed = true;
              }
          }
        if (placed)
          {
            ++rep.rsa.placed;
            rep.placed_diameters.push_back(D);
            consecutive = 0;
          }
        else
          {
            ++rep.rsa.discarded;
            if (++consecutive >= opt.max_failed_inclusions)
              {
                rep.rsa.jammed = true;
                break;
              }
          }
      }
    rep.rsa.fraction = packer.fraction();
    return rep;
  }
} // namespace fracas::hrsa
