#pragma once
// The staggered nonlocal operator on a quadrature-point field (seed §4.3.1, eqs. 4.41-4.45,
// seed_notes item 5), generic over the field: a scalar or the components of a tensor, given as
// indices into the points' state vectors (Ch. 4 applies it to the softening strains, Ch. 2 to
// the strain increment).
//
// For a point I with neighbourhood N(I) = {J : |x_I - x_J| < R} (I itself included, eq. 4.43):
//   alpha*_IJ = alpha(r_IJ) / sum_{K in N(I)} alpha(r_IK),   alpha: bell kernel (eq. 4.41), or
// optionally a Gaussian exp(-r^2 / l^2) cut off at R (whose weight matrix is positive definite)
// normalized over the points that exist (eq. 4.42), which handles boundaries; optionally (not
// in the seed) alpha(r_IJ) V_J / sum_K alpha(r_IK) V_K with the points' integration volumes V
// (the quadrature of eq. 4.40's integral, which the seed's form is on a uniform mesh), and
//   <f>_I = alpha*_II f_I(current) + sum_{J != I} alpha*_IJ  _n f_J        (eqs. 4.44-4.45)
// with the neighbours' values from the last converged step. The operator computes the
// self weight alpha*_II and the share sum_{J != I} alpha*_IJ _n f_J; the point's own current
// value is combined by whoever evaluates the point (the material, at the hook).
//
// Built once: the points' positions are binned in a uniform grid of cell size R, so each
// neighbour search visits 3^dim bins (never all pairs). Across MPI ranks: every rank publishes
// the bounding box of its points; each rank sends, once, the positions of its points within R of
// another rank's box, and then, every step, their values (ghost quadrature points). The weights
// are stored per point (CSR) and reused every step.
//
// Cost. A step visits only the rows whose neighbourhood holds a non-zero value (in Ch. 4 the
// softening strains are exactly zero until a point's surface passes the onset surface, so in a
// fracture run only the process zone and its R-neighbourhood are summed); every other share is
// exactly zero. The visited rows are summed in the same order as the full sum, so the result is
// bit-identical to visiting every row. A row, once needed, stays in the set (the softening
// strains never return to zero; for a field that does, the set only grows towards all rows and
// stays exact). The last step's counts: rows_visited(), active_points().
#include <deal.II/base/point.h>

#include <fracas/material/interface.h>

#include <mpi.h>

#include <vector>

namespace fracas
{
  template <int dim>
  class StaggeredNonlocal
  {
  public:
    /** positions: the locally owned points (each rank its own). volumes: empty (the seed's
        weights, eq. 4.42), or one integration volume per owned point (weights alpha V_J).
        Collective over comm. */
    StaggeredNonlocal(MPI_Comm comm, const std::vector<dealii::Point<dim>> &positions, double R,
                      double gaussian_length = 0., const std::vector<double> &volumes = {});

    unsigned int n_owned() const { return n_local; }
    unsigned int n_ghosts() const { return ghost_positions.size(); }
    double       radius() const { return R; }

    /** alpha*_II of owned point i. */
    double self_weight(unsigned int i) const { return self[i]; }
    /** Neighbours J != I of owned point i: indices (< n_owned: owned, else n_owned + ghost) and
        weights alpha*_IJ. */
    void neighbours(unsigned int i, std::vector<unsigned int> &index, std::vector<double> &weight) const;

    /** The staggered step for a field of n_comp components per point. values: the owned points'
        last converged values, [point][component]. Writes self weights [point] and shares
        [point][component]. Collective (exchanges the ghost values). */
    void apply(const std::vector<double> &values, unsigned int n_comp, std::vector<double> &self_weights,
               std::vector<double> &shares) const;

    /** The full nonlocal average <f>_I = alpha*_II f_I + share_I when every point's current value
        equals its converged one (for tests and post-processing). Collective. */
    std::vector<double> average(const std::vector<double> &values, unsigned int n_comp) const;

    /** Ghost values of a field [ghost][component] (collective). */
    std::vector<double> exchange(const std::vector<double> &values, unsigned int n_comp) const;

