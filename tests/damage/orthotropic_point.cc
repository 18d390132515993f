// The orthotropic damage plugin at one material point (seed Box 4.1, §4.3): laws along material
// axes, rotated axes, unloading, cyclic loading, isotropic case, tangent, rescaling energy,
// snap-back refusal, nonlocal hook, erosion flag, input errors.
#define BOOST_TEST_MODULE damage_orthotropic_point
#include <boost/test/unit_test.hpp>

#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>
#include <fracas/material/orthotropic_damage.h>

#include "damage_point.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using namespace fracas;
using dealii::SymmetricTensor;
using Model = damage::OrthotropicDamageModel;
using damage_point::make;
using damage_point::ortho;
using damage_point::Point;

namespace
{
  template <int dim>
  SymmetricTensor<2, dim> dyad(const dealii::Tensor<1, dim> &n, double e)
  {
    SymmetricTensor<2, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        t[i][j] = e * n[i] * n[j];
    return t;
  }

  /** Bilinear law of stress over modulus: the expected uniaxial-strain response. */
  double bilinear(double e, double k0, double k1)
  {
    const double a = std::abs(e);
    const double s = a <= k0 ? a : a >= k1 ? 0. : k0 * (k1 - a) / (k1 - k0);
    return e < 0 ? -s : s;
  }

  /** Strain grid from 0 to top through the given kinks (kinks are grid points). */
  std::vector<double> grid(std::vector<double> kinks, double top, int n_per)
  {
    std::vector<double> g = {0.};
    kinks.push_back(top);
    double lo = 0.;
    for (const double k : kinks)
      {
        for (int i = 1; i <= n_per; ++i)
          g.push_back(lo + (k - lo) * i / n_per);
        lo = k;
      }
    return g;
  }
} // namespace

BOOST_AUTO_TEST_CASE(registered)
{
  BOOST_TEST(MaterialRegistry<2>::instance().has("orthotropic damage"));
  BOOST_TEST(MaterialRegistry<3>::instance().has("orthotropic damage"));
}

// Uniaxial strain along each material axis reproduces the bilinear law (peak at the onset, zero at
// failure), with the Chow-Wang lateral stress sqrt(1-w) L_21 eps.
BOOST_AUTO_TEST_CASE(bilinear_along_material_axes)
{
  auto               m3 = make<3>(ortho);
  auto               m2 = make<2>(ortho);
  const double       k0[3] = {1e-4, 2e-4, 3e-4}, k1[3] = {1e-3, 2.5e-3, 4e-3};
  double             worst = 0.;
  for (unsigned int ax = 0; ax < 3; ++ax)
    {
      const auto C = m3->elastic_stiffness();
      const double M = C[ax][ax][ax][ax];
      Point<3> p(*m3);
      for (const double e : grid({k0[ax], k1[ax]}, 1.3 * k1[ax], 40))
        {
          SymmetricTensor<2, 3> eps;
          eps[ax][ax]   = e;
          const auto &o = p.step(eps);
          const double ref = M * bilinear(e, k0[ax], k1[ax]);
          worst = std::max(worst, std::abs(o.stress[0][ax][ax] - ref) / (M * k0[ax]));
          const double w = e > 0 ? 1. - bilinear(e, k0[ax], k1[ax]) / e : 0.;
          const unsigned int other = (ax + 1) % 3;
          // (sqrt(1 - w) turns a rounding error of 1e-16 in w near w = 1 into 1e-8: looser bound)
          BOOST_TEST(std::abs(o.stress[0][other][other] - std::sqrt(1. - w) * C[other][other][ax][ax] * e) <=
                     1e-6 * M * k0[ax]);
          if (e == k0[ax])
            BOOST_TEST(std::abs(o.stress[0][ax][ax] - M * k0[ax]) <= 1e-10 * M * k0[ax]);
          if (e == k1[ax])
            BOOST_TEST(std::abs(o.stress[0][ax][ax]) <= 1e-10 * M * k0[ax]);
        }
      if (ax == 2)
        break;
      // 2D plane strain, in-plane axes
      const auto C2 = m2->elastic_stiffness();
      Point<2>   q(*m2);
      for (const double e : grid({k0[ax], k1[ax]}, 1.3 * k1[ax], 40))
        {
          SymmetricTensor<2, 2> eps;
          eps[ax][ax] = e;
          worst = std::max(worst, std::abs(q.step(eps).stress[0][ax][ax] - C2[ax][ax][ax][ax] * bilinear(e, k0[ax], k1[ax])) /
                                    (M * k0[ax]));
        }
    }
  std::cout << "bilinear along axes: max |sigma - law| / peak = " << worst << std::endl;
  BOOST_TEST(worst <= 1e-10);
}

