#pragma once
// Two RVEs (include/fracas/rve/rve.h) built on a periodic DEM unit cell (seed Ch. 2, Box 2.1):
//
// `DEM`: one periodic DEM cell per quadrature point, all starting from the same packing
// (dem_cell_source.h), or from one of `Packing variants` packings generated with consecutive random
// seeds, picked per point by a hash of its position (so the same on any number of ranks): a
// heterogeneous specimen whose points differ in strength and softening as the seeds' cells do.
// The tangent of a point is its variant's probed stiffness; elastic_stiffness() (the time-step estimates) is the
// stiffest variant's. `dem elastic` has no variants (variant 0's cell): in an adaptive run a switched point is
// adopted by its own variant's cell. update() applies the point's strain increment to a copy of the committed
// cell as an affine velocity gradient over `Apply steps` pseudo-time steps (split into pieces of
// at most `Maximum strain increment`), relaxes it dynamically until the unbalanced-force index
// I_uf (eq. 2.57) is below the threshold (Box 2.1 step 4), and returns the homogenized Cauchy
// stress of eq. 2.44b. It does no rotation: it is driven by whatever increment it is given (the
// corotational decorator rotates the increment in and the stress out, eqs. 2.60, 2.62). Tangent:
// the small-strain stiffness probed on the starting cell (a secant-like constant, not consistent).
// The point's cell lives in memory, or in its own restart file per integration point (the seed's
// "restart file per integration point"): `State storage = hdf5` writes it with the DEM cell's HDF5
// I/O (include/fracas/dem/hdf5_io.h), `binary` with UnitCell::save(); two alternating files per
// point (committed and trial). With hdf5 the point's flat save() does not copy the cell: it names
// its committed file, so a checkpoint of the FE problem plus the per-point HDF5 files is the
// restart (tests/femdem/one_element.cc restarts from them bit-identically).
//
// `dem elastic`: the cheap fidelity of adaptive runs: stress = sigma_0 + C : strain, with sigma_0
// the initial stress of the same packing and C its stiffness measured by six small-strain probes.
// A point moved from `dem elastic` to `DEM` is handed over by DEM::adopt, which drives a fresh
// cell from the packing to the point's current strain (a proportional path).
//
// Dimension 2 is plane strain: the 2D increment is embedded with zero out-of-plane components.
#include <fracas/femdem/dem_cell_source.h>
#include <fracas/rve/rve.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace fracas::femdem
{
  /** Where a DEM point keeps its cell. */
  enum class StateStorage
  {
    memory,
    binary,
    hdf5
  };

  template <int dim>
  class DemRVE;

  template <int dim>
  class DemPointState : public rve::RVEPointState<dim>
  {
  public:
    std::unique_ptr<rve::RVEPointState<dim>> clone() const override
    {
      return std::make_unique<DemPointState<dim>>(*this);
    }
    /** [strain, stress, uid, parity, steps, unconverged, I_uf, variant, n_bytes, cell bytes packed in doubles]:
        the cell is included (read from its file when it lives in a binary file), except for a
        cell in its HDF5 file: then n_bytes = -1 and no bytes follow; restore() then takes the
        cell from <State directory>/point_<uid>_<parity>.h5 (which must exist). */
    std::vector<double> save() const override;
    void                restore(const std::vector<double> &data) override;

    /** The cell (shared between a state and its clones: states are never modified in place).
        Null when the cell lives in `file`. */
    std::shared_ptr<const dem::UnitCell> cell;
    std::string                          file;
    StateStorage                         storage = StateStorage::memory; // of the RVE that made it
    std::string                          directory;                      // its State directory
    const DemRVE<dim>                   *owner = nullptr;                // to reserve restored uids
    unsigned long                        uid = 0, steps = 0, unconverged = 0;
    unsigned int                         variant = 0; // the packing variant the point started from
    int                                  parity = 0;
    double                               unbalanced_force_index = 0.;

    /** The cell, from memory or from its file. */
    std::shared_ptr<const dem::UnitCell> get_cell() const;
  };

  /** Counters of one DEM RVE over a run (for the cost reports). */
  struct DemCounters
  {
    std::atomic<unsigned long> updates{0}, steps{0}, unconverged{0}, adoptions{0}, adoption_steps{0};
  };

  template <int dim>
  class DemRVE : public rve::RVE<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    void        initialize(const MaterialContext &context) override;

    std::unique_ptr<rve::RVEPointState<dim>> create_state(const dealii::Point<dim> &x) const override;
    std::unique_ptr<rve::RVEPointState<dim>> adopt(const dealii::Point<dim> &x, const dealii::SymmetricTensor<2, dim> &strain,
                                                   const dealii::SymmetricTensor<2, dim> &stress) const override;
    void update(const rve::RVEInput<dim> &in, const rve::RVEPointState<dim> &committed,
                rve::RVEPointState<dim> &updated, rve::RVEOutput<dim> &out) const override;
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override;
    double                          density() const override;
    double                          relative_cost() const override;

    /** Build in code. */
    void set_settings(const DemCellSettings &s, StateStorage storage = StateStorage::memory,
                      const std::string &directory = "");
    /** n packing variants (seeds Random seed, +1, ..., +n-1; a generated packing only), assigned to the
        points by a hash of their position mixed with map_seed. Call before initialize(). */
    void set_variants(unsigned int n, unsigned long map_seed = 0);
    unsigned int n_variants() const { return n_var; }
    /** The variant a point at x starts from. */
    unsigned int variant_of(const dealii::Point<dim> &x) const;
    StateStorage state_storage() const { return storage; }
    const std::string &state_directory() const { return directory; }
    /** The file of point uid's cell at parity p (binary: .state, hdf5: .h5). */
    std::string state_file(unsigned long uid, int parity) const;
    /** A restored state carries uid: later points must not reuse it (their files would clash). */
    void reserve_uid(unsigned long uid) const;
    const DemCellSettings &settings() const { return s; }
    /** The starting cell of variant 0 (the only one unless Packing variants > 1). */
    const DemCellData     &data() const { return *cell; }
    const DemCellData     &variant_data(unsigned int k) const { return *variants.at(k); }
    DemCounters           &counters() const { return count; }

  private:
    DemCellSettings                    s;
    StateStorage                       storage = StateStorage::memory;
    std::string                        directory;
    std::shared_ptr<const DemCellData> cell; // variants[0]
    std::vector<std::shared_ptr<const DemCellData>> variants;
    std::vector<dealii::SymmetricTensor<4, dim>>    variant_stiffness;
    unsigned int                                    n_var = 1, stiffest = 0;
    unsigned long                                   map_seed = 0;
    mutable std::atomic<unsigned long> next_uid{0};
    mutable DemCounters                count;
    void store(DemPointState<dim> &st, dem::UnitCell &&c) const;
  };

  template <int dim>
  class DemElasticRVE : public rve::RVE<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm) override;
    void        initialize(const MaterialContext &context) override;

    std::unique_ptr<rve::RVEPointState<dim>> create_state(const dealii::Point<dim> &x) const override;
    std::unique_ptr<rve::RVEPointState<dim>> adopt(const dealii::Point<dim> &x, const dealii::SymmetricTensor<2, dim> &strain,
                                                   const dealii::SymmetricTensor<2, dim> &stress) const override;
    void update(const rve::RVEInput<dim> &in, const rve::RVEPointState<dim> &committed,
                rve::RVEPointState<dim> &updated, rve::RVEOutput<dim> &out) const override;
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override { return C; }
    double                          density() const override;

    void                   set_settings(const DemCellSettings &s);
    const DemCellData     &data() const { return *cell; }

  private:
    DemCellSettings                    s;
    std::shared_ptr<const DemCellData> cell;
    dealii::SymmetricTensor<4, dim>    C;
    dealii::SymmetricTensor<2, dim>    sigma0;
  };

  /** The probed 6x6 Voigt stiffness as a rank-4 tensor (dim 2: the plane-strain block). */
  template <int dim>
  dealii::SymmetricTensor<4, dim> stiffness_tensor(const Eigen::Matrix<double, 6, 6> &C);
  /** The dim-block of a 3x3 stress (symmetrized). */
  template <int dim>
  dealii::SymmetricTensor<2, dim> block(const Eigen::Matrix3d &s);
  /** A dim strain (increment) embedded in 3D (plane strain). */
  template <int dim>
  Eigen::Matrix3d embed(const dealii::SymmetricTensor<2, dim> &e);
} // namespace fracas::femdem
