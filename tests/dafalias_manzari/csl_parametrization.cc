// The critical-state line in the optimizer's variables (calibration.h CriticalStateLineMap): the
// map (e0_c, λ_c) <-> (e_c(p1), e_c(p2)) at fixed ξ round-trips and agrees with eq. 3.8, its
// Jacobian matches central differences, and a noise-free bounded LM calibration in these variables
// (M and the CSL free, ξ held) recovers the generating constants.
#define BOOST_TEST_MODULE dafalias_manzari_csl_parametrization
#include <fracas/dafalias_manzari/calibration.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace fracas::dafalias_manzari;

BOOST_AUTO_TEST_CASE(map_round_trip_and_jacobian)
{
  const Parameters     truth = table_3_3("case 12b");
  CriticalStateLineMap map;
  map.p1        = 100.;
  map.p2        = 300.;
  const auto ec = map.to_reference(truth);
  // eq. 3.8 directly
  BOOST_TEST(std::abs(ec[0] - (truth.e0_c - truth.lambda_c * std::pow(100. / truth.p_at, truth.xi))) < 1e-15);
  BOOST_TEST(std::abs(ec[1] - (truth.e0_c - truth.lambda_c * std::pow(300. / truth.p_at, truth.xi))) < 1e-15);
  BOOST_TEST(ec[0] > ec[1]);
  Parameters other = truth;
  other.e0_c       = 0.5;
  other.lambda_c   = 0.3;
  map.from_reference(ec[0], ec[1], other);
  BOOST_TEST(std::abs(other.e0_c - truth.e0_c) < 1e-13);
  BOOST_TEST(std::abs(other.lambda_c - truth.lambda_c) < 1e-13);
  // a different ξ: the same two points, a different (e0_c, λ_c)
  other.xi = 0.3;
  map.from_reference(ec[0], ec[1], other);
  const auto back = map.to_reference(other);
  BOOST_TEST(std::abs(back[0] - ec[0]) < 1e-14);
  BOOST_TEST(std::abs(back[1] - ec[1]) < 1e-14);
  BOOST_TEST(std::abs(other.lambda_c - truth.lambda_c) > 1e-3);
  // Jacobian d(e_c1, e_c2)/d(e0_c, λ_c, ξ) against central differences
  const auto         J = map.jacobian(truth);
  const unsigned int idx[3] = {Parameters::index("e0_c"), Parameters::index("lambda_c"), Parameters::index("xi")};
  for (int j = 0; j < 3; ++j)
    {
      Parameters   a = truth, b = truth;
      const double h = 1e-6;
      a[idx[j]] += h;
      b[idx[j]] -= h;
      const auto ra = map.to_reference(a), rb = map.to_reference(b);
      for (int k = 0; k < 2; ++k)
        BOOST_TEST(std::abs((ra[k] - rb[k]) / (2 * h) - J[k][j]) < 1e-8);
    }
}

BOOST_AUTO_TEST_CASE(noise_free_calibration_in_csl_variables)
{
  const Parameters   truth = table_3_3("case 12b");
  IntegratorSettings set;
  set.stol = 1e-7;
  std::vector<DatabaseEntry> db;
  const double               e0[2] = {0.70, 0.82}, p0[2] = {100., 300.};
  for (int k = 0; k < 2; ++k)
    {
      DatabaseEntry e;
      e.test.type       = TestType::drained_triaxial_compression;
      e.test.e0         = e0[k];
      e.test.p0         = p0[k];
      e.test.max_strain = 0.2;
      e.test.n_steps    = 20;
      e.name            = "t" + std::to_string(k);
      const LabResult r = run_lab_test(truth, set, e.test);
      for (unsigned int i = 2; i < r.records.size(); i += 2)
        e.data.records.push_back(r.records[i]);
      db.push_back(e);
    }
  CalibrationOptions opt      = default_options();
  opt.steps                   = {{{"M", "lambda_c", "e0_c"}}};
  opt.csl_reference_variables = true;
  opt.csl.p1                  = 100.;
  opt.csl.p2                  = 300.;
  opt.max_iterations          = 60;
  opt.function_tolerance      = 1e-12;
  opt.parameter_tolerance     = 1e-12;
  Parameters start = truth;
  start.M          = 1.2;
  start.lambda_c   = 0.14;
  start.e0_c       = 0.95;
  const CalibrationReport rep = calibrate(start, set, db, opt);
  BOOST_TEST_MESSAGE(rep.step_summaries[0]);
  BOOST_TEST(!rep.hit_iteration_cap[0]);
  const auto ec_true = opt.csl.to_reference(truth), ec_cal = opt.csl.to_reference(rep.calibrated);
  BOOST_TEST(std::abs(rep.calibrated.M - truth.M) < 1e-4 * truth.M);
  BOOST_TEST(std::abs(ec_cal[0] - ec_true[0]) < 1e-4);
  BOOST_TEST(std::abs(ec_cal[1] - ec_true[1]) < 1e-4);
  // ξ held at the truth, so e0_c and λ_c follow exactly from the two points
  BOOST_TEST(std::abs(rep.calibrated.e0_c - truth.e0_c) < 1e-3 * truth.e0_c);
  BOOST_TEST(std::abs(rep.calibrated.lambda_c - truth.lambda_c) < 1e-2 * truth.lambda_c);
  BOOST_TEST(rep.f_final < 1e-8);
}
