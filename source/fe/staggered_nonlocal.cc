// The staggered nonlocal operator (seed eqs. 4.41-4.45): neighbour sets by binning, normalized
// bell-kernel weights (eq. 4.42, the bell kernel of eq. 4.41 as damage::bell_weight), ghost
// quadrature points across MPI ranks. See include/fracas/fe/staggered_nonlocal.h.
#include <deal.II/base/mpi.h>

#include <fracas/fe/staggered_nonlocal.h>
#include <fracas/material/nonlocal_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace fracas
{
  namespace
  {
    template <int dim>
    double distance_to_box(const dealii::Point<dim> &x, const double *lo, const double *hi)
    {
      double d2 = 0;
      for (int d = 0; d < dim; ++d)
        {
          const double e = std::max({lo[d] - x[d], 0., x[d] - hi[d]});
          d2 += e * e;
        }
      return std::sqrt(d2);
    }

    /** MemAvailable of /proc/meminfo in bytes, 0 where it cannot be read. */
    double available_memory_bytes()
    {
      std::ifstream in("/proc/meminfo");
      std::string   key, unit;
      double        kb = 0.;
      while (in >> key >> kb >> unit)
        if (key == "MemAvailable:")
          return kb * 1024.;
      return 0.;
    }

    std::string radius_message(const double R)
    {
      std::ostringstream s;
      s << "the nonlocal radius R = " << R << " m";
      return s.str();
    }

    std::string format_gb(const double bytes)
    {
      std::ostringstream s;
      s << std::setprecision(3) << bytes / (1024. * 1024. * 1024.);
      return s.str();
    }

    std::string format_count(const double n)
    {
      std::ostringstream s;
      s << std::setprecision(3) << n;
      return s.str();
    }
  } // namespace

  template <int dim>
  StaggeredNonlocal<dim>::StaggeredNonlocal(MPI_Comm comm, const std::vector<dealii::Point<dim>> &x,
                                            const double R, const double gaussian_length,
                                            const std::vector<double> &volumes)
    : comm(comm)
    , R(R)
    , gaussian_length(gaussian_length)
    , n_local(x.size())
  {
    if (!(R > 0.) || !std::isfinite(R))
      throw std::invalid_argument("the nonlocal radius must be positive and finite, got " + std::to_string(R));
    if (!volumes.empty() && volumes.size() != x.size())
      throw std::invalid_argument("StaggeredNonlocal: one volume per position expected");
    int rank = 0, n_ranks = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &n_ranks);

    // ---- ghost points: owned points within R of another rank's bounding box --------------
    std::vector<double> box(2 * dim), boxes(2 * dim * n_ranks);
    for (int d = 0; d < dim; ++d)
      {
        box[d]       = std::numeric_limits<double>::max();
        box[dim + d] = -std::numeric_limits<double>::max();
      }
    for (const auto &p : x)
      for (int d = 0; d < dim; ++d)
        {
          box[d]       = std::min(box[d], p[d]);
          box[dim + d] = std::max(box[dim + d], p[d]);
        }
    MPI_Allgather(box.data(), 2 * dim, MPI_DOUBLE, boxes.data(), 2 * dim, MPI_DOUBLE, comm);
    std::vector<int>                       send_count(n_ranks, 0), recv_counts(n_ranks, 0);
    std::vector<std::vector<unsigned int>> to_send(n_ranks);
    for (int r = 0; r < n_ranks; ++r)
      if (r != rank && boxes[2 * dim * r] <= boxes[2 * dim * r + dim]) // rank r has points
        {
          for (unsigned int i = 0; i < n_local; ++i)
            if (distance_to_box<dim>(x[i], &boxes[2 * dim * r], &boxes[2 * dim * r + dim]) < R)
              to_send[r].push_back(i);
          send_count[r] = to_send[r].size();
        }
    MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
    for (int r = 0; r < n_ranks; ++r)
      {
        if (send_count[r] > 0)
          {
            send_ranks.push_back(r);
            send_points.push_back(to_send[r]);
          }
        if (recv_counts[r] > 0)
          {
            recv_ranks.push_back(r);
            recv_offset.push_back(ghost_positions.size());
            recv_count.push_back(recv_counts[r]);
            ghost_positions.resize(ghost_positions.size() + recv_counts[r]);
          }
      }
    // Volumes travel with the positions (one more double per point) when they are given. The
    // request is the same on every rank; a rank without points has no volumes either way.
    int any_weighted = volumes.empty() ? 0 : 1;
    MPI_Allreduce(MPI_IN_PLACE, &any_weighted, 1, MPI_INT, MPI_MAX, comm);
    if (any_weighted && volumes.empty() && n_local > 0)
      throw std::invalid_argument("StaggeredNonlocal: volumes given on some ranks only");
    const unsigned int stride = dim + (any_weighted ? 1 : 0);
    std::vector<double> ghost_volumes;
    {
      std::vector<MPI_Request>         requests;
      std::vector<std::vector<double>> send_buffers(send_ranks.size());
      std::vector<double>              recv_buffer(ghost_positions.size() * stride);
      for (unsigned int k = 0; k < recv_ranks.size(); ++k)
        {
          requests.emplace_back();
          MPI_Irecv(&recv_buffer[recv_offset[k] * stride], recv_count[k] * stride, MPI_DOUBLE,
                    recv_ranks[k], 4401, comm, &requests.back());
        }
      for (unsigned int k = 0; k < send_ranks.size(); ++k)
        {
          for (const unsigned int i : send_points[k])
            {
              for (int d = 0; d < dim; ++d)
                send_buffers[k].push_back(x[i][d]);
              if (any_weighted)
                send_buffers[k].push_back(volumes[i]);
            }
          requests.emplace_back();
          MPI_Isend(send_buffers[k].data(), send_buffers[k].size(), MPI_DOUBLE, send_ranks[k],
                    4401, comm, &requests.back());
        }
      MPI_Waitall(requests.size(), requests.data(), MPI_STATUSES_IGNORE);
      if (any_weighted)
        ghost_volumes.resize(ghost_positions.size());
      for (unsigned int g = 0; g < ghost_positions.size(); ++g)
        {
          for (int d = 0; d < dim; ++d)
            ghost_positions[g][d] = recv_buffer[g * stride + d];
          if (any_weighted)
            ghost_volumes[g] = recv_buffer[g * stride + dim];
        }
    }
    const auto volume = [&](const unsigned int j) {
      return !any_weighted ? 1. : j < n_local ? volumes[j] : ghost_volumes[j - n_local];
    };

    // ---- bins of size R over owned + ghost points ------------------------------------------
    const unsigned int n_all = n_local + ghost_positions.size();
    const auto         pos   = [&](const unsigned int j) -> const dealii::Point<dim> & {
      return j < n_local ? x[j] : ghost_positions[j - n_local];
    };
    double lo[3] = {0, 0, 0};
    if (n_all > 0)
      for (int d = 0; d < dim; ++d)
        {
          lo[d] = pos(0)[d];
          for (unsigned int j = 1; j < n_all; ++j)
            lo[d] = std::min(lo[d], pos(j)[d]);
        }
    const auto key = [&](const long *b) {
      long k = 0;
      for (int d = 0; d < dim; ++d)
        k = k * 2000003L + b[d];
      return k;
    };
    const auto bin_of = [&](const dealii::Point<dim> &p, long *b) {
      for (int d = 0; d < dim; ++d)
        b[d] = static_cast<long>(std::floor((p[d] - lo[d]) / R));
    };
    std::unordered_map<long, std::vector<unsigned int>> bins;
    bins.reserve(n_all);
    for (unsigned int j = 0; j < n_all; ++j)
      {
        long b[3];
        bin_of(pos(j), b);
        bins[key(b)].push_back(j);
      }

    // ---- normalized weights, eq. 4.42, over the points that exist -------------------------
    row.assign(1, 0);
    self.resize(n_local);
    sym_scale.resize(n_local);
    start.resize(n_local);
    double mean_estimate = 0.;
    // Reserve the CSR from the mean point density (a ball of radius R around each point), so that
    // it is not copied while it grows (at R = 6 h it holds ~430 entries per point).
    if (n_all > 1)
      {
        double volume = 1.;
        for (int d = 0; d < dim; ++d)
          {
            double hi = pos(0)[d];
            for (unsigned int j = 1; j < n_all; ++j)
              hi = std::max(hi, pos(j)[d]);
            volume *= std::max(hi - lo[d], R);
          }
        const double ball = dim == 2 ? M_PI * R * R : 4. / 3. * M_PI * R * R * R;
        mean_estimate     = std::min<double>(n_all, 1.1 * n_all * ball / volume);
      }
    // A huge R: every point neighbours most of the body and the CSR grows as n^2. Refuse it
    // (collectively, on the estimate summed over the ranks) before allocating, when it would
    // take more than half of the memory this machine has available.
    {
      double bytes = n_local * mean_estimate * (sizeof(unsigned int) + sizeof(double));
      MPI_Allreduce(MPI_IN_PLACE, &bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
      const double available = available_memory_bytes();
      if (available > 0. && bytes > 0.5 * available)
        throw std::length_error(radius_message(R) + " gives about " + format_count(mean_estimate) +
                                " neighbours per quadrature point: the weights would take about " +
                                format_gb(bytes) + " GB, more than half of the " + format_gb(available) +
                                " GB available. R is meant to be a few element sizes (the "
                                "characteristic length of the material)");
    }
    try
      {
        col.reserve(static_cast<std::size_t>(n_local * mean_estimate));
        weight.reserve(static_cast<std::size_t>(n_local * mean_estimate));
      }
    catch (const std::bad_alloc &)
      {
        throw std::length_error(radius_message(R) + ": the neighbour weights (about " +
                                format_count(mean_estimate) +
                                " per quadrature point) cannot be allocated");
      }
    std::vector<unsigned int> idx;
    std::vector<double>       w;
    const double              R2_reject = (R * (1. + 1e-9)) * (R * (1. + 1e-9));
    for (unsigned int i = 0; i < n_local; ++i)
      {
        long b[3], c[3];
        bin_of(x[i], b);
        idx.clear();
        w.clear();
        double       sum = 0., w_self = 0.;
        const int    n_cells = dim == 2 ? 9 : 27;
        for (int n = 0; n < n_cells; ++n)
          {
            int m = n;
            for (int d = 0; d < dim; ++d)
              {
                c[d] = b[d] + (m % 3) - 1;
                m /= 3;
              }
            const auto it = bins.find(key(c));
            if (it == bins.end())
              continue;
            for (const unsigned int j : it->second)
              {
                // Most candidates of the 3^dim bins lie outside R: reject them on the squared
                // distance (with a margin, so that the test on r below decides every
                // borderline case exactly as before), before the square root.
                const double r2 = x[i].distance_square(pos(j));
                if (r2 > R2_reject)
                  continue;
                const double r = std::sqrt(r2);
                if (r >= R)
                  continue;
                const double q = 1. - r * r / (R * R); // eq. 4.41, as damage::bell_weight
                double a = gaussian_length > 0. ?
                             std::exp(-r * r / (gaussian_length * gaussian_length)) :
                             q * q;
                if (any_weighted)
                  a *= volume(j);
                sum += a;
                if (j == i)
                  w_self = a;
                else
                  {
                    idx.push_back(j);
                    w.push_back(a);
                  }
              }
          }
        // sum >= alpha(0) V_I > 0: the point itself is always in its neighbourhood (eq. 4.43).
        self[i] = w_self / sum;
        // alpha(0) = 1, so w_self = V_I and D_I V_I = w_self^2 / self_I.
        sym_scale[i] = w_self / std::sqrt(self[i]);
        {
          std::uint64_t z = 0x9e3779b97f4a7c15ULL;
          for (int d = 0; d < dim; ++d)
            {
              z ^= static_cast<std::uint64_t>(std::llround(x[i][d] * 1e9)) + 0x9e3779b97f4a7c15ULL + (z << 6) + (z >> 2);
              z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
              z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
              z ^= z >> 31;
            }
          start[i] = (z & 1ULL) ? 1. : -1.;
        }
        for (unsigned int k = 0; k < idx.size(); ++k)
          {
            col.push_back(idx[k]);
            weight.push_back(w[k] / sum);
          }
        row.push_back(col.size());
      }

    // Ghost columns transposed (which owned rows hold ghost g), for apply()'s row selection.
    const unsigned int n_ghosts = ghost_positions.size();
    ghost_row_start.assign(n_ghosts + 1, 0);
    for (const unsigned int j : col)
      if (j >= n_local)
        ++ghost_row_start[j - n_local + 1];
    for (unsigned int g = 0; g < n_ghosts; ++g)
      ghost_row_start[g + 1] += ghost_row_start[g];
    ghost_rows.resize(ghost_row_start[n_ghosts]);
    {
      std::vector<unsigned int> fill(ghost_row_start.begin(), ghost_row_start.end() - 1);
      for (unsigned int i = 0; i < n_local; ++i)
        for (unsigned int k = row[i]; k < row[i + 1]; ++k)
          if (col[k] >= n_local)
            ghost_rows[fill[col[k] - n_local]++] = i;
    }
  }

  template <int dim>
  void StaggeredNonlocal<dim>::neighbours(const unsigned int i, std::vector<unsigned int> &index,
                                          std::vector<double> &w) const
  {
    index.assign(col.begin() + row[i], col.begin() + row[i + 1]);
    w.assign(weight.begin() + row[i], weight.begin() + row[i + 1]);
  }

  template <int dim>
  std::vector<double> StaggeredNonlocal<dim>::exchange(const std::vector<double> &values,
                                                       const unsigned int n_comp) const
  {
    if (values.size() != std::size_t(n_local) * n_comp)
      throw std::invalid_argument("StaggeredNonlocal: values must have n_owned x n_comp entries");
    std::vector<double>              ghosts(ghost_positions.size() * n_comp);
    std::vector<std::vector<double>> send_buffers(send_ranks.size());
    std::vector<MPI_Request>         requests;
    requests.reserve(recv_ranks.size() + send_ranks.size());
    for (unsigned int k = 0; k < recv_ranks.size(); ++k)
      {
        requests.emplace_back();
        MPI_Irecv(&ghosts[recv_offset[k] * n_comp], recv_count[k] * n_comp, MPI_DOUBLE,
                  recv_ranks[k], 4402, comm, &requests.back());
      }
    for (unsigned int k = 0; k < send_ranks.size(); ++k)
      {
        send_buffers[k].reserve(send_points[k].size() * n_comp);
        for (const unsigned int i : send_points[k])
          for (unsigned int c = 0; c < n_comp; ++c)
            send_buffers[k].push_back(values[i * n_comp + c]);
        requests.emplace_back();
        MPI_Isend(send_buffers[k].data(), send_buffers[k].size(), MPI_DOUBLE, send_ranks[k], 4402,
                  comm, &requests.back());
      }
    MPI_Waitall(requests.size(), requests.data(), MPI_STATUSES_IGNORE);
    return ghosts;
  }

  template <int dim>
  void StaggeredNonlocal<dim>::apply(const std::vector<double> &values, const unsigned int n_comp,
                                     std::vector<double> &self_weights,
                                     std::vector<double> &shares) const
  {
    const std::vector<double> ghosts = exchange(values, n_comp);
    self_weights                     = self;
    shares.assign(std::size_t(n_local) * n_comp, 0.);

    // Rows to sum: those holding a point whose value is not zero (NaN counts as non-zero, so a
    // bad value still propagates). Every other share is a sum of exact zeros.
    const auto nonzero = [n_comp](const double *v) {
      for (unsigned int c = 0; c < n_comp; ++c)
        if (v[c] != 0.)
          return true;
      return false;
    };
    // The rows to sum are kept from call to call: a point is looked at once, the first time its
    // value is not zero, and then marks the rows that hold it for good. A row marked for a point
    // whose value is zero again sums zeros, which is still exact; for the softening strains
    // (never zero again once non-zero) the marked rows are exactly the rows that need summing.
    const unsigned int n_ghosts = ghost_positions.size();
    if (point_seen.size() != n_local + n_ghosts)
      {
        point_seen.assign(n_local + n_ghosts, 0);
        row_marked.assign(n_local, 0);
        marked_rows.clear();
      }
    const auto mark = [&](const unsigned int i) {
      if (!row_marked[i])
        {
          row_marked[i] = 1;
          marked_rows.push_back(i);
        }
    };
    unsigned int active = 0;
    for (unsigned int j = 0; j < n_local; ++j)
      if (nonzero(&values[std::size_t(j) * n_comp]))
        {
          ++active;
          if (!point_seen[j])
            {
              point_seen[j] = 1;
              // The pattern is symmetric among owned points (|x_I - x_J| < R both ways), so row
              // j lists the owned rows that hold j.
              for (unsigned int k = row[j]; k < row[j + 1]; ++k)
                if (col[k] < n_local)
                  mark(col[k]);
            }
        }
    for (unsigned int g = 0; g < n_ghosts; ++g)
      if (nonzero(&ghosts[std::size_t(g) * n_comp]))
        {
          ++active;
          if (!point_seen[n_local + g])
            {
              point_seen[n_local + g] = 1;
              for (unsigned int t = ghost_row_start[g]; t < ghost_row_start[g + 1]; ++t)
                mark(ghost_rows[t]);
            }
        }
    last_active = active;
    last_rows_visited = marked_rows.size();

    // A neighbour never seen non-zero is zero now: its term would add +0, so it is skipped
    // (the sum of the others keeps its order, and its bits).
    for (const unsigned int i : marked_rows)
      for (unsigned int k = row[i]; k < row[i + 1]; ++k)
        {
          const unsigned int j = col[k];
          if (!point_seen[j])
            continue;
          const double *v = j < n_local ? &values[std::size_t(j) * n_comp] :
                                          &ghosts[std::size_t(j - n_local) * n_comp];
          for (unsigned int c = 0; c < n_comp; ++c)
            shares[std::size_t(i) * n_comp + c] += weight[k] * v[c]; // eq. 4.45, J != I at step n
        }
  }

  template <int dim>
  double StaggeredNonlocal<dim>::smallest_eigenvalue_bound(const unsigned int iterations) const
  {
    const double        c = 0.55; // c - lambda_min dominates |c - 1| while lambda_min < 2 c - 1 = 0.1
    std::vector<double> u(start), v(n_local), Su(n_local);
    double              lowest = 1.;
    for (unsigned int it = 0; it < iterations; ++it)
      {
        double uu = 0.;
        for (const double a : u)
          uu += a * a;
        MPI_Allreduce(MPI_IN_PLACE, &uu, 1, MPI_DOUBLE, MPI_SUM, comm);
        if (!(uu > 0.))
          break;
        const double inv = 1. / std::sqrt(uu);
        for (unsigned int i = 0; i < n_local; ++i)
          {
            u[i] *= inv;
            v[i] = u[i] / sym_scale[i];
          }
        // S u = Y alpha* (Y^-1 u), over the owned rows and the ghosts' values
        const std::vector<double> g = exchange(v, 1);
        double                    uSu = 0.;
        for (unsigned int i = 0; i < n_local; ++i)
          {
            double a = self[i] * v[i];
            for (unsigned int k = row[i]; k < row[i + 1]; ++k)
              a += weight[k] * (col[k] < n_local ? v[col[k]] : g[col[k] - n_local]);
            Su[i] = sym_scale[i] * a;
            uSu += u[i] * Su[i];
          }
        MPI_Allreduce(MPI_IN_PLACE, &uSu, 1, MPI_DOUBLE, MPI_SUM, comm);
        lowest = std::min(lowest, uSu);
        for (unsigned int i = 0; i < n_local; ++i)
          u[i] = c * u[i] - Su[i];
      }
    return lowest;
  }

  template <int dim>
  std::vector<double> StaggeredNonlocal<dim>::average(const std::vector<double> &values,
                                                      const unsigned int n_comp) const
  {
    std::vector<double> s, share;
    apply(values, n_comp, s, share);
    for (unsigned int i = 0; i < n_local; ++i)
      for (unsigned int c = 0; c < n_comp; ++c)
        share[i * n_comp + c] += s[i] * values[i * n_comp + c];
    return share;
  }

  template <int dim>
  NonlocalPointField<dim>::NonlocalPointField(MPI_Comm comm,
                                              const std::vector<dealii::Point<dim>> &positions,
                                              std::vector<std::vector<double> *> committed,
                                              const NonlocalRequest &request,
                                              std::vector<std::vector<double> *> trial,
                                              const std::vector<double> &volumes)
    : nonlocal(comm, positions, request.radius, request.gaussian_length,
               request.volume_weights ? volumes : std::vector<double>{})
    , committed(std::move(committed))
    , trial(std::move(trial))
    , request(request)
    , comm(comm)
  {
    if (this->committed.size() != positions.size())
      throw std::invalid_argument("NonlocalPointField: one state vector per position expected");
    if (!this->trial.empty() && this->trial.size() != positions.size())
      throw std::invalid_argument("NonlocalPointField: one trial state vector per position expected");
  }

  template <int dim>
  void NonlocalPointField<dim>::apply_from(const std::vector<std::vector<double> *> &from)
  {
    const unsigned int nc = request.field.size();
    values.resize(from.size() * nc);
    for (unsigned int i = 0; i < from.size(); ++i)
      for (unsigned int c = 0; c < nc; ++c)
        values[i * nc + c] = (*from[i])[request.field[c]];
    nonlocal.apply(values, nc, self_weights, shares);
    ++updates;
    rows_visited_sum += nonlocal.rows_visited();
  }

  template <int dim>
  void NonlocalPointField<dim>::update()
  {
    apply_from(committed);
    const unsigned int nc = request.field.size();
    for (unsigned int i = 0; i < committed.size(); ++i)
      {
        std::vector<double> &s = *committed[i];
        s[request.self_weight] = self_weights[i];
        for (unsigned int c = 0; c < nc; ++c)
          s[request.share + c] = shares[i * nc + c];
      }
  }

  template <int dim>
  double NonlocalPointField<dim>::refresh()
  {
    if (trial.size() != committed.size())
      throw std::logic_error("NonlocalPointField::refresh: built without the trial states");
    apply_from(trial);
    const unsigned int nc     = request.field.size();
    double             change = 0., scale = 0.;
    for (unsigned int i = 0; i < committed.size(); ++i)
      {
        std::vector<double> &s = *committed[i];
        for (unsigned int c = 0; c < nc; ++c)
          {
            const double v = shares[i * nc + c];
            change         = std::max(change, std::abs(v - s[request.share + c]));
            scale          = std::max(scale, std::abs(v));
            s[request.share + c] = v;
          }
      }
    change = dealii::Utilities::MPI::max(change, comm);
    scale  = dealii::Utilities::MPI::max(scale, comm);
    return scale > 0. ? change / scale : 0.;
  }

  template class StaggeredNonlocal<2>;
  template class StaggeredNonlocal<3>;
  template class NonlocalPointField<2>;
  template class NonlocalPointField<3>;
} // namespace fracas
