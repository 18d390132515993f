// The growth of the ellipsoidal damage surface (Box 4.1 step 5) at one point, no mesh: the seed's
// eq. 4.30 and the minimal-volume expansion (Damage surface expansion = minimal volume, issue 5
// session 7). Both put the trial vector on the surface and agree along an axis; eq. 4.30
// stretches the long axis without bound when a trial vector slightly misaligned with it keeps
// overflowing a short axis (the state found in the cracked cells of the four-point beam: radius
// 2e15 at a strain of 0.2), the minimal-volume rule grows each radius with its own component and
// never has a larger volume than eq. 4.30. The overflow-weighted rule (session 8), its smooth
// variant, is bounded like it, never has a smaller volume and is smooth in the trial vector.
#define BOOST_TEST_MODULE damage_surface_expansion
#include <boost/test/unit_test.hpp>

#include <fracas/material/orthotropic_damage_model.h>

#include <cmath>
#include <random>

using fracas::damage::OrthotropicDamageModel;

namespace
{
  double level(const Eigen::Vector3d &r, const double k, const Eigen::Vector3d &q)
  {
    double f = 0.;
    for (int i = 0; i < 3; ++i)
      f += k * k * q[i] * q[i] / (r[i] * r[i]);
    return f; // 1 on the surface
  }
} // namespace