// Seed Table 4.2 (four_point_bending.md): three-segment law in plane stress, uniaxial stress
// along material axis 1, reproduces the (strain, stress) points.
BOOST_AUTO_TEST_CASE(three_segment_law_uniaxial_stress)
{
  const double E1 = 8.5e9, s0 = 6.5e6, e0 = s0 / E1;
  std::string  s  = "set Young's moduli = 8.5e9, 8.49e9, 8.49e9\nset Poisson's ratios = 0.199, 0.199, 0.199\n"
                   "set Shear moduli = 3.54e9, 3.54e9, 3.54e9\nset Compression weights = 0, 0, 0\n"
                   "set Damage law = piecewise linear\n";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "set Onset effective strains = %.17g, %.17g, %.17g\nset Failure effective strains = 0.144, 0.144, 0.144\n"
                "set Piecewise linear law = %.17g:6.5e6, 0.0109:2.15e6, 0.144:0\n",
                e0, e0, e0, e0);
  auto m = make<2>(s + buf, PlaneCondition::plane_stress);
  const auto law = [&](double e) {
    if (e <= e0) return E1 * e;
    if (e <= 0.0109) return s0 + (2.15e6 - s0) * (e - e0) / (0.0109 - e0);
    if (e <= 0.144) return 2.15e6 * (0.144 - e) / (0.144 - 0.0109);
    return 0.;
  };
  Point<2> p(*m);
  double   worst = 0.;
  for (const double e : grid({e0, 0.0109, 0.144}, 0.16, 30))
    {
      SymmetricTensor<2, 2> eps;
      eps[0][0] = e;
      // sigma_22 = 0: sigma_22 is linear in eps_22 at fixed damage (the compression weight is
      // zero, so eps_22 < 0 does not damage), one secant correction is exact.
      const auto &trial = p.step(eps, 1., false);
      eps[1][1] = -trial.stress[0][1][1] / trial.tangent[0][1][1][1][1];
      const auto &o = p.step(eps);
      BOOST_TEST(std::abs(o.stress[0][1][1]) <= 1e-6);
      worst = std::max(worst, std::abs(o.stress[0][0][0] - law(e)) / s0);
      if (e == e0)
        BOOST_TEST(std::abs(o.stress[0][0][0] - s0) <= 1e-10 * s0);
      if (e == 0.0109)
        BOOST_TEST(std::abs(o.stress[0][0][0] - 2.15e6) <= 1e-10 * s0);
      if (e == 0.144)
        BOOST_TEST(std::abs(o.stress[0][0][0]) <= 1e-10 * s0);
    }
  std::cout << "three-segment law, plane stress: max |sigma - law| / sigma0 = " << worst << std::endl;
  BOOST_TEST(worst <= 1e-10);
}

// The same loading along material axis 1 rotated by 30 degrees gives the rotated response.
BOOST_AUTO_TEST_CASE(rotated_material_axes)
{
  const double c = std::cos(M_PI / 6.), s = std::sin(M_PI / 6.);
  {
    auto     m0 = make<2>(ortho), m30 = make<2>(ortho + "set Material axis angle = 30\n");
    Point<2> p0(*m0), p30(*m30);
    dealii::Tensor<1, 2> n;
    n[0] = c;
    n[1] = s;
    double worst = 0., peak = m0->elastic_stiffness()[0][0][0][0] * 1e-4;
    for (const double e : grid({1e-4, 1e-3}, 1.2e-3, 30))
      {
        SymmetricTensor<2, 2> e0;
        e0[0][0]        = e;
        const auto s0   = p0.step(e0).stress[0];
        const auto s30  = p30.step(dyad<2>(n, e)).stress[0];
        // sigma_30 = R sigma_0 R^T
        dealii::Tensor<2, 2> R;
        R[0][0] = c; R[0][1] = -s; R[1][0] = s; R[1][1] = c;
        const auto expected = R * dealii::Tensor<2, 2>(s0) * dealii::transpose(R);
        for (unsigned int i = 0; i < 2; ++i)
          for (unsigned int j = 0; j < 2; ++j)
            worst = std::max(worst, std::abs(s30[i][j] - expected[i][j]) / peak);
      }
    std::cout << "2D rotated 30 deg: max deviation / peak = " << worst << std::endl;
    BOOST_TEST(worst <= 1e-10);
  }
  {
    // 3D: rotate the MCS by 30 degrees about (1, 1, 1) / sqrt(3), load along the new axis 2.
    dealii::Tensor<1, 3> u;
    u[0] = u[1] = u[2] = 1. / std::sqrt(3.);
    dealii::Tensor<2, 3> R;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        R[i][j] = (i == j ? c : 0.) + (1 - c) * u[i] * u[j] +
                  s * (i == j ? 0. : ((j == (i + 1) % 3) ? -u[3 - i - j] : u[3 - i - j]));
    char buf[300];
    std::snprintf(buf, sizeof buf, "set Material axis 1 = %.17g, %.17g, %.17g\nset Material axis 2 = %.17g, %.17g, %.17g\n",
                  R[0][0], R[1][0], R[2][0], R[0][1], R[1][1], R[2][1]);
    auto     m0 = make<3>(ortho), mr = make<3>(ortho + buf);
    Point<3> p0(*m0), pr(*mr);
    dealii::Tensor<1, 3> a2;
    for (unsigned int i = 0; i < 3; ++i)
      a2[i] = R[i][1];
    double worst = 0., peak = m0->elastic_stiffness()[1][1][1][1] * 2e-4;
    for (const double e : grid({2e-4, 2.5e-3}, 3e-3, 30))
      {
        SymmetricTensor<2, 3> e0;
        e0[1][1]       = e;
        const auto s0  = p0.step(e0).stress[0];
        const auto sr  = pr.step(dyad<3>(a2, e)).stress[0];
        const auto exp = R * dealii::Tensor<2, 3>(s0) * dealii::transpose(R);
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            worst = std::max(worst, std::abs(sr[i][j] - exp[i][j]) / peak);
      }
    std::cout << "3D rotated 30 deg: max deviation / peak = " << worst << std::endl;
    BOOST_TEST(worst <= 1e-10);
  }
}

// Plane strain equals the 3D model with eps_33 = 0 (in-plane stress components).
BOOST_AUTO_TEST_CASE(plane_strain_equals_3d)
{
  auto     m2 = make<2>(ortho + "set Material axis angle = 20\n");
  auto     m3 = make<3>(ortho + "set Material axis 1 = 0.93969262078590838, 0.34202014332566871, 0\n"
                                "set Material axis 2 = -0.34202014332566871, 0.93969262078590838, 0\n");
  Point<2> p2(*m2);
  Point<3> p3(*m3);
  double   worst = 0.;
  for (int k = 1; k <= 60; ++k)
    {
      const double          t = k / 60.;
      SymmetricTensor<2, 2> e2;
      e2[0][0] = 1.5e-3 * t;
      e2[1][1] = -0.4e-3 * t + 0.3e-3 * t * t;
      e2[0][1] = 0.6e-3 * t * (1 - t);
      SymmetricTensor<2, 3> e3;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = i; j < 2; ++j)
          e3[i][j] = e2[i][j];
      const auto s2 = p2.step(e2).stress[0];
      const auto s3 = p3.step(e3).stress[0];
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          worst = std::max(worst, std::abs(s2[i][j] - s3[i][j]) / 3e6);
    }
  std::cout << "plane strain vs 3D: max deviation / 3 MPa = " << worst << std::endl;
  BOOST_TEST(worst <= 1e-9);
}

