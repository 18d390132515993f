#pragma once
// Laboratory tests at one Dafalias-Manzari material point (seed §3.3.3, §3.5): mixed stress/strain
// control solved by Newton on the continuum tangent around the integrator. Plain C++/Eigen.
//
// Axes: triaxial tests load axis 1 (index 0) and keep 2, 3 lateral; in simple shear x (index 0)
// is the shear direction and y (index 1) the vertical: γ = 2 ε_xy, τ = σ_xy.
// Compression positive, kPa.
#include <fracas/dafalias_manzari/model.h>

#include <string>
#include <vector>

namespace fracas
{
  namespace dafalias_manzari
  {
    enum class TestType
    {
      drained_triaxial_compression,            // CTC at constant σ3
      drained_triaxial_compression_constant_p, // constant p' compression (b = 0)
      undrained_triaxial_compression,          // constant volume
      undrained_triaxial_extension,            // constant volume
      true_triaxial_constant_p,                // constant p' and b = (σ2-σ3)/(σ1-σ3)
      undrained_simple_shear,                  // constant volume, monotonic
      drained_simple_shear,                    // constant σ_v, no lateral strain
      cyclic_undrained_simple_shear            // load-controlled cycles of ±τ_amplitude
    };

    /** The names used in .prm files and in the database manifest. */
    std::string to_string(TestType t);
    TestType    test_type_from_string(const std::string &s); // throws std::invalid_argument
    std::vector<std::string> test_type_names();
    bool is_drained(TestType t);

    struct LabTest
    {
      TestType     type = TestType::drained_triaxial_compression;
      double       e0   = 0.7;   // initial void ratio
      double       p0   = 100.;  // initial isotropic mean effective stress (kPa)
      double       max_strain = 0.2; // |ε_a| (triaxial) or |γ| (monotonic simple shear)
      unsigned int n_steps    = 2000;
      double       b          = 0.5;  // true triaxial
      double       tau_amplitude = 7.4; // cyclic simple shear (kPa)
      unsigned int n_cycles      = 20;  // cyclic: full cycles
      double       gamma_step    = 2e-5; // cyclic: shear-strain increment per step
      double       gamma_stop    = 0.05; // cyclic: stop when |γ| exceeds this (liquefaction)
    };

    /** One output row (seed Fig. 3.13-3.19 quantities). */
    struct Record
    {
      double eps_a = 0, eps_v = 0, gamma = 0; // axial, volumetric and engineering shear strain
      double p = 0, q = 0, eta = 0;           // q signed by σ11 - σ33 for triaxial tests
      double e = 0, psi = 0;                  // void ratio, state parameter
      double du = 0;                          // pore-pressure change (undrained tests)
      double tau = 0, sigma_v = 0;            // σ_xy and σ_yy
      double f_rel = 0;                       // f / p (drift check)
      double cycle = 0;                       // cyclic test: number of half cycles completed / 2
      bool   p_floor = false;                 // p at the liquefaction floor
    };

    struct LabResult
    {
      std::vector<Record> records;
      IntegratorStats     stats;
      bool                completed = true;
      std::string         message;            // why it stopped early, if it did
      unsigned long       newton_iterations = 0;
      double              max_control_residual = 0; // largest stress-control residual (kPa)
    };

    LabResult run_lab_test(const Parameters &prm, const IntegratorSettings &set, const LabTest &test);

    /** CSV with header eps_a,eps_v,gamma,p,q,eta,e,psi,du,tau,sigma_v,f_rel,cycle,p_floor; every
        `every`-th record and always the first and the last. */
    void write_csv(const std::string &path, const LabResult &result, unsigned int every = 1);
    std::string csv_header();
  } // namespace dafalias_manzari
} // namespace fracas
