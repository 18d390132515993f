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
      if (a == 1.) // none, or a nonlocal point without neighbours' share: x = rho + c
        s.regularized = rho + c;
      else
        {
          const auto g = [&](const double x) { return x - (1. - a) * hardening(x) - a * rho - c; };
          // Breakpoints of the piecewise-linear g: onset, the law's breakpoints, failure, and the
          // kink where k0 psi(x) drops below rho (only when rho < k0).
          std::vector<double> b = {0., k0, k1};
          for (const double xi : law.breakpoints_xi())
            b.push_back(k0 + xi * (k1 - k0));
          if (rho < k0)
            {
              const double r   = rho / k0;
              const auto  &X   = law.breakpoints_xi();
              const auto  &Phi = law.breakpoints_phi();
              for (size_t j = 1; j < X.size(); ++j)
                if (Phi[j - 1] >= r && r >= Phi[j] && Phi[j - 1] > Phi[j])
                  b.push_back(k0 + (k1 - k0) * (X[j - 1] + (Phi[j - 1] - r) / (Phi[j - 1] - Phi[j]) *
                                                             (X[j] - X[j - 1])));
            }
          b.push_back(std::max(k1, a * rho + c) + k1); // g > 0 there
          std::sort(b.begin(), b.end());
          double x_lo = b[0], g_lo = g(x_lo); // g(0) <= 0 for rho, c >= 0
          s.regularized = b.back();
          for (size_t k = 1; k < b.size(); ++k)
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
