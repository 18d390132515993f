// dm_convergence OUTPUT.csv: speed-accuracy trade of the Dafalias-Manzari integrator. Two
// strain-controlled paths from e0 = 0.75, p'0 = 100 kPa, 10 % axial strain in 20 large increments:
// undrained triaxial compression (ε_r = -ε_a/2) and a dilating path with volume change
// (ε_r = -0.35 ε_a). Strain control keeps the driver out of the comparison (a mixed-control
// Newton would add its own tolerance). For each substep tolerance STOL: substeps, rejected
// substeps, rate evaluations, wall time (all runs in this one process, so times are comparable),
// relative error in q and p against a STOL = 1e-10 reference, largest |f|/p before correction.
#include <fracas/dafalias_manzari/lab_test.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>

using namespace fracas::dafalias_manzari;

int main(int argc, char **argv)
{
  if (argc != 2)
    {
      std::cerr << "usage: dm_convergence OUTPUT.csv\n";
      return 2;
    }
  const Parameters prm = table_3_3("case 12b");
  std::ofstream    o(argv[1]);
  o.precision(6);
  o << "test,stol,substeps,rejected,rate_evaluations,wall_seconds,rel_error_q,rel_error_p,max_drift_before_correction\n";
  struct Path
  {
    const char *name;
    double      lateral;
  };
  for (const Path path : {Path{"undrained triaxial compression", -0.5}, Path{"strain path eps_r = -0.35 eps_a", -0.35}})
    {
      Tensor d = Tensor::Zero();
      d(0, 0)  = 0.1 / 20;
      d(1, 1) = d(2, 2) = path.lateral * d(0, 0);
      auto run = [&](const IntegratorSettings &set, IntegratorStats &st) {
        State s = State::isotropic(100., 0.75);
        for (int k = 0; k < 20; ++k)
          if (integrate(prm, set, s, d, &st) != IntegrationStatus::ok)
            throw std::runtime_error(std::string("integration failed: ") + path.name + " stol " + std::to_string(set.stol) + " increment " + std::to_string(k));
        return derive(prm, set, s);
      };
      IntegratorSettings ref;
      ref.stol         = 1e-10;
      ref.max_substeps = 100000000;
      IntegratorStats st_ref;
      const Derived   rref = run(ref, st_ref);
      for (const double stol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8})
        {
          IntegratorSettings set;
          set.stol = stol;
          IntegratorStats st;
          Derived         b;
          const auto      t0     = std::chrono::steady_clock::now();
          const int       repeat = 5;
          for (int k = 0; k < repeat; ++k)
            {
              st = IntegratorStats();
              b  = run(set, st);
            }
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat;
          o << path.name << ',' << stol << ',' << st.substeps << ',' << st.rejected << ',' << st.rhs_evaluations << ','
            << wall << ',' << std::abs(b.q - rref.q) / std::abs(rref.q) << ',' << std::abs(b.p - rref.p) / std::abs(rref.p)
            << ',' << st.max_drift_before << "\n";
        }
    }
  return 0;
}
