#pragma once
// The stress update of the orthotropic damage model at one material point (seed Ch. 4,
// §4.2.1, Box 4.1) with the unified regularization of §4.3 (eqs. 4.33-4.38, 4.45, 4.53).
// Plain C++/Eigen, three-dimensional in Mandel notation; 2D problems embed their strain
// (plane strain: eps_33 = 0; plane stress: see PlaneMode) and the plugin
// (orthotropic_damage.h) reduces the result.
//
// State of one point (flat, StateIndex): the damage-surface radii ^d k'_# along the three
// material axes (eq. 4.30; the point's own effective strain history, never shrinking), the
// split of each radius (eqs. 4.34-4.38: regularized strain x_# and the point's own softening
// strain k_s#, the field a nonlocal operator averages), the staggered-nonlocal hook (self weight
// and neighbours' share, see below), the damage variables w_I..III of the current DCS, stress,
// strain and work for the energy bookkeeping, and the failure fraction for erosion.
//
// Where the regularization acts. The damage w_# of each principal direction q is obtained by
// the split of eqs. 4.34-4.38 along q itself: own strain on the surface (eq. 4.32), onset and
// failure strains along q (eq. 4.26), operator a k_s + c_q with c_q = sum_i q_i^2 c_i. So the
// rescaled energy per crack area (eq. 4.47) is exact along every direction, not only along the
// material axes. The per-axis split of the radii is kept for the nonlocal field (state
// softening + #) that neighbours read.
//
// Staggered nonlocal hook (eq. 4.45, seed_notes item 5). With Regularization::staggered_nonlocal
// the point reads two things from its *committed* state, which a mesh-level operator writes
// before the step (the model never computes them):
//   committed[nonlocal_self_weight]      = alpha*_II         (normalized weight of the point itself)
//   committed[nonlocal_neighbour_share+#] = sum_{J != I} alpha*_IJ  committed_J[softening + #]
// so that the regularized softening strain is <k_s#> = alpha*_II k_s#(current) + share_#, solved
// consistently with the point's own current k_s# (effective_softening_strain.h). The defaults
// (1, 0) are the local model; the values are copied into the updated state unchanged. The share
// acts only along axes whose own radius has passed the onset (gate: effective_softening_strain.h).
// The softening strains a neighbour contributes are state[softening + #] (0 before its onset).
// Optional over-nonlocal mixture (OrthotropicDamageParameters::over_nonlocal_factor m, not in the
// seed): ]k_s[ = (1 - m) k_s + m <k_s>, i.e. a = 1 - m + m alpha*_II, c = m share; m = 1 is the
// seed's operator above.
#include <fracas/material/damage_law.h>
#include <fracas/material/orthotropic_elasticity.h>
#include <fracas/material/rescaling.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  namespace damage
  {
    enum class Regularization
    {
      none,
      rescaling,
      staggered_nonlocal,
      /** Not in the seed (issue 5, session 24): the integral-type nonlocal damage of
          Pijaudier-Cabot & Bazant (1987) in the seed's staggered form. The damage (Box 4.1 steps
          1-7: effective strain, principal directions, surface, damage variables) is driven by the
          nonlocal strain <eps>_I = alpha*_II eps_I(current) + sum_{J != I} alpha*_IJ _n eps_J
          (eqs. 4.41-4.45 applied to the strain tensor, the neighbours' strains from the last
          converged step), with the local law (no softening-strain split); the stress is the
          damaged stiffness times the point's own strain. The point's own value enters the
          average for every point, loading or not, so the damage-driving field is smooth on the
          scale R whatever the element size (the seed's operator averages only the softening
          strain, and its dissipation falls once R / h is large, results/four_point_bending.md).
          The law is the local law on the scale R: its fracture energy per unit area is the
          law's energy density times a width set by R, not by h_ref. */
      staggered_nonlocal_strain
    };

    enum class EffectiveStrainMode
    {
      /** eq. 4.17: kappa'_ij = D'_ij eps'_ij, tension or compression weight by the sign of eps'_ii. */
      weighted_components,
      /** kappa' = sum_a d(lambda_a) lambda_a n_a (x) n_a over the principal strains of eps' (in 2D
          the in-plane ones), d = tension weight D'_11 for lambda >= 0, else compression D'_11. */
      principal_strains,
      /** Rankine-type drive (not in the seed; issue 4, session 14): kappa' = sum_a d(s_a) (s_a / E'_1)
          n_a (x) n_a over the principal values s_a of the undamaged (effective) stress L' eps'
          (in 2D the in-plane ones; plane stress with sigma'_33 = 0), d as for principal_strains.
          In uniaxial stress it equals principal_strains; in a mode-II crack-tip field it peaks
          near the maximum-hoop-stress direction (70 deg) where the principal strain peaks at
          15 deg. */
      principal_stresses
    };

    enum class PlaneMode
    {
      three_d,
      plane_strain,
      /** sigma_33 = 0 by static condensation of the damaged stiffness; eps_33 does not enter the
          effective strain (it is not a kinematic unknown of the 2D problem). */
      plane_stress
    };

    struct OrthotropicDamageParameters
    {
      double          density = 1.;
      Eigen::Vector3d young{1., 1., 1.};           ///< E1, E2, E3 (Pa)
      Eigen::Vector3d poisson{0., 0., 0.};         ///< nu12, nu13, nu23
      Eigen::Vector3d shear{0.5, 0.5, 0.5};        ///< G23, G13, G12 (Pa)
      Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< columns: MCS axes e'_i in the GCS
      EffectiveStrainMode effective_strain = EffectiveStrainMode::weighted_components;
      Eigen::Vector3d tension_weights{1., 1., 1.};     ///< D'_11, D'_22, D'_33 for eps'_ii >= 0
      Eigen::Vector3d compression_weights{1., 1., 1.}; ///< D'_11, D'_22, D'_33 for eps'_ii < 0
      Eigen::Vector3d shear_weights{1., 1., 1.};       ///< D'_23, D'_13, D'_12
      Eigen::Vector3d onset{1e-4, 1e-4, 1e-4};         ///< ^0 k'_#, eq. 4.23
      Eigen::Vector3d failure{1e-3, 1e-3, 1e-3};       ///< ^1 k'_#, eq. 4.24
      std::shared_ptr<const DamageLaw> law = std::make_shared<BilinearDamageLaw>();
      bool             isotropic          = false; ///< Remarks 1, 2 (axis-1 onset and failure)
      Regularization   regularization     = Regularization::none;
      double           reference_element_size = 1.; ///< h_ref (m), eq. 4.52
      double           erosion_threshold  = 0.95;
      /** false: damaged secant stiffness; true: consistent tangent by central differences of
          the whole update (Box 4.1) from the committed state. */
      bool             numerical_tangent  = false;
      /** Fraction of the undamaged stiffness a fully damaged direction keeps (issue 5): the damage
          variables are capped at 1 - residual_stiffness, so that an implicit tangent stays
          regular. 0 (the default) is the model of the seed. */
      double           residual_stiffness = 0.;
      /** Over-nonlocal factor m of the staggered nonlocal operator (issue 5; Vermeer &
          Brinkgreve 1994, Jirasek & Rolshoven 2003; a deviation from the seed, whose operator
          is m = 1): the regularized softening strain is
            ]k_s[ = (1 - m) k_s + m <k_s> = (1 - m + m alpha*_II) k_s + m share,
          i.e. a = 1 - m + m alpha*_II and c = m share in the affine operator a k_s + c
          (effective_softening_strain.h). m = 1 (the default) is the seed's operator, evaluated
          by the same expressions as before; m > 1 makes a <= 0 possible (a small self weight),
          where a regularized softening strain below zero is taken as zero (the point stays at
          the peak of the law). Used only with Regularization::staggered_nonlocal. */
      double           over_nonlocal_factor = 1.;
      /** Cap on the softening strain a point passes on to its neighbours (issue 5, session 6; not
          in the seed): with it, state[softening + #] (the field the staggered nonlocal operator
          averages) is min(k_s#, ^1k'_#), the failure strain of the axis, while the point's own
          update uses its uncapped k_s. A failed point is stress free, and its further straining
          (an opening, or a spurious mode of a cell without stiffness) then no longer enters the
          average of its neighbours. false (the default): the seed's field. Only with
          Regularization::staggered_nonlocal. */
      bool             cap_averaged_softening = false;
      /** How the damage surface grows (Box 4.1 step 5): seed, eq. 4.30, every radius scaled by
          1 + s |Q'_#*| (the default); minimal_volume (issue 5, session 7;
          expand_surface_minimal_volume); overflow_weighted (session 8; its smooth variant,
          expand_surface_overflow_weighted). Eq. 4.30 stretches an axis without bound when a trial
          vector nearly along it overflows a short axis (the factor needed on the short axis is
          reached only for s ~ 1 / |Q'_short|, which multiplies the long axis by that much, step
          after step); the other two are not in the seed. */
      enum class SurfaceExpansion
      {
        seed,
        minimal_volume,
        overflow_weighted
      };
      SurfaceExpansion surface_expansion = SurfaceExpansion::seed;
      /** IMPL-EX (Oliver, Huespe & Cante 2008; issue 5): the stress of a step uses damage
          variables extrapolated linearly in the pseudo time from the last two committed steps,
          w~ = w_n + (dt_{n+1} / dt_n) (w_n - w_{n-1}), never below w_n, capped like w, in the
          DCS of the last committed surface expansion. (w~ is not forced to be monotone from step
          to step: after a burst of damage it can fall below the last step's w~, a small healing
          whose energy error vanishes with the step size. Forcing it monotone was tried and
          rejected: it ratchets every overshoot into permanent extra damage, and the four-point
          bending beams on the finer meshes then broke through at a fraction of the load.) The stress is then linear in the strain and the secant
          stiffness at w~ is its exact tangent; the implicit update of Box 4.1 is still done and
          is what the state keeps (committed after convergence). Needs the step size
          (MaterialInputs::time_step) and 7 more state variables (implex_*). false (the
          default): the implicit model, state size n_state. */
      bool             implex             = false;
    };

    class OrthotropicDamageModel
    {
    public:
      enum StateIndex : unsigned int
      {
        radius                 = 0,  // 3
        regularized            = 3,  // 3
        softening              = 6,  // 3
        nonlocal_self_weight   = 9,  // 1
        nonlocal_neighbour_share = 10, // 3
        damage_variable        = 13, // 3
        stress                 = 16, // 6 (Mandel, GCS)
        strain                 = 22, // 6 (Mandel, GCS)
        work                   = 28, // 1: int sigma : d eps (trapezoidal)
        failed_fraction        = 29, // 1: max over history and directions of x_q / k1_q
        dcs_rotation           = 30, // 3: DCS of the last surface expansion (rotation vector, MCS)
        n_state                = 33,
        // IMPL-EX only (parameters().implex): appended, so that the implicit model keeps 33.
        implex_previous_damage = 33, // 3: w of the step before the committed one
        implex_previous_step   = 36, // 1: the committed step's size dt_n
        implex_stress_damage   = 37, // 3: the extrapolated w~ the stress of the step used (output)
        n_state_implex         = 40
        // Regularization::staggered_nonlocal_strain only: the neighbours' share of the strain,
        // 6 Mandel components (GCS; in 2D the first 3 hold components 0, 1, 5), appended after
        // the implicit (33) or IMPL-EX (40) state: strain_share_index().
      };
      /** The Mandel components (11, 22, sqrt 2 * 12) a 2D problem has: the plane-stress
          condensation keeps them, and staggered_nonlocal_strain averages them (the plugin's
          request and the update read the shares in this order). */
      static constexpr std::array<unsigned int, 3> in_plane_components{0, 1, 5};
      /** Where the strain shares of staggered_nonlocal_strain start (33, or 40 with IMPL-EX). */
      static unsigned int strain_share_index(const OrthotropicDamageParameters &p)
      {
        return p.implex ? n_state_implex : n_state;
      }
      /** The state size a model of these parameters has. */
      static unsigned int state_size(const OrthotropicDamageParameters &p)
      {
        return strain_share_index(p) + (p.regularization == Regularization::staggered_nonlocal_strain ? 6 : 0);
      }
      static std::vector<std::string> state_names();
      /** The state size of this model: n_state, or n_state_implex with IMPL-EX, and 6 more with
          staggered_nonlocal_strain. */
      unsigned int state_size() const { return state_size(prm); }
      /** state_names() for this model (the IMPL-EX variables appended when on). */
      std::vector<std::string> state_names_of_model() const;

      struct Result
      {
        Vector6 stress;    ///< Mandel, GCS
        Matrix6 stiffness; ///< damaged secant stiffness in the GCS (plane stress: condensed)
        double  stored_energy     = 0.; ///< 1/2 sigma : eps
        double  dissipated_energy = 0.; ///< work - stored
      };

      OrthotropicDamageModel(const OrthotropicDamageParameters &p, PlaneMode plane);

      const OrthotropicDamageParameters &parameters() const { return prm; }

      void initialize_state(double *state) const;

      /** Box 4.1 for the strain eps (GCS) from the committed state; writes the updated state. */
      Result update(const Eigen::Matrix3d &eps, const double *committed, double *state,
                    double element_size, double time_step = 0.) const;

      /** d sigma / d eps (Mandel, GCS) by central differences of update() from the committed
          state: the consistent tangent of the algorithm. 13 updates in 3D, 7 in 2D. */
      Matrix6 numerical_tangent(const Eigen::Matrix3d &eps, const double *committed,
                                double element_size, double time_step = 0.) const;

      /** Undamaged stiffness in the GCS (plane stress: condensed). */
      Matrix6 elastic_stiffness() const;

      /** The regularized effective strain along some principal direction has reached (at any
          time) threshold x the failure strain along it (eq. 4.26): state[failed_fraction]. */
      bool point_failed(const double *state) const;

      /** Largest element size (exclusive) the rescaled laws admit (infinite without rescaling). */
      double largest_admissible_element_size() const;

      /** Effective strain kappa' in the MCS from eps' in the MCS (eq. 4.17, or principal mode). */
      Eigen::Matrix3d effective_strain(const Eigen::Matrix3d &eps_mcs) const;

      /** Principal directions (columns, MCS) and values of a symmetric tensor; in 2D the
          out-of-plane axis stays e'_3. */
      void principal(const Eigen::Matrix3d &k, Eigen::Matrix3d &Q, Eigen::Vector3d &values) const;

      /** Radius of the ellipsoid with semi-axes r along unit direction q (MCS), eqs. 4.26, 4.32. */
      static double surface_radius(const Eigen::Vector3d &r, const Eigen::Vector3d &q);

      /** Expand radii r so that the trial vector k q lies on the surface (eqs. 4.27-4.31).
          Returns the scaling factor s* (0 if inside). */
      static double expand_surface(Eigen::Vector3d &r, double k, const Eigen::Vector3d &q);

      /** The smallest-volume expansion with the axes kept (§4.2.1: "expand the current damage
          surface as little as possible"): minimize sum_# log r_# subject to the trial vector
          x = k q on the surface and no radius shrinking. Its solution is r_# = max(r_#, |x_#| /
          sqrt(mu)), mu from sum_# min(x_#^2 / r_#^2, mu) = 1 (water filling). A trial vector
          along an axis gives eq. 4.30's result; a slightly misaligned one grows each radius in
          proportion to its own component. Returns the largest relative growth (0 if inside). */
      static double expand_surface_minimal_volume(Eigen::Vector3d &r, double k, const Eigen::Vector3d &q);

      /** A smooth expansion of nearly least volume: eq. 4.30's form r_# := (1 + s w_#) r_# with
          the weights w_# = t_# / sum_j t_j, t_# = x_#^2 / r_#^2 (x = k q), instead of |Q'_#|, s
          from sum_# t_# / (1 + s w_#)^2 = 1. An axis grows with its share of the overflow, not
          with the direction cosine of the trial vector, so a slightly misaligned opening does
          not stretch the long axis (eq. 4.30's runaway); for a small overflow dominated by one
          axis it tends to the minimal-volume expansion. Unlike that one (whose active set
          switches), the radii are smooth in the trial vector outside the surface, which is what
          an implicit Newton iteration with a consistent tangent needs. Returns s (0 if
          inside). */
      static double expand_surface_overflow_weighted(Eigen::Vector3d &r, double k, const Eigen::Vector3d &q);

    private:
      Matrix6 reduce(const Matrix6 &C) const;
      /** Damaged stiffness (GCS; plane stress: condensed) of damage w in the DCS Qd (MCS). */
      Matrix6 damaged_stiffness(const Eigen::Vector3d &w, const Eigen::Matrix3d &Qd) const;

      OrthotropicDamageParameters prm;
      PlaneMode                   plane;
      Matrix6                     L_mcs, L_gcs, L_reduced;
      RescalingOperator           rescaler;
      double                      h_max;
    };
  } // namespace damage
} // namespace fracas
