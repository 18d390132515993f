// Unit-cell checks: stress (eq. 2.44b) against an independent all-pairs sum, rigid rotation,
// energy conservation without damping, I_uf under relaxation (eq. 2.57), bit-identical restart.
#define BOOST_TEST_MODULE dem_cell
#include <boost/test/unit_test.hpp>

#include <fracas/dem/laboratory.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace fracas::dem;

namespace
{
  // 300 grains of the seed's size range, overlapping (cloud at solid fraction 0.35 squeezed by 0.8)
  UnitCell squeezed_packing(double mu, unsigned n = 300)
  {
    const Cloud c = random_cloud(n, 0.43e-3, 1.18e-3, 0.35, 11);
    UnitCell    cell;
    cell.initialize(c.H, c.x, c.radii, 2650.0);
    ContactParameters p;
    p.friction = mu;
    cell.set_contact_parameters(p);
    cell.apply_deformation_increment(0.8 * Eigen::Matrix3d::Identity());
    return cell;
  }

  // relaxed frictional packing with contact history
  UnitCell relaxed_packing()
  {
    UnitCell c = squeezed_packing(0.5);
    c.set_body_damping({0.3, 0.3});
    c.evaluate_forces();
    c.set_time_step(0.2 * c.critical_time_step_from_contacts(0.12));
    c.run(3000);
    return c;
  }

  // all pairs, all 27 images: Hertz normal forces only (valid for a first evaluation at rest)
  Eigen::Matrix3d brute_force_stress(const UnitCell &c, unsigned long &n_contacts)
  {
    const auto &H = c.periodic_cell().H;
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    n_contacts = 0;
    for (unsigned i = 0; i < c.n_grains(); ++i)
      for (unsigned j = i + 1; j < c.n_grains(); ++j)
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            for (int d = -1; d <= 1; ++d)
              {
                const Eigen::Vector3d l = c.position(j) + H * Eigen::Vector3d(a, b, d) - c.position(i);
                const double delta = c.radius(i) + c.radius(j) - l.norm();
                if (delta <= 0)
                  continue;
                const double f = hertz_normal_force(c.contact_parameters(),
                                                    effective_radius(c.radius(i), c.radius(j)), delta);
                S -= f * l.normalized() * l.transpose();
                ++n_contacts;
              }
    return S / c.periodic_cell().volume();
  }
} // namespace

BOOST_AUTO_TEST_CASE(stress_equals_independent_sum_over_contacts)
{
  UnitCell c = squeezed_packing(0.5);
  c.evaluate_forces();
  unsigned long         nc = 0;
  const Eigen::Matrix3d S  = brute_force_stress(c, nc);
  BOOST_TEST(nc > 300u);
  BOOST_TEST(c.statistics().n_contacts == nc);
  BOOST_TEST((c.stress() - S).norm() < 1e-12 * S.norm());
  // the same after a large shear of the cell (neighbour list rebuilt through the deformation)
  Eigen::Matrix3d dF = Eigen::Matrix3d::Identity();
  dF(0, 1) = 0.3;
  dF(2, 0) = -0.1;
  c.apply_deformation_increment(dF);
  c.evaluate_forces();
  const Eigen::Matrix3d S2 = brute_force_stress(c, nc);
  BOOST_TEST(c.statistics().n_contacts == nc);
  BOOST_TEST((c.stress() - S2).norm() < 1e-12 * S2.norm());
}

BOOST_AUTO_TEST_CASE(frictional_stress_equals_sum_of_contact_records)
{
  UnitCell c = relaxed_packing();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  double          ft = 0.0;
  for (const auto &k : c.contacts())
    {
      S -= k.force_on_j * k.branch.transpose();
      const Eigen::Vector3d n = k.branch.normalized();
      ft += (k.force_on_j - k.force_on_j.dot(n) * n).norm();
    }
  S /= c.periodic_cell().volume();
  BOOST_TEST(ft > 0.0); // tangential forces present
  BOOST_TEST((c.stress() - S).norm() < 1e-12 * S.norm());
}