// Unloading is elastic with the degraded secant stiffness and reloading retraces it
// (proportional paths).
BOOST_AUTO_TEST_CASE(unloading_is_secant)
{
  auto     m = make<2>(ortho + "set Material axis angle = 10\n");
  Point<2> p(*m);
  SymmetricTensor<2, 2> dir;
  dir[0][0] = 1.;
  dir[1][1] = -0.2;
  dir[0][1] = 0.15;
  for (int k = 1; k <= 40; ++k)
    p.step((5e-4 * k / 40.) * dir);
  const auto   s_top  = p.out.stress[0];
  const auto   radii0 = std::vector<double>(p.committed.begin(), p.committed.begin() + 3);
  BOOST_TEST(p.s(Model::damage_variable) > 0.2);
  for (const double f : {0.75, 0.5, 0.0, -0.3, 0.5, 1.0})
    {
      const auto &o = p.step((5e-4 * f) * dir);
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          BOOST_TEST(std::abs(o.stress[0][i][j] - f * s_top[i][j]) <= 1e-10 * s_top.norm());
      for (unsigned int i = 0; i < 3; ++i)
        BOOST_TEST(p.committed[i] == radii0[i]);
    }
}

// Tangent vs finite differences in an unloaded damaged state. With isotropic damage the secant
// (1 - w) L is the consistent tangent there. With orthotropic damage it is not, even inside the
// surface: a non-proportional strain change rotates the DCS (eq. 4.18) and with it W (printed).
BOOST_AUTO_TEST_CASE(unloading_tangent_finite_differences)
{
  for (const bool iso : {true, false})
  {
  auto     m = make<2>(ortho + "set Material axis angle = 10\n" + (iso ? "set Isotropic damage = true\n" : ""));
  Point<2> p(*m);
  SymmetricTensor<2, 2> dir;
  dir[0][0] = 1.;
  dir[1][1] = -0.2;
  dir[0][1] = 0.15;
  for (int k = 1; k <= 40; ++k)
    p.step((5e-4 * k / 40.) * dir);
  p.step((2.5e-4) * dir);
  const auto   C = p.out.tangent[0];
  const double h = 1e-9;
  double       worst = 0.;
  for (unsigned int k = 0; k < 2; ++k)
    for (unsigned int l = k; l < 2; ++l)
      {
        SymmetricTensor<2, 2> d;
        d[k][l] = h;
        const auto sp = p.step(2.5e-4 * dir + d, 1., false).stress[0];
        const auto sm = p.step(2.5e-4 * dir - d, 1., false).stress[0];
        for (unsigned int i = 0; i < 2; ++i)
          for (unsigned int j = 0; j < 2; ++j)
            {
              const double fd = (sp[i][j] - sm[i][j]) / (2 * h) / (k == l ? 1. : 2.);
              worst = std::max(worst, std::abs(fd - C[i][j][k][l]) / C.norm());
            }
      }
  std::cout << (iso ? "isotropic" : "orthotropic") << " unloading (damage " << p.s(Model::damage_variable)
            << "): |C_secant - C_fd| / |C| = " << worst << std::endl;
  if (iso)
    BOOST_TEST(worst <= 1e-6);
  }
}

// Tangent vs finite differences in elastic loading (3D, rotated axes); on the softening branch
// the secant is not consistent (printed, and asserted to differ so that the claim stays honest).
BOOST_AUTO_TEST_CASE(tangent_finite_differences)
{
  auto     m = make<3>(ortho + "set Material axis 1 = 1, 1, 0\nset Material axis 2 = 0, 0.3, 1\n");
  SymmetricTensor<2, 3> dir;
  dir[0][0] = 1.;
  dir[1][1] = 0.3;
  dir[2][2] = -0.2;
  dir[0][1] = 0.2;
  dir[1][2] = -0.1;
  for (const double amp : {5e-5, 6e-4})
    {
      Point<3> p(*m);
      for (int k = 1; k <= 20; ++k)
        p.step((amp * k / 20.) * dir);
      const auto   C = p.out.tangent[0];
      const double h = amp * 1e-6;
      double       worst = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int l = k; l < 3; ++l)
          {
            SymmetricTensor<2, 3> d;
            d[k][l] = h;
            const auto sp = p.step(amp * dir + d, 1., false).stress[0];
            const auto sm = p.step(amp * dir - d, 1., false).stress[0];
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                worst = std::max(worst, std::abs((sp[i][j] - sm[i][j]) / (2 * h) / (k == l ? 1. : 2.) - C[i][j][k][l]) /
                                          m->elastic_stiffness().norm());
          }
      std::cout << "amplitude " << amp << " (damage I = " << p.s(Model::damage_variable)
                << "): |C_secant - C_fd| / |L| = " << worst << std::endl;
      if (amp < 1e-4)
        BOOST_TEST(worst <= 1e-6); // elastic: the secant is the consistent tangent
      else
        BOOST_TEST(worst > 1e-3); // softening: secant only (documented)
    }
}

