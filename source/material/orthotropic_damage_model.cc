// Stress update of the orthotropic damage model, seed Box 4.1, with the unified regularization
// of seed §4.3 (see orthotropic_damage_model.h and effective_softening_strain.h).
#include <fracas/material/effective_softening_strain.h>
#include <fracas/material/orthotropic_damage_model.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fracas/core/input_error.h>

namespace fracas
{
  namespace damage
  {
    std::vector<std::string> OrthotropicDamageModel::state_names()
    {
      std::vector<std::string> n;
      for (const char *s : {"damage surface radius 1", "damage surface radius 2", "damage surface radius 3",
                            "regularized effective strain 1", "regularized effective strain 2",
                            "regularized effective strain 3", "softening strain 1", "softening strain 2",
                            "softening strain 3", "nonlocal self weight", "nonlocal neighbour share 1",
                            "nonlocal neighbour share 2", "nonlocal neighbour share 3", "damage I",
                            "damage II", "damage III"})
        n.emplace_back(s);
      for (unsigned int k = 0; k < 6; ++k)
        n.push_back("stress mandel " + std::to_string(k));
      for (unsigned int k = 0; k < 6; ++k)
        n.push_back("strain mandel " + std::to_string(k));
      n.emplace_back("work density");
      n.emplace_back("failure fraction");
      for (unsigned int k = 0; k < 3; ++k)
        n.push_back("dcs rotation " + std::to_string(k));
      return n;
    }

    std::vector<std::string> OrthotropicDamageModel::state_names_of_model() const
    {
      std::vector<std::string> n = state_names();
      if (prm.implex)
        for (const char *s : {"implex previous damage I", "implex previous damage II",
                              "implex previous damage III", "implex previous step",
                              "implex stress damage I", "implex stress damage II",
                              "implex stress damage III"})
          n.emplace_back(s);
      if (prm.regularization == Regularization::staggered_nonlocal_strain)
        for (unsigned int k = 0; k < 6; ++k)
          n.push_back("nonlocal strain share " + std::to_string(k));
      return n;
    }

    OrthotropicDamageModel::OrthotropicDamageModel(const OrthotropicDamageParameters &p,
                                                   const PlaneMode                    plane_mode)
      : prm(p)
      , plane(plane_mode)
      , L_mcs(orthotropic_stiffness_mandel(p.young, p.poisson, p.shear))
      , rescaler(p.regularization == Regularization::rescaling ? p.reference_element_size : 1.)
    {
      const Eigen::Matrix3d QtQ = prm.axes.transpose() * prm.axes;
      if (!QtQ.isApprox(Eigen::Matrix3d::Identity(), 1e-12))
        throw std::invalid_argument("material axes are not orthonormal");
      // eq. 4.11: the stiffness in the GCS from the MCS, L = T^T L' T with T the MCS change of basis.
      const Matrix6 T = mandel_change_of_basis(prm.axes);
      L_gcs           = T.transpose() * L_mcs * T;
      L_reduced       = reduce(L_gcs);
      h_max           = std::numeric_limits<double>::infinity();
      // The ratio k1/k0 along a direction (eq. 4.26) is a linear-fractional function of the
      // squared direction cosines, so its minimum (the first to snap back) is on a material axis;
      // in 2D the out-of-plane axis never softens.
      if (prm.regularization == Regularization::rescaling)
        for (unsigned int i = 0; i < (prm.isotropic ? 1u : plane == PlaneMode::three_d ? 3u : 2u); ++i)
          h_max = std::min(h_max, rescaler.largest_admissible_element_size(*prm.law, prm.onset[i],
                                                                           prm.failure[i]));
    }

    void OrthotropicDamageModel::initialize_state(double *s) const
    {
      std::fill(s, s + state_size(), 0.);
      for (unsigned int i = 0; i < 3; ++i)
        {
          const double r0      = prm.isotropic ? prm.onset[0] : prm.onset[i];
          s[radius + i]        = r0; // the damage surface starts at the onset surface (§4.2.1)
          s[regularized + i]   = r0;
        }
      s[nonlocal_self_weight] = 1.;
    }

