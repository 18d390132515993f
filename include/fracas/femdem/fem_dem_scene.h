#pragma once
// The "fem dem" scene: a quasi-static box of one-point hexes (quasi_static_box.h) whose points
// are served by the material of the "Material model" section (normally `rve-driven` with a `DEM`
// RVE, or `dem elastic` -> `DEM` for adaptive fidelity). Tests: plane-strain biaxial compression
// at constant lateral pressure, constant-volume simple shear, and a strip footing (the small
// inhomogeneous case of the adaptive-fidelity study). Writes history.csv and summary.json (time
// steps of eqs. 2.63-2.66, DEM cost counters); checkpoints and restarts.
#include <fracas/core/scene.h>
#include <fracas/femdem/adaptive_switch.h>

#include <string>

namespace fracas::femdem
{
  class FemDemScene : public fracas::Scene
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    /** Refuses the corotational frame: the quasi-static box is small-strain. */
    void        check_consistency(const fracas::RunContext &context) const override;
    void        run(fracas::RunContext &context) override;

  private:
    std::string  test = "biaxial";
    double       L[3] = {0.01, 0.01, 0.01};
    unsigned int N[3] = {1, 1, 1};
    double       pressure = 416e3, strain_increment = 5e-4, final_strain = 0.1, footing_width = 0.5;
    double       hourglass = 0.05, tolerance = 5e-3, coarse_damping = 0., cutback_factor = 10.;
    unsigned int max_iterations = 40, stop_after = 0, max_cutbacks = 0;
    std::string  checkpoint_file, restart_file;
    bool         flat_lateral_face = false; // biaxial: the pressure face kept plane and unsheared
    AdaptiveSwitch adaptive;
  };
} // namespace fracas::femdem
