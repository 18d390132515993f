// Cells of the unit-cell size study of seed Ch. 5 (issue #9, "Must show"): periodic RSA cells of
// equal spheres at a fixed volume fraction, with a growing number of spheres N and several random
// seeds. The edge L = (N (4/3) pi r^3 / phi)^(1/3) makes N spheres give exactly phi, so the cells
// differ only in size and arrangement. Each cell is written as OUTDIR/cell_N<N>_s<seed>.csv and
// .h5; scripts/hrsa_cell_size.py homogenizes them with the `homogenize` scene.
//
//   hrsa_cell_size OUTDIR PHI RADIUS GAP N1,N2,... SEED1,SEED2,...
// prints CSV: n_target,seed,L,inclusions,fraction,jammed,trials,wall_s
#include <fracas/hrsa/generator.h>
#include <fracas/hrsa/hdf5_output.h>
#include <fracas/hrsa/output.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace fracas::hrsa;

namespace
{
  std::vector<long> list(const char *s)
  {
    std::vector<long> v;
    for (char *p = const_cast<char *>(s); *p;)
      {
        v.push_back(std::strtol(p, &p, 10));
        if (*p == ',')
          ++p;
      }
    return v;
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc != 7)
    {
      std::fprintf(stderr, "usage: hrsa_cell_size OUTDIR PHI RADIUS GAP N1,N2,... SEED1,SEED2,...\n");
      return 2;
    }
  const std::string dir = argv[1];
  const double      phi = std::atof(argv[2]), r = std::atof(argv[3]), gap = std::atof(argv[4]);
  if (!(phi > 0 && phi < 0.6 && r > 0 && gap >= 0))
    {
      std::fprintf(stderr, "hrsa_cell_size: need 0 < PHI < 0.6, RADIUS > 0, GAP >= 0\n");
      return 2;
    }
  std::filesystem::create_directories(dir);
  std::printf("n_target,seed,L,inclusions,fraction,jammed,trials,wall_s\n");
  int status = 0;
  for (const long n : list(argv[5]))
    for (const long seed : list(argv[6]))
      {
        GeneratorParameters p;
        p.seed               = static_cast<unsigned long>(seed);
        p.L                  = std::cbrt(n * 4. / 3. * M_PI * r * r * r / phi);
        p.periodic           = true;
        p.gap                = gap;
        p.strategy           = Strategy::rsa;
        p.spec.shape         = Shape::sphere;
        p.spec.semi_axes_min = Vec3::Constant(r);
        p.spec.semi_axes_max = Vec3::Constant(r);
        // Stop at the N-th sphere: a hair below phi, so rounding cannot ask for an (N+1)-th.
        p.rsa.target_fraction       = phi * (1. - 1e-9);
        p.rsa.trials_per_inclusion  = 20000;
        p.rsa.max_failed_inclusions = 50;
        const GeneratorResult res = generate(p);
        const std::string     base = dir + "/cell_N" + std::to_string(n) + "_s" + std::to_string(seed);
        write_inclusions_csv(res.cell, base + ".csv");
        write_inclusions_hdf5(res.cell, base + ".h5");
        std::printf("%ld,%ld,%.12g,%zu,%.12g,%d,%ld,%.4g\n", n, seed, p.L, res.cell.inclusions.size(),
                    res.cell.volume_fraction(), res.rsa.jammed ? 1 : 0, res.rsa.trials, res.wall_seconds);
        if (long(res.cell.inclusions.size()) != n)
          {
            std::fprintf(stderr, "hrsa_cell_size: N = %ld seed %ld placed %zu spheres (jammed)\n", n, seed,
                         res.cell.inclusions.size());
            status = 3;
          }
      }
  return status;
}
