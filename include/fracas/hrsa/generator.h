#pragma once
// One call that builds a unit cell with any strategy of seed §5.2.2/§5.2.4 from plain data, so
// that the fracas scene and the study program share it. Reproducible from the random seed.
#include <fracas/hrsa/fiberform.h>
#include <fracas/hrsa/size_distribution.h>

#include <string>

namespace fracas::hrsa
{
  enum class Strategy
  {
    rsa,         // §5.2.4: RSA to target or jamming
    forced,      // §5.2.2: RSA, then stages of decreasing size (spheres, ellipsoids) or aspect ratio (fibres)
    semi_random, // §5.2.2: FCC seed with eq. (5.1), then forced filling with smaller spheres
    fiberform,   // §5.2.4.2: RSA of fibres, then binders
    sieve        // §5.2.4.5: spheres following a sieve curve
  };
  std::string strategy_name(Strategy s);
  Strategy    strategy_from_name(const std::string &s); // throws std::invalid_argument

  struct GeneratorParameters
  {
    unsigned long seed = 1;
    double        L = 10;
    bool          periodic = true;
    double        gap = 0;
    Strategy      strategy = Strategy::rsa;
    InclusionSpec spec;
    RsaOptions    rsa;
    CheckMode     mode = CheckMode::hierarchy;
    bool          use_grid = true;
    double        grid_cell = 0; // edge of the neighbour grid's cells (0: 2 R_max + gap)
    // forced packing
    int    forced_stages = 6;
    double forced_factor = 0.85; // size factor (spheres, ellipsoids) or aspect-ratio factor (fibres) per stage
    // semi-random
    int fcc_cells = 4;
    // FiberForm
    FiberFormOptions fiberform;
    // sieve curve
    double sieve_D50 = 0.165, sieve_Cu = 2.0;
  };

  struct GeneratorResult
  {
    UnitCell        cell;
    RsaReport       rsa;
    OverlapCounters counters;
    double          predefined_fraction = 0; // eq. (5.1), semi-random only
    FiberFormReport fiberform;
    SieveCurve      sieve;                 // sieve only
    std::vector<double> placed_diameters;  // sieve only
    double          wall_seconds = 0;
  };

  GeneratorResult generate(const GeneratorParameters &p);

  /** The stages of forced packing derived from the base spec (stage 0 is the spec itself). */
  std::vector<InclusionSpec> forced_stages(const InclusionSpec &spec, int stages, double factor);
} // namespace fracas::hrsa
