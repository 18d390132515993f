// Effective softening strain split, seed eqs. 4.33-4.38 (reading: effective_softening_strain.h).
#include <fracas/material/effective_softening_strain.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fracas
{
  namespace damage
  {
    SofteningSplit split_effective_strain(const DamageLaw &law, const double rho, const double k0,
                                          const double k1, const double a, const double c)
    {
      // eq. 4.35: strain on the unloading branch at the stress of the law at x, capped at rho.
      const auto hardening = [&](const double x) { return std::min(rho, k0 * law.peak_ratio(x, k0, k1)); };
      SofteningSplit s;
      if (rho <= k0)
        // The point's own surface has not left the onset surface along this axis: local law
        // (seed §4.3: "adopt the local approach as long as there is no softening response").
        s.regularized = rho;
      else if (a == 1.) // none, or a nonlocal point with unit self weight: x = rho + c
        s.regularized = rho + c;
      else if (a <= 0. && a * (k0 - rho) - c >= 0.)
        // Only the over-nonlocal operator (a = 1 - m + m alpha*_II <= 0 for m > 1): g(k0) >= 0,
        // the regularized softening strain a k_s + c is <= 0. It is taken as zero: the point
        // stays at the peak of the law (k_h = k0), no "hardening" above it.
        s.regularized = k0;
      else // rho > k0: g(k0) = a (k0 - rho) - c < 0, the root lies past the peak
        {
          const auto g = [&](const double x) { return x - (1. - a) * hardening(x) - a * rho - c; };
          // Breakpoints of the piecewise-linear g: onset, the law's breakpoints, failure (rho > k0
          // here, so min(rho, k0 psi(x)) = k0 psi(x) has no other kink).
          // (a small stack buffer: this runs for every softening quadrature point)
          const size_t        nb = law.breakpoints_xi().size() + 8;
          double              buffer[32];
          std::vector<double> heap;
          double             *b = buffer;
          if (nb > 32)
            {
              heap.resize(nb);
              b = heap.data();
            }
          size_t n = 0;
          b[n++]  = 0.;
          b[n++]  = k0;
          b[n++]  = k1;
          for (const double xi : law.breakpoints_xi())
            b[n++] = k0 + xi * (k1 - k0);
          b[n++] = std::max(k1, a * rho + c) + k1; // g > 0 there
          std::sort(b, b + n);
          double x_lo = b[0], g_lo = g(x_lo); // g(0) <= 0 for rho, c >= 0
          s.regularized = b[n - 1];
          for (size_t k = 1; k < n; ++k)
            {
              const double g_hi = g(b[k]);
              if (g_hi >= 0.)
                {
                  s.regularized = (g_hi == g_lo) ? b[k] : x_lo + (b[k] - x_lo) * (-g_lo) / (g_hi - g_lo);
                  break;
                }
              x_lo = b[k];
              g_lo = g_hi;
            }
        }
      s.hardening = hardening(s.regularized);
      s.softening = rho - s.hardening;
      return s;
    }
  } // namespace damage
} // namespace fracas