// Cyclic and non-proportional loading never shrinks the damage surface; along a fixed axis the
// damage never decreases.
BOOST_AUTO_TEST_CASE(cyclic_loading_never_heals)
{
  auto     m = make<3>(ortho + "set Material axis 1 = 1, 0.2, 0.1\nset Material axis 2 = 0, 1, 0.3\n");
  Point<3> p(*m);
  unsigned long seed = 12345;
  auto rnd = [&]() { seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; return double(seed >> 11) / double(1ULL << 53) - 0.5; };
  std::vector<double> r_prev(p.committed.begin(), p.committed.begin() + 3);
  bool                ok = true;
  for (int k = 0; k < 400; ++k)
    {
      const double          amp = 1.5e-3 * std::sin(M_PI * k / 400.) * (1. + 0.3 * std::sin(k * 0.7));
      SymmetricTensor<2, 3> e;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          e[i][j] = amp * rnd();
      p.step(e);
      for (unsigned int i = 0; i < 3; ++i)
        {
          ok = ok && p.committed[i] >= r_prev[i];
          r_prev[i] = p.committed[i];
        }
    }
  BOOST_TEST(ok);
  BOOST_TEST(r_prev[0] > 1e-4); // the surface did grow

  // Tension-compression cycles of growing amplitude along material axis 2 (2D).
  auto     m2 = make<2>(ortho);
  Point<2> q(*m2);
  double   w_prev = 0.;
  bool     mono   = true;
  for (int cycle = 1; cycle <= 6; ++cycle)
    for (int k = 0; k < 40; ++k)
      {
        SymmetricTensor<2, 2> e;
        e[1][1] = 4e-4 * cycle * std::sin(2 * M_PI * k / 40.);
        q.step(e);
        // the damage of the principal direction along axis 2, whichever slot it sits in
        const double w = std::max(q.s(Model::damage_variable), q.s(Model::damage_variable + 1));
        mono = mono && (w >= w_prev - 1e-15);
        w_prev = w;
      }
  BOOST_TEST(mono);
  BOOST_TEST(w_prev > 0.5);
}

// Isotropic option (Remarks 1, 2): stress = (1 - w) L : eps with w = G(max principal effective strain).
BOOST_AUTO_TEST_CASE(isotropic_option)
{
  auto     m = make<3>(ortho + "set Isotropic damage = true\nset Material axis 1 = 1, 2, 0\nset Material axis 2 = 0, 0, 1\n");
  Point<3> p(*m);
  const auto L = m->elastic_stiffness();
  const damage::BilinearDamageLaw law;
  double kmax = 1e-4, worst = 0.;
  for (int k = 1; k <= 80; ++k)
    {
      const double          t = k / 80.;
      SymmetricTensor<2, 3> e;
      e[0][0] = 1.2e-3 * std::sin(3 * t);
      e[1][1] = -4e-4 * t;
      e[2][2] = 3e-4 * std::cos(5 * t);
      e[0][2] = 2e-4 * t;
      const auto &o = p.step(e);
      const auto  ev = dealii::eigenvalues(e);
      for (const double l : ev)
        kmax = std::max(kmax, std::abs(l)); // unit weights: kappa' = eps' has the same eigenvalues
      const double w = law.damage(kmax, 1e-4, 1e-3);
      BOOST_TEST(std::abs(p.s(Model::damage_variable) - w) < 1e-12);
      const auto expected = (1. - w) * (L * e);
      worst = std::max(worst, (o.stress[0] - expected).norm() / (L.norm() * 1e-4));
      BOOST_TEST((o.tangent[0] - (1. - w) * L).norm() <= 1e-12 * L.norm());
    }
  std::cout << "isotropic: max |sigma - (1-w) L eps| / (|L| k0) = " << worst << std::endl;
  BOOST_TEST(worst <= 1e-12);
}

// The principal-strain effective strain: pure shear damages like tension along 45 degrees
// when compression does not damage.
BOOST_AUTO_TEST_CASE(principal_strain_option)
{
  const std::string s = ortho + "set Effective strain = principal strains\nset Compression weights = 0, 0, 0\n";
  auto              m = make<2>(s);
  Point<2>          shear(*m), tension(*m);
  dealii::Tensor<1, 2> n;
  n[0] = n[1] = 1. / std::sqrt(2.);
  for (int k = 1; k <= 30; ++k)
    {
      const double          g = 1.2e-3 * k / 30.;
      SymmetricTensor<2, 2> e;
      e[0][1] = g;
      shear.step(e);
      tension.step(dyad<2>(n, g));
      for (unsigned int i = 0; i < Model::softening; ++i)
        BOOST_TEST(std::abs(shear.s(i) - tension.s(i)) <= 1e-12 * std::abs(tension.s(i)) + 1e-18);
    }
  BOOST_TEST(shear.s(Model::radius) > 2e-4); // the surface grew along both axes
  BOOST_TEST(shear.s(Model::radius + 1) > 2e-4);
}

