// The HRSA study behind results/hrsa.md (issue #9): the seed's reach per shape and strategy,
// the hierarchy against the separating-axis check alone on the same cells (seed Fig. 5.8), and
// generation time against the number of inclusions. Run by scripts/hrsa_study.sh.
//
//   hrsa_study OUTDIR [reach|speed|scaling|all] [case-substring]
#include <fracas/hrsa/generator.h>
#include <fracas/hrsa/output.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace fracas::hrsa;

namespace
{
  struct Case
  {
    std::string         name;
    GeneratorParameters p;
    double              aspect_ratio;
  };

  InclusionSpec spec(Shape s, const Vec3 &mn, const Vec3 &mx)
  {
    InclusionSpec q;
    q.shape         = s;
    q.semi_axes_min = mn;
    q.semi_axes_max = mx;
    return q;
  }

  std::vector<Case> reach_cases()
  {
    std::vector<Case> c;
    auto              base = [](double L, unsigned long seed, double target) {
      GeneratorParameters p;
      p.L = L, p.seed = seed, p.rsa.target_fraction = target;
      p.rsa.trials_per_inclusion = 2000, p.rsa.max_failed_inclusions = 20;
      return p;
    };
    {
      // Monodisperse RSA: the jamming limit (about 0.38) is what plain RSA can do.
      auto p = base(12, 1, 0.60);
      p.spec = spec(Shape::sphere, Vec3::Constant(1), Vec3::Constant(1));
      c.push_back({"sphere_rsa_jam", p, 1});
    }
    {
      // §5.2.2 forced packing: stages of decreasing radius after each jam -> seed's 52.3 %.
      auto p          = base(12, 1, 0.523);
      p.strategy      = Strategy::forced;
      p.spec          = spec(Shape::sphere, Vec3::Constant(1), Vec3::Constant(1));
      p.forced_stages = 12, p.forced_factor = 0.8;
      c.push_back({"sphere_forced_0523", p, 1});
    }
    for (double target : {0.68, 0.74, 0.78})
      {
        // §5.2.2 semi-random: FCC with eq. (5.1)'s phi_pre, fillers from the octahedral hole down.
        auto p          = base(12, 1, target);
        p.strategy      = Strategy::semi_random;
        p.spec          = spec(Shape::sphere, Vec3::Constant(1), Vec3::Constant(1));
        p.fcc_cells     = 3;
        p.forced_stages = 14, p.forced_factor = 0.85;
        p.rsa.trials_per_inclusion = 4000;
        c.push_back({"sphere_semirandom_" + std::to_string(int(std::round(target * 100))), p, 1});
      }
    {
      // §5.2.4.1: straight chopped fibres, aspect ratio 10 (length 10, diameter 1), RSA to jamming.
      // L = 24 > 2 (2R + gap): one periodic image per neighbour; fewer trials than for spheres
      // (each fibre trial visits every fibre: the grid cell is a fibre length).
      auto p = base(24, 1, 0.45);
      p.rsa.trials_per_inclusion = 500, p.rsa.max_failed_inclusions = 10;
      p.spec = spec(Shape::cylinder, Vec3(5, 0.5, 0.5), Vec3(5, 0.5, 0.5));
      c.push_back({"fibre_ar10_rsa_jam", p, 10});
      // Forced: decreasing aspect ratio at fixed diameter (factor 0.8 per stage, down to AR 1).
      p.strategy      = Strategy::forced;
      p.forced_stages = 11, p.forced_factor = 0.7;
      p.grid_cell     = 2.0; // later stages are much smaller than the first fibres
      c.push_back({"fibre_ar10_forced", p, 10});
    }
    {
      // §5.2.4.3: randomly sized and oriented ellipsoids.
      auto p = base(12, 1, 0.50);
      p.rsa.trials_per_inclusion = 500, p.rsa.max_failed_inclusions = 10;
      p.spec = spec(Shape::ellipsoid, Vec3(1.6, 0.8, 0.6), Vec3(2.4, 1.0, 0.8));
      c.push_back({"ellipsoid_rsa_jam", p, 3});
      p.strategy      = Strategy::forced;
      p.forced_stages = 6, p.forced_factor = 0.75;
      p.grid_cell     = 2.0;
      c.push_back({"ellipsoid_forced", p, 3});
    }
    for (double target : {0.05, 0.10})
      {
        // §5.2.4.2 FiberForm: fibres of aspect ratio 10 plus binders.
        auto p = base(30, 1, target);
        p.strategy                = Strategy::fiberform;
        p.spec                    = spec(Shape::cylinder, Vec3(6, 0.6, 0.6), Vec3(6, 0.6, 0.6));
        p.fiberform.binder_length = 1.2, p.fiberform.binder_radius = 0.3;
        c.push_back({"fiberform_" + std::to_string(int(std::round(target * 100))), p, 10});
      }
    {
      // §5.2.4.5: Nevada-sand-like sieve curve, D50 = 0.165 mm, Cu = 2 (lengths in mm).
      auto p     = base(2.4, 1, 0.50);
      p.strategy = Strategy::sieve;
      p.rsa.max_failed_inclusions = 200;
      c.push_back({"sieve_nevada", p, 1});
    }
    return c;
  }

