#pragma once
// The "dem laboratory" scene: a periodic DEM unit cell run as a virtual laboratory test
// (packing by isotropic compaction, small-strain moduli, biaxial/triaxial compression at constant
// confinement, constant-volume simple shear, cyclic simple shear). Thin: parameters and CSV only;
// the mechanics lives in fracas_dem_engine (unit_cell.h, laboratory.h).
#include <fracas/core/scene.h>
#include <fracas/dem/laboratory.h>

#include <string>

namespace fracas::dem
{
  class LaboratoryScene : public fracas::Scene
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    void        run(fracas::RunContext &context) override;

  private:
    std::string   test, initial_state, save_state;
    std::string   strain_path_file; // Test = strain path
    unsigned int  n_grains = 400, threads = 1;
    double        d_min = 0.43e-3, d_max = 1.18e-3, solid_fraction = 0.3, compaction_strain_per_step = 1e-5;
    SizeDistribution distribution = SizeDistribution::uniform_diameter;
    std::uint64_t seed = 1;
    ContactParameters contact;
    double        compaction_friction = 0.0, body_damping = 0.0, compaction_body_damping = 0.2;
    double        density = 2650.0, density_scaling = 1.0, safety = 0.2;
    double        pressure = 416e3;
    double        strain_increment = 2e-4, final_strain = 0.2, modulus_strain = 1e-5;
    unsigned long apply_steps = 20;
    unsigned int  cycles = 2;
    RelaxationSettings relax;
    unsigned long compaction_max_steps = 2000000;
    double        servo_strain_per_step = 2e-5;
  };
} // namespace fracas::dem
