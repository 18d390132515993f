// Two-grain checks of the Hertz–Mindlin contact (eqs. 2.53–2.56), periodic images and the
// critical time step (eqs. 2.63–2.64).
#define BOOST_TEST_MODULE dem_contact
#include <boost/test/unit_test.hpp>

#include <fracas/dem/unit_cell.h>

#include <cmath>

using namespace fracas::dem;

namespace
{
  ContactParameters undamped(double mu)
  {
    ContactParameters p;
    p.friction = mu;
    p.normal_damping = p.tangent_damping = 0.0;
    return p;
  }

  // i at c, j at c + (r1 + r2 − δ) e_x in a cube of side 10 mm
  UnitCell two_grains(double r1, double r2, double delta, double density = 2650.0)
  {
    const double L = 10e-3;
    std::vector<double> x = {5e-3, 5e-3, 5e-3, 5e-3 + r1 + r2 - delta, 5e-3, 5e-3};
    UnitCell c;
    c.initialize(Eigen::Matrix3d::Identity() * L, x, {r1, r2}, density);
    return c;
  }
} // namespace

BOOST_AUTO_TEST_CASE(hertz_normal_force_against_closed_form)
{
  // classical Hertz: f = (4/3) E* √R* δ^{3/2}, E* = E / (2 (1 − ν²)) = G / (1 − ν), R* = R1R2/(R1+R2)
  const double G = 29e9, nu = 0.15, Estar = 2 * G * (1 + nu) / (2 * (1 - nu * nu));
  for (const double r2 : {0.5e-3, 0.3e-3, 0.215e-3})
    for (const double delta : {1e-8, 1e-7, 1e-6, 5e-6})
      {
        const double r1 = 0.5e-3;
        UnitCell     c  = two_grains(r1, r2, delta);
        c.set_contact_parameters(undamped(0.5));
        c.evaluate_forces();
        const double Rs = r1 * r2 / (r1 + r2);
        const double f  = 4.0 / 3.0 * Estar * std::sqrt(Rs) * std::pow(delta, 1.5);
        BOOST_TEST(c.force(1)[0] == f, boost::test_tools::tolerance(1e-7));
        BOOST_TEST(c.force(0)[0] == -f, boost::test_tools::tolerance(1e-7));
        BOOST_TEST(std::abs(c.force(1)[1]) < 1e-12 * f);
        // k_n of eq. 2.53 is the derivative of that force
        const double h  = 1e-4 * delta;
        const double Re = effective_radius(r1, r2);
        const double kn = hertz_normal_stiffness(c.contact_parameters(), Re, delta);
        const double fd = (hertz_normal_force(c.contact_parameters(), Re, delta + h) -
                           hertz_normal_force(c.contact_parameters(), Re, delta - h)) / (2 * h);
        BOOST_TEST(kn == fd, boost::test_tools::tolerance(1e-6));
        BOOST_TEST(c.stress().trace() < 0.0); // compressive contact: negative (tension positive)
      }
}

BOOST_AUTO_TEST_CASE(separated_grains_have_no_force)
{
  UnitCell c = two_grains(0.5e-3, 0.3e-3, -1e-7);
  c.evaluate_forces();
  BOOST_TEST(c.force(1).norm() == 0.0);
  BOOST_TEST(c.statistics().n_contacts == 0u);
}

