// DEM throughput: particle-steps per second of a dense periodic cell (Hertz–Mindlin, μ = 0.5,
// Table 2.1 contact parameters) for several grain counts and thread counts, and the cost of one
// quasi-static simple-shear increment (γ = 1e-4, relaxed to I_uf < 0.01) versus the grain count.
// usage: dem_throughput STEPS N1 [N2 ...]   (threads 1 and 2 for each N)
// prints CSV: grains,threads,particle_steps_per_s,contacts_per_grain,increment_steps,increment_seconds
#include <fracas/dem/laboratory.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace fracas::dem;

int main(int argc, char **argv)
{
  if (argc < 3)
    {
      std::fprintf(stderr, "usage: dem_throughput STEPS N1 [N2 ...]\n");
      return 2;
    }
  const unsigned long steps = std::strtoul(argv[1], nullptr, 10);
  std::printf("grains,threads,particle_steps_per_s,contacts_per_grain,increment_steps,increment_seconds\n");
  for (int a = 2; a < argc; ++a)
    {
      const unsigned n = std::strtoul(argv[a], nullptr, 10);
      const Cloud    c = random_cloud(n, 0.43e-3, 1.18e-3, 0.3, 7);
      UnitCell       cell;
      cell.initialize(c.H, c.x, c.radii, 2650.0);
      ContactParameters cp;
      cp.friction = 0.0;
      cell.set_contact_parameters(cp);
      cell.set_body_damping({0.2, 0.2});
      cell.set_time_step(estimate_time_step(cp, 0.215e-3, 0.59e-3, 2650.0, 416e3, 0.2));
      MixedControl mc;
      mc.stress_controlled = {{true, true, true}};
      mc.target_stress     = Eigen::Vector3d::Constant(-416e3);
      RelaxationSettings rs;
      rs.max_steps                  = 400000;
      rs.unbalanced_force_tolerance = 0.02;
      rs.stress_tolerance           = 0.02;
      rs.max_strain_rate            = 1e-5 / cell.time_step();
      quasi_static_increment(cell, mc, 1, rs);
      cp.friction = 0.5;
      cell.set_contact_parameters(cp);
      cell.set_body_damping({0.0, 0.0});
      cell.save("dem_throughput.state");
      for (unsigned threads : {1u, 2u})
        {
          cell.load("dem_throughput.state");
          cell.set_threads(threads);
          const auto   t0 = std::chrono::steady_clock::now();
          cell.run(steps);
          const double s  = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double z  = cell.statistics().coordination;
          // one quasi-static increment of constant-volume simple shear
          cell.load("dem_throughput.state");
          cell.set_threads(threads);
          MixedControl sh;
          sh.strain_increment(0, 1) = 1e-4;
          RelaxationSettings r2;
          r2.max_steps = 200000;
          const auto      t1  = std::chrono::steady_clock::now();
          IncrementReport rep = quasi_static_increment(cell, sh, 20, r2);
          const double    s1  = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
          std::printf("%u,%u,%.4g,%.3f,%lu,%.4g\n", n, threads, double(n) * steps / s, z, rep.steps, s1);
          std::fflush(stdout);
        }
    }
  std::remove("dem_throughput.state");
  return 0;
}
