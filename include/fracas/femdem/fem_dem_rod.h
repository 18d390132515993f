#pragma once
// The "fem dem rod" scene: wave propagation in a dry granular rod (seed §2.3.3, Fig. 2.7-2.8).
// A 10 mm x 10 mm x 100 mm rod along z, N one-point hex elements in a row (the foundation's
// SolidProblem: Q1, one-point quadrature, lumped mass, the material of the "Material model"
// section, normally `rve-driven` with a `DEM` RVE at every point), the left end (z = 0) fixed,
// the right end (z = L) driven transversally, u_y = a sin(2 pi f t), and held at the cell's
// initial axial stress (a constant end traction, so that the start is in equilibrium).
//
// Periodic lateral faces with one element across mean that the four nodes of each cross-section
// move together: every layer of nodes is one rigid slice with the summed mass and force of its
// nodes (hourglass modes then vanish). The time integration is the foundation's explicit central
// difference (v_{n+1/2} = v_{n-1/2} + dt M^-1 (f_ext - f_int), u_{n+1} = u_n + dt v_{n+1/2}),
// written out here because the foundation's integrator has no time function for a prescribed
// displacement (only linear ramps); it calls SolidProblem::internal_force and commit_state as
// the foundation's integrator does. The slice forces are A sigma . e_z of the elements' point
// stresses, which is what the assembled f_int sums to over a slice (checked every step), but
// independent of the partition: 1 and N MPI ranks run bit-identical arithmetic.
//
// Output: rod.csv (every step: the element-9 point's strain and stress, the end displacement and
// reaction; every `Cell statistics interval` steps its cell's porosity and coordination number),
// summary.json metrics: coarse time step and its critical value (eq. 2.65), fine time step and
// its critical value (eqs. 2.63-2.64), alpha (eq. 2.66), grains, DEM steps per MPI rank and the
// max/mean ratio (the load balance), wall time.
#include <fracas/core/scene.h>

#include <memory>
#include <string>

namespace fracas
{
  template <int dim>
  class SolidProblem;
  template <int dim>
  class MeshScene;
} // namespace fracas

namespace fracas::femdem
{
  class FemDemRodScene : public fracas::Scene
  {
  public:
    FemDemRodScene();
    ~FemDemRodScene() override;
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    /** Mesh, material (the packing and its probes), checks: input errors before any output. */
    void check_consistency(const fracas::RunContext &context) const override;
    void run(fracas::RunContext &context) override;

  private:
    mutable std::unique_ptr<MeshScene<3>>    mesh;
    mutable std::unique_ptr<SolidProblem<3>> problem;
    mutable double                           prep_seconds = 0.;
    double       length = 0.1, width = 0.01, amplitude = 1e-4, frequency = 1e4, end_time = 1e-3, time_step = 1e-6;
    unsigned int n_elements = 10, probe_element = 9, stats_interval = 10;
    double       coarse_damping = 0.;
  };
} // namespace fracas::femdem
