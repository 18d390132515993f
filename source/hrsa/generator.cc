// Strategy dispatch (seed Fig. 5.3 flowchart: generate, check with the hierarchy, accept/reject).
#include <fracas/hrsa/generator.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace fracas::hrsa
{
  std::string strategy_name(const Strategy s)
  {
    switch (s)
      {
        case Strategy::rsa: return "rsa";
        case Strategy::forced: return "forced";
        case Strategy::semi_random: return "semi-random";
        case Strategy::fiberform: return "fiberform";
        case Strategy::sieve: return "sieve";
      }
    return "?";
  }

  Strategy strategy_from_name(const std::string &s)
  {
    if (s == "rsa") return Strategy::rsa;
    if (s == "forced") return Strategy::forced;
    if (s == "semi-random") return Strategy::semi_random;
    if (s == "fiberform") return Strategy::fiberform;
    if (s == "sieve") return Strategy::sieve;
    throw std::invalid_argument("unknown strategy '" + s + "' (rsa|forced|semi-random|fiberform|sieve)");
  }

  std::vector<InclusionSpec> forced_stages(const InclusionSpec &spec, const int n, const double f)
  {
    std::vector<InclusionSpec> st{spec};
    for (int k = 1; k < n; ++k)
      {
        InclusionSpec s = st.back();
        if (spec.shape == Shape::cylinder || spec.shape == Shape::spherocylinder)
          {
            // Decreasing aspect ratio at fixed cross-section (Kari et al. as cited in §5.1) down
            // to length = diameter (a = b), then decreasing size at that aspect ratio.
            if (s.semi_axes_min[0] * f >= s.semi_axes_min[1])
              {
                s.semi_axes_min[0] *= f;
                s.semi_axes_max[0] = std::max(s.semi_axes_max[0] * f, s.semi_axes_min[0]);
              }
            else if (s.semi_axes_min[0] > s.semi_axes_min[1])
              {
                s.semi_axes_min[0] = s.semi_axes_min[1];
                s.semi_axes_max[0] = s.semi_axes_max[1];
              }
            else
              {
                s.semi_axes_min *= f;
                s.semi_axes_max *= f;
              }
          }
        else
          {
            s.semi_axes_min *= f;
            s.semi_axes_max *= f;
          }
        st.push_back(s);
      }
    return st;
  }

  GeneratorResult generate(const GeneratorParameters &p)
  {
    const auto      t0 = std::chrono::steady_clock::now();
    GeneratorResult res;
    Rng             rng(p.seed);
    double          Rmax = p.spec.max_bounding_radius();
    if (p.strategy == Strategy::sieve)
      {
        res.sieve = lognormal_sieve_curve(p.sieve_D50, p.sieve_Cu);
        Rmax      = 0.5 * res.sieve.size.back();
      }
    double fcc_a = 0, fcc_r = 0;
    if (p.strategy == Strategy::semi_random)
      {
        res.predefined_fraction = eq51_predefined_fraction(p.rsa.target_fraction);
        fcc_a                   = p.L / p.fcc_cells;
        fcc_r                   = std::cbrt(res.predefined_fraction * fcc_a * fcc_a * fcc_a * 3. / (16. * M_PI));
        Rmax                    = std::max(Rmax, fcc_r);
      }
    Packer packer(p.L, p.periodic, p.gap, Rmax, p.mode, p.use_grid, p.grid_cell);
    switch (p.strategy)
      {
        case Strategy::rsa: res.rsa = rsa_fill(packer, p.spec, p.rsa, rng); break;
        case Strategy::forced:
          res.rsa = forced_fill(packer, forced_stages(p.spec, p.forced_stages, p.forced_factor), p.rsa, rng);
          break;
        case Strategy::semi_random:
          {
            if (p.spec.shape != Shape::sphere)
              throw std::invalid_argument("semi-random packing is for spheres");
            if (res.predefined_fraction > 0)
              fcc_seed(packer, p.fcc_cells, res.predefined_fraction, rng);
            // Fillers start at the octahedral hole of the FCC arrangement (or the spec's radius
            // if smaller) and shrink stage by stage.
            InclusionSpec s = p.spec;
            if (res.predefined_fraction > 0)
              {
                const double hole = 0.5 * fcc_a - fcc_r - p.gap;
                if (hole <= 0)
                  throw std::invalid_argument("semi-random: FCC arrangement leaves no hole");
                s.semi_axes_min = s.semi_axes_max = Vec3::Constant(std::min(hole * 0.999, p.spec.semi_axes_max[0]));
              }
            res.rsa = forced_fill(packer, forced_stages(s, p.forced_stages, p.forced_factor), p.rsa, rng);
            break;
          }
        case Strategy::fiberform:
          {
            if (p.spec.shape != Shape::cylinder && p.spec.shape != Shape::spherocylinder)
              throw std::invalid_argument("FiberForm needs cylinder or spherocylinder fibres");
            res.rsa       = rsa_fill(packer, p.spec, p.rsa, rng);
            res.fiberform = add_binders(packer.cell(), p.fiberform);
            break;
          }
        case Strategy::sieve:
          {
            const double V   = p.rsa.target_fraction * p.L * p.L * p.L;
            const auto   d   = draw_grain_diameters(res.sieve, V, rng);
            auto         rep = sieve_pack(packer, d, p.rsa, rng);
            res.rsa              = rep.rsa;
            res.placed_diameters = rep.placed_diameters;
            break;
          }
      }
    res.rsa.fraction = packer.cell().volume_fraction(1);
    res.counters     = packer.checker().counters();
    res.cell         = packer.cell();
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }
} // namespace fracas::hrsa
