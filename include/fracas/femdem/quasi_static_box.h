#pragma once
// A small quasi-static finite-element problem for FEM×DEM examples: a structured box of Q1 hex
// elements with one-point (centroid) quadrature and Flanagan–Belytschko hourglass stiffness
// (seed §2.3.1, seed_notes item 12), any Material<3> at the points (here `rve-driven` with DEM
// cells), prescribed displacements (scaled by a load factor) and constant normal pressures.
//
// Why not the explicit SolidProblem: in the seed (Box 2.1) the coarse problem is explicit with
// mass scaling and damping only to reach static equilibrium; every coarse step costs one DEM
// relaxation per point. Solving the static equilibrium directly — a quasi-Newton (Broyden)
// iteration started from the stiffness K_0 of the probed cell, each iterate evaluated from the
// committed states — reaches the same equilibrium with a few DEM relaxations per load increment,
// which is what lets these examples run in minutes on one core. Small strain, undeformed geometry.
//
// Linear algebra: the quasi-Newton inverse starts from K_0^-1 on the free dofs. Up to
// dense_limit() free dofs (default 3000: every example up to 16 x 8 x 1 elements) K_0^-1 is a dense
// inverse and each Broyden update a dense rank-one update, O(n^2) per iteration and O(n^3) once.
// Above it, K_0 is a sparse LDL^T factorization and the updates are kept as pairs of vectors
// (J_k = K_0^-1 + sum_i a_i b_i^T, the same good-Broyden matrices in product form), O(n k) per
// iteration, restarted from K_0^-1 when k reaches update_limit(). A 64 x 32 x 1 mesh (about
// 12 000 free dofs) spent about 100 s and 1.3 GB on the dense inverse alone.
//
// Checkpoint: save() writes u, the quasi-Newton matrix (or its update pairs), the increment counter and every point's
// committed state (for `rve-driven`, its RVE state with the whole DEM cell) into one binary file;
// restore() reads it into a freshly set-up problem, which then continues bit-identically.
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>