  std::string fmt(double x, int prec = 4)
  {
    std::ostringstream s;
    s << std::setprecision(prec) << std::fixed << x;
    return s.str();
  }

  void run_reach(const std::string &out, const std::string &filter)
  {
    std::ofstream f(out + "/hrsa.csv");
    f << "shape,strategy,aspect_ratio,target_fraction,achieved_fraction,inclusions,wall_s,case,jammed,trials,"
         "discarded,predefined_fraction,binders,level1,level2,level3\n";
    for (const auto &c : reach_cases())
      {
        if (!filter.empty() && c.name.find(filter) == std::string::npos)
          continue;
        const auto        r   = generate(c.p);
        const std::string dir = out + "/cases/" + c.name;
        std::filesystem::create_directories(dir);
        write_inclusions_csv(r.cell, dir + "/inclusions.csv");
        const auto vox = voxelize(r.cell, 128);
        std::ofstream(dir + "/slice.csv") << [&] {
          std::ostringstream s; // the voxel slice x = L/2, for the picture
          const int          n = 128, i = n / 2;
          for (int j = 0; j < n; ++j)
            {
              for (int k = 0; k < n; ++k)
                s << int(vox[(std::size_t(i) * n + j) * n + k]) << (k + 1 < n ? "," : "\n");
            }
          return s.str();
        }();
        long phase1 = 0;
        for (const auto &I : r.cell.inclusions)
          phase1 += I.phase == 1;
        const auto &k = r.counters;
        f << shape_name(c.p.spec.shape) << ',' << strategy_name(c.p.strategy) << ',' << c.aspect_ratio << ','
          << c.p.rsa.target_fraction << ',' << fmt(r.rsa.fraction) << ',' << phase1 << ',' << fmt(r.wall_seconds, 3)
          << ',' << c.name << ',' << (r.rsa.jammed ? 1 : 0) << ',' << r.rsa.trials << ',' << r.rsa.discarded << ','
          << fmt(r.predefined_fraction) << ',' << r.fiberform.binders << ','
          << k.level1_separated + k.level1_overlap << ',' << k.level2_separated + k.level2_overlap << ','
          << k.level3_separated + k.level3_overlap << std::endl;
        std::cout << c.name << ": fraction " << r.rsa.fraction << " (target " << c.p.rsa.target_fraction << "), "
                  << phase1 << " inclusions, " << r.wall_seconds << " s, jammed " << r.rsa.jammed
                  << ", voxel fraction " << voxel_fraction(vox, 1) << ", binders " << r.fiberform.binders
                  << ", fibres with >= 2 bonds " << r.fiberform.fibres_with_two_or_more_bonds << "/" << r.fiberform.fibres
                  << std::endl;
        if (c.p.strategy == Strategy::sieve)
          {
            std::ofstream s(out + "/hrsa_sieve.csv");
            s << "size_mm,target_passing,generated_passing\n";
            const auto m = measured_passing(r.sieve, r.placed_diameters);
            for (std::size_t q = 0; q < m.size(); ++q)
              s << r.sieve.size[q] << ',' << r.sieve.passing[q] << ',' << m[q] << '\n';
            write_dem_packing_csv(r.cell, dir + "/dem_packing.csv");
          }
      }
  }

