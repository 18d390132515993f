#pragma once
// Pieces shared by the FEM x DEM scenes that run their own explicit central-difference loop around
// the foundation's SolidProblem (internal_force / commit_state), because the foundation's
// integrator has only linear ramps for prescribed displacements and no periodic ties: the granular
// rod (seed §2.3.3, fem_dem_rod.h) and the simple-shear shear band (seed §2.3.4,
// fem_dem_simple_shear.h).
//
// - NodeGroups: owned dofs gathered into groups of nodes that move as one (a rigid slice of the rod,
//   a periodic pair x = 0 / x = L, the two faces of a one-element-thick periodic slab). Group sums
//   (masses, forces) are added member by member in a fixed order given by the scene (by position,
//   not by dof number, which depends on the partition), so 1 and N ranks run the same arithmetic.
// - The DEM RVEs of an rve-driven material, their step counters, the statistics of a point's
//   committed DEM cell (porosity, coordination number, grain rotations).
// - The summary metrics both scenes report: DEM steps per rank and max/mean (load balance),
//   relaxations that hit the step cap, and the time steps of both scales (eqs. 2.63-2.66).
#include <fracas/core/json.h>
#include <fracas/dem/unit_cell.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/scene/mesh_scene.h>
#include <fracas/femdem/dem_rve.h>
#include <fracas/femdem/rve_lookup.h>
#include <fracas/rve/rve_driven.h>

#include <mpi.h>

#include <vector>

namespace fracas::femdem
{
  /** nx x ny x 1 hexes on [0, W] x [0, H] x [0, T], faces named x_min ... z_max (colorized): the
      block of the simple-shear and the biaxial scenes. */
  class BlockMesh : public MeshScene<3>
  {
  public:
    BlockMesh(double W, double H, double T, unsigned nx, unsigned ny);
    void parse_parameters(dealii::ParameterHandler &) override {}
    void create_mesh(dealii::parallel::distributed::Triangulation<3> &tria) const override;
    std::map<std::string, dealii::types::boundary_id> boundary_names() const override;

  private:
    double   W, H, T;
    unsigned nx, ny;
  };

  /** Every owned dof's node coordinates and component, as vectors on the owned dofs (x, y, z of the
      node, and 0 / 1 / 2): what a block scene sorts its dofs into node groups by. */
  struct DofCoordinates
  {
    VectorType x, y, z, component;
  };
  DofCoordinates dof_coordinates(const SolidProblem<3> &P, MPI_Comm comm);

  /** A prescribed displacement whose velocity rises by a half cosine over t_r to v0, then stays. */
  double ramped_displacement(double t, double v0, double t_r);

  class NodeGroups
  {
  public:
    NodeGroups() = default;
    /** group[i], member[i] of every owned dof i (member < members_per_group, one dof per slot). */
    NodeGroups(unsigned n_groups, unsigned members_per_group, const std::vector<unsigned> &group,
               const std::vector<unsigned> &member, MPI_Comm comm);
    /** out[g] = sum over the members of g of owned[i], in member order (collective). */
    void sum(const double *owned, std::vector<double> &out) const;
    /** owned[i] = values[group of i]. */
    void scatter(const std::vector<double> &values, double *owned) const;
    unsigned n_groups() const { return ng; }

  private:
    unsigned              ng = 0, nm = 0;
    std::vector<unsigned> grp, slot;
    MPI_Comm              comm = MPI_COMM_NULL;
    mutable std::vector<double> all;
  };

  /** The rve-driven material of P, looking through the decorators (nullptr if another material). */
  const rve::RveDriven<3> *rve_driven(const SolidProblem<3> &P);
  /** The DEM RVEs among its slots. */
  std::vector<const DemRVE<3> *> dem_rves(const rve::RveDriven<3> *rd);
  /** Refuses, naming `param`, a slot (1-based, as in the prm) that Material model/Rve-driven does not have. */
  void require_rve_slot(const rve::RveDriven<3> &rd, unsigned int slot, const std::string &param);
  /** The counters of these RVEs summed, on this rank. */
  struct DemCounterTotals
  {
    unsigned long updates = 0, steps = 0, unconverged = 0, adoptions = 0, adoption_steps = 0;
  };
  DemCounterTotals dem_counter_totals(const std::vector<const DemRVE<3> *> &dems);
  /** DEM steps (relaxation + adoption) of these RVEs on this rank. */
  unsigned long dem_steps(const std::vector<const DemRVE<3> *> &dems);
  /** Statistics of the point's committed DEM cell; false if the point is not served by a DEM RVE. */
  bool committed_cell_statistics(const rve::RveDriven<3> &rd, const QuadraturePointState<3> &q,
                                 dem::CellStatistics &out);

  /** Into m (collective): dem_steps, dem_steps_per_rank, dem_steps_max_over_mean, dem_updates,
      dem_relaxations_not_converged, dem_adoptions, dem_adoption_steps (switched points' cells brought
      to their state; part of dem_steps), and with DEM RVEs the grains, the fine and coarse time steps
      and alpha of eqs. 2.63-2.66 (coarse_critical_dt: the coarse critical step eq. 2.65 of the
      run, after any mass scaling; xi_c: the coarse damping ratio). With mass_damping c > 0 the
      ratio of eqs. 2.65-2.66 is the one that damping gives the highest coarse mode, c / (2 omega_max^c),
      and xi_c must be 0; coarse_damping_ratio reports the ratio used. */
  void report_dem_metrics(Json &m, const std::vector<const DemRVE<3> *> &dems, double coarse_critical_dt,
                          double xi_c, MPI_Comm comm, double mass_damping = 0.);
} // namespace fracas::femdem
