// Damage laws, the effective softening strain split and the rescaling operator (plain C++ parts
// of seed §4.2-4.3), without the tensor machinery.
#define BOOST_TEST_MODULE damage_law
#include <boost/test/unit_test.hpp>

#include <fracas/material/damage_law.h>
#include <fracas/material/effective_softening_strain.h>
#include <fracas/material/rescaling.h>

#include <cmath>
#include <stdexcept>

using namespace fracas::damage;

BOOST_AUTO_TEST_CASE(bilinear_literal_equals_normalized_form)
{
  // eqs. 4.21-4.22 as printed against 1 - k0 phi(xi) / k with phi = 1 - xi.
  const BilinearDamageLaw b;
  const double            k0 = 1e-4, k1 = 1.3e-3;
  for (int i = 0; i <= 200; ++i)
    {
      const double k = 1.5 * k1 * i / 200.;
      const double normalized = k <= k0 ? 0. : k >= k1 ? 1. : 1. - k0 * b.peak_ratio(k, k0, k1) / k;
      BOOST_TEST(std::abs(b.damage(k, k0, k1) - normalized) < 1e-14);
      BOOST_TEST(std::abs(b.damage(-k, k0, k1) - b.damage(k, k0, k1)) == 0.); // eq. 4.20
    }
  BOOST_TEST(b.damage(k0, k0, k1) == 0.);
  BOOST_TEST(std::abs(b.damage(k1 * (1 - 1e-15), k0, k1) - 1.) < 1e-12);
  BOOST_TEST(std::abs(b.normalized_energy(k0, k1) - 0.5 * k1 / k0) < 1e-12);
  BOOST_TEST(std::abs(b.max_softening_slope_ratio(k0, k1) - k0 / (k1 - k0)) < 1e-15);
}

BOOST_AUTO_TEST_CASE(piecewise_linear_law)
{
  // Seed Table 4.2: (eps0, sigma0 = 6.5 MPa), (0.0109, 2.15 MPa), (0.144, 0); eps0 = sigma0 / E11.
  const double                   E = 8.5e9, e0 = 6.5e6 / E;
  const PiecewiseLinearDamageLaw law({{e0, 6.5e6}, {0.0109, 2.15e6}, {0.144, 0.}});
  BOOST_TEST(law.onset_strain() == e0);
  BOOST_TEST(law.failure_strain() == 0.144);
  const auto sigma = [&](double x) { return E * e0 * law.stress_ratio(x, e0, 0.144); };
  BOOST_TEST(std::abs(sigma(e0) - 6.5e6) < 1e-10 * 6.5e6);
  BOOST_TEST(std::abs(sigma(0.0109) - 2.15e6) < 1e-10 * 6.5e6);
  BOOST_TEST(sigma(0.144) == 0.);
  BOOST_TEST(std::abs(sigma(0.5 * (0.0109 + 0.144)) - 0.5 * 2.15e6) < 1e-10 * 6.5e6);
  double w_prev = 0.;
  for (int i = 0; i <= 1000; ++i)
    {
      const double w = law.damage(0.16 * i / 1000., e0, 0.144);
      BOOST_TEST(w >= w_prev); // G never decreases with the effective strain
      w_prev = w;
    }
  // Two points give the bilinear law.
  const PiecewiseLinearDamageLaw two({{1e-4, 3.}, {1e-3, 0.}});
  const BilinearDamageLaw        bl;
  for (int i = 0; i <= 50; ++i)
    {
      const double k = 1.2e-3 * i / 50.;
      BOOST_TEST(std::abs(two.damage(k, 1e-4, 1e-3) - bl.damage(k, 1e-4, 1e-3)) < 1e-14);
    }
  BOOST_CHECK_THROW(PiecewiseLinearDamageLaw({{1e-4, 3.}, {2e-4, 4.}, {1e-3, 0.}}), std::invalid_argument);
  BOOST_CHECK_THROW(PiecewiseLinearDamageLaw({{1e-4, 3.}, {1e-3, 1.}}), std::invalid_argument);
  BOOST_CHECK_THROW(PiecewiseLinearDamageLaw({{1e-4, 3.}, {1e-5, 0.}}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(softening_split_identities)
{
  const PiecewiseLinearDamageLaw law({{1e-4, 3.}, {4e-4, 1.}, {2e-3, 0.}});
  const double                   k0 = 1e-4, k1 = 2e-3;
  for (const double a : {0.3, 1., 2.5})
    for (const double c : {0., 2e-5})
      for (int i = 0; i <= 60; ++i)
        {
          const double rho = 0.5 * k0 + 3e-3 * i / 60.;
          const auto   s   = split_effective_strain(law, rho, k0, k1, a, c);
          // eq. 4.34 and eq. 4.38: rho = k_h + k_s, x = k_h + a k_s + c
          BOOST_TEST(std::abs(s.hardening + s.softening - rho) < 1e-18);
          if (rho > k0) // past the onset (below it the gate keeps the local law)
            BOOST_TEST(std::abs(s.regularized - (s.hardening + a * s.softening + c)) < 1e-15);
          // eq. 4.35: k_h is the unloading-branch strain at the law's stress at x
          BOOST_TEST(std::abs(s.hardening - std::min(rho, k0 * law.peak_ratio(s.regularized, k0, k1))) < 1e-18);
          if (a == 1. && c == 0.)
            BOOST_TEST(s.regularized == rho);
          if (rho <= k0) // gate: local law before the onset
            BOOST_TEST((s.regularized == rho && s.softening == 0.));
        }
}

BOOST_AUTO_TEST_CASE(rescaling_limit)
{
  const RescalingOperator op(0.01);
  const BilinearDamageLaw b;
  BOOST_TEST(std::abs(op.largest_admissible_element_size(b, 1e-4, 1e-3) - 0.01 * 10.) < 1e-15);
  BOOST_TEST(std::abs(op.factor(0.02) - 2.) < 1e-15);
  BOOST_CHECK_THROW(RescalingOperator(0.), std::invalid_argument);
}

#include <fracas/material/nonlocal_kernel.h>

BOOST_AUTO_TEST_CASE(nonlocal_weights)
{
  const double R = 3e-3;
  BOOST_TEST(bell_weight(0., R) == 1.);
  BOOST_TEST(bell_weight(R, R) == 0.);
  BOOST_TEST(bell_weight(1.1 * R, R) == 0.);
  BOOST_TEST(std::abs(bell_weight(0.5 * R, R) - 0.5625) < 1e-15);
  // A point near a boundary with neighbours on one side, and points beyond R.
  const std::vector<double> d = {0., 1e-3, 2e-3, 2.9e-3, 3e-3, 4e-3};
  const auto                w = normalized_weights(d, R);
  double                    sum = 0.;
  for (const double x : w)
    sum += x;
  BOOST_TEST(std::abs(sum - 1.) < 1e-15);
  BOOST_TEST(w[4] == 0.);
  BOOST_TEST(w[5] == 0.);
  BOOST_TEST(w[0] > w[1]);
  // eq. 4.45 through the hook: with equal values the nonlocal value is that value.
  const std::vector<double> v = {7., 7., 7., 7., 7., 7.};
  const auto                s = nonlocal_share(d, v, 0, R);
  BOOST_TEST(std::abs(s.self_weight * 7. + s.share - 7.) < 1e-14);
  BOOST_CHECK_THROW(normalized_weights({4e-3}, R), std::invalid_argument);
}
