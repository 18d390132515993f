#pragma once
// Calibration of the Dafalias-Manzari constants on an extended digital database (seed §3.2.4,
// eqs. 3.18-3.24): weighted least squares over any set of tests, bounds, a bounded trust-region
// Levenberg-Marquardt solver (Ceres Solver) with a central-difference Jacobian (eq. 3.23), a
// multi-step strategy (subsets of constants at a time), training/verification split, and
// standard errors from J^T W J.
//
// The database (EDD): a directory holding manifest.csv and one CSV per test in the lab-test format
// (lab_test.h: eps_a,eps_v,gamma,p,q,eta,e,psi,du,tau,sigma_v,f_rel,cycle,p_floor). Manifest
// columns: name,file,source,set,test,e0,p0,b,max_strain,n_steps,weight with source one of
// experiment|dem|synthetic and set training|verification. Experimental and DEM virtual tests sit
// side by side; only `source` tells them apart.
#include <fracas/dafalias_manzari/lab_test.h>

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace fracas
{
  namespace dafalias_manzari
  {
    struct DatabaseEntry
    {
      std::string name, file, source = "synthetic", set = "training";
      LabTest     test;
      double      weight = 1.;
      LabResult   data; // the measured (or virtual) curve, read from file
    };

    /** Reads dir/manifest.csv and every test file it names; throws std::runtime_error. */
    std::vector<DatabaseEntry> read_database(const std::string &dir);
    /** Writes dir/manifest.csv and dir/<file> for every entry. */
    void write_database(const std::string &dir, const std::vector<DatabaseEntry> &entries);

    /**
     * Target quantities of one test (eq. 3.20): y = {q/p0, e} for drained tests; in undrained tests
     * e is constant and carries no information, so y = {q/p0, p/p0} there. The abscissa is ε_a for
     * triaxial tests and γ for simple shear; model curves are interpolated onto the data points.
     * Load-controlled cyclic simple shear: y = {γ, p/p0} at the stress reversals, matched by their
     * half-cycle count (the data hold one record per reversal).
     * Each quantity of each test is one data set of eq. 3.19 with weight w / (y^T y).
     */
    /** Residual vector sqrt(W) (ŷ(θ) - y) over entries of `set` ("training", "verification", or ""
        for all). f(θ) = ½ |r|² is eq. 3.18. A simulation that stops early (integrator failure,
        liquefaction) holds its last value, which keeps r finite and smooth enough for the solver;
        false only if r is not finite. */
    bool residuals(const Parameters &theta, const IntegratorSettings &settings, const std::vector<DatabaseEntry> &db,
                   const std::string &set, std::vector<double> &r);
    /** The model's predicted curves (same abscissae as the data) for plots. */
    std::vector<LabResult> predictions(const Parameters &theta, const IntegratorSettings &settings,
                                       const std::vector<DatabaseEntry> &db);
    /** Writes the data and the curves of θ_start and θ_calibrated side by side (for the fit
        plots of scripts/dm_plots.py): test,set,type,e0,p0,x,q_data,q_start,q_calibrated,y2_name,
        y2_data,y2_start,y2_calibrated, with x = γ for simple shear and ε_a otherwise, y2 = e for
        drained and p for undrained tests. Throws std::runtime_error if the file cannot be written. */
    void write_fits_csv(const std::string &path, const Parameters &start, const Parameters &calibrated,
                        const IntegratorSettings &settings, const std::vector<DatabaseEntry> &db);

    /**
     * Critical-state line (eq. 3.8, e_c = e0_c - λ_c (p/p_at)^ξ) in better-conditioned variables for
     * the optimizer: the void ratios e_c(p1), e_c(p2) at two reference pressures that span the data.
     * Tests at 100-300 kPa fix e_c there but hardly its curvature, so (e0_c, λ_c, ξ) slide along a
     * valley (correlations 0.998-0.99997) while (e_c(p1), e_c(p2)) are nearly independent. At fixed ξ
     * the map is linear and exact both ways; the reported constants stay e0_c and λ_c.
     */
    struct CriticalStateLineMap
    {
      double p1 = 100., p2 = 300.; // kPa
      /** (e_c(p1), e_c(p2)) of θ. */
      std::array<double, 2> to_reference(const Parameters &theta) const;
      /** Sets θ.e0_c and θ.λ_c so that e_c(p1) = ec1 and e_c(p2) = ec2 with θ's ξ and p_at. */
      void from_reference(double ec1, double ec2, Parameters &theta) const;
      /** d(e_c(p1), e_c(p2)) / d(e0_c, λ_c, ξ): row k = reference pressure k. */
      std::array<std::array<double, 3>, 2> jacobian(const Parameters &theta) const;
    };

    struct CalibrationStep
    {
      std::vector<std::string> free; // names of the constants calibrated in this step
    };

    struct CalibrationOptions
    {
      std::vector<CalibrationStep>                 steps;
      std::array<double, Parameters::n_constants> lower, upper;
      double       relative_fd_step = 1e-2; // eq. 3.23 δθ_j = relative_fd_step * max(|θ_j|, scale_j)
      double       c1               = 0.;   // eq. 3.24 C1: stop when f <= c1 (seed: 0.01)
      double       c2               = 1e-8; // eq. 3.24 C2: projected-gradient tolerance
      unsigned int max_iterations   = 50; // per step; reaching it is reported (CalibrationReport::hit_iteration_cap)
      bool         verbose          = false;
      double       initial_trust_region_radius = 1e4; // Ceres's default
      std::ostream *log             = nullptr; // progress: one line per LM iteration (f, evaluations, constants)
      // Ceres's relative tolerances on the cost change and the step (besides eq. 3.24's C1, C2).
      double       function_tolerance  = 1e-10;
      double       parameter_tolerance = 1e-10;
      // If set, a step that frees both e0_c and lambda_c optimizes e_c(p1) and the drop
      // Δe_c = e_c(p1) - e_c(p2) in their place (CriticalStateLineMap), bounded by csl_bounds and
      // csl_drop_bounds; θ's own bounds on e0_c, λ_c are then not imposed.
      bool                  csl_reference_variables = false;
      CriticalStateLineMap  csl;
      std::array<double, 2> csl_bounds      = {{0.3, 1.3}};
      std::array<double, 2> csl_drop_bounds = {{1e-5, 0.5}};
    };
    /** Bounds: a broad physically admissible box around Table 3.3's range. */
    CalibrationOptions default_options();

    struct CalibrationReport
    {
      Parameters                                  start, calibrated;
      std::array<double, Parameters::n_constants> std_error;   // NaN: not identifiable (J^T W J singular)
      std::array<bool, Parameters::n_constants>   calibrated_flag; // free in some step
      std::vector<double>                         cost_per_step; // f after each step
      double       f_start = 0, f_final = 0, f_verification_start = 0, f_verification_final = 0;
      unsigned int n_residuals = 0, iterations = 0, simulations = 0;
      std::vector<std::string> step_summaries;
      std::vector<bool>        hit_iteration_cap; // per step: stopped by max_iterations, not by a tolerance
      std::vector<std::string> termination;       // per step: Ceres's message (which criterion ended it)
      double       smallest_singular_value = 0;
    };

    CalibrationReport calibrate(const Parameters &start, const IntegratorSettings &settings,
                                const std::vector<DatabaseEntry> &db, const CalibrationOptions &options);

    /** Standard errors from J^T W J at θ (free constants only), central differences. If
        `correlation` is given it receives the correlation matrix of (J^T W J)^-1 over `free`
        (NaN rows/columns for constants without influence). */
    std::array<double, Parameters::n_constants> standard_errors(const Parameters &theta, const IntegratorSettings &settings,
                                                                const std::vector<DatabaseEntry> &db,
                                                                const std::vector<unsigned int> &free,
                                                                double relative_step, double *smallest_sv = nullptr,
                                                                std::vector<std::vector<double>> *correlation = nullptr);
  } // namespace dafalias_manzari
} // namespace fracas
