// dm_identifiability OUTPUT_DIR [--quick] [--stol S] [--max-iterations N] [--steps N] [--every N]
//                    [--check-fd]: the identifiability study of issue #10.
// 1. A synthetic extended digital database from Case 12b (Table 3.3, lambda_c = 0.113): drained
//    CTC, undrained TC/TE and true triaxial tests (training) plus drained/undrained/simple-shear
//    verification tests, with 2 % noise (multiplicative on q and p, 2 % of the change e - e0 on
//    e), written in the EDD format (manifest.csv + one CSV per test).
// 2. A perturbed start (±20 % on every calibrated constant, fixed seed), the multi-step bounded LM
//    calibration, standard errors from J^T W J for all 15 constants.
// 3. OUTPUT_DIR/dafalias_manzari.csv (parameter,true,start,calibrated,std_error), a fits CSV for the
//    plots, the correlation matrix of (J^T W J)^-1 and a summary text; OUTPUT_DIR/progress.log gets
//    one line per LM iteration while it runs.
// --check-fd: instead of calibrating, compares central-difference Jacobian columns (eq. 3.23) at the
//    generating constants for substep tolerances 1e-7 (reference), 1e-6, 1e-5 and steps 1e-2, 5e-3:
//    the derivative noise from adaptive substepping that a looser tolerance brings.
#include <fracas/dafalias_manzari/calibration.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <tuple>

using namespace fracas::dafalias_manzari;

