// Packing strategies, seed §5.2.2 and §5.2.4 (RSA, forced, semi-random FCC with eq. 5.1).
#include <fracas/hrsa/packing.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace fracas::hrsa
{
  Mat3 random_rotation(Rng &rng)
  {
    std::normal_distribution<double> N(0., 1.);
    Eigen::Quaterniond               q(N(rng), N(rng), N(rng), N(rng));
    q.normalize();
    return q.toRotationMatrix();
  }

  double InclusionSpec::max_bounding_radius() const
  {
    // Bound via an inclusion of the largest semi-axes (the envelope scales with them).
    const Inclusion I = make_inclusion(shape, Vec3::Zero(), Mat3::Identity(), semi_axes_max, envelope);
    return I.bounding_radius;
  }

  Inclusion InclusionSpec::draw(Rng &rng) const
  {
    std::uniform_real_distribution<double> U(0., 1.);
    Vec3                                   ax;
    if (shape == Shape::sphere)
      ax = Vec3::Constant(semi_axes_min[0] + U(rng) * (semi_axes_max[0] - semi_axes_min[0]));
    else
      for (int i = 0; i < 3; ++i)
        ax[i] = semi_axes_min[i] + U(rng) * (semi_axes_max[i] - semi_axes_min[i]);
    Mat3 R = Mat3::Identity();
    switch (orientation)
      {
        case Orientation::fixed: R = rotation_from_angles(phi, theta, psi); break;
        case Orientation::ranged:
          R = rotation_from_angles(phi + U(rng) * (phi_max - phi), theta + U(rng) * (theta_max - theta),
                                   2 * M_PI * U(rng));
          break;
        case Orientation::random: R = random_rotation(rng); break;
      }
    return make_inclusion(shape, Vec3::Zero(), R, ax, envelope);
  }

  // --- Grid ----------------------------------------------------------------------------------
  SpatialGrid::SpatialGrid(const double L, const double cell_edge, const bool periodic)
    : L_(L), periodic_(periodic)
  {
    n_ = std::max(1, int(std::floor(L / cell_edge)));
    n_ = std::min(n_, 128);
    h_ = L / n_;
    cells_.assign(std::size_t(n_) * n_ * n_, {});
  }

  template <class F>
  void SpatialGrid::for_cells(const Vec3 &x, const double reach, F f) const
  {
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d)
      {
        lo[d] = int(std::floor((x[d] - reach) / h_));
        hi[d] = int(std::floor((x[d] + reach) / h_));
        if (periodic_)
          {
            if (hi[d] - lo[d] + 1 >= n_)
              lo[d] = 0, hi[d] = n_ - 1; // the box spans the whole period
          }
        else
          lo[d] = std::max(lo[d], 0), hi[d] = std::min(hi[d], n_ - 1);
      }
    auto wrap = [this](int i) { return ((i % n_) + n_) % n_; };
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k)
          f(index(wrap(i), wrap(j), wrap(k)));
  }

  void SpatialGrid::insert(const int id, const Vec3 &x, const double reach)
  {
    for_cells(x, reach, [&](int c) { cells_[c].push_back(id); });
    if (stamp_.size() <= std::size_t(id))
      stamp_.resize(std::size_t(id) + 1, 0u);
  }

  void SpatialGrid::neighbours(const Vec3 &x, const double reach, std::vector<int> &out)
  {
    out.clear();
    ++query_;
    for_cells(x, reach, [&](int c) {
      for (const int id : cells_[c])
        if (stamp_[id] != query_)
          {
            stamp_[id] = query_;
            out.push_back(id);
          }
    });
    std::sort(out.begin(), out.end()); // deterministic, insertion order
  }

  double UnitCell::volume_fraction(const int phase) const
  {
    double V = 0;
    for (const auto &I : inclusions)
      if (I.phase == phase)
        V += I.volume();
    return V / (L * L * L);
  }

  // --- Packer --------------------------------------------------------------------------------
  Packer::Packer(const double L, const bool periodic, const double gap, const double Rmax,
                 const CheckMode mode, const bool use_grid, const double grid_cell)
    : checker_(gap, mode), grid_(L, grid_cell > 0 ? grid_cell : 2 * Rmax + gap, periodic), Rmax_(Rmax),
      use_grid_(use_grid)
  {
    if (!(L > 0) || !(Rmax > 0) || gap < 0)
      throw std::invalid_argument("Packer: need L > 0, R > 0, gap >= 0");
    cell_.L         = L;
    cell_.periodic  = periodic;
    // Two images of one inclusion can both be within reach only if L < 2 (2 Rmax + gap).
    min_image_only_ = L >= 2. * (2. * Rmax + gap);
  }

  void Packer::add(const Inclusion &inc)
  {
    Inclusion I = inc;
    if (cell_.periodic)
      {
        // Wrap the centre into [0, L)^3 (§5.2, periodic unit cells).
        Vec3 t = Vec3::Zero();
        for (int i = 0; i < 3; ++i)
          t[i] = -cell_.L * std::floor(I.center[i] / cell_.L);
        if (t.squaredNorm() > 0)
          I.translate(t);
      }
    grid_.insert(int(cell_.inclusions.size()), I.center, I.bounding_radius + 0.5 * gap());
    if (I.phase == 1)
      volume1_ += I.volume();
    cell_.inclusions.push_back(std::move(I));
  }

  bool Packer::fits(const Inclusion &cand)
  {
    const double L = cell_.L;
    if (!cell_.periodic)
      for (int i = 0; i < 3; ++i)
        {
          const Vec3 e = Vec3::Unit(i);
          if (cand.support(e)[i] > L - 0.5 * gap() || cand.support(-e)[i] < 0.5 * gap())
            return false;
        }
    if (use_grid_)
      grid_.neighbours(cand.center, cand.bounding_radius + 0.5 * gap(), scratch_);
    else
      {
        scratch_.resize(cell_.inclusions.size());
        for (std::size_t k = 0; k < scratch_.size(); ++k)
          scratch_[k] = int(k);
      }
    // Candidate copies shifted by -s for each periodic shift s of a neighbour (built lazily).
    std::array<Inclusion, 27> shifted;
    std::array<bool, 27>      built{};
    auto                      shifted_candidate = [&](int sx, int sy, int sz) -> const Inclusion & {
      const int id = (sx + 1) * 9 + (sy + 1) * 3 + (sz + 1);
      if (id == 13)
        return cand;
      if (!built[id])
        {
          shifted[id] = cand;
          shifted[id].translate(-L * Vec3(sx, sy, sz));
          built[id] = true;
        }
      return shifted[id];
    };
    for (const int j : scratch_)
      {
        const Inclusion &B = cell_.inclusions[j];
        if (!cell_.periodic)
          {
            if (checker_.overlap(cand, B))
              return false;
            continue;
          }
        if (min_image_only_)
          {
            const Vec3 d = B.center - cand.center;
            int        s[3];
            for (int i = 0; i < 3; ++i)
              s[i] = d[i] > 0.5 * L ? 1 : (d[i] < -0.5 * L ? -1 : 0);
            // B's image nearest the candidate is B - s L; equivalently shift the candidate by +s L.
            if (checker_.overlap(shifted_candidate(-s[0], -s[1], -s[2]), B))
              return false;
          }
        else
          for (int sx = -1; sx <= 1; ++sx)
            for (int sy = -1; sy <= 1; ++sy)
              for (int sz = -1; sz <= 1; ++sz)
                if (checker_.overlap(shifted_candidate(sx, sy, sz), B))
                  return false;
      }
    return true;
  }

  // --- RSA, §5.2.4 ---------------------------------------------------------------------------
  RsaReport rsa_fill(Packer &packer, const InclusionSpec &spec, const RsaOptions &opt, Rng &rng)
  {
    RsaReport                              rep;
    std::uniform_real_distribution<double> U(0., 1.);
    const double                           L = packer.cell().L;
    long                                   consecutive_failures = 0;
    while (packer.fraction() < opt.target_fraction && rep.placed < opt.max_inclusions)
      {
        Inclusion shape  = spec.draw(rng);
        bool      placed = false;
        for (long t = 0; t < opt.trials_per_inclusion && !placed; ++t)
          {
            ++rep.trials;
            Inclusion cand = shape;
            cand.translate(Vec3(U(rng) * L, U(rng) * L, U(rng) * L));
            if (packer.fits(cand))
              {
                packer.add(cand);
                placed = true;
              }
          }
        if (placed)
          {
            ++rep.placed;
            consecutive_failures = 0;
          }
        else
          {
            ++rep.discarded;
            if (++consecutive_failures >= opt.max_failed_inclusions)
              {
                rep.jammed = true;
                break;
              }
          }
      }
    rep.fraction = packer.fraction();
    return rep;
  }

  RsaReport forced_fill(Packer &packer, const std::vector<InclusionSpec> &stages, const RsaOptions &opt, Rng &rng)
  {
    RsaReport total;
    for (const auto &spec : stages)
      {
        const RsaReport r = rsa_fill(packer, spec, opt, rng);
        total.placed += r.placed;
        total.discarded += r.discarded;
        total.trials += r.trials;
        total.jammed = r.jammed;
        if (!r.jammed)
          break; // target reached
      }
    total.fraction = packer.fraction();
    return total;
  }

  // --- Semi-random packing, §5.2.2 -----------------------------------------------------------
  double eq51_predefined_fraction(const double phi)
  {
    double a, b;
    if (phi < 0.55)
      return 0.;
    if (phi <= 0.60)
      a = 4.4, b = 2.34;
    else if (phi <= 0.70)
      a = 3.0, b = 1.5;
    else if (phi <= 0.74)
      a = 2.0, b = 0.80;
    else
      return 0.74; // the seed's "0 and 0.74": the full FCC arrangement
    return (a - b / phi) * phi;
  }

  void fcc_seed(Packer &packer, const int nc, const double phi_pre, Rng &rng)
  {
    if (nc < 1 || !(phi_pre > 0) || phi_pre > M_PI / (3. * std::sqrt(2.)) + 1e-12)
      throw std::invalid_argument("fcc_seed: need nc >= 1 and 0 < phi_pre <= 0.7405");
    const double L = packer.cell().L, a = L / nc;
    // 4 spheres per cubic FCC cell: 4 (4/3 pi r^3) / a^3 = phi_pre.
    const double r = std::cbrt(phi_pre * a * a * a * 3. / (16. * M_PI));
    std::uniform_real_distribution<double> U(0., 1.);
    const Vec3   origin(U(rng) * a, U(rng) * a, U(rng) * a);
    const Vec3   basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < nc; ++j)
        for (int k = 0; k < nc; ++k)
          for (const auto &bv : basis)
            packer.add(make_inclusion(Shape::sphere, origin + a * (Vec3(i, j, k) + bv), Mat3::Identity(),
                                      Vec3::Constant(r)));
  }
} // namespace fracas::hrsa