#include <fracas/material/interface.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace fracas::femdem
{
  class QuasiStaticBox
  {
  public:
    enum Face
    {
      x_min,
      x_max,
      y_min,
      y_max,
      z_min,
      z_max
    };
    /** u_c = lambda (c + g . x) on the nodes of `face` with x[range_axis] in [lo, hi]. */
    struct Displacement
    {
      Face                  face;
      unsigned int          component;
      double                c = 0.;
      std::array<double, 3> g{{0., 0., 0.}};
      int                   range_axis = -1;
      double                lo = -1e300, hi = 1e300;
    };
    /** Constant normal pressure p (compression positive) on a face. */
    struct Pressure
    {
      Face   face;
      double p;
    };

    /** All the free dofs of `component` on `face` move together (one unknown): a flat, rigid
        face in that direction, e.g. the lateral face of a biaxial element kept plane and
        unsheared like the periodic DEM cell's side (eps_xy = eps_xz = 0, seed Fig. 2.5). */
    struct Tie
    {
      Face         face;
      unsigned int component;
    };

    QuasiStaticBox(Material<3> &material, const std::array<double, 3> &lengths, const std::array<unsigned, 3> &cells,
                   double hourglass_coefficient = 0.05);
    void set_boundary_conditions(const std::vector<Displacement> &d, const std::vector<Pressure> &p,
                                 const std::vector<Tie> &ties = {});

    /** Force tolerance: |residual|_inf <= tol * sigma_ref * (face area of one element). */
    void set_tolerance(double tol, double sigma_ref, unsigned int max_iterations = 40);

    /** Largest number of free dofs solved with the dense inverse (see the file comment); call
        before set_boundary_conditions(). 0: always the sparse factorization. */
    void         set_dense_limit(unsigned int n) { dense_limit_ = n; }
    unsigned int dense_limit() const { return dense_limit_; }
    /** Sparse path: at most this many update pairs are kept; when it is reached, the iteration
        restarts from K_0^-1. Default 0: 2^24 / (free dofs), 256 MB of pairs (at least 50). */
    void         set_update_limit(unsigned int n) { update_limit_ = n; }
    unsigned int update_limit() const
    {
      return update_limit_ ? update_limit_ : std::max<unsigned>(50, (1u << 24) / std::max<std::size_t>(1, unknowns.size()));
    }
    /** Whether the current boundary conditions use the sparse factorization. */
    bool uses_sparse_factorization() const { return sparse; }

    /** Solve for equilibrium at load factor lambda from the committed state, then commit.
        Returns whether it converged (within max_iterations; with cutbacks, every sub-step). */
    bool increment(double lambda);

    /** Cutback: an attempt whose final residual exceeds `factor` x the tolerance is discarded
        and the increment applied in two halves, at most `max_depth` levels deep (0: never; the
        default, which commits the attempt as it is). */
    void set_cutbacks(unsigned int max_depth, double factor = 10.)
    {
      max_cutbacks  = max_depth;
      cutback_factor = factor;
    }
    /** Cutbacks made since construction (not restored from a checkpoint). */
    unsigned long n_cutbacks_made() const { return n_cutbacks; }

    // ---- results --------------------------------------------------------------------
    unsigned int n_points() const { return n_el; }
    const dealii::SymmetricTensor<2, 3> &stress(unsigned int e) const { return sig[e]; }
    const dealii::SymmetricTensor<2, 3> &strain(unsigned int e) const { return eps_c[e]; }
    dealii::Point<3> centre(unsigned int e) const { return centres[e]; }
    /** Volume averages of the point stresses and strains. */
    dealii::SymmetricTensor<2, 3> average_stress() const;
    dealii::SymmetricTensor<2, 3> average_strain() const;
    /** Sum of (f_int - f_ext) over the nodes of a face, component c (the reaction). */
    double reaction(Face f, unsigned int c) const;
    /** Sum of the internal force over the dofs prescribed by displacement condition b (the
        force the support or footing applies). */
    double support_force(unsigned int b) const;
    unsigned int last_iterations() const { return iterations; }
    unsigned long total_iterations() const { return all_iterations; }
    unsigned int n_increments() const { return n_inc; }
    double       load_factor() const { return lambda_c; }
    double       residual_norm() const { return last_residual; }
    /** The committed flat state of point e (for rve-driven: [slot, id, generation, ...]). */
    const std::vector<double> &committed_state(unsigned int e) const { return q_committed[e]; }

    // ---- checkpoint ------------------------------------------------------------------
    void save(const std::string &file) const;
    void restore(const std::string &file);

  private:
    Material<3>                         &material;
    std::array<double, 3>                L, h;
    std::array<unsigned, 3>              n;
    unsigned int                         n_nodes = 0, n_el = 0, n_dof = 0;
    double                               V = 0., k_hg = 0., kappa = 0.05;
    std::vector<std::array<unsigned, 8>> el;
    std::vector<dealii::Point<3>>        x, centres;
    double                               dN[8][3]; // shape gradients at the centroid
    double                               gam[4][8];
    std::vector<Displacement>            disp;
    std::vector<Pressure>                pres;
    std::vector<int>                     prescribed; // index into disp, or -1
    std::vector<std::vector<unsigned>>   unknowns; // the free dofs of each unknown (one, or a tied group)
    Eigen::VectorXd                      u, u_c, f_ext;
    Eigen::MatrixXd                      Jinv; // quasi-Newton inverse on the free dofs
    Eigen::MatrixXd                      K0inv; // its start, K_0^-1 (restored when the iteration diverges)
    // sparse path: K_0 factorized, J = K_0^-1 + sum_i qa[i] qb[i]^T
    bool                                 sparse       = false;
    unsigned int                         dense_limit_ = 3000, update_limit_ = 0;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> K0f;
    std::vector<Eigen::VectorXd>         qa, qb;
    std::vector<std::vector<double>>     q_committed, q_trial;
    std::vector<dealii::SymmetricTensor<2, 3>> sig, eps_c, eps_trial, sig_trial;
    Eigen::VectorXd                      F; // f_int - f_ext at the last converged state
    double                               tol = 5e-3, sigma_ref = 1., lambda_c = 0., last_residual = 0.;
    unsigned int                         max_it = 40, iterations = 0, n_inc = 0, max_cutbacks = 0;
    unsigned long                        all_iterations = 0, n_cutbacks = 0;
    double                               cutback_factor = 10.;
    Eigen::VectorXd                      F_trial; // f_int - f_ext at the last iterate

    bool            on_face(unsigned node, Face f) const;
    Eigen::VectorXd internal_force(const Eigen::VectorXd &u_now); // evaluates the points (trial)
    void            assemble_initial_jacobian();
    bool            solve(double lambda);  // iterate from the committed state (no commit)
    void            commit(double lambda); // the last iterate becomes the committed state
    bool            reach(double lambda, unsigned int depth, unsigned int &iterations_so_far);
    double          force_limit() const;   // the residual tolerance in N
    Eigen::VectorXd apply_inverse(const Eigen::VectorXd &v) const; // J v
    void            broyden_update(const Eigen::VectorXd &s, const Eigen::VectorXd &y);
    void            reset_inverse(); // J = K_0^-1
  };
} // namespace fracas::femdem