int main(int argc, char **argv)
{
  if (argc < 2)
    {
      std::cerr << "usage: dm_identifiability OUTPUT_DIR [--quick] [--stol S] [--max-iterations N] [--steps N] "
                   "[--every N] [--function-tolerance F] [--parameter-tolerance P] [--legacy] [--check-fd] "
                   "[--cyclic-se CALIBRATED_CSV [--cyclic-cycles N]]\n";
      return 2;
    }
  const std::string out      = argv[1];
  bool              quick    = false, check_fd = false, legacy = false;
  double            stol     = 1e-7, ftol_rel = 1e-6, ptol_rel = 1e-6;
  unsigned int      max_it   = 100, n_steps = 40, every = 2, cyclic_cycles = 10;
  std::string       cyclic_se_csv;
  for (int a = 2; a < argc; ++a)
    {
      const std::string k = argv[a];
      auto              next = [&]() -> std::string {
        if (a + 1 >= argc)
          throw std::invalid_argument(k + " needs a value");
        return argv[++a];
      };
      if (k == "--quick")
        quick = true;
      else if (k == "--check-fd")
        check_fd = true;
      else if (k == "--stol")
        stol = std::stod(next());
      else if (k == "--max-iterations")
        max_it = std::stoul(next());
      else if (k == "--steps")
        n_steps = std::stoul(next());
      else if (k == "--every")
        every = std::stoul(next());
      else if (k == "--function-tolerance")
        ftol_rel = std::stod(next());
      else if (k == "--parameter-tolerance")
        ptol_rel = std::stod(next());
      else if (k == "--legacy")
        legacy = true;
      else if (k == "--cyclic-se")
        cyclic_se_csv = next();
      else if (k == "--cyclic-cycles")
        cyclic_cycles = std::stoul(next());
      else
        {
          std::cerr << "dm_identifiability: unknown option " << k << "\n";
          return 2;
        }
    }
  std::filesystem::create_directories(out);
  const auto t0 = std::chrono::steady_clock::now();

  const Parameters   truth = table_3_3("case 12b");
  IntegratorSettings set;
  set.stol = stol; // central differences of eq. 3.23 must not be integration noise (see --check-fd)

  // --- 1. synthetic EDD ---------------------------------------------------------------------
  struct Spec
  {
    TestType    type;
    double      e0, p0, strain;
    std::string set;
  };
  std::vector<Spec> specs = {
    {TestType::drained_triaxial_compression, 0.64, 100, 0.2, "training"},
    {TestType::drained_triaxial_compression, 0.80, 100, 0.2, "training"},
    {TestType::drained_triaxial_compression, 0.70, 300, 0.2, "training"},
    {TestType::drained_triaxial_compression, 0.84, 300, 0.2, "training"},
    {TestType::undrained_triaxial_compression, 0.80, 100, 0.1, "training"},
    {TestType::undrained_triaxial_compression, 0.77, 300, 0.1, "training"},
    {TestType::undrained_triaxial_extension, 0.80, 100, 0.1, "training"},
    {TestType::true_triaxial_constant_p, 0.74, 100, 0.2, "training"},
    {TestType::drained_triaxial_compression, 0.74, 200, 0.2, "verification"},
    {TestType::undrained_triaxial_compression, 0.79, 200, 0.1, "verification"},
    {TestType::undrained_simple_shear, 0.79, 100, 0.2, "verification"},
  };
  if (quick)
    specs = {specs[0], specs[1], specs[4], specs[8]};
  std::mt19937       rng(20261214);
  std::normal_distribution<double> gauss(0., 1.);
  std::vector<DatabaseEntry>      db;
  for (unsigned int k = 0; k < specs.size(); ++k)
    {
      DatabaseEntry e;
      e.test.type       = specs[k].type;
      e.test.e0         = specs[k].e0;
      e.test.p0         = specs[k].p0;
      e.test.max_strain = specs[k].strain;
      e.test.n_steps    = n_steps;
      e.test.b          = 0.5;
      e.set             = specs[k].set;
      e.source          = "synthetic";
      std::string n     = to_string(e.test.type);
      for (auto &c : n)
        if (c == ' ')
          c = '_';
      e.name = n + "_" + std::to_string(k);
      e.file = e.name + ".csv";
      const LabResult full = run_lab_test(truth, set, e.test);
      for (unsigned int i = every; i < full.records.size(); i += every)
        {
          Record r = full.records[i];
          r.q *= 1 + 0.02 * gauss(rng);
          r.p *= 1 + 0.02 * gauss(rng);
          r.e = e.test.e0 + (r.e - e.test.e0) * (1 + 0.02 * gauss(rng));
          e.data.records.push_back(r);
        }
      db.push_back(e);
    }
  write_database(out + "/edd", db);
  db = read_database(out + "/edd"); // calibrate from what is on disk (the format round trip)

  if (!cyclic_se_csv.empty())
    {
      // Would the cyclic undrained simple-shear test make z_max and c_z identifiable? Standard
      // errors of all 15 constants at the calibrated point of CALIBRATED_CSV (a
      // dafalias_manzari.csv of this study), from the monotonic training set alone and with a
      // load-controlled cyclic test added (seed §3.5: ±7.4 kPa at p'0 = 80 kPa, e0 = 0.736;
      // data: γ and p at each stress reversal, 2 % noise).
      // CALIBRATED_CSV = "truth": at the generating constants instead, where the residuals are
      // the noise alone (s² of the cyclic rows is then not inflated by the calibrated model's
      // misfit of a test it was not trained on).
      Parameters cal = truth;
      if (cyclic_se_csv != "truth")
      {
        std::ifstream in(cyclic_se_csv);
        if (!in)
          throw std::runtime_error("cannot read " + cyclic_se_csv);
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line))
          {
            std::stringstream ls(line);
            std::string       name, v[3];
            std::getline(ls, name, ',');
            for (auto &x : v)
              std::getline(ls, x, ',');
            cal[Parameters::index(name)] = std::stod(v[2]);
          }
      }
      DatabaseEntry cy;
      cy.test.type          = TestType::cyclic_undrained_simple_shear;
      cy.test.e0            = 0.736;
      cy.test.p0            = 80;
      cy.test.tau_amplitude = 7.4;
      cy.test.n_cycles      = cyclic_cycles;
      cy.test.gamma_step    = 1e-5;
      cy.test.gamma_stop    = 0.05;
      cy.set                = "training";
      cy.source             = "synthetic";
      cy.name               = "cyclic_undrained_simple_shear";
      cy.file               = cy.name + ".csv";
      const auto      tc    = std::chrono::steady_clock::now();
      const LabResult full  = run_lab_test(truth, set, cy.test);
      const double    tcyc  = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
      double          last  = 0;
      for (const auto &r0 : full.records)
        if (r0.cycle > last)
          {
            Record r = r0;
            r.gamma *= 1 + 0.02 * gauss(rng);
            r.p *= 1 + 0.02 * gauss(rng);
            cy.data.records.push_back(r);
            last = r0.cycle;
          }
      std::vector<DatabaseEntry> with = db;
      with.push_back(cy);
      write_database(out + "/edd_with_cyclic", with);
      std::vector<unsigned int> all;
      for (unsigned int i = 0; i < Parameters::n_constants; ++i)
        all.push_back(i);
      std::vector<std::vector<double>> c0, c1;
      double                           sv0 = 0, sv1 = 0;
      const auto se0 = standard_errors(cal, set, db, all, 1e-2, &sv0, &c0);
      const auto se1 = standard_errors(cal, set, with, all, 1e-2, &sv1, &c1);
      std::vector<double> r0, r1;
      residuals(cal, set, db, "training", r0);
      residuals(cal, set, with, "training", r1);
      double f0 = 0, f1 = 0;
      for (double v : r0)
        f0 += 0.5 * v * v;
      for (double v : r1)
        f1 += 0.5 * v * v;
      std::ofstream f(out + "/dafalias_manzari_se_with_cyclic.csv");
      f.precision(6);
      f << "parameter,at,std_error_monotonic,std_error_with_cyclic,largest_abs_correlation_with_cyclic,with\n";
      for (unsigned int i = 0; i < Parameters::n_constants; ++i)
        {
          double       cm = 0;
          unsigned int jm = i;
          for (unsigned int j = 0; j < Parameters::n_constants; ++j)
            if (j != i && std::isfinite(c1[i][j]) && std::abs(c1[i][j]) > std::abs(cm))
              cm = c1[i][j], jm = j;
          f << Parameters::names()[i] << ',' << cal[i] << ',' << se0[i] << ',' << se1[i] << ',' << cm << ','
            << Parameters::names()[jm] << "\n";
        }
      std::ofstream t(out + "/dafalias_manzari_se_with_cyclic.txt");
      t << "cyclic test: " << cyclic_cycles << " cycles requested, " << full.records.size() << " strain steps, "
        << cy.data.records.size() << " reversals, last cycle " << (full.records.empty() ? 0. : full.records.back().cycle)
        << ", " << (full.message.empty() ? "completed" : full.message) << ", " << tcyc << " s wall per run\n";
      t << "f at this point: monotonic training " << f0 << ", with the cyclic test " << f1 << " (cyclic test alone "
        << f1 - f0 << ")\n";
      t << "smallest singular value of sqrt(W) J (15 constants, zero columns removed): monotonic " << sv0
        << ", with cyclic " << sv1 << "\n";
      t << "wall seconds " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << "\n";
      t.close();
      std::ifstream back(out + "/dafalias_manzari_se_with_cyclic.txt");
      std::cout << back.rdbuf();
      std::ifstream back2(out + "/dafalias_manzari_se_with_cyclic.csv");
      std::cout << back2.rdbuf();
      return 0;
    }

  if (check_fd)
    {
      // Derivative noise of eq. 3.23 against the substep tolerance and the difference step.
      const std::vector<std::string> names = {"G0", "nu", "M", "c", "lambda_c", "e0_c", "xi", "h0", "c_h", "n_b", "A0", "n_d"};
      auto column = [&](const double tol, const double rel, const unsigned int i) {
        IntegratorSettings s2 = set;
        s2.stol               = tol;
        Parameters          a = truth, b = truth;
        const double        h = rel * std::abs(truth[i]);
        a[i] += h;
        b[i] -= h;
        std::vector<double> ra, rb;
        residuals(a, s2, db, "training", ra);
        residuals(b, s2, db, "training", rb);
        std::vector<double> c(ra.size());
        for (unsigned int k = 0; k < ra.size(); ++k)
          c[k] = (ra[k] - rb[k]) / (2 * h) * std::abs(truth[i]); // d r / d ln θ
        return c;
      };
      std::ofstream f(out + "/fd_check.csv");
      f << "parameter,norm_ref,rel_diff_stol1e-6,rel_diff_stol1e-5,rel_diff_stol1e-5_step5e-3,rel_diff_stol1e-7_step5e-3\n";
      std::cout << "relative difference of J columns (d r / d ln theta) against STOL 1e-7, step 1e-2\n";
      for (const auto &n : names)
        {
          const unsigned int  i   = Parameters::index(n);
          const auto          ref = column(1e-7, 1e-2, i);
          double              nr  = 0;
          for (double v : ref)
            nr += v * v;
          nr = std::sqrt(nr);
          f << n << ',' << nr;
          std::cout << n << " |J| " << nr;
          for (const auto &c : std::vector<std::pair<double, double>>{{1e-6, 1e-2}, {1e-5, 1e-2}, {1e-5, 5e-3}, {1e-7, 5e-3}})
            {
              const auto col = column(c.first, c.second, i);
              double     d   = 0;
              for (unsigned int k = 0; k < col.size(); ++k)
                d += (col[k] - ref[k]) * (col[k] - ref[k]);
              f << ',' << std::sqrt(d) / std::max(nr, 1e-300);
              std::cout << "  [" << c.first << ", " << c.second << "] " << std::sqrt(d) / std::max(nr, 1e-300);
            }
          f << "\n";
          std::cout << std::endl;
        }
      // cost of one training evaluation per tolerance
      for (const double tol : {1e-7, 1e-6, 1e-5})
        {
          IntegratorSettings s2 = set;
          s2.stol               = tol;
          const auto          a = std::chrono::steady_clock::now();
          std::vector<double> r;
          residuals(truth, s2, db, "training", r);
          std::cout << "one training evaluation at STOL " << tol << ": "
                    << std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count() << " s wall\n";
        }
      return 0;
    }

  // --- 2. perturbed start, multi-step calibration -----------------------------------------
  CalibrationOptions opt = default_options();
  if (quick)
    opt.steps = {{{"M", "h0"}}};
  // The start: ±20 % on every calibrated constant, signs drawn in the order of the legacy steps
  // (so the start equals session 3's except where that one was clipped). A perturbation that
  // would leave the bounds takes the other sign instead of being clipped onto the bound (c_h:
  // 1.21 × 1.2 = 1.452 > 1.22 -> 1.21 × 0.8 = 0.968); the c_h bound stays, since 1/c_h should
  // exceed the void ratios of the data (e up to 0.84 here, so c_h < 1.19 already for most of it).
  Parameters                        start = truth;
  std::uniform_int_distribution<int> coin(0, 1);
  for (const auto &step : opt.steps)
    for (const auto &n : step.free)
      {
        const unsigned int i = Parameters::index(n);
        if (start[i] != truth[i])
          continue; // already perturbed in an earlier step
        double s = coin(rng) ? 1.2 : 0.8;
        if (legacy)
          start[i] = std::min(std::max(truth[i] * s, opt.lower[i]), opt.upper[i]);
        else
          {
            if (truth[i] * s > opt.upper[i] || truth[i] * s < opt.lower[i])
              s = 2. - s; // reflect the sign
            start[i] = truth[i] * s;
          }
      }
  if (!legacy && !quick)
    {
      // The CSL in the variables e_c(100 kPa), e_c(300 kPa) (CriticalStateLineMap), ξ held at its
      // start value until the last step frees it. Step 1: strength and CSL (M, e_c), which the
      // large-strain ends of the tests fix; step 2: the pre-failure response (G0 with the plastic
      // modulus h0, c_h, n_b and dilatancy A0, n_d, which trade off against it: with G0 in step 1
      // and h0, c_h at their start, a first attempt pushed G0 onto its upper bound 400, where
      // one evaluation costs 10x more); step 3: all 12 jointly.
      opt.csl_reference_variables = true;
      opt.csl.p1                  = 100.;
      opt.csl.p2                  = 300.;
      opt.steps = {{{"M", "lambda_c", "e0_c"}},
                   {{"G0", "h0", "c_h", "n_b", "A0", "n_d"}},
                   {{"G0", "nu", "M", "c", "lambda_c", "e0_c", "xi", "h0", "c_h", "n_b", "A0", "n_d"}}};
      opt.function_tolerance  = ftol_rel;
      opt.parameter_tolerance = ptol_rel;
    }
  std::ofstream progress(out + "/progress.log");
  progress << "STOL " << stol << ", " << n_steps << " strain steps per test, every " << every
           << "th step a data point, at most " << max_it << " LM iterations per step\n";
  progress << "start:";
  for (unsigned int i = 0; i < Parameters::n_constants; ++i)
    progress << ' ' << Parameters::names()[i] << '=' << start[i];
  progress << std::endl;
  opt.verbose                 = false;
  opt.log                     = &progress;
  opt.max_iterations          = max_it; // per step (cost: each LM iteration is 2 N + 1 objective evaluations)
  const CalibrationReport rep = calibrate(start, set, db, opt);
  progress << "calibration done; standard errors of all 15 constants next" << std::endl;

  // Standard errors for all 15 constants at the calibrated point (fixed ones included, to show
  // which ones the data cannot constrain).
  std::vector<unsigned int> all;
  for (unsigned int i = 0; i < Parameters::n_constants; ++i)
    all.push_back(i);
  double                           sv_all = 0;
  std::vector<std::vector<double>> corr;
  const auto se_all = standard_errors(rep.calibrated, set, db, all, opt.relative_fd_step, &sv_all, &corr);
  {
    std::ofstream c(out + "/dafalias_manzari_correlation.csv");
    c.precision(4);
    c << "parameter";
    for (unsigned int i = 0; i < all.size(); ++i)
      c << ',' << Parameters::names()[i];
    c << "\n";
    for (unsigned int i = 0; i < all.size(); ++i)
      {
        c << Parameters::names()[i];
        for (unsigned int j = 0; j < all.size(); ++j)
          c << ',' << corr[i][j];
        c << "\n";
      }
  }
  // The strongest correlations among the calibrated constants.
  std::vector<std::tuple<double, unsigned int, unsigned int>> pairs;
  for (unsigned int i = 0; i < all.size(); ++i)
    for (unsigned int j = i + 1; j < all.size(); ++j)
      if (rep.calibrated_flag[i] && rep.calibrated_flag[j] && std::isfinite(corr[i][j]))
        pairs.emplace_back(std::abs(corr[i][j]), i, j);
  std::sort(pairs.rbegin(), pairs.rend());

  // The CSL in the optimizer's variables: (e_c(p1), e_c(p2), ξ) in place of (e0_c, λ_c, ξ).
  // Cov_y = A Cov_θ A^T with A = d y / d θ (CriticalStateLineMap::jacobian); Cov_θ from the
  // standard errors and correlations of all 15 constants above.
  std::ostringstream csl_text;
  {
    const CriticalStateLineMap map = opt.csl;
    const unsigned int         ie = Parameters::index("e0_c"), il = Parameters::index("lambda_c"),
                       ix = Parameters::index("xi");
    const unsigned int idx[3] = {ie, il, ix};
    double             C[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        C[a][b] = corr[idx[a]][idx[b]] * se_all[idx[a]] * se_all[idx[b]];
    const auto d = map.jacobian(rep.calibrated);
    double     A[3][3] = {{d[0][0], d[0][1], d[0][2]}, {d[1][0], d[1][1], d[1][2]}, {0, 0, 1}};
    double     Cy[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        {
          Cy[a][b] = 0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              Cy[a][b] += A[a][i] * C[i][j] * A[b][j];
        }
    const auto        yt = map.to_reference(truth), ys = map.to_reference(start), yc = map.to_reference(rep.calibrated);
    const std::string nm[3] = {"e_c(" + std::to_string(int(map.p1)) + " kPa)", "e_c(" + std::to_string(int(map.p2)) + " kPa)", "xi"};
    const double      tv[3] = {yt[0], yt[1], truth.xi}, sv[3] = {ys[0], ys[1], start.xi},
                 cv[3] = {yc[0], yc[1], rep.calibrated.xi};
    std::ofstream f(out + "/dafalias_manzari_csl_variables.csv");
    f.precision(8);
    f << "variable,true,start,calibrated,std_error,corr_with_ec1,corr_with_ec2,corr_with_xi\n";
    csl_text << "CSL variables (true, start, calibrated, se):";
    for (int a = 0; a < 3; ++a)
      {
        f << nm[a] << ',' << tv[a] << ',' << sv[a] << ',' << cv[a] << ',' << std::sqrt(Cy[a][a]);
        for (int b = 0; b < 3; ++b)
          f << ',' << Cy[a][b] / std::sqrt(Cy[a][a] * Cy[b][b]);
        f << "\n";
        csl_text << "  " << nm[a] << ' ' << tv[a] << ' ' << sv[a] << ' ' << cv[a] << ' ' << std::sqrt(Cy[a][a]);
      }
    csl_text << "; correlations e_c1/e_c2 " << Cy[0][1] / std::sqrt(Cy[0][0] * Cy[1][1]) << ", e_c1/xi "
             << Cy[0][2] / std::sqrt(Cy[0][0] * Cy[2][2]) << ", e_c2/xi " << Cy[1][2] / std::sqrt(Cy[1][1] * Cy[2][2]);
  }

  // --- 3. outputs ---------------------------------------------------------------------------
  {
    std::ofstream c(out + "/dafalias_manzari.csv");
    c.precision(8);
    c << "parameter,true,start,calibrated,std_error,calibrated_in_steps,std_error_all15\n";
    for (unsigned int i = 0; i < Parameters::n_constants; ++i)
      c << Parameters::names()[i] << ',' << truth[i] << ',' << start[i] << ',' << rep.calibrated[i] << ','
        << rep.std_error[i] << ',' << (rep.calibrated_flag[i] ? 1 : 0) << ',' << se_all[i] << "\n";
  }
  write_fits_csv(out + "/dafalias_manzari_fits.csv", start, rep.calibrated, set, db);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream s(out + "/dafalias_manzari_summary.txt");
  s << "residuals " << rep.n_residuals << " (training)\n";
  s << "f training: start " << rep.f_start << " calibrated " << rep.f_final << "\n";
  s << "f verification: start " << rep.f_verification_start << " calibrated " << rep.f_verification_final << "\n";
  for (unsigned int k = 0; k < rep.step_summaries.size(); ++k)
    s << rep.step_summaries[k] << "\n  stopped by: " << (rep.hit_iteration_cap[k] ? "ITERATION CAP" : rep.termination[k]) << "\n";
  s << "strongest correlations (all 15 in J^T W J, calibrated pairs):";
  for (unsigned int k = 0; k < std::min<std::size_t>(8, pairs.size()); ++k)
    s << ' ' << Parameters::names()[std::get<1>(pairs[k])] << '/' << Parameters::names()[std::get<2>(pairs[k])] << ' '
      << corr[std::get<1>(pairs[k])][std::get<2>(pairs[k])];
  s << "\n";
  s << csl_text.str() << "\n";
  s << "settings: STOL " << stol << ", " << n_steps << " strain steps, data every " << every << ", max "
    << max_it << " LM iterations per step\n";
  s << "LM iterations " << rep.iterations << ", objective evaluations " << rep.simulations << "\n";
  s << "smallest singular value of sqrt(W) J (calibrated constants) " << rep.smallest_singular_value << "\n";
  s << "smallest singular value of sqrt(W) J (all 15, zero columns removed) " << sv_all << "\n";
  s << "wall seconds " << wall << "\n";
  s.close();
  std::ifstream back(out + "/dafalias_manzari_summary.txt");
  std::cout << back.rdbuf();
  return 0;
}
