#pragma once
// The "fem dem simple shear" scene: the shear band of a simple-shear test on a dense grain assembly
// (seed §2.3.4, Figs. 2.9-2.14). A W x H x T block (seed: 50.6 mm wide along x, 118 mm high along y,
// 12.7 mm thick along z) of nx x ny x 1 one-point hexes (seed: 5 x 12 x 1; the foundation's
// SolidProblem with hourglass control and lumped mass), every point a DEM unit cell (`rve-driven`
// with a `DEM` RVE) started from one packing; one element (or a whole row) near three quarters of
// the height is served instead by the imperfect cell of RVE slot `Imperfect RVE` (the packing with
// grains removed, `Grains removed` of the DEM RVE) to fix where the band forms.
//
// Boundary conditions (seed Fig. 2.9):
// - periodic lateral faces: the nodes at x = 0 and x = W are tied (the pair moves as one: their
//   masses and forces are summed), and so are the two faces z = 0 and z = T of the one-element-thick
//   slab (every element then has eps_zz = eps_xz = eps_yz = 0 from the z gradient: plane strain);
// - bottom (y = 0) fixed;
// - top (y = H): u_x prescribed, u_x(t) from a velocity ramped smoothly (half cosine over `Ramp
//   time`) to a constant that reaches `Final shear strain` x H at the end; u_z = 0; the vertical
//   dofs of all top nodes tied to one vertical displacement loaded by -p0 W T (constant vertical
//   stress p0, the platen free to rise: dilatancy).
// Outputs: shear stress from the bottom reaction / area (and from the top driver, which must agree
// in a quasi-static run), vertical stress from the bottom reaction, the mean stress of the points,
// the assembly's porosity and coordination number (mean over the cells), against the shear strain
// u_x(top) / H; per-cell samples (porosity, coordination, grain rotations, point strain and stress)
// for the porosity profile over the height and the band.
//
// Time integration: explicit central difference (v_{n+1/2} = v_{n-1/2} + dt M^-1 (f_ext - f_int),
// u_{n+1} = u_n + dt v_{n+1/2}) around SolidProblem::internal_force / commit_state, the loop of the
// granular rod (fem_dem_rod.h, explicit_box.h), here with the assembled f_int (hourglass forces
// included). Coarse-scale mass scaling (seed §2.3.4): the nodal masses are multiplied by `Mass
// scaling`, which raises the critical step of eq. 2.65 by its square root; since the DEM cells are
// relaxed quasi-statically at every update, this only rescales the coarse time, and what decides
// quasi-staticity is the loading time in units of the specimen's shear-wave period; the run reports
// the kinetic / shear-work ratio and the top-bottom reaction mismatch to show it. No coarse damping.
//
// Adaptive fidelity (issue 11 item 4; adaptive_switch.h): with `Adaptive criterion` not none, points start
// on the `Initial RVE` of the rve-driven material (normally `dem elastic`, the stiffness probed from the
// cell) and are switched once, by the criterion on their committed state after each step, to `Adaptive
// target RVE` (a DEM slot), whose cell first adopts the point's state. The imperfect cells start on their
// own slot. shear.csv gets the number and share of points served by a DEM slot.
//
// Files: shear.csv (every `Output interval` steps and at the end), cells.csv (every `Cell
// statistics interval` steps and at the end: one row per element), summary.json metrics.
#include <fracas/core/scene.h>
#include <fracas/femdem/adaptive_switch.h>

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
  class FemDemSimpleShearScene : public fracas::Scene
  {
  public:
    FemDemSimpleShearScene();
    ~FemDemSimpleShearScene() override;
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    void        check_consistency(const fracas::RunContext &context) const override;
    void        run(fracas::RunContext &context) override;

  private:
    mutable std::unique_ptr<MeshScene<3>>    mesh;
    mutable std::unique_ptr<SolidProblem<3>> problem;
    mutable double                           prep_seconds = 0.;
    double       width = 0.0506, height = 0.118, thickness = 0.0127, p0 = 416e3;
    double       final_strain = 0.12, loading_time = 1., ramp_time = 0.1, time_step = 1e-3, mass_scaling = 1.;
    double       coarse_damping = 0., mass_damping = 0.;
    bool         damp_affine    = false;
    unsigned int nx = 5, ny = 12, imperfect_row = 9, imperfect_column = 3, imperfect_slot = 2;
    unsigned int output_interval = 10, stats_interval = 100;
    AdaptiveSwitch adaptive;
  };
} // namespace fracas::femdem