    /** An upper bound of the smallest eigenvalue of the weight matrix (alpha*_IJ): the smallest
        Rayleigh quotient met in `iterations` power iterations on 0.55 I - S, where
        S = Y alpha* Y^-1 (Y_I = sqrt(D_I V_I), D_I the row sum before normalization) is symmetric
        with alpha*'s eigenvalues. A negative value proves a negative eigenvalue: averaged, the
        field's mode of that eigenvector is reversed, so an averaged strain gets a
        negative-stiffness mode (a Gaussian cut at 2 l has one once R / h passes about 2.7:
        results/fem_dem_biaxial_dm.md). The start vector is a hash of the positions, so the
        bound does not depend on the number of ranks beyond rounding. Does not touch the rows
        apply() visits. Collective. */
    double smallest_eigenvalue_bound(unsigned int iterations = 300) const;

    /** Stored neighbour pairs (CSR entries) of the owned points. */
    std::size_t n_pairs() const { return col.size(); }
    /** Of the last apply(): rows summed, and points (owned + ghost) with a non-zero value. */
    unsigned int rows_visited() const { return last_rows_visited; }
    unsigned int active_points() const { return last_active; }

  private:
    MPI_Comm                           comm;
    double                             R;
    double                             gaussian_length = 0.; // 0: bell kernel (eq. 4.41)
    unsigned int                       n_local = 0;
    std::vector<dealii::Point<dim>>    ghost_positions;
    // Exchange pattern: per neighbour rank, the owned points sent / ghosts received (contiguous).
    std::vector<int>                        send_ranks, recv_ranks;
    std::vector<std::vector<unsigned int>>  send_points;
    std::vector<unsigned int>               recv_offset, recv_count;
    // CSR over owned points, J != I.
    std::vector<unsigned int> row, col;
    std::vector<double>       weight, self;
    // Y_I of smallest_eigenvalue_bound() and its start vector (+-1 from a hash of the position).
    std::vector<double>       sym_scale, start;
    // Transposed pattern of the ghost columns: for ghost g, the owned rows that hold it.
    std::vector<unsigned int> ghost_row_start, ghost_rows;
    // The rows apply() sums, kept from call to call (mutable: apply() is logically const):
    // points (owned, then ghosts) already seen non-zero, and the rows they mark.
    mutable std::vector<unsigned char> point_seen, row_marked;
    mutable std::vector<unsigned int>  marked_rows;
    mutable unsigned int               last_rows_visited = 0, last_active = 0;
  };

  /** The operator bound to the points' state vectors as a material's NonlocalRequest asks:
      update() reads committed[field[i]] of every owned point, and writes
      committed[self_weight] = alpha*_II and committed[share + i] = the neighbours' share. Built
      by SolidProblem::setup() only when the request is enabled; update() is the pre-pass of
      SolidProblem::internal_force(). */
  template <int dim>
  class NonlocalPointField
  {
  public:
    /** volumes: the points' integration volumes, used when request.volume_weights. */
    NonlocalPointField(MPI_Comm comm, const std::vector<dealii::Point<dim>> &positions,
                       std::vector<std::vector<double> *> committed, const NonlocalRequest &request,
                       std::vector<std::vector<double> *> trial = {},
                       const std::vector<double> &volumes = {});
    void                          update();
    /** One more pass of the operator within a step (the quasi-static integrator's 'Nonlocal
        iterations', not in the seed): the shares are recomputed from the points' *trial*
        values trial[field[i]] (the state of the step being solved) instead of the converged
        ones, and written into committed[share + i] (the self weights do not change). Returns
        max |share_new - share_old| / max |share_new| over all points of all ranks (0 when every
        share is zero). Needs the trial states given to the constructor. Collective. */
    double                        refresh();
    const StaggeredNonlocal<dim> &op() const { return nonlocal; }
    /** Pre-passes run, and the rows summed over all of them (owned points of this rank). */
    unsigned long n_updates() const { return updates; }
    double        rows_visited_total() const { return rows_visited_sum; }

  private:
    /** The operator on the values field[i] of the given states: self_weights and shares. */
    void apply_from(const std::vector<std::vector<double> *> &from);

    StaggeredNonlocal<dim>             nonlocal;
    std::vector<std::vector<double> *> committed, trial;
    NonlocalRequest                    request;
    MPI_Comm                           comm;
    std::vector<double>                values, self_weights, shares;
    unsigned long                      updates          = 0;
    double                             rows_visited_sum = 0.;
  };
} // namespace fracas
