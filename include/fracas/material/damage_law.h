#pragma once
// Damage laws G of the orthotropic damage model (seed Ch. 4, eqs. 4.19-4.22, Table 4.2).
//
// Every law here is written in one normalized form. Along a direction with onset strain k0 and
// failure strain k1 the effective stress-strain curve (eq. 4.33) is
//     f(k) = E k                         for |k| <= k0
//     f(k) = E k0 phi(xi),  xi = (|k| - k0) / (k1 - k0)   for k0 < |k| < k1
//     f(k) = 0                           for |k| >= k1
// with a softening shape phi(0) = 1, phi(1) = 0, non-increasing, piecewise linear. The damage
// G(k) = 1 - f(k) / (E k) (eqs. 4.19-4.20) then needs no modulus. The bilinear law
// (eqs. 4.21-4.22) is phi(xi) = 1 - xi; the piecewise-linear law (the three-segment law of
// seed Table 4.2) has any number of breakpoints given as (strain, stress) points along the
// reference material axis, mapped onto [k0, k1] of every other direction by xi.
// Plain C++ (no deal.II).
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fracas
{
  namespace damage
  {
    class DamageLaw
    {
    public:
      virtual ~DamageLaw() = default;
      virtual std::string name() const = 0;

      /** Damage w = G(|kappa|) for onset k0 and failure k1 (eqs. 4.19-4.20). */
      virtual double damage(double kappa, double k0, double k1) const;

      /** Softening shape phi(xi) on [0, 1] (1 at the peak, 0 at failure), clipped outside. */
      double shape(double xi) const;

      /** f(x) / (E k0): the stress over the peak stress of this law at effective strain x >= 0,
          with the elastic branch below the peak: x / k0 for x <= k0. */
      double stress_ratio(double x, double k0, double k1) const;

      /** psi(x): 1 up to the peak, phi(xi) on the softening branch, 0 beyond failure. The
          strain on the unloading branch at the current stress (eq. 4.35 with E* = S0 / k0) is
          k0 psi(x) once x > k0. */
      double peak_ratio(double x, double k0, double k1) const;

      /** Largest |d f / d x| / E on the softening branch: k0 max|phi'| / (k1 - k0). */
      double max_softening_slope_ratio(double k0, double k1) const;

      /** Area under f(x) / (E k0) from 0 to k1 divided by k0: 1/2 + (k1/k0 - 1) int phi dxi. */
      double normalized_energy(double k0, double k1) const;

      const std::vector<double> &breakpoints_xi() const { return xi; }
      const std::vector<double> &breakpoints_phi() const { return phi; }

    protected:
      /** Breakpoints of phi: xi[0] = 0, phi[0] = 1, ..., xi.back() = 1, phi.back() = 0. */
      std::vector<double> xi, phi;
    };

    /** Bilinear law, eqs. 4.21-4.22: G(k) = a / |k| + b, a = 1 / (1/k1 - 1/k0), b = -a / k0. */
    class BilinearDamageLaw : public DamageLaw
    {
    public:
      BilinearDamageLaw();
      std::string name() const override { return "bilinear"; }
      double      damage(double kappa, double k0, double k1) const override;
    };

    /** Piecewise-linear effective stress-strain law through (strain, stress) points along the
        reference axis: the first point is the peak (onset), the last has zero stress (failure),
        stresses must not increase. Only the ratios sigma_k / sigma_0 and the positions
        (eps_k - eps_0) / (eps_n - eps_0) enter; the peak stress is E k0 of the loading. Throws
        std::invalid_argument with the reason on a bad list. */
    class PiecewiseLinearDamageLaw : public DamageLaw
    {
    public:
      explicit PiecewiseLinearDamageLaw(const std::vector<std::pair<double, double>> &points);
      std::string name() const override { return "piecewise linear"; }
      double      onset_strain() const { return eps0; }
      double      failure_strain() const { return eps1; }

    private:
      double eps0, eps1;
    };
  } // namespace damage
} // namespace fracas
