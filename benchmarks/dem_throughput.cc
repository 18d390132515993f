// DEM throughput: particle-steps per second of a dense periodic cell (Hertz–Mindlin, μ = 0.5,
// Table 2.1 contact parameters) for several grain counts and thread counts, and the cost of one
// quasi-static simple-shear increment (γ = 1e-4, relaxed to I_uf < 0.01) versus the grain count.
// usage: dem_throughput STEPS THREADS N1 [N2 ...]   (THREADS: comma-separated list, e.g. 1,2)
// prints CSV: grains,threads,particle_steps_per_s (wall),particle_steps_per_cpu_s (process CPU time,
// all threads), coordination, increment_steps, increment_seconds (wall)
#include <fracas/dem/laboratory.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace fracas::dem;

int main(int argc, char **argv)
{
  if (argc < 4)
    {
      std::fprintf(stderr, "usage: dem_throughput STEPS THREADS N1 [N2 ...]\n");
      return 2;
    }
  const unsigned long steps = std::strtoul(argv[1], nullptr, 10);
  std::vector<unsigned> thread_list;
  for (char *p = argv[2]; *p;)
    {
      thread_list.push_back(std::strtoul(p, &p, 10));
      if (*p == ',')
        ++p;
    }
  std::printf("grains,threads,particle_steps_per_s,particle_steps_per_cpu_s,coordination,increment_steps,"
              "increment_seconds\n");
  for (int a = 3; a < argc; ++a)
    {
      const unsigned n = std::strtoul(argv[a], nullptr, 10);
      const Cloud    c = random_cloud(n, 0.43e-3, 1.18e-3, 0.35, 7);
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
      rs.unbalanced_force_tolerance = 0.05; // a dense cell for timing; not a result packing
      rs.stress_tolerance           = 0.05;
      rs.max_strain_rate            = 3e-5 / cell.time_step();
      quasi_static_increment(cell, mc, 1, rs);
      cp.friction = 0.5;
      cell.set_contact_parameters(cp);
      cell.set_body_damping({0.0, 0.0});
      cell.save("dem_throughput.state");
      for (unsigned threads : thread_list)
        {
          cell.load("dem_throughput.state");
          cell.set_threads(threads);
          timespec c0, c1;
          clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
          const auto   t0 = std::chrono::steady_clock::now();
          cell.run(steps);
          const double s  = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
          const double cpu = (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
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
          std::printf("%u,%u,%.4g,%.4g,%.3f,%lu,%.4g\n", n, threads, double(n) * steps / s,
                      double(n) * steps / cpu, z, rep.steps, s1);
          std::fflush(stdout);
        }
    }
  std::remove("dem_throughput.state");
  return 0;
}