    Matrix6 OrthotropicDamageModel::reduce(const Matrix6 &C) const
    {
      if (plane != PlaneMode::plane_stress)
        return C;
      // sigma_33 = 0: condense the 33 row and column; 13 and 23 decouple from the in-plane
      // components because the MCS and the DCS share e_3 in 2D.
      Matrix6 R = Matrix6::Zero();
      for (const unsigned int a : in_plane_components)
        for (const unsigned int b : in_plane_components)
          R(a, b) = C(2, 2) > 0. ? C(a, b) - C(a, 2) * C(2, b) / C(2, 2) : C(a, b);
      return R;
    }

    Matrix6 OrthotropicDamageModel::elastic_stiffness() const { return L_reduced; }

    Matrix6 OrthotropicDamageModel::damaged_stiffness(const Eigen::Vector3d &w,
                                                      const Eigen::Matrix3d &Qd) const
    {
      if (w[0] == 0. && w[1] == 0. && w[2] == 0.)
        return L_reduced; // undamaged: no change of basis needed
      if (prm.isotropic)
        return reduce((1. - w[0]) * L_gcs); // Remark 1: (1 - w) L
      // eq. 4.13 (seed_notes item 1): Chow-Wang damage effect tensor in the DCS.
      Vector6 Wd;
      const Eigen::Vector3d m = (Eigen::Vector3d::Ones() - w).cwiseMax(0.);
      Wd << std::sqrt(m[0]), std::sqrt(m[1]), std::sqrt(m[2]), std::sqrt(std::sqrt(m[1] * m[2])),
        std::sqrt(std::sqrt(m[2] * m[0])), std::sqrt(std::sqrt(m[0] * m[1]));
      // eq. 4.16 in the DCS, rotated back to the GCS (eq. 4.11): P maps GCS components to
      // DCS components, the DCS axes being Q' Q~ in the GCS.
      const Matrix6 P  = mandel_change_of_basis(prm.axes * Qd);
      const Matrix6 Ld = P * L_gcs * P.transpose();
      return reduce(P.transpose() * (Wd.asDiagonal() * Ld * Wd.asDiagonal()) * P);
    }

    bool OrthotropicDamageModel::point_failed(const double *s) const
    {
      return s[failed_fraction] >= prm.erosion_threshold;
    }

    double OrthotropicDamageModel::largest_admissible_element_size() const { return h_max; }

    Matrix6 OrthotropicDamageModel::numerical_tangent(const Eigen::Matrix3d &eps,
                                                      const double          *committed,
                                                      const double           element_size,
                                                      const double           time_step) const
    {
      std::vector<double> scratch(state_size());
      const Vector6       e0 = to_mandel(eps);
      const double delta = 1e-7 * std::max(e0.norm(), prm.onset.minCoeff());
      Matrix6      T     = Matrix6::Zero();
      for (int k = 0; k < 6; ++k)
        {
          if (plane != PlaneMode::three_d && k != 0 && k != 1 && k != 5)
            continue; // only in-plane strain components exist in 2D
          Vector6 ep = e0, em = e0;
          ep[k] += delta;
          em[k] -= delta;
          const Vector6 sp =
            update(from_mandel(ep), committed, scratch.data(), element_size, time_step).stress;
          const Vector6 sm =
            update(from_mandel(em), committed, scratch.data(), element_size, time_step).stress;
          T.col(k)         = (sp - sm) / (2. * delta);
        }
      return T;
    }

