#pragma once
// The "fem dem biaxial" scene: plane-strain biaxial compression of a dense grain assembly, local
// against nonlocal, on several meshes (seed §2.3.5, Figs. 2.15-2.19). A W x H x T block (seed:
// 40 mm wide along x, 105 mm high along y, 5 mm thick along z) of nx x ny x 1 one-point hexes
// (the foundation's SolidProblem with hourglass control and lumped mass), every point a DEM unit
// cell (`rve-driven` with a `DEM` RVE), either directly (local) or behind the decorator
// `nonlocal strain increment` (seed eq. 2.58: the cells are driven by the nonlocal average of the
// strain increment; the seed's 2R = 13.5 mm).
//
// Boundary conditions (seed Fig. 2.15a; the seed does not give its asymmetric bottom in words, so
// this one is ours):
// - plane strain: u_z = 0 at every node, and the nodes of z = 0 and z = T move together in x and y
//   (one element through the thickness: eps_zz = eps_xz = eps_yz = 0);
// - top (y = H): u_y prescribed downwards (displacement control), the velocity ramped smoothly
//   (half cosine over `Ramp time`) to a constant that reaches `Final axial strain` x H at the end,
//   optionally after a slow phase to `Slow strain` at `Slow time` (the pre-peak branch then spans
//   several axial periods: a peak reached within a fraction of a period is reached first near the
//   loaded top, which then takes all the deformation), or with `Ramp time = 0` at one velocity from
//   the start with every node's initial vertical velocity that of the homogeneous solution,
//   -v y / H (no wave runs down from the top); `Top platen`: smooth (u_x free), rough (u_x = 0), or
//   tilting (smooth, and the platen is rigid but free to rotate about its centre, whose u_y is the
//   prescribed one: u_y = u_c + theta (x - W/2), theta integrated from the moment of the top nodes'
//   forces about the centre with the inertia sum M_i (x_i - W/2)^2, so the platen carries no moment);
// - sides (x = 0, x = W): the constant confining pressure p0 as nodal forces p0 T l_j, l_j the
//   node's tributary length (reference configuration, consistent with the small-strain stresses);
// - bottom (y = 0), asymmetric: u_y = 0 everywhere; u_x = 0 on the nodes with x <= `Rough bottom
//   fraction` x W (a rough left part; at least the corner x = 0 is pinned), u_x free on the rest
//   (smooth). With a fraction of 0 only the corner is pinned: the homogeneous solution then meets
//   every condition, and identical cells never localize; the rough part breaks that.
// The cells start from their packing's isotropic stress, which is p0: the start is in equilibrium.
//
// Outputs: biaxial.csv (every `Output interval` steps and at the end): axial strain -u_top / H,
// the axial stress from the top driver and from the bottom reaction over the initial area W T, the
// deviatoric stress q = sigma_axial - p0, the mean horizontal stress of the points (in static
// equilibrium exactly -p0: every vertical cut carries the side force), volumetric strain, kinetic
// energy / work, DEM steps and wall time; elements.csv (every `Element output interval` steps and
// at the end): per element its centre and the strains and stresses of its point (the vertical
// strain eps_yy for the contours); summary.json metrics (peak, residual, DEM steps per rank, both
// scales' time steps, eqs. 2.63-2.66).
//
// Time integration: the explicit central difference of the granular rod and the simple shear
// (explicit_box.h) around SolidProblem::internal_force / commit_state, coarse mass scaling (seed
// §2.3.4-2.3.5) and an optional mass-proportional damping (`Mass damping`, 1/s: the force -c M v on
// every free dof; c = 0 by default).
#include <fracas/core/scene.h>

#include <deal.II/base/point.h>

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
  class FemDemBiaxialScene : public fracas::Scene
  {
  public:
    FemDemBiaxialScene();
    ~FemDemBiaxialScene() override;
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    void        check_consistency(const fracas::RunContext &context) const override;
    void        run(fracas::RunContext &context) override;

    /** "coarse" / "medium" / "fine" or "NXxNY" (e.g. "8x21") -> {nx, ny}; false if neither. */
    static bool parse_mesh(const std::string &text, unsigned &nx, unsigned &ny);

  private:
    mutable std::unique_ptr<MeshScene<3>>    mesh;
    mutable std::unique_ptr<SolidProblem<3>> problem;
    mutable double                           prep_seconds = 0.;
    mutable double                           dt_run       = 0.; // the time step used (Time step, or 0.9 x critical)
    std::string  mesh_name = "coarse", regularization = "local";
    double       width = 0.04, height = 0.105, thickness = 0.005, p0 = 416e3;
    double       final_strain = 0.04, loading_time = 1., ramp_time = 0.1, time_step = 1e-3, mass_scaling = 1.;
    double       rough_fraction = 0.5, mass_damping = 0., slow_strain = 0., slow_time = 0.;
    bool         damp_affine    = false; // Damping reference = affine
    std::string  top_platen     = "smooth"; // smooth | rough | tilting
    double       weak_radius = 0., weak_x = 0.5, weak_y = 0.5; // the weak zone (0: none)
    unsigned int weak_slot = 2;
    unsigned int nx = 8, ny = 21;
    /** Whether a point lies in the weak zone (within Weak zone radius of its centre). */
    bool in_weak_zone(const dealii::Point<3> &c) const
    {
      const double dx = c[0] - weak_x * width, dy = c[1] - weak_y * height;
      return weak_radius > 0. && dx * dx + dy * dy <= weak_radius * weak_radius;
    }
    unsigned int output_interval = 10, element_interval = 50;
  };
} // namespace fracas::femdem
