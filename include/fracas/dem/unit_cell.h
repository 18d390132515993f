#pragma once
// A periodic DEM unit cell (seed §2.2.3): spheres in a deformable periodic cell, Hertz–Mindlin
// contacts found through a cell-list-built Verlet list, velocity-Verlet (leap-frog) pseudo-time
// integration with contact and body damping, homogenized stress (eq. 2.44b) and the unbalanced-
// force index (eq. 2.57). The whole state (grains, contact history, neighbour list, H) can be saved
// and restored bit-identically, so that a finite-element quadrature point can own one cell.
//
// Data layout: flat std::vector<double> arrays of 3 N entries (x0 y0 z0 x1 ...), one half
// neighbour list (i < j) in CSR form whose entries carry the contact history.
#include <fracas/dem/hertz_mindlin.h>
#include <fracas/dem/periodic_cell.h>

#include <Eigen/Dense>

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace fracas::dem
{
  /** Body (mass) damping: Cundall's local non-viscous damping F_k -= α |F_k| sign(v_k), per
   *  component, dimensionless α (seed Table 2.1 "viscosity coefficient for body damping"). */
  struct BodyDamping
  {
    double translational = 0.0;
    double rotational    = 0.0;
  };

  /** Homogenized quantities of the current configuration. */
  struct CellStatistics
  {
    Eigen::Matrix3d stress         = Eigen::Matrix3d::Zero(); // Cauchy, tension positive, eq. 2.44b (contacts)
    Eigen::Matrix3d kinetic_stress = Eigen::Matrix3d::Zero(); // −(1/V) Σ m v' ⊗ v' (not in the seed's 2.44b)
    Eigen::Matrix3d fabric         = Eigen::Matrix3d::Zero(); // (1/N_c) Σ n ⊗ n over contacts
    double          mean_pressure  = 0.0;                     // −tr(σ)/3, compression positive
    double          porosity       = 0.0;
    double          coordination   = 0.0;   // 2 N_c / N (all grains)
    double          mechanical_coordination = 0.0; // 2 N_c' / N' without rattlers (< 2 contacts)
    unsigned long   n_contacts     = 0;
    double          unbalanced_force_index = 0.0; // eq. 2.57
    double          kinetic_energy = 0.0;
    double          mean_rotation  = 0.0;   // mean |θ| of the accumulated grain rotations, rad
    double          max_rotation   = 0.0;
  };

  class UnitCell
  {
  public:
    UnitCell() = default;

    // ---- set-up -------------------------------------------------------------------------
    /** Grains at Cartesian positions x (3N), radii r; density ρ (kg/m³, include mass scaling). */
    void initialize(const Eigen::Matrix3d &H,
                    const std::vector<double> &x,
                    const std::vector<double> &radii,
                    double density);
    void set_contact_parameters(const ContactParameters &p) { contact = p; }
    void set_body_damping(const BodyDamping &d) { damping = d; }
    void set_time_step(double dt_) { dt = dt_; }
    /** Verlet skin, as a fraction of the largest radius. */
    void set_skin(double fraction_of_rmax) { skin_fraction = fraction_of_rmax; }
    /** Cartesian velocity gradient L of the cell (1/s): H' = L H. */
    void set_velocity_gradient(const Eigen::Matrix3d &L_) { L = L_; }
    void set_threads(unsigned int n) { n_threads = n == 0 ? 1 : n; }
    void set_velocity(unsigned int i, const Eigen::Vector3d &v);
    void set_angular_velocity(unsigned int i, const Eigen::Vector3d &w);
    /** Change the density (mass scaling) of all grains. */
    void set_density(double density);

    // ---- time stepping ------------------------------------------------------------------
    /** One velocity-Verlet step (equivalent to the central-difference leap-frog of §2.2.3.2). */
    void step();
    /** n steps. */
    void run(unsigned long n);
    /** Affine remap of the cell and all grains by a deformation-gradient increment, at once; the
     *  rotation of dF (polar decomposition) also turns the velocities and the stored tangential
     *  contact forces, so a rigid rotation of the cell rotates the stress and changes nothing else. */
    void apply_deformation_increment(const Eigen::Matrix3d &dF);

    // ---- measurements -------------------------------------------------------------------
    CellStatistics statistics() const;
    /** Cauchy stress from the last force evaluation (eq. 2.44b), tension positive. */
    const Eigen::Matrix3d &stress() const { return contact_stress; }
    double unbalanced_force_index() const;
    /** Critical time step (2.63)–(2.64) from the current contacts (max ω over contacts). Returns
     *  +inf if there is no contact. */
    double critical_time_step_from_contacts(double xi) const;
    /** Elastic energy stored in the normal springs (exact for Hertz) and the tangential springs
     *  (f_t²/(2 k_t), approximate), J. */
    double elastic_energy() const;
    double kinetic_energy() const; // translational + rotational of the fluctuating motion
    double solid_volume() const;
    double porosity() const { return 1.0 - solid_volume() / cell.volume(); }

    // ---- state --------------------------------------------------------------------------
    void save(const std::string &filename) const;
    void load(const std::string &filename);
    /** The same binary format on a stream (a quadrature point keeps its cell in memory or in
     *  its own restart file this way); `name` appears in error messages. */
    void save(std::ostream &out) const;
    void load(std::istream &in, const std::string &name = "stream");
    bool operator==(const UnitCell &o) const; // bit-identical state (used by tests)

    // ---- access -------------------------------------------------------------------------
    unsigned int            n_grains() const { return static_cast<unsigned int>(r.size()); }
    const PeriodicCell     &periodic_cell() const { return cell; }
    const Eigen::Matrix3d  &velocity_gradient() const { return L; }
    double                  time_step() const { return dt; }
    double                  time() const { return t; }
    unsigned long           n_steps() const { return steps; }
    unsigned long           n_rebuilds() const { return rebuilds; }
    double                  radius(unsigned int i) const { return r[i]; }
    double                  mass(unsigned int i) const { return m[i]; }
    Eigen::Vector3d         position(unsigned int i) const; // x = H s (primary image)
    Eigen::Vector3d         velocity(unsigned int i) const { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }
    Eigen::Vector3d         angular_velocity(unsigned int i) const { return {w[3 * i], w[3 * i + 1], w[3 * i + 2]}; }
    Eigen::Vector3d         force(unsigned int i) const { return {f[3 * i], f[3 * i + 1], f[3 * i + 2]}; }
    Eigen::Vector3d         torque(unsigned int i) const { return {tq[3 * i], tq[3 * i + 1], tq[3 * i + 2]}; }
    const ContactParameters &contact_parameters() const { return contact; }

    /** One contact of the current configuration (for independent checks). */
    struct ContactRecord
    {
      unsigned int    i, j;
      Eigen::Vector3d branch;     // from the centre of i to the centre of the image of j
      Eigen::Vector3d force_on_j; // total contact force exerted by i on j
      double          overlap;
    };
    std::vector<ContactRecord> contacts() const;

    /** Evaluate the contact forces of the current configuration now (step() does this itself). */
    void evaluate_forces() { compute_forces(); }
    /** Rebuild the neighbour list now (also done automatically when the skin is used up). */
    void rebuild_neighbour_list();

  private:
    friend struct UnitCellHdf5; // HDF5 save/restore (hdf5_io.cc) reads and writes the members
    void compute_forces();
    bool neighbour_list_outdated() const;
    void update_shift_table();

    PeriodicCell      cell;
    Eigen::Matrix3d   L = Eigen::Matrix3d::Zero();
    ContactParameters contact;
    BodyDamping       damping;
    double            dt = 1e-7, t = 0.0, density = 2650.0, skin_fraction = 0.2;
    unsigned long     steps = 0, rebuilds = 0;
    unsigned int      n_threads = 1;

    // grains
    std::vector<double> s;   // fractional coordinates (unwrapped between rebuilds)
    std::vector<double> v;   // fluctuating velocity, m/s
    std::vector<double> w;   // angular velocity, rad/s
    std::vector<double> f;   // force, N
    std::vector<double> tq;  // torque, N m
    std::vector<double> rot; // accumulated rotation ∫ω dt, rad
    std::vector<double> r, m, inv_m, inv_I;
    double              r_max = 0.0;

    // Verlet list (half, i < j) built with a cell-list grid; entries carry the history.
    std::vector<std::uint32_t> nl_start; // N+1
    std::vector<std::uint32_t> nl_j;
    std::vector<std::uint8_t>  nl_image;  // index into shift table (27 images)
    std::vector<double>        nl_ft;     // tangential spring force on j, 3 per entry
    std::vector<double>        nl_fc;     // total contact force on j at the last evaluation, 3 per entry
    std::vector<std::uint8_t>  nl_touch;  // 1 when in contact at the last force evaluation
    std::vector<double>        s_build;   // s at the last rebuild
    Eigen::Matrix3d            H_build = Eigen::Matrix3d::Identity();
    double                     cutoff_skin = 0.0;
    Eigen::Vector3d            shift[27];

    // results of the last force evaluation
    Eigen::Matrix3d contact_stress = Eigen::Matrix3d::Zero();
    double          sum_contact_force2 = 0.0;
    unsigned long   n_touch = 0;
    bool                forces_valid = false;
    std::vector<double> x;             // Cartesian positions H s of the last force evaluation
    std::vector<double> thread_buffer; // per-thread force/torque accumulators (threads > 1)
  };
} // namespace fracas::dem