    Eigen::Matrix3d OrthotropicDamageModel::effective_strain(const Eigen::Matrix3d &e) const
    {
      Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
      if (prm.effective_strain == EffectiveStrainMode::weighted_components)
        {
          // eq. 4.17, diagonal weights; tension/compression weights for the normal components.
          for (int i = 0; i < 3; ++i)
            k(i, i) = (e(i, i) >= 0. ? prm.tension_weights[i] : prm.compression_weights[i]) * e(i, i);
          k(1, 2) = k(2, 1) = prm.shear_weights[0] * e(1, 2);
          k(0, 2) = k(2, 0) = prm.shear_weights[1] * e(0, 2);
          k(0, 1) = k(1, 0) = prm.shear_weights[2] * e(0, 1);
        }
      else
        {
          Eigen::Matrix3d Q;
          Eigen::Vector3d l;
          if (prm.effective_strain == EffectiveStrainMode::principal_stresses)
            {
              // Effective (undamaged) stress in the MCS, scaled by 1 / E'_1 to a strain measure.
              Eigen::Matrix3d e_full = e;
              if (plane == PlaneMode::plane_stress)
                {
                  // eps'_33 from sigma'_33 = 0 (the in-plane material axes do not couple the
                  // out-of-plane normal stress to the shear strains in the MCS).
                  const Vector6 v = to_mandel(e);
                  e_full(2, 2)    = -(L_mcs(2, 0) * v[0] + L_mcs(2, 1) * v[1] +
                                   L_mcs(2, 5) * v[5]) / L_mcs(2, 2);
                }
              Eigen::Matrix3d sig = from_mandel(L_mcs * to_mandel(e_full)) / prm.young[0];
              if (plane != PlaneMode::three_d)
                sig(2, 2) = 0.; // only the in-plane principal values drive the damage in 2D
              principal(sig, Q, l);
            }
          else
            principal(e, Q, l);
          for (int a = 0; a < 3; ++a)
            {
              const double d = l[a] >= 0. ? prm.tension_weights[0] : prm.compression_weights[0];
              k += d * l[a] * Q.col(a) * Q.col(a).transpose();
            }
        }
      return k;
    }

    void OrthotropicDamageModel::principal(const Eigen::Matrix3d &k, Eigen::Matrix3d &Q,
                                           Eigen::Vector3d &values) const
    {
      if (plane != PlaneMode::three_d)
        {
          // In-plane eigenproblem in closed form; e'_3 stays a principal axis.
          const double t = 0.5 * std::atan2(2. * k(0, 1), k(0, 0) - k(1, 1));
          const double c = std::cos(t), s = std::sin(t);
          Q << c, -s, 0., s, c, 0., 0., 0., 1.;
          values[0] = c * c * k(0, 0) + 2. * c * s * k(0, 1) + s * s * k(1, 1);
          values[1] = s * s * k(0, 0) - 2. * c * s * k(0, 1) + c * c * k(1, 1);
          values[2] = k(2, 2);
          return;
        }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(k);
      Q      = es.eigenvectors();
      values = es.eigenvalues();
    }

    double OrthotropicDamageModel::surface_radius(const Eigen::Vector3d &r, const Eigen::Vector3d &q)
    {
      double sum = 0.;
      for (int i = 0; i < 3; ++i)
        sum += q[i] * q[i] / (r[i] * r[i]);
      return 1. / std::sqrt(sum);
    }

    namespace
    {
      /** Root s >= 0 of f(s) = sum_# x2_# / (r_# (1 + s w_#))^2 - 1 (eq. 4.31 and its
          overflow-weighted variant) by Newton's method from s = 0 (f(0) > 0): f is convex and
          decreasing for s >= 0, so the iterates increase monotonically to the root. */
      double scaling_root(const Eigen::Vector3d &x2, const Eigen::Vector3d &r, const Eigen::Vector3d &w)
      {
        double s = 0.;
        for (int it = 0; it < 100; ++it)
          {
            double fs = -1., df = 0.;
            for (int i = 0; i < 3; ++i)
              {
                const double g = 1. + s * w[i];
                fs += x2[i] / (r[i] * r[i] * g * g);
                df -= 2. * x2[i] * w[i] / (r[i] * r[i] * g * g * g);
              }
            const double ds = -fs / df;
            s += ds;
            if (std::abs(ds) <= 1e-15 * (1. + s))
              break;
          }
        return s;
      }
    } // namespace