// The principal-stress (Rankine-type) effective strain (not in the seed): with isotropic damage
// and no compression damage, w = G(max over the history of the largest positive in-plane principal
// value of L eps / E). Checked in plane strain (sigma_33 does not enter), in plane stress (uniaxial
// stress gives kappa = eps_11, as the principal-strain option does) and against the principal-
// strain option in pure shear, where the two differ by the factor 1 + nu.
BOOST_AUTO_TEST_CASE(principal_stress_option)
{
  const double      E = 190e9, nu = 0.3, k0 = 4.44e-3, k1 = 1.75e-2;
  const std::string iso = "set Young's moduli = 190e9, 190e9, 190e9\nset Poisson's ratios = 0.3, 0.3, 0.3\n"
                          "set Shear moduli = 73.076923076923e9, 73.076923076923e9, 73.076923076923e9\n"
                          "set Onset effective strains = 4.44e-3, 4.44e-3, 4.44e-3\n"
                          "set Failure effective strains = 1.75e-2, 1.75e-2, 1.75e-2\n"
                          "set Isotropic damage = true\nset Compression weights = 0, 0, 0\n";
  const damage::BilinearDamageLaw law;
  const double lambda = E * nu / ((1. + nu) * (1. - 2. * nu)), mu = E / (2. * (1. + nu));
  auto in_plane_max = [](double a, double b, double c) {
    return 0.5 * (a + b) + std::sqrt(0.25 * (a - b) * (a - b) + c * c);
  };

  // Plane strain, a non-proportional path: w from the in-plane principal stress only.
  {
    auto     m = make<2>(iso + "set Effective strain = principal stresses\n");
    Point<2> p(*m);
    double   kmax = k0;
    for (int k = 1; k <= 60; ++k)
      {
        const double          t = k / 60.;
        SymmetricTensor<2, 2> e;
        e[0][0] = 9e-3 * std::sin(2.5 * t);
        e[1][1] = -3e-3 * t + 4e-3 * t * t;
        e[0][1] = 5e-3 * std::sin(4. * t);
        p.step(e);
        const double tr  = e[0][0] + e[1][1];
        const double s11 = lambda * tr + 2. * mu * e[0][0], s22 = lambda * tr + 2. * mu * e[1][1];
        kmax = std::max(kmax, std::max(0., in_plane_max(s11, s22, 2. * mu * e[0][1])) / E);
        BOOST_TEST(std::abs(p.s(Model::damage_variable) - law.damage(kmax, k0, k1)) < 1e-12);
      }
    BOOST_TEST(p.s(Model::damage_variable) > 0.2); // the path did damage the point
  }

  // Pure shear, plane strain: principal stresses +-2 mu g, kappa = g / (1 + nu) against g for
  // the principal-strain option.
  {
    auto     ms = make<2>(iso + "set Effective strain = principal stresses\n");
    auto     me = make<2>(iso + "set Effective strain = principal strains\n");
    Point<2> ps(*ms), pe(*me);
    for (int k = 1; k <= 40; ++k)
      {
        const double          g = 1.5e-2 * k / 40.;
        SymmetricTensor<2, 2> e;
        e[0][1] = g;
        ps.step(e);
        pe.step(e);
        BOOST_TEST(std::abs(ps.s(Model::damage_variable) - law.damage(std::max(k0, g / (1. + nu)), k0, k1)) < 1e-12);
        BOOST_TEST(std::abs(pe.s(Model::damage_variable) - law.damage(std::max(k0, g), k0, k1)) < 1e-12);
      }
  }

  // Plane stress, uniaxial stress along x: kappa = eps_11 for both options.
  {
    auto     ms = make<2>(iso + "set Effective strain = principal stresses\n", PlaneCondition::plane_stress);
    auto     me = make<2>(iso + "set Effective strain = principal strains\n", PlaneCondition::plane_stress);
    Point<2> ps(*ms), pe(*me);
    for (int k = 1; k <= 30; ++k)
      {
        const double          a = 1.2e-2 * k / 30.;
        SymmetricTensor<2, 2> e;
        e[0][0] = a;
        e[1][1] = -nu * a;
        const double sx = ps.step(e).stress[0][0][0];
        pe.step(e);
        BOOST_TEST(std::abs(ps.s(Model::damage_variable) - law.damage(std::max(k0, a), k0, k1)) < 1e-12);
        BOOST_TEST(std::abs(ps.s(Model::damage_variable) - pe.s(Model::damage_variable)) < 1e-12);
        BOOST_TEST(std::abs(sx - (1. - law.damage(std::max(k0, a), k0, k1)) * E * a) <= 1e-9 * E * a);
      }
  }
}

namespace
{
  /** Ramp uniaxial strain along axis 1 (plane strain) to past failure; returns h_e * dissipated
      energy density (material output) and h_e * int sigma d eps (trapezoids on the outputs). */
  std::pair<double, double> crack_energy(const OrthotropicDamage<2> &m, double h_e, const std::vector<double> &g,
                                         double *peak = nullptr, double *end_stress = nullptr)
  {
    Point<2> p(m);
    double   W = 0., s_old = 0., e_old = 0., smax = 0.;
    for (const double e : g)
      {
        SymmetricTensor<2, 2> eps;
        eps[0][0] = e;
        const double s = p.step(eps, h_e).stress[0][0][0];
        W += 0.5 * (s + s_old) * (e - e_old);
        s_old = s;
        e_old = e;
        smax  = std::max(smax, s);
      }
    if (peak)
      *peak = smax;
    if (end_stress)
      *end_stress = s_old;
    return {h_e * p.out.dissipated_energy_density[0], h_e * W};
  }
} // namespace

// Rescaling (eqs. 4.47, 4.52-4.53): h_e int sigma d eps = G_f = h_ref int f dx for every h_e.
BOOST_AUTO_TEST_CASE(rescaling_energy_per_crack_area)
{
  const double h_ref = 0.01, k0 = 1e-4, k1 = 1e-3;
  auto         m = make<2>(ortho + "set Regularization = rescaling\nset Reference element size = 0.01\n");
  const double M  = m->elastic_stiffness()[0][0][0][0];
  const double Gf = h_ref * 0.5 * M * k0 * k1;
  BOOST_TEST(std::abs(m->largest_admissible_element_size() - h_ref * k1 / k0) <= 1e-15);
  for (const double h_e : {0.001, 0.0025, 0.005, 0.01, 0.02, 0.05, 0.09})
    {
      const double a      = h_e / h_ref;
      const double e_fail = k1 / a; // the element's own strain at failure: rho = k_s = x / a
      double       peak, end;
      const auto   E = crack_energy(*m, h_e, grid({k0, e_fail}, 1.2 * std::max(e_fail, k0), 200), &peak, &end);
      std::printf("rescaling h_e/h_ref = %5.2f: dissipated*h_e/G_f = %.12f, h_e int sigma deps/G_f = %.12f\n", a,
                  E.first / Gf, E.second / Gf);
      BOOST_TEST(std::abs(E.first / Gf - 1.) <= 1e-9);
      BOOST_TEST(std::abs(E.second / Gf - 1.) <= 1e-9);
      BOOST_TEST(std::abs(peak - M * k0) <= 1e-10 * M * k0); // the peak is not rescaled
      BOOST_TEST(std::abs(end) <= 1e-10 * M * k0);
    }
  // Without regularization the energy per area scales with h_e (the pathology).
  auto m0 = make<2>(ortho);
  const auto E1 = crack_energy(*m0, 0.001, grid({k0, k1}, 1.2 * k1, 200));
  const auto E2 = crack_energy(*m0, 0.02, grid({k0, k1}, 1.2 * k1, 200));
  BOOST_TEST(std::abs(E2.first / E1.first - 20.) < 1e-9);
}

