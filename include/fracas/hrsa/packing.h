#pragma once
// Packing strategies of seed §5.2.2 and §5.2.4: random sequential adsorption (RSA) to a target
// fraction or jamming, forced packing with decreasing size or aspect ratio, semi-random packing
// seeded with FCC (eq. 5.1), and the volume-fraction correction of eq. (5.6). The cell is a cube
// of edge L, periodic (inclusions crossing a face wrap around) or closed (inclusions inside).
#include <fracas/hrsa/overlap.h>

#include <random>
#include <vector>

namespace fracas::hrsa
{
  using Rng = std::mt19937_64;

  /** Uniform random rotation (Haar measure on SO(3), from a random unit quaternion). */
  Mat3 random_rotation(Rng &rng);

  /** What to draw for each new inclusion: fixed, ranged (uniform in [min,max]) or random. */
  struct InclusionSpec
  {
    Shape shape = Shape::sphere;
    Vec3  semi_axes_min = Vec3::Ones(), semi_axes_max = Vec3::Ones(); // equal: fixed size
    enum class Orientation
    {
      fixed,  // phi, theta, psi below
      ranged, // phi in [phi, phi_max], theta in [theta, theta_max], psi random
      random  // uniform on SO(3)
    } orientation = Orientation::random;
    double          phi = 0, theta = M_PI / 2, psi = 0, phi_max = 0, theta_max = 0;
    EnvelopeOptions envelope;
    /** The largest bounding radius this spec can produce (for the grid). */
    double max_bounding_radius() const;
    /** Draw a shape (size and orientation) at the origin. */
    Inclusion draw(Rng &rng) const;
  };

  /** Uniform grid of cells holding inclusion indices: level 1's "only near neighbours are
   *  visited". An inclusion is entered in every cell its bounding box (centre +- reach) meets,
   *  so that a small cell edge works with inclusions of very different sizes (forced packing).
   *  Cell indices wrap in a periodic cell. */
  class SpatialGrid
  {
  public:
    SpatialGrid() = default;
    SpatialGrid(double L, double cell_edge, bool periodic);
    void insert(int id, const Vec3 &x, double reach);
    /** Indices whose boxes meet the box x +- reach (each once, order of insertion). */
    void neighbours(const Vec3 &x, double reach, std::vector<int> &out);
    int  cells_per_side() const { return n_; }

  private:
    double                        L_ = 1, h_ = 1;
    int                           n_ = 1;
    bool                          periodic_ = true;
    std::vector<std::vector<int>> cells_;
    std::vector<unsigned>         stamp_;
    unsigned                      query_ = 0;
    int                           index(int i, int j, int k) const { return (i * n_ + j) * n_ + k; }
    template <class F>
    void for_cells(const Vec3 &x, double reach, F f) const;
  };

  struct UnitCell
  {
    double                 L = 1;
    bool                   periodic = true;
    std::vector<Inclusion> inclusions;
    /** Sum of exact volumes of the inclusions of this phase over L^3 (each inclusion once: its
     *  parts beyond a face are inside the cell through the wrap). */
    double volume_fraction(int phase = 1) const;
  };

  /** Places inclusions one by one with the overlap hierarchy (or SAT alone) and a grid. */
  class Packer
  {
  public:
    /** max_bounding_radius: the largest R of any inclusion that will be added. */
    /** grid_cell: edge of the grid's cells (0: 2 R_max + gap).
     *  use_grid = false visits every placed inclusion (the "SAT alone" baseline of Fig. 5.8). */
    Packer(double L, bool periodic, double gap, double max_bounding_radius,
           CheckMode mode = CheckMode::hierarchy, bool use_grid = true, double grid_cell = 0.);
    /** True if cand (its centre inside [0,L)^3) keeps the gap to every placed inclusion (all
     *  periodic images) and, in a closed cell, lies inside the box. */
    bool fits(const Inclusion &cand);
    /** Add without checking (e.g. an FCC seed). */
    void add(const Inclusion &inc);
    UnitCell &cell() { return cell_; }
    const UnitCell &cell() const { return cell_; }
    OverlapChecker &checker() { return checker_; }
    /** Phase-1 fraction, kept as a running sum (summing all inclusions per trial would make
     *  RSA quadratic). */
    double          fraction() const { return volume1_ / (cell_.L * cell_.L * cell_.L); }
    double          gap() const { return checker_.gap(); }

  private:
    UnitCell         cell_;
    OverlapChecker   checker_;
    SpatialGrid      grid_;
    double           Rmax_;
    bool             min_image_only_;
    bool             use_grid_;
    std::vector<int> scratch_;
    double           volume1_ = 0;
  };

  struct RsaOptions
  {
    double        target_fraction = 0.3;
    long          trials_per_inclusion = 1000; // positions tried before an inclusion is discarded
    long          max_failed_inclusions = 20;  // consecutive discards that declare jamming
    long          max_inclusions = 10000000;
  };

  struct RsaReport
  {
    long   placed = 0, discarded = 0, trials = 0;
    bool   jammed = false;
    double fraction = 0;
  };

  /** §5.2.4: RSA of inclusions drawn from spec until the target fraction or jamming. */
  RsaReport rsa_fill(Packer &packer, const InclusionSpec &spec, const RsaOptions &options, Rng &rng);

  /** §5.2.2 forced packing: RSA with each spec in turn (e.g. decreasing size or aspect ratio),
   *  moving to the next when the previous one jams, until the target is reached. */
  RsaReport forced_fill(Packer &packer, const std::vector<InclusionSpec> &stages,
                        const RsaOptions &options, Rng &rng);

  /** Eq. (5.1): phi_pre = f(phi) phi, f = a - b/phi with the seed's (a, b) per range
   *  (4.4, 2.34) on [0.55, 0.60], (3.0, 1.5) on [0.60, 0.70], (2.0, 0.80) on [0.70, 0.74] and
   *  phi_pre = 0.74 (full FCC) above 0.74; 0 below 0.55 (no ordered packing needed). */
  double eq51_predefined_fraction(double phi);

  /** §5.2.2 semi-random packing, step 1: an FCC arrangement of spheres (lattice origin random)
   *  whose fraction is phi_pre, with nc unit cells per side (L = nc * lattice constant). */
  void fcc_seed(Packer &packer, int nc, double phi_pre, Rng &rng);

  /** Eq. (5.6): V_gen = V_act (1 + V_err). */
  inline double eq56_generated_fraction(const double actual, const double error) { return actual * (1. + error); }
} // namespace fracas::hrsa
