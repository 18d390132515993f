#pragma once
// The continuum problem on a distributed mesh: Q1 displacement elements (full or one-point
// integration with Flanagan-Belytschko hourglass control), lumped mass, internal forces from a
// pluggable material evaluated cell by cell, boundary conditions, probes, reactions and output.
// Time integrators (include/fracas/integrator/interface.h) drive it.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <fracas/core/json.h>
#include <fracas/fe/boundary_conditions.h>
#include <fracas/material/interface.h>
#include <fracas/output/writer.h>
#include <fracas/scene/mesh_scene.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  /** State of one quadrature point (kept in a CellDataStorage). */
  template <int dim>
  struct QuadraturePointState
  {
    std::vector<double>             state, committed;
    dealii::SymmetricTensor<2, dim> stress, strain;
    double                          stored_energy = 0, dissipated_energy = 0;
  };

  /** Sums over the locally owned cells of one internal-force evaluation. */
  struct ForceTotals
  {
    double stored_energy     = 0; // J (per unit thickness in 2D)
    double dissipated_energy = 0;
    double hourglass_energy  = 0;
    unsigned long qp_updates = 0;
  };

  template <int dim>
  class NonlocalPointField;

  template <int dim>
  class SolidProblem
  {
  public:
    explicit SolidProblem(MPI_Comm comm);
    ~SolidProblem();

    /** Global entries used by every finite-element scene (Dimension, Finite elements, Output,
        Boundary conditions). */
    static void declare_parameters(dealii::ParameterHandler &prm);

    /** Mesh, material, dofs, boundary conditions, mass, caches. prm at top level. Throws
        InputError; writes nothing. */
    void setup(dealii::ParameterHandler &prm, MeshScene<dim> &scene, PlaneCondition plane);

    // ---- operations used by the integrators -------------------------------------------
    /** f_int(u): assembles internal (+ hourglass) forces into f (owned), updates the points'
        trial state from their committed state, stores stress/strain/energies per point. */
    ForceTotals internal_force(const VectorType &u_ghosted, const VectorType &u_old_ghosted,
                               VectorType &f, double time, double time_step);
    /** f = K_0 v with the undamaged elastic stiffness K_0 (stiffness-proportional damping). */
    void elastic_force(const VectorType &v_ghosted, VectorType &f) const;
    /** Accept the trial state of every point (end of a converged step). Element erosion (issue
        3 item 3): a cell all of whose points satisfy material->point_failed() on the committed
        state is eroded, permanently; from then on internal_force() skips it (no stress, no
        internal or hourglass force; its nodes keep their mass) and its stored plus dissipated
        energy at erosion counts as dissipated, so that the energy balance still closes. */
    void commit_state();
    /** Eroded cells over all ranks (collective). */
    unsigned long n_eroded_cells() const;
    /** Visit every locally owned cell: center, size h_e, eroded flag and its points. */
    void for_each_cell(const std::function<void(const dealii::Point<dim> &center, double h_e,
                                                bool eroded,
                                                const std::vector<QuadraturePointState<dim> *> &)> &f) const
    {
      for (const auto &c : cells)
        f(c.center, c.element_size, c.eroded, c.points);
    }
    /** External (traction) force at time t into f (owned). */
    void external_force(double time, VectorType &f) const;

    /** Minimum over cells of L_e / c_d (see compute_mass_and_time_step), and the cruder
        h_min / c_d with the shortest edge of the mesh. */
    double critical_time_step() const { return dt_critical; }
    double critical_time_step_estimate() const { return dt_estimate; }

    /** Visit every locally owned quadrature point with its cell's center and size h_e. */
    void for_each_point(const std::function<void(const dealii::Point<dim> &center, double h_e,
                                                 const QuadraturePointState<dim> &)> &f) const
    {
      for (const auto &c : cells)
        for (const auto *p : c.points)
          f(c.center, c.element_size, *p);
    }

    /** Nodal values of a vector field at the owned dofs. */
    void interpolate_nodal(const std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)> &field,
                           VectorType &v) const;

    // ---- kinematic constraints on owned dofs -------------------------------------------
    enum class DofKind : unsigned char
    {
      free,
      zero,
      velocity,
      displacement
    };
    struct Constraint
    {
      unsigned int local; // index into the owned range
      DofKind      kind;
      double       value;
      int          bc; // index into boundary_conditions (for the ramp)
    };
    const std::vector<Constraint> &constraints() const { return kinematic; }

    // ---- probes and reactions ------------------------------------------------------------
    std::vector<std::string> probe_columns() const;
    /** Displacement and velocity components of each probe (collective). */
    std::vector<double> probe_values(const VectorType &u, const VectorType &v) const;
    std::vector<std::string> reaction_columns() const;
    /** Sum of r over the constrained dofs of each reaction boundary (collective). */
    std::vector<double> reaction_values(const VectorType &r) const;

    // ---- output ---------------------------------------------------------------------------
    /** Writes solution-NNNN.pvtu (+ .vtu per rank) and updates solution.pvd (collective). */
    void write_vtu(const std::string &directory, unsigned int frame, double time,
                   const VectorType &u_ghosted, const VectorType &v_ghosted);

    // ---- data -------------------------------------------------------------------------------
    MPI_Comm                                         comm;
    dealii::parallel::distributed::Triangulation<dim> triangulation;
    dealii::FESystem<dim>                            fe;
    dealii::DoFHandler<dim>                          dof_handler;
    dealii::IndexSet                                 owned_dofs, relevant_dofs;
    std::unique_ptr<Material<dim>>                   material;
    std::string                                      material_name;
    std::vector<BoundaryCondition>                   boundary_conditions;
    std::map<std::string, dealii::types::boundary_id> boundary_ids;
    VectorType                                       lumped_mass; // owned
    bool                                             one_point = false;
    double                                           hourglass_coefficient = 0.;
    double                                           mass_scaling_dt = 0.;
    double                                           added_mass_fraction = 0.;
    double                                           min_element_size = 0.;
    double                                           wave_speed = 0.; // c_d (m/s)
    PlaneCondition                                   plane = PlaneCondition::three_d;
    std::string                                      output_directory;
    std::vector<std::unique_ptr<OutputWriter<dim>>>  writers;
    dealii::ConditionalOStream                       pcout;
    mutable dealii::TimerOutput                      timer;

    /** The staggered nonlocal operator, built at the end of setup() only when the material's
        nonlocal_request() asks for it (null otherwise). */
    std::unique_ptr<NonlocalPointField<dim>> nonlocal;
    /** The nonlocal operator's self weights alpha*_II over all points (how well R resolves the
        mesh; written to summary.json). */
    double nonlocal_self_mean = 1., nonlocal_self_min = 1., nonlocal_self_max = 1.;
    /** 1 - m + m StaggeredNonlocal::smallest_eigenvalue_bound() of an averaged strain increment, m its
        NonlocalRequest::average_fraction (1: not computed). */
    double nonlocal_eigenvalue_bound = 1.;

    // ---- implicit (issue 5) ---------------------------------------------------------------
    // Defined in source/fe/tangent_assembly.cc; used by the quasi-static Newton integrator.
    /** Homogeneous constraints (the Newton increment) on every kinematically constrained dof,
        owned and ghost, and the stiffness matrix's sparsity with them eliminated (collective). */
    void setup_tangent(dealii::TrilinosWrappers::SparseMatrix &K);
    /** The small-strain internal force f_int(u) of internal_force() (same element loop, same
        hourglass forces, same point-state update from the committed state) and, if K is not
        null, the tangent K = d f_int / d u from the material's tangent (MaterialInputs
        need_tangent), assembled with implicit_constraints eliminated. Unlike internal_force()
        it does NOT run the staggered nonlocal pre-pass: the integrator calls nonlocal->update()
        once per load step (neighbours' converged values, eq. 4.44). Eroded cells carry no force;
        they add eroded_stiffness * K_0 (undamaged elastic) to K only, so that nodes surrounded
        by eroded cells keep a regular system without changing the residual. */
    ForceTotals assemble_implicit(const VectorType &u_ghosted, const VectorType &u_old_ghosted,
                                  VectorType &f, dealii::TrilinosWrappers::SparseMatrix *K,
                                  double time, double time_step, double eroded_stiffness);
    dealii::AffineConstraints<double> implicit_constraints;

    // ---- hinged plates (issue 5; Boundary conditions/Hinged plate) --------------------------
    // Defined in source/fe/hinged_plates.cc. One entry per connected piece of a hinged
    // boundary, the same list on every MPI rank (set up from the gathered boundary faces); the
    // local indices are into this rank's owned range and list only the dofs it owns.
    struct HingedPlate
    {
      std::string  name;      // boundary name, with _1, _2, ... when it has several pieces
      int          bc = -1;   // index into boundary_conditions (value, ramp)
      unsigned int component = 1, axis = 0;
      double       x_c = 0.;  // hinge position along axis
      bool         spreader = false; // one of the two plates of a spreader beam ('spreader')
      // Every slave of the plate (the same list on every rank): u_g = sum_k c_k u_{M_k} + mean a,
      // M_k indices into hinged_masters; local: its index in this rank's owned range, else -1.
      struct Slave
      {
        dealii::types::global_dof_index             global = 0;
        int                                         local  = -1;
        std::vector<std::pair<unsigned int, double>> terms;
        double                                      mean = 0.;
      };
      std::vector<Slave> slaves;
      std::vector<std::pair<unsigned int, double>> nodes;  // owned plate dofs, (local, x_j - x_c)
    };
    // The master dofs of all plates (global index, and the local index where this rank owns it).
    std::vector<std::pair<dealii::types::global_dof_index, int>> hinged_masters;
    std::vector<HingedPlate> hinged_plates;
    /** Sets the slave dofs of every plate from its masters: u_j = sum_k c_jk u_{M_k} + g_j a
        with a = value * factor(bc) (owned entries; the caller compresses). */
    void apply_hinged_plates(VectorType &u,
                             const std::function<double(const BoundaryCondition &)> &factor) const;
    /** r_{M_k} += sum_j c_jk r_j, r_j = 0 (the residual of the free dofs under the constraints). */
    void condense_hinged_plates(VectorType &r) const;
    /** The value of every master dof (hinged_masters), on every rank (collective). */
    std::vector<double> hinged_plate_masters(const VectorType &u) const;
    /** Sum of f_j^2 over all plate dofs (the reaction part of a force scale; collective). */
    double hinged_plate_force_squares(const VectorType &f) const;
    /** hinge_<name>_rotation, hinge_<name>_moment per plate, and hinge_<name>_force and
        _displacement (the mean a) per plate of a spreader beam. */
    std::vector<std::string> hinged_plate_columns() const;
    /** Rotation b of each plate from u, moment sum_j r_j (x_j - x_c) of the force r, and (spreader
        plates) the force sum_j r_j and the mean a. */
    std::vector<double> hinged_plate_values(const VectorType &u, const VectorType &r) const;
    // ---- end implicit (issue 5) -----------------------------------------------------------

    unsigned int n_cells_global() const { return triangulation.n_global_active_cells(); }
    unsigned int n_quadrature_points() const { return n_q; }

  private:
    struct CellCache
    {
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<double> grad;      // [q][vertex][d]
      std::vector<double> JxW;       // [q]
      std::vector<double> gamma;     // hourglass vectors [mode][vertex]
      double              hourglass_stiffness = 0;
      double              element_size        = 0;
      std::vector<QuadraturePointState<dim> *> points;
      dealii::Point<dim>  center;
      bool                eroded         = false; // see commit_state()
      double              eroded_energy  = 0;     // (stored + dissipated) at erosion (J)
    };
    unsigned int                                        n_q = 0, n_v = 0;
    std::vector<unsigned int>                           dof_vertex, dof_component;
    std::vector<CellCache>                              cells;
    std::vector<typename dealii::Triangulation<dim>::active_cell_iterator> cell_iterators;
    dealii::CellDataStorage<typename dealii::Triangulation<dim>::cell_iterator,
                            QuadraturePointState<dim>>
                            qp_storage;
    std::vector<Constraint> kinematic;
    std::vector<std::pair<int, std::vector<double>>> traction_loads; // bc index, owned nodal force
    struct ProbeData
    {
      std::string                                  name;
      int                                          owner = -1;
      std::array<dealii::types::global_dof_index, dim> dofs;
    };
    std::vector<ProbeData> probe_data;
    struct ReactionData
    {
      std::string                 name;
      std::vector<unsigned int>   local; // owned local indices of constrained dofs
      std::vector<unsigned int>   component;
    };
    std::vector<ReactionData> reaction_data;
    double                    dt_critical = 0, dt_estimate = 0;
    std::vector<std::pair<double, std::string>> pvd_records;

    /** internal_force() when material->finite_strain() (issue 6): F at n+1 and n+1/2, the
        mid-step strain increment (seed Box 2.1), force on the current configuration. */
    ForceTotals internal_force_finite_strain(const VectorType &u_ghosted,
                                             const VectorType &u_old_ghosted, VectorType &f,
                                             double time, double time_step);
    // Pieces of the cell loop shared by internal_force(), internal_force_finite_strain() and
    // assemble_implicit(), so that the three paths cannot drift apart.
    /** Small strain sym(grad u) at n+1, its increment from n, position and state views of
        every point of c, from the cell's nodal displacements ul (n+1) and uo (n). */
    void small_strain_inputs(const CellCache &c, const std::vector<double> &ul,
                             const std::vector<double> &uo, MaterialInputs<dim> &in) const;
    /** Store point q's stress, strain and energies and add its energies to t. */
    void store_point_results(const CellCache &c, unsigned int q, const MaterialInputs<dim> &in,
                             const MaterialOutputs<dim> &out, ForceTotals &t) const;
    /** fl_I += int sigma grad N_I dV of point q (small-strain force). */
    void add_small_strain_force(const CellCache &c, unsigned int q, const MaterialOutputs<dim> &out,
                                std::vector<double> &fl) const;
    /** One-point cells: Flanagan-Belytschko hourglass forces into fl, energy into t. */
    void add_hourglass_force(const CellCache &c, const std::vector<double> &ul,
                             std::vector<double> &fl, ForceTotals &t) const;
    // ---- finite strain (issue 6), shared by internal_force_finite_strain() and the
    // finite-strain branch of assemble_implicit(); defined in source/fe/finite_strain_force.cc.
    /** F_{n+1}, F_{n+1/2}, the mid-step increment sym(grad_X (u_{n+1} - u_n) F_{n+1/2}^-1)
        (seed Box 2.1 steps 1, 3), sym(grad_X u) as output strain, position and state views. */
    void finite_strain_inputs(const CellCache &c, const std::vector<double> &ul,
                              const std::vector<double> &uo, MaterialInputs<dim> &in) const;
    /** fl_I += int J sigma F^-T grad_X N_I dV of point q (current-configuration force). */
    void add_finite_strain_force(const CellCache &c, unsigned int q, const MaterialInputs<dim> &in,
                                 const MaterialOutputs<dim> &out, std::vector<double> &fl) const;
    /** Collective: if any rank's failure is not empty, every rank throws NumericalFailure with
        the message of the lowest failing rank. */
    void throw_collective_failure(std::string failure, double time, double time_step) const;
    /** ke += the consistent finite-strain tangent of point q (material part on the current
        configuration + geometric stiffness); defined in source/fe/tangent_assembly.cc. */
    void add_finite_strain_stiffness(const CellCache &c, unsigned int q,
                                     const MaterialInputs<dim> &in, const MaterialOutputs<dim> &out,
                                     dealii::FullMatrix<double> &ke) const;
    // ---- end finite strain (issue 6)
    void setup_cells();
    void setup_constraints();
    /** Hinged plates: the pieces, masters and slaves of every 'hinged' boundary condition;
        marks their dofs for the reactions and the pin in table (setup_constraints). */
    void setup_hinged_plates(std::vector<Constraint> &table,
                             std::map<std::string, std::map<unsigned int, unsigned int>> &reaction_dofs);
    /** The current strain increments into the nonlocal field slots (NonlocalRequest::
        current_strain_increment, Ch. 2 eq. 2.58). */
    void write_current_strain_increments(const VectorType &u, const VectorType &u_old);
    bool                      nonlocal_current_increment = false;
    std::vector<unsigned int> nonlocal_request_field;
    void setup_traction();
    void setup_probes(const MeshScene<dim> &scene);
    void compute_mass_and_time_step();
  };
} // namespace fracas