BOOST_AUTO_TEST_CASE(rescaling_three_segment_law)
{
  // Four-point bending law (Table 4.2) with h_ref = 2.6 mm; uniaxial strain (plane strain).
  const double e0 = 6.5e6 / 8.5e9, h_ref = 2.6e-3;
  char         buf[600];
  std::snprintf(buf, sizeof buf,
                "set Young's moduli = 8.5e9, 8.49e9, 8.49e9\nset Poisson's ratios = 0.199, 0.199, 0.199\n"
                "set Shear moduli = 3.54e9, 3.54e9, 3.54e9\nset Damage law = piecewise linear\n"
                "set Onset effective strains = %.17g, %.17g, %.17g\nset Failure effective strains = 0.144, 0.144, 0.144\n"
                "set Piecewise linear law = %.17g:6.5e6, 0.0109:2.15e6, 0.144:0\n"
                "set Regularization = rescaling\nset Reference element size = 2.6e-3\n",
                e0, e0, e0, e0);
  auto m = make<2>(buf);
  const damage::PiecewiseLinearDamageLaw law({{e0, 6.5e6}, {0.0109, 2.15e6}, {0.144, 0.}});
  const double M  = m->elastic_stiffness()[0][0][0][0];
  const double Gf = h_ref * M * e0 * e0 * law.normalized_energy(e0, 0.144);
  const double hmax = m->largest_admissible_element_size();
  std::printf("three-segment law: largest admissible element size %.6g m (h_ref %.3g m)\n", hmax, h_ref);
  for (const double h_e : {0.625e-3, 1.25e-3, 2.5e-3, 2.6e-3, 10e-3, 0.95 * hmax})
    {
      const double a = h_e / h_ref;
      // element strains at the law's breakpoints: rho = k_h + (x - k_h) / a
      std::vector<double> kinks;
      for (const double x : {e0, 0.0109, 0.144})
        {
          const double kh = e0 * law.peak_ratio(x, e0, 0.144);
          kinks.push_back(kh + (x - kh) / a);
        }
      const auto E = crack_energy(*m, h_e, grid(kinks, 1.1 * kinks.back(), 200));
      std::printf("three-segment h_e = %.4g m: dissipated*h_e/G_f = %.12f, h_e int sigma deps/G_f = %.12f\n", h_e,
                  E.first / Gf, E.second / Gf);
      BOOST_TEST(std::abs(E.first / Gf - 1.) <= 1e-9);
      BOOST_TEST(std::abs(E.second / Gf - 1.) <= 1e-9);
    }
}

// A rescaled law that would snap back is refused, naming the largest admissible element size.
BOOST_AUTO_TEST_CASE(snap_back_refused)
{
  auto     m = make<2>(ortho + "set Regularization = rescaling\nset Reference element size = 0.01\n");
  Point<2> p(*m);
  SymmetricTensor<2, 2> e;
  e[0][0] = 1e-5;
  BOOST_CHECK_NO_THROW(p.step(e, 0.099));
  try
    {
      p.step(e, 0.1);
      BOOST_FAIL("no refusal");
    }
  catch (const InputError &err)
    {
      const std::string what = err.what();
      std::cout << what << std::endl;
      BOOST_TEST(err.parameter() == "Material model/Orthotropic damage/Reference element size");
      BOOST_TEST(what.find("largest admissible element size is 0.1") != std::string::npos);
    }
}

// The staggered-nonlocal hook: self weight and neighbours' share read from the committed state.
BOOST_AUTO_TEST_CASE(nonlocal_hook)
{
  auto     ml = make<2>(ortho);
  auto     mn = make<2>(ortho + "set Regularization = staggered nonlocal\n");
  Point<2> pl(*ml), pn(*mn), pw(*mn);
  for (int k = 1; k <= 30; ++k)
    {
      SymmetricTensor<2, 2> e;
      e[0][0] = 6e-4 * k / 30.;
      const auto sl = pl.step(e).stress[0];
      const auto sn = pn.step(e).stress[0]; // defaults (1, 0): local
      BOOST_TEST((sl - sn).norm() <= 1e-13 * sl.norm());
      // an operator writes alpha*_II = 0.4 and the neighbours' share 0.6 * 1e-3 into the committed state
      pw.committed[Model::nonlocal_self_weight]         = 0.4;
      pw.committed[Model::nonlocal_neighbour_share]     = 0.6 * 1e-3;
      pw.step(e);
      const double kh = pw.s(Model::radius) - pw.s(Model::softening);
      if (pw.s(Model::radius) > 1e-4) // past its own onset
        BOOST_TEST(std::abs(pw.s(Model::regularized) - (kh + 0.4 * pw.s(Model::softening) + 6e-4)) <= 1e-15);
      else
        BOOST_TEST(pw.s(Model::regularized) == pw.s(Model::radius));
      BOOST_TEST(pw.s(Model::nonlocal_self_weight) == 0.4); // copied through
    }
  BOOST_TEST(pw.s(Model::damage_variable) > pl.s(Model::damage_variable)); // more softened neighbours damage it more

  // Gate: before its own onset a point is not damaged by its neighbours' share.
  Point<2> pe(*mn);
  SymmetricTensor<2, 2> e;
  e[0][0] = 0.9e-4;
  pe.committed[Model::nonlocal_self_weight]     = 0.4;
  pe.committed[Model::nonlocal_neighbour_share] = 6e-4;
  const auto s_e = pe.step(e).stress[0];
  BOOST_TEST(pe.s(Model::damage_variable) == 0.);
  BOOST_TEST(std::abs(s_e[0][0] - ml->elastic_stiffness()[0][0][0][0] * 0.9e-4) <= 1e-12 * std::abs(s_e[0][0]));
}

