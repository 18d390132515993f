// Periodic DEM unit cell: neighbour search, Hertz–Mindlin forces, velocity-Verlet stepping,
// homogenization (seed §2.2.3, eqs. 2.44b, 2.53–2.57, 2.63–2.64).
#include <fracas/dem/unit_cell.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <stdexcept>

#ifdef _OPENMP
#  include <omp.h>
#endif

namespace fracas::dem
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    inline int image_index(const int n0, const int n1, const int n2)
    {
      return (n0 + 1) * 9 + (n1 + 1) * 3 + (n2 + 1);
    }
  } // namespace

  void UnitCell::initialize(const Eigen::Matrix3d &H, const std::vector<double> &x_, const std::vector<double> &radii,
                            const double density_)
  {
    if (x_.size() != 3 * radii.size())
      throw std::invalid_argument("UnitCell::initialize: positions must have 3 entries per radius");
    if (std::abs(H.determinant()) <= 0.0)
      throw std::invalid_argument("UnitCell::initialize: singular cell matrix H");
    cell.H = H;
    const unsigned int N = static_cast<unsigned int>(radii.size());
    const Eigen::Matrix3d Hinv = H.inverse();
    s.resize(3 * N);
    for (unsigned int i = 0; i < N; ++i)
      {
        const Eigen::Vector3d si = Hinv * Eigen::Vector3d(x_[3 * i], x_[3 * i + 1], x_[3 * i + 2]);
        for (int k = 0; k < 3; ++k)
          s[3 * i + k] = si[k] - std::floor(si[k]);
      }
    r = radii;
    r_max = *std::max_element(r.begin(), r.end());

    // Order the grains along a coarse grid (z, y, x bins of about one diameter) so that
    // neighbours are close in memory; done once, before there is any contact history.
    {
      const Eigen::Vector3d wdt = cell.perpendicular_widths();
      int nb[3];
      for (int k = 0; k < 3; ++k)
        nb[k] = std::max(1, static_cast<int>(wdt[k] / (2.0 * r_max)));
      std::vector<unsigned int> order(N);
      std::vector<long>         key(N);
      for (unsigned int i = 0; i < N; ++i)
        {
          long b[3];
          for (int k = 0; k < 3; ++k)
            b[k] = std::min<long>(nb[k] - 1, static_cast<long>(s[3 * i + k] * nb[k]));
          key[i]   = (b[2] * nb[1] + b[1]) * nb[0] + b[0];
          order[i] = i;
        }
      std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return key[a] < key[b]; });
      std::vector<double> s2(3 * N), r2(N);
      for (unsigned int i = 0; i < N; ++i)
        {
          for (int k = 0; k < 3; ++k)
            s2[3 * i + k] = s[3 * order[i] + k];
          r2[i] = r[order[i]];
        }
      s.swap(s2);
      r.swap(r2);
    }

    v.assign(3 * N, 0.0);
    w.assign(3 * N, 0.0);
    f.assign(3 * N, 0.0);
    tq.assign(3 * N, 0.0);
    rot.assign(3 * N, 0.0);
    set_density(density_);
    nl_start.clear();
    nl_j.clear();
    nl_image.clear();
    nl_ft.clear();
    nl_fc.clear();
    nl_touch.clear();
    t = 0.0;
    steps = 0;
    rebuilds = 0;
    forces_valid = false;
    rebuild_neighbour_list();
  }

  void UnitCell::set_density(const double density_)
  {
    density = density_;
    const unsigned int N = n_grains();
    m.resize(N);
    inv_m.resize(N);
    inv_I.resize(N);
    for (unsigned int i = 0; i < N; ++i)
      {
        m[i]     = density * 4.0 / 3.0 * pi * r[i] * r[i] * r[i];
        inv_m[i] = 1.0 / m[i];
        inv_I[i] = 1.0 / (0.4 * m[i] * r[i] * r[i]); // I_sphere = 2/5 m R² (eq. 2.64)
      }
  }

  void UnitCell::set_velocity(const unsigned int i, const Eigen::Vector3d &vel)
  {
    for (int k = 0; k < 3; ++k)
      v[3 * i + k] = vel[k];
    forces_valid = false;
  }

  void UnitCell::set_angular_velocity(const unsigned int i, const Eigen::Vector3d &om)
  {
    for (int k = 0; k < 3; ++k)
      w[3 * i + k] = om[k];
    forces_valid = false;
  }

  Eigen::Vector3d UnitCell::position(const unsigned int i) const
  {
    Eigen::Vector3d si(s[3 * i], s[3 * i + 1], s[3 * i + 2]);
    for (int k = 0; k < 3; ++k)
      si[k] -= std::floor(si[k]);
    return cell.H * si;
  }

  double UnitCell::solid_volume() const
  {
    double V = 0.0;
    for (const double ri : r)
      V += 4.0 / 3.0 * pi * ri * ri * ri;
    return V;
  }

  void UnitCell::update_shift_table()
  {
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c)
          shift[image_index(a, b, c)] = cell.H * Eigen::Vector3d(a, b, c);
  }

  // ---------------------------------------------------------------------------------------
  // Neighbour search: a cell-list grid in fractional coordinates builds a half Verlet list of
  // all pairs closer than r_i + r_j + skin. A bin is at least 2 r_max + skin wide in every
  // perpendicular direction, so any such pair lies in the same or an adjacent bin; with at least
  // three bins per direction the periodic image of each pair is unique and is read off the bin
  // wrap. Contact history is carried over from the old list by the pair (i, j).
  void UnitCell::rebuild_neighbour_list()
  {
    const unsigned int N = n_grains();
    for (auto &sk : s)
      sk -= std::floor(sk);
    const double skin = skin_fraction * r_max;
    const double cut  = 2.0 * r_max + skin;
    const Eigen::Vector3d wdt = cell.perpendicular_widths();
    int nb[3];
    for (int k = 0; k < 3; ++k)
      {
        nb[k] = static_cast<int>(wdt[k] / cut);
        if (nb[k] < 3)
          throw std::runtime_error("dem::UnitCell: the periodic cell is too small for its grains (" +
                                   std::to_string(wdt[k]) + " m across, needs at least 3 x " +
                                   std::to_string(cut) + " m); use more grains");
      }
    const long n_bins = static_cast<long>(nb[0]) * nb[1] * nb[2];
    std::vector<int>           bin_of(3 * N);
    std::vector<std::uint32_t> bin_start(n_bins + 1, 0), bin_items(N);
    std::vector<long>          bin_id(N);
    for (unsigned int i = 0; i < N; ++i)
      {
        for (int k = 0; k < 3; ++k)
          bin_of[3 * i + k] = std::min(nb[k] - 1, static_cast<int>(s[3 * i + k] * nb[k]));
        bin_id[i] = (static_cast<long>(bin_of[3 * i + 2]) * nb[1] + bin_of[3 * i + 1]) * nb[0] + bin_of[3 * i];
        ++bin_start[bin_id[i] + 1];
      }
    for (long b = 0; b < n_bins; ++b)
      bin_start[b + 1] += bin_start[b];
    {
      std::vector<std::uint32_t> fill(bin_start.begin(), bin_start.end() - 1);
      for (unsigned int i = 0; i < N; ++i)
        bin_items[fill[bin_id[i]]++] = i;
    }
    x.resize(3 * N);
    for (unsigned int i = 0; i < N; ++i)
      {
        const Eigen::Vector3d xi = cell.H * Eigen::Vector3d(s[3 * i], s[3 * i + 1], s[3 * i + 2]);
        for (int k = 0; k < 3; ++k)
          x[3 * i + k] = xi[k];
      }
    update_shift_table();

    std::vector<std::uint32_t> new_start(N + 1, 0), new_j;
    std::vector<std::uint8_t>  new_image;
    new_j.reserve(nl_j.size() + 8 * N);
    new_image.reserve(nl_j.size() + 8 * N);
    std::vector<std::pair<std::uint32_t, std::uint8_t>> row;
    for (unsigned int i = 0; i < N; ++i)
      {
        row.clear();
        const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
        for (int o2 = -1; o2 <= 1; ++o2)
          for (int o1 = -1; o1 <= 1; ++o1)
            for (int o0 = -1; o0 <= 1; ++o0)
              {
                int c[3] = {bin_of[3 * i] + o0, bin_of[3 * i + 1] + o1, bin_of[3 * i + 2] + o2};
                int n[3] = {0, 0, 0};
                for (int k = 0; k < 3; ++k)
                  {
                    if (c[k] < 0)
                      c[k] += nb[k], n[k] = -1;
                    else if (c[k] >= nb[k])
                      c[k] -= nb[k], n[k] = 1;
                  }
                const int              img = image_index(n[0], n[1], n[2]);
                const Eigen::Vector3d &sh  = shift[img];
                const long b = (static_cast<long>(c[2]) * nb[1] + c[1]) * nb[0] + c[0];
                for (std::uint32_t q = bin_start[b]; q < bin_start[b + 1]; ++q)
                  {
                    const std::uint32_t j = bin_items[q];
                    if (j <= i)
                      continue;
                    const double d0 = x[3 * j] + sh[0] - xi0, d1 = x[3 * j + 1] + sh[1] - xi1,
                                 d2 = x[3 * j + 2] + sh[2] - xi2;
                    const double rc = r[i] + r[j] + skin;
                    if (d0 * d0 + d1 * d1 + d2 * d2 < rc * rc)
                      row.emplace_back(j, static_cast<std::uint8_t>(img));
                  }
              }
        std::sort(row.begin(), row.end());
        for (const auto &e : row)
          {
            new_j.push_back(e.first);
            new_image.push_back(e.second);
          }
        new_start[i + 1] = static_cast<std::uint32_t>(new_j.size());
      }

    // carry the contact history over (both rows sorted by j)
    std::vector<double>       new_ft(3 * new_j.size(), 0.0), new_fc(3 * new_j.size(), 0.0);
    std::vector<std::uint8_t> new_touch(new_j.size(), 0);
    if (!nl_start.empty())
      for (unsigned int i = 0; i < N; ++i)
        {
          std::uint32_t a = nl_start[i];
          for (std::uint32_t k = new_start[i]; k < new_start[i + 1]; ++k)
            {
              while (a < nl_start[i + 1] && nl_j[a] < new_j[k])
                ++a;
              if (a < nl_start[i + 1] && nl_j[a] == new_j[k])
                {
                  for (int c = 0; c < 3; ++c)
                    {
                      new_ft[3 * k + c] = nl_ft[3 * a + c];
                      new_fc[3 * k + c] = nl_fc[3 * a + c];
                    }
                  new_touch[k] = nl_touch[a];
                }
            }
        }
    nl_start.swap(new_start);
    nl_j.swap(new_j);
    nl_image.swap(new_image);
    nl_ft.swap(new_ft);
    nl_fc.swap(new_fc);
    nl_touch.swap(new_touch);
    s_build     = s;
    H_build     = cell.H;
    cutoff_skin = skin;
    ++rebuilds;
  }

  // A pair can come into contact only after its branch vector changed by more than the skin:
  // Δl = H (Δs_j − Δs_i) + (H H_build⁻¹ − I) l_build, |l_build| < 2 r_max + skin.
  bool UnitCell::neighbour_list_outdated() const
  {
    const unsigned int N     = n_grains();
    const auto        &H     = cell.H;
    double             max2  = 0.0;
    for (unsigned int i = 0; i < N; ++i)
      {
        const double a = s[3 * i] - s_build[3 * i], b = s[3 * i + 1] - s_build[3 * i + 1],
                     c = s[3 * i + 2] - s_build[3 * i + 2];
        const double d0 = H(0, 0) * a + H(0, 1) * b + H(0, 2) * c;
        const double d1 = H(1, 0) * a + H(1, 1) * b + H(1, 2) * c;
        const double d2 = H(2, 0) * a + H(2, 1) * b + H(2, 2) * c;
        max2 = std::max(max2, d0 * d0 + d1 * d1 + d2 * d2);
      }
    const double strain = (H * H_build.inverse() - Eigen::Matrix3d::Identity()).norm();
    return 2.0 * std::sqrt(max2) + strain * (2.0 * r_max + cutoff_skin) >= cutoff_skin;
  }

  // ---------------------------------------------------------------------------------------
  // Contact forces (eqs. 2.53–2.56) and the contact stress (eq. 2.44b).
  void UnitCell::compute_forces()
  {
    const unsigned int N = n_grains();
    const auto        &H = cell.H;
    x.resize(3 * N);
    for (unsigned int i = 0; i < N; ++i)
      {
        const double a = s[3 * i], b = s[3 * i + 1], c = s[3 * i + 2];
        x[3 * i]     = H(0, 0) * a + H(0, 1) * b + H(0, 2) * c;
        x[3 * i + 1] = H(1, 0) * a + H(1, 1) * b + H(1, 2) * c;
        x[3 * i + 2] = H(2, 0) * a + H(2, 1) * b + H(2, 2) * c;
      }
    update_shift_table();

    const double G = contact.shear_modulus, nu = contact.poisson_ratio;
    const double cn  = std::sqrt(2.0) * G / (1.0 - nu);       // k_n = cn √(R^e δ)
    const double ct  = 2.0 * std::sqrt(2.0) * G / (2.0 - nu); // k_t = ct √(R^e δ)
    const double mu  = contact.friction;
    const double bn2 = 2.0 * contact.normal_damping, bt2 = 2.0 * contact.tangent_damping;
    const double h   = dt;
    const double ratio_t = std::sqrt(ct / cn);
    const double L00 = L(0, 0), L01 = L(0, 1), L02 = L(0, 2), L10 = L(1, 0), L11 = L(1, 1), L12 = L(1, 2),
                 L20 = L(2, 0), L21 = L(2, 1), L22 = L(2, 2);

    int nthreads = static_cast<int>(n_threads);
#ifndef _OPENMP
    nthreads = 1;
#endif
    if (nthreads > 1)
      thread_buffer.assign(static_cast<std::size_t>(nthreads) * 6 * N, 0.0);
    std::vector<double> partial(static_cast<std::size_t>(nthreads) * 12, 0.0);

#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
    {
      int tid = 0;
#ifdef _OPENMP
      tid = omp_get_thread_num();
#endif
      double *F, *T;
      if (nthreads > 1)
        {
          F = thread_buffer.data() + static_cast<std::size_t>(tid) * 6 * N;
          T = F + 3 * N;
        }
      else
        {
          std::fill(f.begin(), f.end(), 0.0);
          std::fill(tq.begin(), tq.end(), 0.0);
          F = f.data();
          T = tq.data();
        }
      double S[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      double sumF2 = 0.0;
      double ntouch = 0.0;
      // static contiguous chunks: the same thread count always gives the same sums
      const unsigned int chunk = (N + nthreads - 1) / nthreads;
      const unsigned int i0 = std::min(N, chunk * tid), i1 = std::min(N, i0 + chunk);
      for (unsigned int i = i0; i < i1; ++i)
        {
          const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
          const double ri = r[i], mi = m[i];
          for (std::uint32_t k = nl_start[i]; k < nl_start[i + 1]; ++k)
            {
              const std::uint32_t    j  = nl_j[k];
              const Eigen::Vector3d &sh = shift[nl_image[k]];
              const double d0 = x[3 * j] + sh[0] - xi0, d1 = x[3 * j + 1] + sh[1] - xi1,
                           d2 = x[3 * j + 2] + sh[2] - xi2;
              const double rs = ri + r[j];
              const double dd = d0 * d0 + d1 * d1 + d2 * d2;
              if (dd >= rs * rs)
                {
                  if (nl_touch[k])
                    {
                      nl_touch[k] = 0;
                      nl_ft[3 * k] = nl_ft[3 * k + 1] = nl_ft[3 * k + 2] = 0.0;
                      nl_fc[3 * k] = nl_fc[3 * k + 1] = nl_fc[3 * k + 2] = 0.0;
                    }
                  continue;
                }
              const double dist  = std::sqrt(dd);
              const double inv   = 1.0 / dist;
              const double n0 = d0 * inv, n1 = d1 * inv, n2 = d2 * inv;
              const double delta = rs - dist;
              const double rj = r[j], mj = m[j];
              const double Re   = 2.0 * ri * rj / rs;  // eq. 2.55
              const double sq   = std::sqrt(Re * delta);
              const double kn   = cn * sq;             // eq. 2.53
              const double kt   = ct * sq;             // eq. 2.54
              const double fnel = (2.0 / 3.0) * kn * delta;
              const double meff = mi * mj / (mi + mj);
              // relative velocity of the contact point of j with respect to i: fluctuating
              // velocities + affine field L l + spins
              const double *vi = &v[3 * i], *vj = &v[3 * j], *wi = &w[3 * i], *wj = &w[3 * j];
              const double a0 = ri * wi[0] + rj * wj[0], a1 = ri * wi[1] + rj * wj[1], a2 = ri * wi[2] + rj * wj[2];
              const double u0 = vj[0] - vi[0] + L00 * d0 + L01 * d1 + L02 * d2 - (a1 * n2 - a2 * n1);
              const double u1 = vj[1] - vi[1] + L10 * d0 + L11 * d1 + L12 * d2 - (a2 * n0 - a0 * n2);
              const double u2 = vj[2] - vi[2] + L20 * d0 + L21 * d1 + L22 * d2 - (a0 * n1 - a1 * n0);
              const double un = u0 * n0 + u1 * n1 + u2 * n2;
              const double snk = std::sqrt(meff * kn); // √(m* k_n); √(m* k_t) = √(ct/cn) √(m* k_n)
              double fn = fnel - bn2 * snk * un;
              if (fn < 0.0)
                fn = 0.0;
              // tangential spring: rotate the stored force into the new contact plane (keep its
              // magnitude), then add the increment −k_t ds (eq. 2.54)
              double *ft = &nl_ft[3 * k];
              double  t0 = 0.0, t1 = 0.0, t2 = 0.0;
              if (nl_touch[k])
                {
                  t0 = ft[0], t1 = ft[1], t2 = ft[2];
                  const double old2 = t0 * t0 + t1 * t1 + t2 * t2;
                  if (old2 > 0.0)
                    {
                      const double tn = t0 * n0 + t1 * n1 + t2 * n2;
                      t0 -= tn * n0, t1 -= tn * n1, t2 -= tn * n2;
                      const double new2 = t0 * t0 + t1 * t1 + t2 * t2;
                      if (new2 > 0.0)
                        {
                          const double sc = std::sqrt(old2 / new2);
                          t0 *= sc, t1 *= sc, t2 *= sc;
                        }
                    }
                }
              const double ut0 = u0 - un * n0, ut1 = u1 - un * n1, ut2 = u2 - un * n2;
              t0 -= kt * ut0 * h, t1 -= kt * ut1 * h, t2 -= kt * ut2 * h;
              // Coulomb limit |f_t| ≤ μ f_n (on the elastic normal force)
              const double fmax = mu * fnel;
              const double tt   = t0 * t0 + t1 * t1 + t2 * t2;
              double       T0, T1, T2;
              if (tt > fmax * fmax)
                {
                  const double sc = tt > 0.0 ? fmax / std::sqrt(tt) : 0.0;
                  t0 *= sc, t1 *= sc, t2 *= sc;
                  T0 = t0, T1 = t1, T2 = t2; // sliding: no viscous part
                }
              else
                {
                  const double ctv = bt2 * ratio_t * snk; // eq. 2.56, C = 2 β √(m* k_t)
                  T0 = t0 - ctv * ut0, T1 = t1 - ctv * ut1, T2 = t2 - ctv * ut2;
                }
              ft[0] = t0, ft[1] = t1, ft[2] = t2;
              nl_touch[k] = 1;
              // total force on j
              const double F0 = fn * n0 + T0, F1 = fn * n1 + T1, F2 = fn * n2 + T2;
              double *fc = &nl_fc[3 * k];
              fc[0] = F0, fc[1] = F1, fc[2] = F2;
              F[3 * j] += F0, F[3 * j + 1] += F1, F[3 * j + 2] += F2;
              F[3 * i] -= F0, F[3 * i + 1] -= F1, F[3 * i + 2] -= F2;
              // torques: −r n × F on both grains
              const double c0 = n1 * F2 - n2 * F1, c1 = n2 * F0 - n0 * F2, c2 = n0 * F1 - n1 * F0;
              T[3 * i] -= ri * c0, T[3 * i + 1] -= ri * c1, T[3 * i + 2] -= ri * c2;
              T[3 * j] -= rj * c0, T[3 * j + 1] -= rj * c1, T[3 * j + 2] -= rj * c2;
              // eq. 2.44b: Σ f ⊗ l (compression positive here)
              S[0] += F0 * d0, S[1] += F0 * d1, S[2] += F0 * d2;
              S[3] += F1 * d0, S[4] += F1 * d1, S[5] += F1 * d2;
              S[6] += F2 * d0, S[7] += F2 * d1, S[8] += F2 * d2;
              sumF2 += F0 * F0 + F1 * F1 + F2 * F2;
              ntouch += 1.0;
            }
        }
      double *P = &partial[12 * tid];
      for (int c = 0; c < 9; ++c)
        P[c] = S[c];
      P[9]  = sumF2;
      P[10] = ntouch;
    }
    if (nthreads > 1)
      {
        for (unsigned int q = 0; q < 3 * N; ++q)
          {
            double a = 0.0, b = 0.0;
            for (int th = 0; th < nthreads; ++th)
              {
                a += thread_buffer[static_cast<std::size_t>(th) * 6 * N + q];
                b += thread_buffer[static_cast<std::size_t>(th) * 6 * N + 3 * N + q];
              }
            f[q]  = a;
            tq[q] = b;
          }
      }
    double S[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}, sumF2 = 0.0, ntouch = 0.0;
    for (int th = 0; th < nthreads; ++th)
      {
        for (int c = 0; c < 9; ++c)
          S[c] += partial[12 * th + c];
        sumF2 += partial[12 * th + 9];
        ntouch += partial[12 * th + 10];
      }
    const double V = cell.volume();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        contact_stress(a, b) = -S[3 * a + b] / V; // tension positive
    sum_contact_force2 = sumF2;
    n_touch            = static_cast<unsigned long>(ntouch);
    forces_valid       = true;
  }

  // ---------------------------------------------------------------------------------------
  // Velocity Verlet = central-difference leap-frog with synchronized velocities (§2.2.3.2).
  // Body damping (local, non-viscous) is applied in the kicks; the forces f stay the pure
  // contact forces so that I_uf (eq. 2.57) measures the true unbalance.
  void UnitCell::step()
  {
    if (!forces_valid)
      compute_forces();
    const unsigned int N  = n_grains();
    const double       at = damping.translational, ar = damping.rotational;
    const double       hh = 0.5 * dt;
    auto kick = [&]() {
      if (at == 0.0 && ar == 0.0)
        {
          double *__restrict V = v.data(), *__restrict W = w.data();
          const double *__restrict Fp = f.data(), *__restrict Tp = tq.data(), *__restrict im = inv_m.data(),
                                   *__restrict iI = inv_I.data();
          for (unsigned int i = 0; i < N; ++i)
            {
              const double a = hh * im[i], b = hh * iI[i];
              V[3 * i] += a * Fp[3 * i], V[3 * i + 1] += a * Fp[3 * i + 1], V[3 * i + 2] += a * Fp[3 * i + 2];
              W[3 * i] += b * Tp[3 * i], W[3 * i + 1] += b * Tp[3 * i + 1], W[3 * i + 2] += b * Tp[3 * i + 2];
            }
          return;
        }
      auto sgn = [](double q) { return q > 0.0 ? 1.0 : (q < 0.0 ? -1.0 : 0.0); };
      for (unsigned int i = 0; i < N; ++i)
        for (int k = 0; k < 3; ++k)
          {
            const unsigned q = 3 * i + k;
            const double   F = f[q] - at * std::abs(f[q]) * sgn(v[q]);
            const double   T = tq[q] - ar * std::abs(tq[q]) * sgn(w[q]);
            v[q] += hh * F * inv_m[i];
            w[q] += hh * T * inv_I[i];
          }
    };
    kick();
    // drift: H_{n+1} = (I + L dt) H_n, s_{n+1} = s_n + H_{n+1}⁻¹ v dt
    cell.H                 = (Eigen::Matrix3d::Identity() + dt * L) * cell.H;
    const Eigen::Matrix3d B = cell.H.inverse() * dt;
    for (unsigned int i = 0; i < N; ++i)
      {
        const double a = v[3 * i], b = v[3 * i + 1], c = v[3 * i + 2];
        s[3 * i] += B(0, 0) * a + B(0, 1) * b + B(0, 2) * c;
        s[3 * i + 1] += B(1, 0) * a + B(1, 1) * b + B(1, 2) * c;
        s[3 * i + 2] += B(2, 0) * a + B(2, 1) * b + B(2, 2) * c;
        rot[3 * i] += dt * w[3 * i];
        rot[3 * i + 1] += dt * w[3 * i + 1];
        rot[3 * i + 2] += dt * w[3 * i + 2];
      }
    t += dt;
    ++steps;
    if (neighbour_list_outdated())
      rebuild_neighbour_list();
    compute_forces();
    kick();
  }

  void UnitCell::run(const unsigned long n)
  {
    for (unsigned long k = 0; k < n; ++k)
      step();
  }

  void UnitCell::apply_deformation_increment(const Eigen::Matrix3d &dF)
  {
    cell.deform(dF);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(dF, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    auto turn = [&R](std::vector<double> &a) {
      for (std::size_t q = 0; q + 2 < a.size(); q += 3)
        {
          const Eigen::Vector3d u = R * Eigen::Vector3d(a[q], a[q + 1], a[q + 2]);
          a[q] = u[0], a[q + 1] = u[1], a[q + 2] = u[2];
        }
    };
    turn(v), turn(w), turn(nl_ft), turn(nl_fc);
    if (neighbour_list_outdated())
      rebuild_neighbour_list();
    forces_valid = false;
  }

  // ---------------------------------------------------------------------------------------
  double UnitCell::unbalanced_force_index() const
  {
    // eq. 2.57: sqrt( (1/n_p) Σ |F_unbalanced|² / ((1/n_c) Σ |f_contact|²) )
    if (n_touch == 0)
      return 0.0;
    double sum = 0.0;
    for (double q : f)
      sum += q * q;
    const double np = n_grains();
    return std::sqrt((sum / np) / (sum_contact_force2 / n_touch));
  }

  double UnitCell::critical_time_step_from_contacts(const double xi) const
  {
    double best = std::numeric_limits<double>::infinity();
    for (unsigned int i = 0; i < n_grains(); ++i)
      for (std::uint32_t k = nl_start[i]; k < nl_start[i + 1]; ++k)
        if (nl_touch[k])
          {
            const unsigned j = nl_j[k];
            const Eigen::Vector3d d = Eigen::Vector3d(x[3 * j], x[3 * j + 1], x[3 * j + 2]) + shift[nl_image[k]] -
                                      Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
            const double delta = r[i] + r[j] - d.norm();
            if (delta <= 0)
              continue;
            const double Re = effective_radius(r[i], r[j]);
            const double kn = hertz_normal_stiffness(contact, Re, delta);
            const double kt = mindlin_tangential_stiffness(contact, Re, delta);
            best = std::min(best, critical_time_step(kn, kt, std::min(m[i], m[j]), xi));
          }
    return best;
  }

  double UnitCell::kinetic_energy() const
  {
    double E = 0.0;
    for (unsigned int i = 0; i < n_grains(); ++i)
      {
        const double I = 1.0 / inv_I[i];
        for (int k = 0; k < 3; ++k)
          E += 0.5 * m[i] * v[3 * i + k] * v[3 * i + k] + 0.5 * I * w[3 * i + k] * w[3 * i + k];
      }
    return E;
  }

  std::vector<UnitCell::ContactRecord> UnitCell::contacts() const
  {
    std::vector<ContactRecord> out;
    for (unsigned int i = 0; i < n_grains(); ++i)
      for (std::uint32_t k = nl_start[i]; k < nl_start[i + 1]; ++k)
        if (nl_touch[k])
          {
            const unsigned j = nl_j[k];
            ContactRecord  c;
            c.i = i;
            c.j = j;
            c.branch = Eigen::Vector3d(x[3 * j], x[3 * j + 1], x[3 * j + 2]) + shift[nl_image[k]] -
                       Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
            c.force_on_j = Eigen::Vector3d(nl_fc[3 * k], nl_fc[3 * k + 1], nl_fc[3 * k + 2]);
            c.overlap    = r[i] + r[j] - c.branch.norm();
            out.push_back(c);
          }
    return out;
  }

  double UnitCell::elastic_energy() const
  {
    double E = 0.0;
    for (const auto &c : contacts())
      {
        if (c.overlap <= 0)
          continue;
        const double Re = effective_radius(r[c.i], r[c.j]);
        E += hertz_normal_energy(contact, Re, c.overlap);
      }
    for (unsigned int i = 0; i < n_grains(); ++i)
      for (std::uint32_t k = nl_start[i]; k < nl_start[i + 1]; ++k)
        if (nl_touch[k])
          {
            const unsigned j = nl_j[k];
            const Eigen::Vector3d d = Eigen::Vector3d(x[3 * j], x[3 * j + 1], x[3 * j + 2]) + shift[nl_image[k]] -
                                      Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
            const double delta = r[i] + r[j] - d.norm();
            if (delta <= 0)
              continue;
            const double kt  = mindlin_tangential_stiffness(contact, effective_radius(r[i], r[j]), delta);
            const double ft2 = nl_ft[3 * k] * nl_ft[3 * k] + nl_ft[3 * k + 1] * nl_ft[3 * k + 1] +
                               nl_ft[3 * k + 2] * nl_ft[3 * k + 2];
            E += 0.5 * ft2 / kt;
          }
    return E;
  }

  CellStatistics UnitCell::statistics() const
  {
    CellStatistics st;
    const unsigned int N = n_grains();
    const double       V = cell.volume();
    st.stress        = contact_stress;
    st.mean_pressure = -contact_stress.trace() / 3.0;
    st.porosity      = porosity();
    std::vector<unsigned> z(N, 0);
    for (unsigned int i = 0; i < N; ++i)
      for (std::uint32_t k = nl_start[i]; k < nl_start[i + 1]; ++k)
        if (nl_touch[k])
          {
            ++z[i];
            ++z[nl_j[k]];
            ++st.n_contacts;
          }
    st.coordination = N > 0 ? 2.0 * st.n_contacts / N : 0.0;
    unsigned long nm = 0, zm = 0;
    for (unsigned int i = 0; i < N; ++i)
      if (z[i] >= 2)
        ++nm, zm += z[i];
    st.mechanical_coordination = nm > 0 ? double(zm) / nm : 0.0;
    for (const auto &c : contacts())
      {
        const Eigen::Vector3d n = c.branch.normalized();
        st.fabric += n * n.transpose();
      }
    if (st.n_contacts > 0)
      st.fabric /= double(st.n_contacts);
    for (unsigned int i = 0; i < N; ++i)
      {
        const Eigen::Vector3d vi = velocity(i);
        st.kinetic_stress -= m[i] * vi * vi.transpose() / V;
        const double th = std::sqrt(rot[3 * i] * rot[3 * i] + rot[3 * i + 1] * rot[3 * i + 1] +
                                    rot[3 * i + 2] * rot[3 * i + 2]);
        st.mean_rotation += th / N;
        st.max_rotation = std::max(st.max_rotation, th);
      }
    st.unbalanced_force_index = unbalanced_force_index();
    st.kinetic_energy         = kinetic_energy();
    return st;
  }

  // ---------------------------------------------------------------------------------------
  // Save / restore: a versioned binary image of every member that influences the continuation.
  namespace
  {
    constexpr std::uint64_t magic = 0x66726163617364ULL; // "fracasd"
    constexpr std::uint64_t format_version = 1;

    template <class T>
    void put(std::ostream &o, const T &v) { o.write(reinterpret_cast<const char *>(&v), sizeof(T)); }
    template <class T>
    void put_vec(std::ostream &o, const std::vector<T> &v)
    {
      put<std::uint64_t>(o, v.size());
      o.write(reinterpret_cast<const char *>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
    }
    template <class T>
    void get(std::istream &in, T &v) { in.read(reinterpret_cast<char *>(&v), sizeof(T)); }
    template <class T>
    void get_vec(std::istream &in, std::vector<T> &v)
    {
      std::uint64_t n = 0;
      get(in, n);
      if (!in || n > (1ULL << 34))
        throw std::runtime_error("dem::UnitCell::load: corrupt state file");
      v.resize(n);
      in.read(reinterpret_cast<char *>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    }
  } // namespace

  void UnitCell::save(const std::string &filename) const
  {
    std::ofstream o(filename, std::ios::binary);
    if (!o)
      throw std::runtime_error("dem::UnitCell::save: cannot open " + filename);
    save(o);
    if (!o)
      throw std::runtime_error("dem::UnitCell::save: write failed for " + filename);
  }

  void UnitCell::save(std::ostream &o) const
  {
    put(o, magic);
    put(o, format_version);
    put(o, cell.H);
    put(o, L);
    put(o, contact);
    put(o, damping);
    put(o, dt), put(o, t), put(o, density), put(o, skin_fraction);
    put(o, steps), put(o, rebuilds), put(o, n_threads);
    put_vec(o, s), put_vec(o, v), put_vec(o, w), put_vec(o, f), put_vec(o, tq), put_vec(o, rot);
    put_vec(o, r), put_vec(o, m), put_vec(o, inv_m), put_vec(o, inv_I);
    put(o, r_max);
    put_vec(o, nl_start), put_vec(o, nl_j), put_vec(o, nl_image), put_vec(o, nl_ft), put_vec(o, nl_fc),
      put_vec(o, nl_touch), put_vec(o, s_build);
    put(o, H_build), put(o, cutoff_skin);
    put(o, contact_stress), put(o, sum_contact_force2), put(o, n_touch);
    const std::uint8_t fv = forces_valid ? 1 : 0;
    put(o, fv);
    put_vec(o, x);
  }

  void UnitCell::load(const std::string &filename)
  {
    std::ifstream in(filename, std::ios::binary);
    if (!in)
      throw std::runtime_error("dem::UnitCell::load: cannot open " + filename);
    load(in, filename);
  }

  void UnitCell::load(std::istream &in, const std::string &filename)
  {
    std::uint64_t mg = 0, ver = 0;
    get(in, mg), get(in, ver);
    if (mg != magic || ver != format_version)
      throw std::runtime_error("dem::UnitCell::load: " + filename + " is not a fracas DEM state (version 1)");
    get(in, cell.H);
    get(in, L);
    get(in, contact);
    get(in, damping);
    get(in, dt), get(in, t), get(in, density), get(in, skin_fraction);
    get(in, steps), get(in, rebuilds), get(in, n_threads);
    get_vec(in, s), get_vec(in, v), get_vec(in, w), get_vec(in, f), get_vec(in, tq), get_vec(in, rot);
    get_vec(in, r), get_vec(in, m), get_vec(in, inv_m), get_vec(in, inv_I);
    get(in, r_max);
    get_vec(in, nl_start), get_vec(in, nl_j), get_vec(in, nl_image), get_vec(in, nl_ft), get_vec(in, nl_fc),
      get_vec(in, nl_touch), get_vec(in, s_build);
    get(in, H_build), get(in, cutoff_skin);
    get(in, contact_stress), get(in, sum_contact_force2), get(in, n_touch);
    std::uint8_t fv = 0;
    get(in, fv);
    forces_valid = fv != 0;
    get_vec(in, x);
    if (!in)
      throw std::runtime_error("dem::UnitCell::load: truncated state file " + filename);
  }

  bool UnitCell::operator==(const UnitCell &o) const
  {
    auto same = [](const auto &a, const auto &b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
    };
    return cell.H == o.cell.H && L == o.L && t == o.t && steps == o.steps && same(s, o.s) && same(v, o.v) &&
           same(w, o.w) && same(f, o.f) && same(tq, o.tq) && same(rot, o.rot) && same(r, o.r) && same(m, o.m) &&
           same(nl_start, o.nl_start) && same(nl_j, o.nl_j) && same(nl_image, o.nl_image) &&
           same(nl_ft, o.nl_ft) && same(nl_touch, o.nl_touch) && contact_stress == o.contact_stress;
  }
} // namespace fracas::dem