    double OrthotropicDamageModel::expand_surface(Eigen::Vector3d &r, const double k,
                                                  const Eigen::Vector3d &q)
    {
      // eq. 4.27 / 4.29: is the trial vector k q outside the current surface?
      Eigen::Vector3d x2, aq;
      double          f = -1.;
      for (int i = 0; i < 3; ++i)
        {
          x2[i] = k * k * q[i] * q[i];
          aq[i] = std::abs(q[i]);
          f += x2[i] / (r[i] * r[i]);
        }
      if (!(f > 0.))
        return 0.;
      // eq. 4.31 by Newton's method from s = 0.
      const double s = scaling_root(x2, r, aq);
      // eq. 4.30: ^d k'_# := (1 + s* |Q'_#*|) ^d k'_#; the surface never shrinks.
      for (int i = 0; i < 3; ++i)
        r[i] *= std::max(1., 1. + s * aq[i]);
      return s;
    }

    double OrthotropicDamageModel::expand_surface_minimal_volume(Eigen::Vector3d &r, const double k,
                                                                 const Eigen::Vector3d &q)
    {
      // t_# = x_#^2 / r_#^2; inside (or on) the surface: nothing to do.
      std::array<double, 3> t;
      double                sum = 0.;
      for (int i = 0; i < 3; ++i)
        {
          t[i] = k * k * q[i] * q[i] / (r[i] * r[i]);
          sum += t[i];
        }
      if (!(sum > 1.))
        return 0.;
      // Water filling: the axes with the largest t are lowered to a common level mu, sum_#
      // min(t_#, mu) = 1; with the others at their t (untouched radii).
      std::array<double, 3> d = t;
      std::sort(d.begin(), d.end()); // ascending
      double below = 0., mu = 1.;
      for (int n = 0; n < 3; ++n)
        {
          const double level = (1. - below) / double(3 - n); // the 3 - n largest at a common level
          if (level <= d[n])
            {
              mu = level;
              break;
            }
          below += d[n];
        }
      double growth = 0.;
      for (int i = 0; i < 3; ++i)
        if (t[i] > mu)
          {
            const double ri = std::abs(k * q[i]) / std::sqrt(mu);
            growth          = std::max(growth, ri / r[i] - 1.);
            r[i]            = std::max(r[i], ri);
          }
      return growth;
    }

    double OrthotropicDamageModel::expand_surface_overflow_weighted(Eigen::Vector3d &r, const double k,
                                                                    const Eigen::Vector3d &q)
    {
      Eigen::Vector3d t;
      for (int i = 0; i < 3; ++i)
        t[i] = k * k * q[i] * q[i] / (r[i] * r[i]);
      const double sum = t.sum();
      if (!(sum > 1.))
        return 0.;
      const Eigen::Vector3d w = t / sum;
      // f(s) = sum_# t_# / (1 + s w_#)^2 - 1, the root as for eq. 4.31 (radii 1: the same
      // arithmetic as t_# / (1 + s w_#)^2).
      const double s = scaling_root(t, Eigen::Vector3d::Ones(), w);
      for (int i = 0; i < 3; ++i)
        r[i] *= 1. + s * w[i];
      return s;
    }