// Erosion flag at 95 % of the failure strain (regularized).
BOOST_AUTO_TEST_CASE(point_failed_threshold)
{
  auto     m = make<2>(ortho);
  Point<2> p(*m);
  SymmetricTensor<2, 2> e;
  e[0][0] = 0.94e-3;
  p.step(e);
  BOOST_TEST(!m->point_failed(dealii::ArrayView<const double>(p.committed.data(), p.committed.size())));
  e[0][0] = 0.96e-3;
  p.step(e);
  BOOST_TEST(m->point_failed(dealii::ArrayView<const double>(p.committed.data(), p.committed.size())));
}

BOOST_AUTO_TEST_CASE(input_errors)
{
  const auto param = [](const std::string &s) -> std::string {
    try
      {
        make<2>(s);
      }
    catch (const InputError &e)
      {
        return e.parameter();
      }
    return "";
  };
  const std::string p = "Material model/Orthotropic damage/";
  BOOST_TEST(param("set Failure effective strains = 1e-3, 1e-4, 1e-3\n") == p + "Failure effective strains");
  BOOST_TEST(param("set Poisson's ratios = 0.9, 0.9, 0.9\n") == p + "Poisson's ratios");
  BOOST_TEST(param("set Damage law = piecewise linear\nset Piecewise linear law = 1e-4:3, 2e-3:0\n") ==
             p + "Piecewise linear law");
  BOOST_TEST(param("set Damage law = piecewise linear\nset Piecewise linear law = 1e-4:3, 1e-3:1\n") ==
             p + "Piecewise linear law");
  BOOST_CHECK_THROW(make<2>("", PlaneCondition::three_d), InputError);
}

// The 'numerical consistent' tangent matches finite differences (of the plugin's evaluate, with
// another step) on a softening branch, where the secant does not.
BOOST_AUTO_TEST_CASE(numerical_consistent_tangent)
{
  for (const bool planar : {false, true})
    {
      const std::string s = ortho + "set Tangent = numerical consistent\n" +
                            (planar ? "set Material axis angle = 25\n" : "set Material axis 1 = 1, 1, 0\nset Material axis 2 = 0, 0.3, 1\n");
      double worst = 0., worst_secant = 0.;
      if (planar)
        {
          auto     m = make<2>(s, PlaneCondition::plane_stress);
          auto     ms = make<2>(ortho + "set Material axis angle = 25\n", PlaneCondition::plane_stress);
          Point<2> p(*m), ps(*ms);
          SymmetricTensor<2, 2> dir;
          dir[0][0] = 1.;
          dir[1][1] = 0.3;
          dir[0][1] = 0.2;
          for (int k = 1; k <= 20; ++k)
            {
              p.step((6e-4 * k / 20.) * dir);
              ps.step((6e-4 * k / 20.) * dir);
            }
          const auto C = p.step(6e-4 * dir, 1., false).tangent[0];
          const auto Cs = ps.step(6e-4 * dir, 1., false).tangent[0];
          const double h = 6e-4 * 1e-6;
          for (unsigned int k = 0; k < 2; ++k)
            for (unsigned int l = k; l < 2; ++l)
              {
                SymmetricTensor<2, 2> d;
                d[k][l] = h;
                const auto sp = p.step(6e-4 * dir + d, 1., false).stress[0];
                const auto sm = p.step(6e-4 * dir - d, 1., false).stress[0];
                for (unsigned int i = 0; i < 2; ++i)
                  for (unsigned int j = 0; j < 2; ++j)
                    {
                      const double fd = (sp[i][j] - sm[i][j]) / (2 * h) / (k == l ? 1. : 2.);
                      worst = std::max(worst, std::abs(fd - C[i][j][k][l]) / C.norm());
                      worst_secant = std::max(worst_secant, std::abs(fd - Cs[i][j][k][l]) / C.norm());
                    }
              }
        }
      else
        {
          auto     m = make<3>(s);
          Point<3> p(*m);
          SymmetricTensor<2, 3> dir;
          dir[0][0] = 1.;
          dir[1][1] = 0.3;
          dir[2][2] = -0.2;
          dir[0][1] = 0.2;
          dir[1][2] = -0.1;
          for (int k = 1; k <= 20; ++k)
            p.step((6e-4 * k / 20.) * dir);
          const auto   C = p.step(6e-4 * dir, 1., false).tangent[0];
          const double h = 6e-4 * 1e-6;
          for (unsigned int k = 0; k < 3; ++k)
            for (unsigned int l = k; l < 3; ++l)
              {
                SymmetricTensor<2, 3> d;
                d[k][l] = h;
                const auto sp = p.step(6e-4 * dir + d, 1., false).stress[0];
                const auto sm = p.step(6e-4 * dir - d, 1., false).stress[0];
                for (unsigned int i = 0; i < 3; ++i)
                  for (unsigned int j = 0; j < 3; ++j)
                    worst = std::max(worst, std::abs((sp[i][j] - sm[i][j]) / (2 * h) / (k == l ? 1. : 2.) -
                                                     C[i][j][k][l]) / C.norm());
              }
        }
      std::cout << (planar ? "plane stress" : "3D") << " softening: |C_numerical - C_fd| / |C| = " << worst;
      if (planar)
        std::cout << ", secant: " << worst_secant;
      std::cout << std::endl;
      BOOST_TEST(worst <= 1e-5);
      if (planar)
        BOOST_TEST(worst_secant > 1e-2);
    }
}

