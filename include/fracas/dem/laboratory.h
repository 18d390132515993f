#pragma once
// Virtual laboratory on a periodic DEM unit cell: packing generation, dynamic relaxation to a
// quasi-static state per load increment (seed §2.2.3.2, criterion I_uf of eq. 2.57) and mixed
// stress/strain control of the cell (servo on the diagonal stress components).
#include <fracas/dem/unit_cell.h>

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <vector>

namespace fracas::dem
{
  /** How diameters are drawn in [d_min, d_max]: uniform in diameter (by number), or with equal
   *  solid volume per diameter interval (number density ∝ d⁻³, more small grains). */
  enum class SizeDistribution
  {
    uniform_diameter,
    uniform_volume
  };

  /** A sparse random cloud of spheres in a cube whose solid fraction is `solid_fraction`,
   *  without overlaps; reproducible from `seed`. */
  struct Cloud
  {
    Eigen::Matrix3d     H;
    std::vector<double> x, radii;
  };
  Cloud random_cloud(unsigned int n, double d_min, double d_max, double solid_fraction, std::uint64_t seed,
                     SizeDistribution distribution = SizeDistribution::uniform_diameter);

  struct RelaxationSettings
  {
    double        unbalanced_force_tolerance = 0.01; // I_uf threshold (seed: e.g. 0.01)
    double        stress_tolerance  = 0.01;  // |σ_kk − target| ≤ tol |target| on servo components
    unsigned long min_steps         = 20;    // relaxation steps at least, after the strain is applied
    unsigned long max_steps         = 20000; // per increment; reaching it is reported
    unsigned int  check_interval    = 10;
    double        servo_modulus     = 3.0e8; // estimate of the cell's stiffness for the servo, Pa
    double        servo_steps       = 100;   // the servo closes a stress gap over about this many steps
    double        max_strain_rate   = 1.0;   // bound on the servo's strain rate, 1/s
  };

  /** Mixed control: for each diagonal component either a prescribed strain (through the velocity
   *  gradient) or a target Cauchy stress (tension positive). Off-diagonal components are always
   *  strain controlled. */
  struct MixedControl
  {
    Eigen::Matrix3d     strain_increment = Eigen::Matrix3d::Zero(); // ∫ L dt over one increment
    std::array<bool, 3> stress_controlled = {{false, false, false}};
    Eigen::Vector3d     target_stress = Eigen::Vector3d::Zero();
  };

  struct IncrementReport
  {
    unsigned long steps = 0;   // pseudo-time steps taken (application + relaxation)
    double        unbalanced_force_index = 0.0;
    bool          converged = false;
  };

  /** Apply one increment over `apply_steps` steps, then relax (servo still active) until I_uf
   *  and the stress error are below tolerance, or max_steps (then converged = false). */
  IncrementReport quasi_static_increment(UnitCell &cell, const MixedControl &control, unsigned long apply_steps,
                                         const RelaxationSettings &settings);

  /** Deformation gradient of the cell relative to a reference H0: F = H H0⁻¹. */
  inline Eigen::Matrix3d deformation_gradient(const UnitCell &c, const Eigen::Matrix3d &H0)
  {
    return c.periodic_cell().H * H0.inverse();
  }

  /** A conservative time step for a cell of these grains at mean pressure p: eqs. 2.63–2.64 with
   *  the smallest grain and an overlap estimated for a contact force 8 p r_max². */
  double estimate_time_step(const ContactParameters &cp, double r_min, double r_max, double density,
                            double pressure, double safety);
} // namespace fracas::dem
