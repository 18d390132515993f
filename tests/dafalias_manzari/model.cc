// Dafalias-Manzari model core: eq. 3.5 elasticity, eq. 3.13 Lode function, critical state limits
// of drained and undrained triaxial paths, yield-surface drift, substepping convergence, p -> 0.
#define BOOST_TEST_MODULE dafalias_manzari_model
#include <fracas/dafalias_manzari/lab_test.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace fracas::dafalias_manzari;

namespace
{
  Parameters         case12b() { return table_3_3("case 12b"); }
  IntegratorSettings settings() { return IntegratorSettings(); }
  LabTest            test(TestType t, double e0, double p0, double strain, unsigned int n)
  {
    LabTest l;
    l.type       = t;
    l.e0         = e0;
    l.p0         = p0;
    l.max_strain = strain;
    l.n_steps    = n;
    return l;
  }
} // namespace

BOOST_AUTO_TEST_CASE(lode_function_eq_3_13)
{
  // g = 1 at θ = 0 (compression, cos 3θ = 1) and c at θ = π/3 (extension, cos 3θ = -1).
  BOOST_TEST(lode_g(1., 0.78) == 1., boost::test_tools::tolerance(1e-14));
  BOOST_TEST(lode_g(-1., 0.78) == 0.78, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(lode_g(0., 0.78) == 2 * 0.78 / 1.78, boost::test_tools::tolerance(1e-14));
  // The convention of derive(): triaxial compression stress gives θ = 0, extension θ = π/3.
  const Parameters prm = case12b();
  State            s   = State::isotropic(100., 0.7);
  s.sigma(0, 0)        = 150.;
  BOOST_TEST(derive(prm, settings(), s).cos3theta == 1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(derive(prm, settings(), s).g == 1., boost::test_tools::tolerance(1e-12));
  s.sigma(0, 0) = 50.;
  BOOST_TEST(derive(prm, settings(), s).cos3theta == -1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(derive(prm, settings(), s).g == 0.78, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(critical_state_line_eq_3_8)
{
  const Parameters prm = case12b();
  BOOST_TEST(critical_void_ratio(prm, prm.p_at) == prm.e0_c - prm.lambda_c, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(critical_void_ratio(prm, 0.) == prm.e0_c, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(critical_void_ratio(prm, 4 * prm.p_at) == prm.e0_c - prm.lambda_c * std::pow(4., prm.xi),
             boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(elastic_response_eq_3_5)
{
  const Parameters         prm = case12b();
  const IntegratorSettings set = settings();
  const double             p0 = 80., e0 = 0.7;
  double                   G, K;
  elastic_moduli(prm, p0, e0, set.p_floor, G, K);
  BOOST_TEST(G == prm.G0 * prm.p_at * std::pow(2.97 - e0, 2) / (1 + e0) * std::sqrt(p0 / prm.p_at),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(K / G == 2 * (1 + prm.nu) / (3 * (1 - 2 * prm.nu)), boost::test_tools::tolerance(1e-12));

  // A small strain increment inside the yield cone (m = 0.02) is elastic: dp = K dε_v,
  // ds = 2G de, and the void ratio follows de = -(1 + e) dε_v.
  State  s   = State::isotropic(p0, e0);
  Tensor eps = Tensor::Zero();
  eps(0, 0) = 2e-6;
  eps(1, 1) = 1e-6;
  eps(2, 2) = 0.5e-6;
  eps(0, 1) = eps(1, 0) = 0.3e-6;
  State s1 = s;
  BOOST_REQUIRE(integrate(prm, set, s1, eps) == IntegrationStatus::ok);
  BOOST_TEST(yield_function(prm, s1) < 0.); // still elastic
  const double dev_v = eps.trace();
  // Moduli at the midpoint of the increment (the increment is finite: p moves by ~0.1 kPa).
  double Gm, Km;
  elastic_moduli(prm, 0.5 * (s.sigma.trace() + s1.sigma.trace()) / 3., 0.5 * (s.e + s1.e), set.p_floor, Gm, Km);
  const Tensor dsig = s1.sigma - s.sigma;
  BOOST_TEST(dsig.trace() / 3. / dev_v == Km, boost::test_tools::tolerance(1e-6));
  const Tensor dsd = deviator(dsig), ded = deviator(eps);
  BOOST_TEST(dsd(0, 1) / ded(0, 1) == 2 * Gm, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(dsd(0, 0) / ded(0, 0) == 2 * Gm, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(s1.e - e0 == -(1 + 0.5 * (s.e + s1.e)) * dev_v, boost::test_tools::tolerance(1e-8));

  // Isotropic compression stays inside the cone (elastic for any size). Closed form with
  // 1 + e = (1 + e0) exp(-ε_v): sqrt(p1) - sqrt(p0) = (k/2) ∫ F(e(ε)) dε, F = (2.97-e)²/(1+e),
  // k = G0 sqrt(p_at) 2(1+ν)/(3(1-2ν)); the integral by Simpson's rule.
  IntegratorSettings fine = set;
  fine.stol               = 1e-9;
  State        iso        = State::isotropic(50., e0);
  const double ev         = 0.01;
  BOOST_REQUIRE(integrate(prm, fine, iso, (ev / 3) * Tensor::Identity()) == IntegrationStatus::ok);
  const double k = 2 * (1 + prm.nu) / (3 * (1 - 2 * prm.nu)) * prm.G0 * std::sqrt(prm.p_at);
  auto         F = [&](double x) {
    const double e = (1 + e0) * std::exp(-x) - 1;
    return (2.97 - e) * (2.97 - e) / (1 + e);
  };
  double     I = 0;
  const int  N = 200;
  for (int i = 0; i <= N; ++i)
    I += (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2)) * F(ev * i / N);
  I *= ev / N / 3;
  const double p_exact = std::pow(std::sqrt(50.) + 0.5 * k * I, 2);
  BOOST_TEST(iso.sigma.trace() / 3. == p_exact, boost::test_tools::tolerance(1e-7));
  BOOST_TEST(iso.e == (1 + e0) * std::exp(-ev) - 1, boost::test_tools::tolerance(1e-7));
  BOOST_TEST(norm(deviator(iso.sigma)) < 1e-9);
}

BOOST_AUTO_TEST_CASE(drained_compression_reaches_critical_state)
{
  const Parameters prm = case12b();
  for (const auto type : {TestType::drained_triaxial_compression_constant_p, TestType::drained_triaxial_compression})
    for (const double e0 : {0.60, 0.85}) // dense (ψ0 < 0) and loose (ψ0 > 0)
      {
        const LabResult r = run_lab_test(prm, settings(), test(type, e0, 100., 0.8, 1600));
        BOOST_REQUIRE(r.completed);
        const Record &b = r.records.back();
        BOOST_TEST_MESSAGE(to_string(type) << " e0 " << e0 << ": eta " << b.eta << " psi " << b.psi);
        BOOST_TEST(std::abs(b.eta - prm.M) < 0.01);
        BOOST_TEST(std::abs(b.psi) < 0.005);
        if (type == TestType::drained_triaxial_compression_constant_p)
          BOOST_TEST(std::abs(b.p - 100.) < 1e-2);
      }
}

BOOST_AUTO_TEST_CASE(undrained_compression_and_extension_reach_critical_state)
{
  const Parameters prm = case12b();
  for (const double e0 : {0.78, 0.83})
    {
      const LabResult c = run_lab_test(prm, settings(), test(TestType::undrained_triaxial_compression, e0, 100., 0.4, 800));
      const LabResult x = run_lab_test(prm, settings(), test(TestType::undrained_triaxial_extension, e0, 100., 0.4, 800));
      BOOST_REQUIRE(c.completed);
      BOOST_REQUIRE(x.completed);
      const Record &bc = c.records.back(), &bx = x.records.back();
      BOOST_TEST_MESSAGE("e0 " << e0 << ": TC eta " << bc.eta << " psi " << bc.psi << "; TE eta " << bx.eta << " psi "
                               << bx.psi);
      BOOST_TEST(std::abs(bc.eta - prm.M) < 0.01);
      BOOST_TEST(std::abs(bc.psi) < 0.005);
      BOOST_TEST(std::abs(bx.eta + prm.c * prm.M) < 0.01); // q < 0 in extension: η → -c M
      BOOST_TEST(std::abs(bx.psi) < 0.005);
      BOOST_TEST(std::abs(bc.eps_v) < 1e-12); // constant volume
      BOOST_TEST(std::abs(bc.e - e0) < 1e-10);
    }
}

BOOST_AUTO_TEST_CASE(no_drift_off_the_yield_surface)
{
  const Parameters prm = case12b();
  for (const auto type : {TestType::drained_triaxial_compression, TestType::undrained_triaxial_compression,
                          TestType::true_triaxial_constant_p, TestType::drained_simple_shear})
    {
      const LabResult r = run_lab_test(prm, settings(), test(type, 0.7, 100., 0.2, 400));
      BOOST_REQUIRE(r.completed);
      double fmax = 0.;
      for (std::size_t k = 5; k < r.records.size(); ++k) // after first yield
        fmax = std::max(fmax, std::abs(r.records[k].f_rel));
      BOOST_TEST_MESSAGE(to_string(type) << ": max |f|/p " << fmax << " before correction " << r.stats.max_drift_before);
      BOOST_TEST(fmax <= 1.01 * settings().ftol);
      BOOST_TEST(r.stats.max_drift_after <= 1.01 * settings().ftol);
    }
  // Without drift correction the same path does drift (the check above can fail).
  IntegratorSettings nod = settings();
  nod.drift_correction   = false;
  nod.stol               = 1e-2;
  const LabResult r = run_lab_test(prm, nod, test(TestType::drained_triaxial_compression, 0.7, 100., 0.2, 100));
  double          fmax = 0.;
  for (const auto &rec : r.records)
    fmax = std::max(fmax, std::abs(rec.f_rel));
  BOOST_TEST(fmax > 10 * settings().ftol);
}

BOOST_AUTO_TEST_CASE(substepping_error_falls_with_tolerance)
{
  const Parameters prm  = case12b();
  LabTest          t    = test(TestType::undrained_triaxial_compression, 0.75, 100., 0.05, 10); // large increments
  IntegratorSettings ref = settings();
  ref.stol               = 1e-9;
  const double q_ref     = run_lab_test(prm, ref, t).records.back().q;
  double       previous  = 1e300;
  double       err_first = 0, err_last = 0;
  for (const double stol : {1e-3, 1e-4, 1e-5, 1e-6})
    {
      IntegratorSettings set = settings();
      set.stol               = stol;
      const LabResult r      = run_lab_test(prm, set, t);
      BOOST_REQUIRE(r.completed);
      const double err = std::abs(r.records.back().q - q_ref) / std::abs(q_ref);
      BOOST_TEST_MESSAGE("stol " << stol << " rel. error " << err << " substeps " << r.stats.substeps);
      BOOST_TEST(err < previous); // falls as the tolerance tightens
      if (stol == 1e-3)
        err_first = err;
      err_last = err;
      previous = err;
    }
  BOOST_TEST(err_last < 1e-2 * err_first);
  BOOST_TEST(err_last < 1e-5);
}

BOOST_AUTO_TEST_CASE(liquefaction_p_floor_never_nan)
{
  // A very loose sample in undrained compression liquefies statically (p -> 0).
  const Parameters prm = case12b();
  const LabResult  r   = run_lab_test(prm, settings(), test(TestType::undrained_triaxial_compression, 0.98, 200., 0.2, 400));
  BOOST_REQUIRE(r.completed);
  bool hit = false;
  for (const auto &rec : r.records)
    {
      BOOST_REQUIRE(std::isfinite(rec.p) && std::isfinite(rec.q) && std::isfinite(rec.e));
      BOOST_REQUIRE(rec.p >= settings().p_floor * (1 - 1e-12));
      hit = hit || rec.p_floor;
    }
  BOOST_TEST(r.records.back().p < 1.0);
  BOOST_TEST(hit);
  // Directly below zero: a state with p < 0 is raised to the floor, not propagated.
  State s = State::isotropic(1., 0.9);
  Tensor ext = -1e-3 * Tensor::Identity();
  BOOST_REQUIRE(integrate(prm, settings(), s, ext) == IntegrationStatus::ok);
  BOOST_TEST(s.sigma.trace() / 3. >= settings().p_floor * (1 - 1e-12));
  BOOST_TEST(s.sigma.allFinite());
  BOOST_TEST(s.p_floor_hits > 0u);
}

BOOST_AUTO_TEST_CASE(true_triaxial_critical_state_follows_g)
{
  // At constant p and b the critical stress ratio is g(θ) M (eq. 3.12, Lode dependent).
  const Parameters prm = case12b();
  LabTest          t   = test(TestType::true_triaxial_constant_p, 0.80, 100., 0.6, 1200);
  t.b                  = 0.5;
  const LabResult r    = run_lab_test(prm, settings(), t);
  BOOST_REQUIRE(r.completed);
  const Record &b = r.records.back();
  // η = q/p with q = sqrt(3/2) ||s||; on the critical surface sqrt(3/2)||r|| ≈ g M (m small).
  BOOST_TEST_MESSAGE("b = 0.5: eta " << b.eta << " psi " << b.psi);
  // b = 0.5 from an isotropic start: s = diag(s1, 0, -s1), tr n³ = 0, g = 2c/(1+c).
  BOOST_TEST(std::abs(b.eta - lode_g(0., prm.c) * prm.M) < 0.01);
  BOOST_TEST(std::abs(b.psi) < 0.01);
}

BOOST_AUTO_TEST_CASE(parameter_checks)
{
  Parameters p = case12b();
  BOOST_TEST(p.check().empty());
  p.m = 2.;
  BOOST_TEST(p.check().find("m must") != std::string::npos);
  p    = case12b();
  p.nu = 0.5;
  BOOST_TEST(p.check().find("nu") != std::string::npos);
  BOOST_CHECK_THROW(table_3_3("case 99"), std::invalid_argument);
  BOOST_TEST(table_3_3("case 12b", true).lambda_c == 1.13);
  BOOST_TEST(table_3_3("case 12b").lambda_c == 0.113);
}

BOOST_AUTO_TEST_CASE(hardening_denominator_floor_lets_a_stiff_reversal_through)
{
  // A point of the biaxial scene with DM points (prm/fem_dem_biaxial_dm.prm, fine mesh, 5.3 %):
  // dense, dilating, its alpha 1e-4 past alpha_in along n (a recent reversal, so h is huge) and on
  // the bounding surface; the increment unloads it slightly. Its plastic modulus then swings
  // between +-1e6 between substeps and the default floor (1e-7) stalls after 200000 substeps.
  const double sigma_[6]    = {320.17911947839224, 3442.2773673659731, 1650.3819861765048, -71.057886413588577, 0, 0};
  const double alpha_[6]    = {-0.81168554783354674, 0.89572868130658334, -0.084043133473021739, -0.038891217898089102, 0, 0};
  const double z_[6]        = {3.1847124008424572, -3.8000382260002299, 0.61532582515791356, 0.062663239539079457, 0, 0};
  const double alpha_in_[6] = {-0.81175306971810368, 0.89553541844320916, -0.083782348725065972, -0.038954688346093398, 0, 0};
  const double deps_[6]     = {-4.3528204466430909e-05, -6.9975548073586413e-05, 0, -1.2974031949802844e-05, 0, 0};
  auto         tensor       = [](const double *v) {
    Tensor t;
    t << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    return t;
  };
  State s0;
  s0.sigma         = tensor(sigma_);
  s0.alpha         = tensor(alpha_);
  s0.z             = tensor(z_);
  s0.alpha_in      = tensor(alpha_in_);
  s0.e             = 0.58650727864472829;
  const Tensor     deps = tensor(deps_);
  const Parameters prm  = case12b();
  IntegratorSettings set = settings();
  set.stol               = 1e-3; // the prm's
  State s = s0;
  BOOST_TEST((integrate(prm, set, s, deps) == IntegrationStatus::too_many_substeps));
  BOOST_TEST((s.sigma - s0.sigma).norm() == 0.); // left at the start of the increment
  // The reference: the default floor over 100 sub-increments.
  State ref = s0;
  for (int k = 0; k < 100; ++k)
    BOOST_REQUIRE(integrate(prm, set, ref, deps / 100.) == IntegrationStatus::ok);
  set.h_denominator_floor = 1e-4;
  IntegratorStats st;
  BOOST_REQUIRE(integrate(prm, set, s, deps, &st) == IntegrationStatus::ok);
  BOOST_TEST_MESSAGE("floor 1e-4: " << st.substeps << " substeps; |sigma - ref| = " << (s.sigma - ref.sigma).norm()
                                    << " kPa of " << ref.sigma.norm());
  BOOST_TEST((s.sigma - ref.sigma).norm() < 0.05); // kPa, of about 3900 (measured 0.01)
  BOOST_TEST(st.substeps < 5000u);                  // measured 1274
}