BOOST_AUTO_TEST_CASE(tangential_stick_then_slip_at_mu_fn)
{
  // Heavy grains (they do not move), the cell sheared with L_yx = γ̇: the contact of j relative to
  // i slides tangentially at u_t = γ̇ l_x. Before slip |f_t| = k_t u_t t (k_t constant at fixed
  // δ), after slip |f_t| = μ f_n exactly.
  const double r1 = 0.5e-3, r2 = 0.4e-3, delta = 1e-6, mu = 0.3;
  UnitCell     c = two_grains(r1, r2, delta, 1e25);
  c.set_contact_parameters(undamped(mu));
  c.set_skin(0.5);
  const double dt = 1e-6, rate = 1e-2; // shear strain 1e-8 per step
  c.set_time_step(dt);
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(1, 0) = rate;
  c.set_velocity_gradient(L);
  const double Re = effective_radius(r1, r2);
  const double kt = mindlin_tangential_stiffness(c.contact_parameters(), Re, delta);
  const double fn = hertz_normal_force(c.contact_parameters(), Re, delta);
  const double lx = r1 + r2 - delta;
  const double n_slip = mu * fn / (kt * rate * lx * dt); // steps to reach slip
  bool         checked_stick = false;
  for (unsigned long k = 1; k < 2 * n_slip; ++k)
    {
      c.step();
      const Eigen::Vector3d F = c.force(1);
      if (k == static_cast<unsigned long>(0.5 * n_slip))
        {
          // ft is on j and opposes the relative sliding (+y); relative error from the geometric change
          BOOST_TEST(-F[1] == kt * rate * lx * dt * k, boost::test_tools::tolerance(2e-3));
          checked_stick = true;
        }
    }
  BOOST_TEST(checked_stick);
  const auto contacts = c.contacts();
  BOOST_REQUIRE(contacts.size() == 1u);
  const Eigen::Vector3d n  = contacts[0].branch.normalized();
  const Eigen::Vector3d F  = contacts[0].force_on_j;
  const Eigen::Vector3d Ft = F - F.dot(n) * n;
  const double fn_now = hertz_normal_force(c.contact_parameters(), Re, contacts[0].overlap);
  BOOST_TEST(Ft.norm() == mu * fn_now, boost::test_tools::tolerance(1e-10));
  BOOST_TEST(F.dot(n) == fn_now, boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(contact_across_periodic_image_in_a_sheared_cell)
{
  // A sheared cell (H with off-diagonal entries): grain 0 near the face s_x = 0, grain 1 near
  // s_x = 1, touching only through the image of 1 at H (s_1 − e_x).
  Eigen::Matrix3d H;
  H << 10e-3, 2e-3, 1e-3, 0, 9e-3, 1.5e-3, 0, 0, 11e-3;
  const double r0 = 0.5e-3, r1 = 0.3e-3, delta = 2e-6;
  const Eigen::Vector3d s0(0.02, 0.5, 0.5);
  const Eigen::Vector3d x0 = H * s0;
  // image of 1 sits at x0 − (r0 + r1 − δ) m, m a unit vector; the grain itself one period further
  const Eigen::Vector3d m  = Eigen::Vector3d(1, 0.3, -0.2).normalized();
  const Eigen::Vector3d x1 = x0 - (r0 + r1 - delta) * m + H.col(0);
  UnitCell c;
  c.initialize(H, {x0[0], x0[1], x0[2], x1[0], x1[1], x1[2]}, {r0, r1}, 2650.0);
  c.set_contact_parameters(undamped(0.5));
  c.evaluate_forces();
  const auto contacts = c.contacts();
  BOOST_REQUIRE(contacts.size() == 1u);
  const auto &k = contacts[0];
  // branch from the lower index to the image of the other: ±(r0 + r1 − δ) m
  const Eigen::Vector3d expected = (k.i == 0 ? -1.0 : 1.0) * (r0 + r1 - delta) * m;
  BOOST_TEST((k.branch - expected).norm() < 1e-15);
  BOOST_TEST(k.overlap == delta, boost::test_tools::tolerance(1e-8));
  const double f = hertz_normal_force(c.contact_parameters(), effective_radius(r0, r1), delta);
  BOOST_TEST(c.force(0).norm() == f, boost::test_tools::tolerance(1e-7));
  BOOST_TEST(c.force(0).dot(m) > 0.0); // grain 0 pushed away from the image, along +m
  // stress of one contact: σ = −f n ⊗ l / V
  const Eigen::Matrix3d sig = -f * (r0 + r1 - delta) * m * m.transpose() / std::abs(H.determinant());
  BOOST_TEST((c.stress() - sig).norm() < 1e-9 * sig.norm());
}

BOOST_AUTO_TEST_CASE(critical_time_step_formula)
{
  // eq. 2.63 with ξ = 0 is 2/ω_max; eq. 2.64: ω_θ = √(5 k_t / (2 m))
  BOOST_TEST(critical_time_step(4.0, 0.1, 1.0, 0.0) == 1.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(critical_time_step(1.0, 1.6, 1.0, 0.0) == 1.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(critical_time_step(4.0, 0.1, 1.0, 0.5) == std::sqrt(1.25) - 0.5, boost::test_tools::tolerance(1e-14));
  // a two-grain collision integrated at 0.9 of the critical step stays bounded, at 2.2x it blows up
  for (const double factor : {0.9, 2.2})
    {
      UnitCell c = two_grains(0.5e-3, 0.5e-3, 1e-6);
      c.set_contact_parameters(undamped(0.0));
      const double kn = hertz_normal_stiffness(c.contact_parameters(), 0.5e-3, 1e-6);
      const double meff = 0.5 * c.mass(0); // relative motion of two equal grains
      c.set_time_step(factor * 2.0 / std::sqrt(kn / meff));
      double maxv = 0.0;
      for (int k = 0; k < 200; ++k)
        {
          c.step();
          maxv = std::max(maxv, c.velocity(1).norm());
        }
      const double vmax_exact = std::sqrt(2 * hertz_normal_energy(c.contact_parameters(), 0.5e-3, 1e-6) / meff) / 2;
      if (factor < 1)
        BOOST_TEST(maxv < 1.5 * vmax_exact);
      else
        BOOST_TEST(maxv > 1.5 * vmax_exact);
    }
}
