// dm_calibrate_edd DB_DIR OUTPUT_DIR [options]: calibrates Dafalias-Manzari constants on the
// training tests of an extended digital database (seed §3.2.4, §3.4; e.g. the DEM virtual tests of
// scripts/dm_dem_edd.sh) with the multi-step bounded LM of calibration.h, and predicts its
// verification tests forward.
//   --start NAME=V      start value of a constant (default: Table 3.3 Case 12b), repeatable
//   --step A,B,C        constants free in one step, repeatable, in order (required)
//   --bound NAME=LO:HI  bounds of a constant (default: default_options()), repeatable
//   --stol S            substep tolerance (default 1e-6)
//   --max-iterations N  LM iterations per step (default 15; reaching it is reported)
//   --radius R          initial LM trust-region radius (default Ceres's 1e4; smaller keeps the
//                       first steps near a hand-made start instead of on the bounds)
//   --csl P1,P2         optimize the critical-state line as e_c(P1) and e_c(P1) - e_c(P2) (kPa) in
//                       steps that free both e0_c and lambda_c (calibration.h CriticalStateLineMap)
//   --tolerance T       Ceres's relative cost-change and step tolerances (default 1e-10)
// Writes OUTPUT_DIR/calibration.csv (parameter,start,calibrated,std_error,free), fits.csv (the
// format of dm_identifiability's fits, read by scripts/dm_plots.py fits), per_test.csv (f of each
// test at start and at the calibrated constants), correlation.csv, summary.txt and progress.log.
#include <fracas/dafalias_manzari/calibration.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

using namespace fracas::dafalias_manzari;

namespace
{
  std::vector<std::string> split(const std::string &s, const char sep)
  {
    std::vector<std::string> out;
    std::string              c;
    std::istringstream       in(s);
    while (std::getline(in, c, sep))
      out.push_back(c);
    return out;
  }

  double half_norm2(const std::vector<double> &r)
  {
    double f = 0;
    for (double v : r)
      f += v * v;
    return 0.5 * f;
  }