BOOST_AUTO_TEST_CASE(along_an_axis_and_on_the_diagonal_both_rules_agree)
{
  for (int axis = 0; axis < 3; ++axis)
    {
      Eigen::Vector3d r(1e-3, 2e-3, 3e-3), a = r, b = r, q = Eigen::Vector3d::Zero();
      q[axis] = 1.;
      OrthotropicDamageModel::expand_surface(a, 5e-3, q);
      OrthotropicDamageModel::expand_surface_minimal_volume(b, 5e-3, q);
      BOOST_TEST((a - b).norm() <= 1e-15);
      BOOST_TEST(b[axis] == 5e-3, boost::test_tools::tolerance(1e-14));
    }
  // equal radii, a trial vector on the diagonal of the 1-2 plane: both give the circle of radius k
  Eigen::Vector3d r(1e-3, 1e-3, 1e-3), a = r, b = r, q(std::sqrt(0.5), std::sqrt(0.5), 0.);
  OrthotropicDamageModel::expand_surface(a, 4e-3, q);
  OrthotropicDamageModel::expand_surface_minimal_volume(b, 4e-3, q);
  BOOST_TEST((a - b).norm() <= 1e-14);
  BOOST_TEST(b[0] == 4e-3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(b[2] == 1e-3); // the axis without a component is untouched
  // inside: nothing changes, 0 returned
  Eigen::Vector3d c = b;
  BOOST_TEST(OrthotropicDamageModel::expand_surface_minimal_volume(c, 1e-3, q) == 0.);
  BOOST_TEST((c - b).norm() == 0.);
}

BOOST_AUTO_TEST_CASE(a_slightly_misaligned_opening_stretches_eq_4_30_without_bound)
{
  // A crack opening along axis 1 with the principal direction 0.04 rad off it: the radii of a
  // cracked point (r1 = 0.2 along the opening, r2 = 0.008 across), the opening growing by 2.5 %
  // per step; every step the component across (k sin 0.04) overflows r2 a little.
  const double    theta = 0.04;
  Eigen::Vector3d q(std::cos(theta), std::sin(theta), 0.);
  Eigen::Vector3d seed(0.2, 0.008, 7.6e-4), mv = seed, ow = seed;
  double          k = 0.2;
  for (int n = 0; n < 40; ++n)
    {
      k *= 1.025;
      OrthotropicDamageModel::expand_surface(seed, k, q);
      OrthotropicDamageModel::expand_surface_minimal_volume(mv, k, q);
      OrthotropicDamageModel::expand_surface_overflow_weighted(ow, k, q);
      BOOST_TEST(level(seed, k, q) <= 1. + 1e-9); // all contain the trial vector
      BOOST_TEST(level(mv, k, q) <= 1. + 1e-12);
      BOOST_TEST(level(ow, k, q) <= 1. + 1e-12);
    }
  BOOST_TEST_MESSAGE("after 40 steps, k = " << k << ": eq. 4.30 radii " << seed.transpose()
                                          << "; minimal volume " << mv.transpose());
  BOOST_TEST(seed[0] > 1e3 * k);                   // eq. 4.30: the long axis runs away
  BOOST_TEST(mv[0] <= std::sqrt(2.) * k * 1.0001); // minimal volume: at most sqrt(2) x the opening
  BOOST_TEST(mv[1] >= k * std::sin(theta));        // and the short axis follows its component
  BOOST_TEST(mv[1] <= std::sqrt(2.) * k * std::sin(theta) * 1.0001);
  // overflow weighted: bounded like minimal volume (both axes at the same share here)
  BOOST_TEST_MESSAGE("overflow weighted " << ow.transpose());
  BOOST_TEST(ow[0] <= std::sqrt(2.) * k * 1.0001);
  BOOST_TEST(ow[1] >= k * std::sin(theta));
  BOOST_TEST(ow[1] <= std::sqrt(2.) * k * std::sin(theta) * 1.0001);
  BOOST_TEST(ow[2] == 7.6e-4); // no component, no growth
}

BOOST_AUTO_TEST_CASE(bounded_rules_lie_on_the_surface_and_minimal_volume_is_least)
{
  // Random radii, directions and trial strains: minimal volume and overflow weighted put the
  // trial vector on the surface and never shrink a radius; minimal volume never has a larger
  // volume than eq. 4.30 or than overflow weighted.
  std::mt19937                           gen(7);
  std::uniform_real_distribution<double> u(-1., 1.), pos(0.2, 3.);
  unsigned                               expanded = 0, ow_above_seed = 0;
  for (int n = 0; n < 2000; ++n)
    {
      Eigen::Vector3d r(pos(gen) * 1e-3, pos(gen) * 1e-3, pos(gen) * 1e-3), q(u(gen), u(gen), u(gen));
      q.normalize();
      const double    k = pos(gen) * 2e-3;
      Eigen::Vector3d a = r, b = r, c = r;
      OrthotropicDamageModel::expand_surface(a, k, q);
      const double g = OrthotropicDamageModel::expand_surface_minimal_volume(b, k, q);
      const double s = OrthotropicDamageModel::expand_surface_overflow_weighted(c, k, q);
      BOOST_TEST((g > 0.) == (s > 0.)); // both expand exactly when the trial point is outside
      if (g > 0.)
        ++expanded;
      for (const Eigen::Vector3d *e : {&b, &c})
        {
          BOOST_TEST(std::abs(level(*e, k, q) - (g > 0. ? 1. : level(r, k, q))) <= 1e-12); // on the surface
          for (int i = 0; i < 3; ++i)
            BOOST_TEST((*e)[i] >= r[i]); // never shrinks
        }
      BOOST_TEST(b.prod() <= a.prod() * (1. + 1e-12));
      BOOST_TEST(b.prod() <= c.prod() * (1. + 1e-12));
      if (c.prod() > a.prod() * (1. + 1e-12))
        ++ow_above_seed;
    }
  BOOST_TEST_MESSAGE(expanded << " expansions; overflow weighted above eq. 4.30 in volume: " << ow_above_seed);
  BOOST_TEST(expanded > 500u);
}

BOOST_AUTO_TEST_CASE(overflow_weighted_radii_are_smooth_where_minimal_volume_has_a_kink)
{
  // Two axes with nearly equal shares of the trial level: the minimal-volume rule switches from
  // one active axis to two as the direction turns (a kink in r(theta)); the overflow-weighted
  // radii have a continuous derivative. Second differences of r_1 over theta, at a step h:
  // O(h^2) for a smooth function, O(h) across a kink.
  const Eigen::Vector3d r0(1e-3, 1e-3, 1e-3);
  const double          k = 1.2e-3, h = 1e-4;
  auto                  radius = [&](const double theta, const bool mv) {
    Eigen::Vector3d r = r0, q(std::cos(theta), std::sin(theta), 0.);
    if (mv)
      OrthotropicDamageModel::expand_surface_minimal_volume(r, k, q);
    else
      OrthotropicDamageModel::expand_surface_overflow_weighted(r, k, q);
    return r[0];
  };
  double worst_mv = 0., worst_ow = 0.;
  for (double theta = 0.3; theta < 0.7; theta += 0.5 * h)
    {
      worst_mv = std::max(worst_mv, std::abs(radius(theta - h, true) - 2. * radius(theta, true) +
                                             radius(theta + h, true)));
      worst_ow = std::max(worst_ow, std::abs(radius(theta - h, false) - 2. * radius(theta, false) +
                                             radius(theta + h, false)));
    }
  BOOST_TEST_MESSAGE("largest second difference: minimal volume " << worst_mv << ", overflow weighted " << worst_ow);
  BOOST_TEST(worst_ow < 1e-2 * worst_mv);
  BOOST_TEST(worst_ow < 10. * h * h * k);
}