BOOST_AUTO_TEST_CASE(rigid_rotation_rotates_the_stress_only)
{
  UnitCell c = relaxed_packing();
  for (unsigned i = 0; i < c.n_grains(); ++i)
    {
      c.set_velocity(i, Eigen::Vector3d::Zero());
      c.set_angular_velocity(i, Eigen::Vector3d::Zero());
    }
  c.evaluate_forces();
  const Eigen::Matrix3d s1 = c.stress();
  const unsigned long   n1 = c.statistics().n_contacts;
  const Eigen::Matrix3d R  = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  c.apply_deformation_increment(R);
  c.evaluate_forces();
  BOOST_TEST(c.statistics().n_contacts == n1);
  BOOST_TEST((c.stress() - R * s1 * R.transpose()).norm() < 1e-9 * s1.norm());
  BOOST_TEST(c.stress().trace() == s1.trace(), boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(energy_conserved_without_damping)
{
  // frictionless, no contact or body damping: kinetic + Hertz energy conserved over 10^4 steps
  UnitCell          c = squeezed_packing(0.0, 300);
  ContactParameters p;
  p.friction = 0.0;
  p.normal_damping = p.tangent_damping = 0.0;
  c.set_contact_parameters(p);
  std::mt19937_64 g(5);
  for (unsigned i = 0; i < c.n_grains(); ++i)
    c.set_velocity(i, Eigen::Vector3d((g() % 2001) / 1000.0 - 1.0, (g() % 2001) / 1000.0 - 1.0,
                                      (g() % 2001) / 1000.0 - 1.0) * 0.05);
  c.evaluate_forces();
  c.set_time_step(0.004 * c.critical_time_step_from_contacts(0.0));
  const double E0 = c.kinetic_energy() + c.elastic_energy();
  double       err = 0.0;
  for (int k = 0; k < 10000; ++k)
    {
      c.step();
      if (k % 100 == 99)
        err = std::max(err, std::abs(c.kinetic_energy() + c.elastic_energy() - E0) / E0);
    }
  BOOST_TEST_MESSAGE("max relative energy error " << err << ", rebuilds " << c.n_rebuilds());
  BOOST_TEST(err < 1e-6);
  BOOST_TEST(c.kinetic_energy() > 0.05 * E0); // something did move
}

BOOST_AUTO_TEST_CASE(unbalanced_force_index_falls_under_relaxation)
{
  UnitCell c = squeezed_packing(0.5);
  c.set_body_damping({0.3, 0.3});
  c.evaluate_forces();
  c.set_time_step(0.2 * c.critical_time_step_from_contacts(0.12));
  c.run(1);
  const double i0 = c.unbalanced_force_index();
  c.run(3000);
  const double i1 = c.unbalanced_force_index();
  BOOST_TEST_MESSAGE("I_uf " << i0 << " -> " << i1);
  BOOST_TEST(i0 > 0.3);
  BOOST_TEST(i1 < 0.01);
}

BOOST_AUTO_TEST_CASE(save_restore_continues_bit_identically)
{
  for (const unsigned threads : {1u, 2u})
    {
      UnitCell a = squeezed_packing(0.5);
      a.set_threads(threads);
      a.set_time_step(0.2 * (a.evaluate_forces(), a.critical_time_step_from_contacts(0.12)));
      Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
      L(0, 1) = 50.0; // shear while relaxing: history, rebuilds, image changes
      a.set_velocity_gradient(L);
      a.run(500);
      const std::string file = "dem_cell_restart_" + std::to_string(threads) + ".state";
      a.save(file);
      a.run(700);
      UnitCell b;
      b.load(file);
      b.run(700);
      std::remove(file.c_str());
      BOOST_TEST(a.n_rebuilds() > 2u);
      BOOST_TEST((a == b));
      BOOST_TEST(a.stress()(0, 1) == b.stress()(0, 1)); // exact
    }
}

BOOST_AUTO_TEST_CASE(two_threads_give_the_same_forces)
{
  UnitCell a = relaxed_packing(), b = a;
  b.set_threads(2);
  a.evaluate_forces();
  b.evaluate_forces();
  double scale = 0.0; // largest contact force: the net forces of a relaxed packing are tiny
  for (const auto &k : a.contacts())
    scale = std::max(scale, k.force_on_j.norm());
  BOOST_TEST(scale > 0.0);
  double diff = 0.0;
  for (unsigned i = 0; i < a.n_grains(); ++i)
    diff = std::max(diff, (a.force(i) - b.force(i)).norm());
  BOOST_TEST(diff <= 1e-13 * scale);
}