    OrthotropicDamageModel::Result OrthotropicDamageModel::update(const Eigen::Matrix3d &eps,
                                                                  const double          *committed,
                                                                  double                *state,
                                                                  const double element_size,
                                                                  const double time_step) const
    {
      std::copy(committed, committed + state_size(), state);

      // staggered_nonlocal_strain: Box 4.1 is driven by the nonlocal strain alpha*_II eps +
      // share (the neighbours' converged strains); the stress below uses the point's own eps.
      const bool      nonlocal_strain = prm.regularization == Regularization::staggered_nonlocal_strain;
      Eigen::Matrix3d eps_nonlocal;
      if (nonlocal_strain)
        {
          const double       alpha = committed[nonlocal_self_weight];
          const unsigned int s0    = strain_share_index(prm);
          Vector6            e     = to_mandel(eps);
          if (plane == PlaneMode::three_d)
            for (unsigned int k = 0; k < 6; ++k)
              e[k] = alpha * e[k] + committed[s0 + k];
          else
            {
              for (unsigned int k = 0; k < 3; ++k)
                e[in_plane_components[k]] = alpha * e[in_plane_components[k]] + committed[s0 + k];
              e[2] = 0.; // eps_33 is not a 2D unknown (plane stress) or zero (plane strain)
            }
          eps_nonlocal = from_mandel(e);
        }
      const Eigen::Matrix3d &eps_drive = nonlocal_strain ? eps_nonlocal : eps;
      // The local law: no regularization, or the nonlocal strain (its law is the local one).
      const bool local_law = prm.regularization == Regularization::none || nonlocal_strain;

      // Box 4.1 step 1: strain in the MCS, eps'_ij = Q'_ki Q'_lj eps_kl.
      const Eigen::Matrix3d eps_m = prm.axes.transpose() * eps_drive * prm.axes;
      // Step 2: effective strain (eq. 4.17).
      const Eigen::Matrix3d kap = effective_strain(eps_m);
      // Step 3: principal directions (DCS, eq. 4.18) and trial principal effective strains.
      Eigen::Matrix3d Qt;
      Eigen::Vector3d k_tr;
      principal(kap, Qt, k_tr);

      // Steps 4-6: damage surface (eqs. 4.27-4.31), or the sphere of Remark 2.
      Eigen::Vector3d rho(committed[radius], committed[radius + 1], committed[radius + 2]);
      bool            expanded = false;
      if (prm.isotropic)
        rho.setConstant(std::max(rho[0], k_tr.cwiseAbs().maxCoeff()));
      else
        for (int s = 0; s < 3; ++s)
          {
            const double grown =
              prm.surface_expansion == OrthotropicDamageParameters::SurfaceExpansion::overflow_weighted ?
                expand_surface_overflow_weighted(rho, k_tr[s], Qt.col(s)) :
              prm.surface_expansion == OrthotropicDamageParameters::SurfaceExpansion::minimal_volume ?
                expand_surface_minimal_volume(rho, k_tr[s], Qt.col(s)) :
                expand_surface(rho, k_tr[s], Qt.col(s));
            expanded = grown > 0. || expanded;
          }

      // The damage coordinate system (DCS) in which W acts: the principal directions of the trial
      // effective strain while the surface expands (Box 4.1); on elastic steps (unloading,
      // reloading inside the surface, compression with zero weights) the DCS of the last
      // expansion. Following the trial directions on elastic steps would rotate the damage
      // tensor without dissipation: when the normal components of a cracked point go into
      // compression (weight 0), the principal directions of k' are set by the shear term alone
      // (45 deg) or are undefined (k' = 0), the crack "heals" along its normal and the cyclic
      // closing/opening creates energy (the negative dissipation of the crack-band bar with
      // 'none' on 80 and 160 elements, results/crack_band.md).
      Eigen::Matrix3d Qd = Qt;
      if (!prm.isotropic)
        {
          if (expanded)
            {
              Eigen::Matrix3d R = Qt;
              if (R.determinant() < 0.)
                R.col(2) = -R.col(2); // an eigenvector's sign is free: make it a rotation
              const Eigen::AngleAxisd aa(R);
              const Eigen::Vector3d   v = aa.angle() * aa.axis();
              for (int k = 0; k < 3; ++k)
                state[dcs_rotation + k] = v[k];
            }
          else
            {
              const Eigen::Vector3d v(committed[dcs_rotation], committed[dcs_rotation + 1],
                                      committed[dcs_rotation + 2]);
              const double angle = v.norm();
              Qd = angle > 0. ? Eigen::AngleAxisd(angle, v / angle).toRotationMatrix() :
                                Eigen::Matrix3d::Identity();
            }
        }

      // The regularization operator ]k_s[ = a k_s + c (eqs. 4.38, 4.45, 4.53).
      double          a = 1.;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      if (prm.regularization == Regularization::rescaling)
        {
          if (!(element_size > 0.) || !std::isfinite(element_size))
            throw std::invalid_argument("orthotropic damage with rescaling needs a positive element size");
          if (!(element_size < h_max))
            {
              std::ostringstream m;
              m << "an element of size h_e = " << element_size
                << " m is too large for the rescaled damage law: it would snap back. The largest "
                   "admissible element size is "
                << h_max << " m (h_ref (1 + E/|E_t|max), seed eq. 4.53); refine the mesh or "
                << "lower the reference element size.";
              throw InputError("Material model/Orthotropic damage/Reference element size", m.str());
            }
          a = rescaler.factor(element_size);
        }
      else if (prm.regularization == Regularization::staggered_nonlocal)
        {
          a = committed[nonlocal_self_weight];
          for (int i = 0; i < 3; ++i)
            c[i] = committed[nonlocal_neighbour_share + i];
          // Over-nonlocal mixture (1 - m) k_s + m <k_s> (Vermeer & Brinkgreve 1994; Jirasek &
          // Rolshoven 2003; not in the seed): a = 1 - m + m alpha*_II, c = m share. Skipped for
          // m = 1, the seed's operator, so that its results keep their bits.
          const double m = prm.over_nonlocal_factor;
          if (m != 1.)
            {
              a = 1. - m + m * a;
              c *= m;
            }
        }

      // Effective softening strain per material axis (eqs. 4.34-4.38).
      const unsigned int n_axes = prm.isotropic ? 1 : 3;
      Eigen::Vector3d    x, kh;
      for (unsigned int i = 0; i < n_axes; ++i)
        {
          const SofteningSplit sp =
            split_effective_strain(*prm.law, rho[i], prm.onset[i], prm.failure[i], a, c[i]);
          x[i]                    = sp.regularized;
          kh[i]                   = sp.hardening;
          state[softening + i]    = sp.softening;
        }
      if (prm.isotropic)
        {
          x.setConstant(x[0]);
          kh.setConstant(kh[0]);
          for (int i = 1; i < 3; ++i)
            state[softening + i] = state[softening];
        }
      // Optional cap of the field the neighbours average (cap_averaged_softening): at most the
      // failure strain of the axis; the point's own split above used the uncapped k_s.
      if (prm.cap_averaged_softening)
        for (int i = 0; i < 3; ++i)
          state[softening + i] =
            std::min(state[softening + i], prm.isotropic ? prm.failure[0] : prm.failure[i]);
      for (int i = 0; i < 3; ++i)
        {
          state[radius + i]      = rho[i];
          state[regularized + i] = x[i];
        }

      // Damage variables w_# in the DCS (eqs. 4.19-4.22 at the principal effective strains on the
      // surface, eqs. 4.26 and 4.32). With a regularization, the split of eqs. 4.34-4.38 is done
      // along each principal direction q: the point's own strain on its surface (eq. 4.32), the
      // onset and failure strains along q (eq. 4.26) and the operator ]k_s[ = a k_s + c_q with
      // c_q = sum_i q_i^2 c_i (the neighbours' share as a tensor in the MCS, projected on q).
      // This keeps eq. 4.47 exact along any direction under proportional loading; splitting the
      // radii and evaluating the law on the regularized ellipsoid instead is exact only along the
      // material axes (19 % off at 15 degrees, measured before this choice was made).
      Eigen::Vector3d w;
      double          failure_fraction = committed[failed_fraction];
      if (prm.isotropic)
        {
          w.setConstant(local_law ?
                          prm.law->damage(rho[0], prm.onset[0], prm.failure[0]) :
                          1. - kh[0] / rho[0]);
          failure_fraction = std::max(failure_fraction, x[0] / prm.failure[0]);
        }
      else
        for (int d = 0; d < 3; ++d)
          {
            const Eigen::Vector3d q   = Qd.col(d);
            const double          own = surface_radius(rho, q);         // eq. 4.32
            const double          k0  = surface_radius(prm.onset, q);   // eq. 4.26, m = 0
            const double          k1  = surface_radius(prm.failure, q); // eq. 4.26, m = 1
            if (local_law)
              {
                w[d]             = prm.law->damage(own, k0, k1);
                failure_fraction = std::max(failure_fraction, own / k1);
              }
            else
              {
                double cq = 0.;
                for (int i = 0; i < 3; ++i)
                  cq += q[i] * q[i] * c[i];
                const SofteningSplit sp = split_effective_strain(*prm.law, own, k0, k1, a, cq);
                w[d]                    = 1. - sp.hardening / own;
                failure_fraction        = std::max(failure_fraction, sp.regularized / k1);
              }
            w[d] = std::min(1., std::max(0., w[d]));
          }
      // Residual stiffness (issue 5): a fully damaged direction keeps this fraction; 0: no cap.
      // With rescaling the fraction is scaled by a = h_e / h_ref: a broken element of size h_e
      // opened by delta then carries the residual stress r E delta / h_ref on every mesh (an
      // unscaled cap gives r E delta / h_e, a traction and an energy that grow as the mesh is
      // refined: 11 % less dissipation from N = 40 to N = 160 on the crack-band bar,
      // results/four_point_bending.md).
      const double residual =
        prm.residual_stiffness * (prm.regularization == Regularization::rescaling ? a : 1.);
      const double cap = residual > 0. ? std::max(0., 1. - residual) : 1.;
      if (residual > 0.)
        for (int d = 0; d < 3; ++d)
          w[d] = std::min(w[d], cap);
      state[failed_fraction] = failure_fraction;
      for (int d = 0; d < 3; ++d)
        state[damage_variable + d] = w[d];

      Result r;
      if (!prm.implex)
        r.stiffness = damaged_stiffness(w, Qd);
      else
        {
          // IMPL-EX (Oliver, Huespe & Cante 2008): the stress of this step uses the damage
          // extrapolated from the committed step n and the one before it, in the DCS of the
          // committed state; the implicit update above is what the state keeps (and what the
          // next step extrapolates from once it is committed).
          Eigen::Vector3d w_n, w_nm1;
          for (int d = 0; d < 3; ++d)
            {
              w_n[d]   = committed[damage_variable + d];
              w_nm1[d] = committed[implex_previous_damage + d];
            }
          const double    dt_n  = committed[implex_previous_step];
          const double    ratio = dt_n > 0. && time_step > 0. ? time_step / dt_n : 0.;
          Eigen::Vector3d w_x   = w_n + ratio * (w_n - w_nm1);
          for (int d = 0; d < 3; ++d)
            w_x[d] = std::min(cap, std::max(w_n[d], w_x[d]));
          Eigen::Matrix3d Qc = Eigen::Matrix3d::Identity();
          const Eigen::Vector3d v(committed[dcs_rotation], committed[dcs_rotation + 1],
                                  committed[dcs_rotation + 2]);
          if (v.norm() > 0.)
            Qc = Eigen::AngleAxisd(v.norm(), v / v.norm()).toRotationMatrix();
          r.stiffness = damaged_stiffness(w_x, Qc);
          for (int d = 0; d < 3; ++d)
            state[implex_previous_damage + d] = w_n[d];
          state[implex_previous_step] = time_step;
          for (int d = 0; d < 3; ++d)
            state[implex_stress_damage + d] = w_x[d];
        }

      // Stress; energy bookkeeping by the trapezoidal rule on the work.
      Eigen::Matrix3d e = eps;
      if (plane == PlaneMode::plane_stress)
        e(2, 2) = 0.; // sigma_33 = 0: the condensed stiffness acts on the in-plane strain only
      const Vector6 em = to_mandel(e);
      r.stress         = r.stiffness * em;
      Vector6 s_old, e_old;
      for (int k = 0; k < 6; ++k)
        {
          s_old[k] = committed[stress + k];
          e_old[k] = committed[strain + k];
        }
      const double W       = committed[work] + 0.5 * (s_old + r.stress).dot(em - e_old);
      r.stored_energy      = 0.5 * r.stress.dot(em);
      r.dissipated_energy  = W - r.stored_energy;
      for (int k = 0; k < 6; ++k)
        {
          state[stress + k] = r.stress[k];
          state[strain + k] = em[k];
        }
      state[work] = W;
      return r;
    }
  } // namespace damage
} // namespace fracas