// The committed material blocks of the replays parse and give the intended laws.
BOOST_AUTO_TEST_CASE(replay_material_files)
{
  for (const std::string name : {"damage_four_point_bending_material", "damage_kalthoff_material"})
    {
      dealii::ParameterHandler prm;
      prm.enter_subsection("Material model");
      prm.enter_subsection("Orthotropic damage");
      OrthotropicDamage<2>::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.parse_input(std::string(FRACAS_SOURCE_DIR) + "/prm/" + name + ".prm");
      prm.enter_subsection("Material model");
      prm.enter_subsection("Orthotropic damage");
      OrthotropicDamage<2> m;
      m.parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      MaterialContext ctx;
      ctx.dim = 2;
      const bool kalthoff = name == "damage_kalthoff_material";
      ctx.plane = kalthoff ? PlaneCondition::plane_strain : PlaneCondition::plane_stress;
      m.initialize(ctx);
      const auto  &p = m.get_parameters();
      const double E = p.young[0];
      // G_f = h_ref x area under the uniaxial-stress law
      const double Gf = p.reference_element_size * E * p.onset[0] * p.onset[0] * p.law->normalized_energy(p.onset[0], p.failure[0]);
      std::printf("%s: G_f = %.6g J/m^2, largest admissible element %.4g m\n", name.c_str(), Gf,
                  m.largest_admissible_element_size());
      if (kalthoff)
        {
          BOOST_TEST(std::abs(Gf / 2.213e4 - 1.) < 1e-4);
          BOOST_TEST(m.largest_admissible_element_size() > 3e-3);
        }
      else
        BOOST_TEST(m.largest_admissible_element_size() > 2.5e-3); // the coarse beam mesh
    }
}

// Rescaling off the material axes: the energy per crack area is exact along any direction
// (the split is done along the principal direction, orthotropic_damage_model.h).
BOOST_AUTO_TEST_CASE(rescaling_off_axis_energy)
{
  const std::string iso = "set Young's moduli = 30e9, 30e9, 30e9\nset Poisson's ratios = 0.2, 0.2, 0.2\n"
                          "set Shear moduli = 12.5e9, 12.5e9, 12.5e9\nset Onset effective strains = 1e-4, 1e-4, 1e-4\n"
                          "set Failure effective strains = 1e-3, 1e-3, 1e-3\nset Regularization = rescaling\n"
                          "set Reference element size = 0.01\n";
  double worst = 0.;
  for (const double angle : {0., 15., 30., 45.})
    for (const double r : {0.5, 2.})
      {
        auto         m  = make<2>(iso + "set Material axis angle = " + std::to_string(angle) + "\n");
        const double M  = m->elastic_stiffness()[0][0][0][0];
        const double Gf = 0.01 * 0.5 * M * 1e-4 * 1e-3;
        const auto   E  = crack_energy(*m, r * 0.01, grid({1e-4}, 1.5e-3 / r, 4000));
        std::printf("rescaling, load at %2.0f deg to the material axes, h_e/h_ref = %.1f: h_e D / G_f = %.6f\n",
                    angle, r, E.first / Gf);
        worst = std::max(worst, std::abs(E.first / Gf - 1.));
      }
  BOOST_TEST(worst <= 1e-6);
}

// Regression (crack-band bar, 'none' on 80 elements): a point cracked along x that is closed in
// compression, with a little shear, keeps its crack. With compression weight 0 the effective
// strain is then the shear term alone, whose principal directions are at 45 deg; before the
// damage coordinate system was frozen on elastic steps the damage tensor rotated with them, the
// point regained stiffness along x and a closing/opening cycle returned more work than it took.
BOOST_AUTO_TEST_CASE(cracked_point_keeps_its_crack_in_compression)
{
  auto m = make<2>("set Young's moduli = 30e9, 30e9, 30e9\nset Poisson's ratios = 0, 0, 0\n"
                   "set Shear moduli = 15e9, 15e9, 15e9\nset Compression weights = 0, 0, 0\n"
                   "set Onset effective strains = 1e-4, 1e-4, 1e-4\n"
                   "set Failure effective strains = 1e-3, 1e-3, 1e-3\n",
                   PlaneCondition::plane_stress);
  Point<2> p(*m);
  SymmetricTensor<2, 2> e;
  for (int i = 1; i <= 40; ++i) // open the crack along x to 1.5 x the failure strain
    {
      e[0][0] = 1.5e-3 * i / 40;
      p.step(e);
    }
  BOOST_TEST(std::abs(p.out.stress[0][0][0]) < 1e-6 * 30e9 * 1e-4);
  double work = 0., s_old = p.out.stress[0][0][0], e_old = e[0][0];
  for (int i = 1; i <= 40; ++i) // close it into compression with a small shear
    {
      e[0][0] = 1.5e-3 - 2.5e-3 * i / 40;
      e[0][1] = 1e-6 * i / 40;
      p.step(e);
      work += 0.5 * (s_old + p.out.stress[0][0][0]) * (e[0][0] - e_old);
      s_old = p.out.stress[0][0][0];
      e_old = e[0][0];
      // the crack (w = 1 along x) carries no normal stress along x, in compression as well
      BOOST_TEST(std::abs(p.out.stress[0][0][0]) < 1e-6 * 30e9 * 1e-4);
    }
  BOOST_TEST(std::abs(work) < 1e-9 * 30e9 * 1e-8);
}