  GeneratorParameters speed_cell(double L)
  {
    GeneratorParameters p;
    p.L = L, p.seed = 7, p.rsa.target_fraction = 0.25;
    p.rsa.trials_per_inclusion = 2000;
    p.spec = spec(Shape::ellipsoid, Vec3(2, 1, 1), Vec3(2, 1, 1));
    return p;
  }

  void run_speed(const std::string &out)
  {
    // Seed Fig. 5.8: the same cells (same seed, same decisions) with the hierarchy and with the
    // separating-axis check alone. Three variants, measured side by side in one run.
    std::ofstream f(out + "/hrsa_speed.csv");
    f << "L,inclusions,method,wall_s,pairs,level1,level2,level3,identical_cell\n";
    for (double L : {10., 14., 20.})
      {
        auto       p = speed_cell(L);
        const auto h = generate(p);
        p.mode       = CheckMode::sat_only;
        const auto g = generate(p); // SAT on the grid's near neighbours
        p.use_grid   = false;
        const auto s = generate(p); // SAT alone on every pair
        auto same    = [&](const GeneratorResult &a) {
          if (a.cell.inclusions.size() != h.cell.inclusions.size())
            return 0;
          for (std::size_t k = 0; k < a.cell.inclusions.size(); ++k)
            if ((a.cell.inclusions[k].center - h.cell.inclusions[k].center).norm() != 0.)
              return 0;
          return 1;
        };
        for (auto [name, r] : {std::pair<const char *, const GeneratorResult *>{"hierarchy", &h},
                               {"grid+SAT", &g},
                               {"SAT alone", &s}})
          {
            const auto &k = r->counters;
            f << L << ',' << r->cell.inclusions.size() << ',' << name << ',' << fmt(r->wall_seconds, 4) << ','
              << k.pairs << ',' << k.level1_separated + k.level1_overlap << ','
              << k.level2_separated + k.level2_overlap << ',' << k.level3_separated + k.level3_overlap << ','
              << same(*r) << std::endl;
            std::cout << "speed L=" << L << " " << name << ": " << r->wall_seconds << " s, N "
                      << r->cell.inclusions.size() << std::endl;
          }
      }
  }

  void run_scaling(const std::string &out)
  {
    std::ofstream f(out + "/hrsa_scaling.csv");
    f << "shape,L,inclusions,wall_s,trials,us_per_inclusion,pairs_per_trial\n";
    for (double L : {20., 40., 60., 80.})
      {
        GeneratorParameters p;
        p.L = L, p.seed = 3, p.rsa.target_fraction = 0.30;
        p.spec = spec(Shape::sphere, Vec3::Constant(1), Vec3::Constant(1));
        const auto r = generate(p);
        f << "sphere," << L << ',' << r.cell.inclusions.size() << ',' << fmt(r.wall_seconds, 4) << ',' << r.rsa.trials
          << ',' << fmt(1e6 * r.wall_seconds / r.cell.inclusions.size(), 2) << ','
          << fmt(double(r.counters.pairs) / r.rsa.trials, 3) << std::endl;
        std::cout << "scaling sphere L=" << L << ": N " << r.cell.inclusions.size() << " " << r.wall_seconds << " s" << std::endl;
      }
    for (double L : {10., 20., 40.})
      {
        auto       p = speed_cell(L);
        const auto r = generate(p);
        f << "ellipsoid," << L << ',' << r.cell.inclusions.size() << ',' << fmt(r.wall_seconds, 4) << ','
          << r.rsa.trials << ',' << fmt(1e6 * r.wall_seconds / r.cell.inclusions.size(), 2) << ','
          << fmt(double(r.counters.pairs) / r.rsa.trials, 3) << std::endl;
        std::cout << "scaling ellipsoid L=" << L << ": N " << r.cell.inclusions.size() << " " << r.wall_seconds << " s" << std::endl;
      }
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc < 2)
    {
      std::cerr << "usage: hrsa_study OUTDIR [reach|speed|scaling|all] [case-substring]\n";
      return 2;
    }
  const std::string out = argv[1], what = argc > 2 ? argv[2] : "all", filter = argc > 3 ? argv[3] : "";
  std::filesystem::create_directories(out);
  if (what == "reach" || what == "all")
    run_reach(out, filter);
  if (what == "speed" || what == "all")
    run_speed(out);
  if (what == "scaling" || what == "all")
    run_scaling(out);
  return 0;
}
