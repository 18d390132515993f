// dm_convergence OUTPUT.csv: speed-accuracy trade of the Dafalias-Manzari integrator. For an
// undrained and a drained triaxial compression (e0 = 0.75, p'0 = 100 kPa, 10 % axial strain in 20
// large increments) and each substep tolerance STOL: substeps, rejected substeps, rate
// evaluations, wall time (all runs in this one process, so the times are comparable), relative
// error in q and p against a STOL = 1e-10 reference, largest |f|/p before drift correction.
#include <fracas/dafalias_manzari/lab_test.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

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
  for (const auto type : {TestType::undrained_triaxial_compression, TestType::drained_triaxial_compression})
    {
      LabTest t;
      t.type       = type;
      t.e0         = 0.75;
      t.p0         = 100;
      t.max_strain = 0.1;
      t.n_steps    = 20;
      IntegratorSettings ref;
      ref.stol          = 1e-10;
      const Record rref = run_lab_test(prm, ref, t).records.back();
      for (const double stol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8})
        {
          IntegratorSettings set;
          set.stol      = stol;
          const auto t0 = std::chrono::steady_clock::now();
          LabResult  r;
          const int  repeat = 5;
          for (int k = 0; k < repeat; ++k)
            r = run_lab_test(prm, set, t);
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeat;
          const Record &b   = r.records.back();
          o << to_string(type) << ',' << stol << ',' << r.stats.substeps << ',' << r.stats.rejected << ','
            << r.stats.rhs_evaluations << ',' << wall << ',' << std::abs(b.q - rref.q) / std::abs(rref.q) << ','
            << std::abs(b.p - rref.p) / std::abs(rref.p) << ',' << r.stats.max_drift_before << "\n";
        }
    }
  return 0;
}