  /** f (eq. 3.18) of one test alone. */
  double f_of(const Parameters &p, const IntegratorSettings &s, const DatabaseEntry &e)
  {
    std::vector<double> r;
    residuals(p, s, std::vector<DatabaseEntry>{e}, "", r);
    return half_norm2(r);
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc < 3)
    {
      std::cerr << "usage: dm_calibrate_edd DB_DIR OUTPUT_DIR --step A,B,.. [--step ..] [--start NAME=V] "
                   "[--bound NAME=LO:HI] [--stol S] [--max-iterations N]\n";
      return 2;
    }
  try
    {
      const std::string  dbdir = argv[1], out = argv[2];
      Parameters         start = table_3_3("case 12b");
      CalibrationOptions opt   = default_options();
      opt.steps.clear();
      opt.max_iterations = 15;
      IntegratorSettings set;
      set.stol = 1e-6;
      for (int a = 3; a < argc; ++a)
        {
          const std::string k = argv[a];
          if (a + 1 >= argc)
            throw std::invalid_argument(k + " needs a value");
          const std::string v = argv[++a];
          if (k == "--start" || k == "--bound")
            {
              const auto nv = split(v, '=');
              if (nv.size() != 2)
                throw std::invalid_argument(k + " " + v + ": expected NAME=VALUE");
              const unsigned int i = Parameters::index(nv[0]);
              if (k == "--start")
                start[i] = std::stod(nv[1]);
              else
                {
                  const auto lh = split(nv[1], ':');
                  if (lh.size() != 2)
                    throw std::invalid_argument(k + " " + v + ": expected NAME=LO:HI");
                  opt.lower[i] = std::stod(lh[0]);
                  opt.upper[i] = std::stod(lh[1]);
                }
            }
          else if (k == "--step")
            {
              CalibrationStep st;
              for (const auto &n : split(v, ','))
                {
                  Parameters::index(n); // throws if unknown
                  st.free.push_back(n);
                }
              opt.steps.push_back(st);
            }
          else if (k == "--stol")
            set.stol = std::stod(v);
          else if (k == "--max-iterations")
            opt.max_iterations = std::stoul(v);
          else if (k == "--radius")
            opt.initial_trust_region_radius = std::stod(v);
          else if (k == "--csl")
            {
              const auto pp = split(v, ',');
              if (pp.size() != 2 || !(std::stod(pp[0]) > 0) || !(std::stod(pp[1]) > std::stod(pp[0])))
                throw std::invalid_argument("--csl " + v + ": expected P1,P2 with 0 < P1 < P2 (kPa)");
              opt.csl_reference_variables = true;
              opt.csl.p1                  = std::stod(pp[0]);
              opt.csl.p2                  = std::stod(pp[1]);
            }
          else if (k == "--tolerance")
            opt.function_tolerance = opt.parameter_tolerance = std::stod(v);
          else
            throw std::invalid_argument("unknown option " + k);
        }
      if (opt.steps.empty())
        throw std::invalid_argument("--step: at least one step of free constants is needed");
      if (!start.check().empty())
        throw std::invalid_argument("--start: " + start.check());
      for (const auto &st : opt.steps)
        for (const auto &n : st.free)
          {
            const unsigned int i = Parameters::index(n);
            if (start[i] < opt.lower[i] || start[i] > opt.upper[i])
              throw std::invalid_argument("--start " + n + " lies outside its bounds");
          }

      std::filesystem::create_directories(out);
      const auto t0 = std::chrono::steady_clock::now();
      const auto db = read_database(dbdir);
      std::ofstream progress(out + "/progress.log");
      progress << "database " << dbdir << ": " << db.size() << " tests; STOL " << set.stol << ", at most "
               << opt.max_iterations << " LM iterations per step" << std::endl;
      opt.log                     = &progress;
      const CalibrationReport rep = calibrate(start, set, db, opt);

      std::vector<unsigned int> free;
      for (unsigned int i = 0; i < Parameters::n_constants; ++i)
        if (rep.calibrated_flag[i])
          free.push_back(i);
      std::vector<std::vector<double>> corr;
      double                           sv = 0;
      standard_errors(rep.calibrated, set, db, free, opt.relative_fd_step, &sv, &corr);
      {
        std::ofstream c(out + "/calibration.csv");
        c.precision(6);
        c << "parameter,start,calibrated,std_error,free\n";
        for (unsigned int i = 0; i < Parameters::n_constants; ++i)
          c << Parameters::names()[i] << ',' << start[i] << ',' << rep.calibrated[i] << ',' << rep.std_error[i] << ','
            << (rep.calibrated_flag[i] ? 1 : 0) << "\n";
      }
      {
        std::ofstream c(out + "/correlation.csv");
        c.precision(4);
        c << "parameter";
        for (unsigned int i : free)
          c << ',' << Parameters::names()[i];
        c << "\n";
        for (unsigned int a = 0; a < free.size(); ++a)
          {
            c << Parameters::names()[free[a]];
            for (unsigned int b = 0; b < free.size(); ++b)
              c << ',' << corr[a][b];
            c << "\n";
          }
      }
      {
        std::ofstream c(out + "/per_test.csv");
        c.precision(6);
        c << "test,source,set,e0,p0,f_start,f_calibrated\n";
        for (const auto &e : db)
          c << e.name << ',' << e.source << ',' << e.set << ',' << e.test.e0 << ',' << e.test.p0 << ','
            << f_of(start, set, e) << ',' << f_of(rep.calibrated, set, e) << "\n";
      }
      write_fits_csv(out + "/fits.csv", start, rep.calibrated, set, db);
      std::vector<std::tuple<double, unsigned int, unsigned int>> pairs;
      for (unsigned int a = 0; a < free.size(); ++a)
        for (unsigned int b = a + 1; b < free.size(); ++b)
          if (std::isfinite(corr[a][b]))
            pairs.emplace_back(std::abs(corr[a][b]), a, b);
      std::sort(pairs.rbegin(), pairs.rend());
      std::ofstream s(out + "/summary.txt");
      s << "database " << dbdir << ", " << db.size() << " tests, " << rep.n_residuals << " training residuals\n";
      s << "f training: start " << rep.f_start << " calibrated " << rep.f_final << "\n";
      s << "f verification: start " << rep.f_verification_start << " calibrated " << rep.f_verification_final << "\n";
      for (unsigned int k = 0; k < rep.step_summaries.size(); ++k)
        s << rep.step_summaries[k] << "\n  stopped by: " << (rep.hit_iteration_cap[k] ? "ITERATION CAP" : rep.termination[k])
          << "\n";
      {
        const CriticalStateLineMap map = opt.csl_reference_variables ? opt.csl : CriticalStateLineMap{100., 400.};
        const auto                 ec  = map.to_reference(rep.calibrated);
        s << "calibrated CSL: e_c(" << map.p1 << " kPa) = " << ec[0] << ", e_c(" << map.p2 << " kPa) = " << ec[1] << "\n";
      }
      s << "LM iterations " << rep.iterations << ", objective evaluations " << rep.simulations << "\n";
      s << "smallest singular value of sqrt(W) J " << sv << "\n";
      s << "strongest correlations:";
      for (unsigned int k = 0; k < std::min<std::size_t>(6, pairs.size()); ++k)
        s << ' ' << Parameters::names()[free[std::get<1>(pairs[k])]] << '/'
          << Parameters::names()[free[std::get<2>(pairs[k])]] << ' '
          << corr[std::get<1>(pairs[k])][std::get<2>(pairs[k])];
      s << "\n";
      s << "wall seconds " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << "\n";
      s.close();
      std::ifstream back(out + "/summary.txt");
      std::cout << back.rdbuf();
    }
  catch (const std::exception &e)
    {
      std::cerr << "dm_calibrate_edd: " << e.what() << "\n";
      return 2;
    }
  return 0;
}
