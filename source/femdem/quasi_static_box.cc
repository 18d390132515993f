// Quasi-static structured-box FE problem with one-point hexes (see quasi_static_box.h).
#include <fracas/core/input_error.h>
#include <fracas/femdem/quasi_static_box.h>
#include <fracas/femdem/rve_lookup.h>
#include <fracas/rve/rve_driven.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace fracas::femdem
{
  QuasiStaticBox::QuasiStaticBox(Material<3> &m, const std::array<double, 3> &lengths,
                                 const std::array<unsigned, 3> &cells, const double hourglass)
    : material(m), L(lengths), n(cells), kappa(hourglass)
  {
    for (int d = 0; d < 3; ++d)
      {
        if (n[d] == 0 || !(L[d] > 0))
          throw std::invalid_argument("QuasiStaticBox: need positive lengths and cell counts");
        h[d] = L[d] / n[d];
      }
    n_nodes = (n[0] + 1) * (n[1] + 1) * (n[2] + 1);
    n_el    = n[0] * n[1] * n[2];
    n_dof   = 3 * n_nodes;
    V       = h[0] * h[1] * h[2];
    auto id = [&](unsigned i, unsigned j, unsigned k) { return i + (n[0] + 1) * (j + (n[1] + 1) * k); };
    x.resize(n_nodes);
    for (unsigned k = 0; k <= n[2]; ++k)
      for (unsigned j = 0; j <= n[1]; ++j)
        for (unsigned i = 0; i <= n[0]; ++i)
          x[id(i, j, k)] = dealii::Point<3>(i * h[0], j * h[1], k * h[2]);
    for (unsigned k = 0; k < n[2]; ++k)
      for (unsigned j = 0; j < n[1]; ++j)
        for (unsigned i = 0; i < n[0]; ++i)
          {
            std::array<unsigned, 8> e;
            for (unsigned a = 0; a < 8; ++a)
              e[a] = id(i + (a & 1), j + ((a >> 1) & 1), k + ((a >> 2) & 1));
            el.push_back(e);
            centres.emplace_back((i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]);
          }
    // centroid gradients of the trilinear shape functions and the hourglass base vectors
    // (for a rectangular box the Flanagan-Belytschko gamma vectors equal them)
    double bb = 0.;
    for (unsigned a = 0; a < 8; ++a)
      {
        const double s[3] = {(a & 1) ? 1. : -1., (a & 2) ? 1. : -1., (a & 4) ? 1. : -1.};
        for (int d = 0; d < 3; ++d)
          {
            dN[a][d] = s[d] / (4. * h[d]);
            bb += dN[a][d] * dN[a][d];
          }
        gam[0][a] = s[0] * s[1];
        gam[1][a] = s[1] * s[2];
        gam[2][a] = s[2] * s[0];
        gam[3][a] = s[0] * s[1] * s[2];
      }
    const auto C    = material.elastic_stiffness();
    double     cmax = 0.;
    for (unsigned i = 0; i < 3; ++i)
      cmax = std::max(cmax, C[i][i][i][i]);
    k_hg = kappa * cmax * V * bb / 8.;

    const unsigned int ns = material.n_state_variables();
    q_committed.assign(n_el, std::vector<double>(ns, 0.));
    for (auto &q : q_committed)
      material.initialize_state(dealii::ArrayView<double>(q.data(), q.size()));
    q_trial = q_committed;
    sig.assign(n_el, {});
    eps_c.assign(n_el, {});
    eps_trial = eps_c;
    sig_trial = sig;
    u   = Eigen::VectorXd::Zero(n_dof);
    u_c = u;
    f_ext = Eigen::VectorXd::Zero(n_dof);
    F     = Eigen::VectorXd::Zero(n_dof);
    prescribed.assign(n_dof, -1);
  }

  bool QuasiStaticBox::on_face(const unsigned node, const Face f) const
  {
    const int    axis  = f / 2;
    const double bound = (f % 2) ? L[axis] : 0.;
    return std::abs(x[node][axis] - bound) < 1e-9 * L[axis];
  }

  void QuasiStaticBox::set_boundary_conditions(const std::vector<Displacement> &d, const std::vector<Pressure> &p,
                                               const std::vector<Tie> &ties)
  {
    disp = d;
    pres = p;
    prescribed.assign(n_dof, -1);
    for (unsigned b = 0; b < disp.size(); ++b)
      for (unsigned v = 0; v < n_nodes; ++v)
        if (on_face(v, disp[b].face))
          {
            const auto &bc = disp[b];
            if (bc.range_axis >= 0 && (x[v][bc.range_axis] < bc.lo - 1e-12 || x[v][bc.range_axis] > bc.hi + 1e-12))
              continue;
            prescribed[3 * v + bc.component] = b;
          }
    // unknowns: one per free dof, except that the free dofs of a tied face component share one
    std::vector<int> group(n_dof, -1);
    for (unsigned t = 0; t < ties.size(); ++t)
      for (unsigned v = 0; v < n_nodes; ++v)
        if (on_face(v, ties[t].face) && prescribed[3 * v + ties[t].component] < 0)
          group[3 * v + ties[t].component] = t;
    unknowns.clear();
    std::vector<int> unknown_of_tie(ties.size(), -1);
    for (unsigned i = 0; i < n_dof; ++i)
      if (prescribed[i] < 0)
        {
          if (group[i] < 0)
            unknowns.push_back({i});
          else if (unknown_of_tie[group[i]] < 0)
            {
              unknown_of_tie[group[i]] = unknowns.size();
              unknowns.push_back({i});
            }
          else
            unknowns[unknown_of_tie[group[i]]].push_back(i);
        }
    // pressure loads: -p n A/4 on the four nodes of each element face
    f_ext.setZero();
    for (const auto &pr : pres)
      {
        const int    axis = pr.face / 2;
        const double sign = (pr.face % 2) ? 1. : -1.;
        const double A    = V / h[axis];
        for (const auto &e : el)
          {
            unsigned on = 0;
            for (unsigned a = 0; a < 8; ++a)
              on += on_face(e[a], pr.face);
            if (on == 4)
              for (unsigned a = 0; a < 8; ++a)
                if (on_face(e[a], pr.face))
                  f_ext[3 * e[a] + axis] += -pr.p * sign * A / 4.;
          }
      }
    assemble_initial_jacobian();
  }

  void QuasiStaticBox::set_tolerance(const double t, const double s, const unsigned int m)
  {
    tol       = t;
    sigma_ref = s;
    max_it    = m;
  }

  namespace
  {
    const char *const singular_message =
      "QuasiStaticBox: the elastic stiffness K_0 on the free dofs is singular (the displacement "
      "conditions leave a rigid-body motion free)";
  }

  void QuasiStaticBox::assemble_initial_jacobian()
  {
    // K_0 = sum_e V B^T C B + hourglass stiffness, restricted to the free dofs (a tied group's
    // rows and columns summed): inverted densely up to dense_limit_ free dofs, else factorized.
    const auto     C  = material.elastic_stiffness();
    const unsigned nf = unknowns.size();
    auto element_entry = [&](unsigned a, unsigned b, unsigned i, unsigned k) {
      double kab = 0.;
      for (unsigned j = 0; j < 3; ++j)
        for (unsigned l = 0; l < 3; ++l)
          kab += dN[a][j] * C[i][j][k][l] * dN[b][l];
      kab *= V;
      if (i == k)
        for (unsigned m = 0; m < 4; ++m)
          kab += k_hg * gam[m][a] * gam[m][b];
      return kab;
    };
    sparse = nf > dense_limit_;
    qa.clear();
    qb.clear();
    if (sparse)
      {
        std::vector<int> unknown_of(n_dof, -1);
        for (unsigned k = 0; k < nf; ++k)
          for (const unsigned i : unknowns[k])
            unknown_of[i] = k;
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(std::size_t(el.size()) * 576);
        for (const auto &e : el)
          for (unsigned a = 0; a < 8; ++a)
            for (unsigned b = 0; b < 8; ++b)
              for (unsigned i = 0; i < 3; ++i)
                for (unsigned k = 0; k < 3; ++k)
                  {
                    const int r = unknown_of[3 * e[a] + i], c = unknown_of[3 * e[b] + k];
                    if (r >= 0 && c >= 0)
                      t.emplace_back(r, c, element_entry(a, b, i, k));
                  }
        Eigen::SparseMatrix<double> Kf(nf, nf);
        Kf.setFromTriplets(t.begin(), t.end());
        K0f.compute(Kf);
        // a zero pivot is reported; a rigid-body mode left free shows as a pivot at rounding level
        if (K0f.info() != Eigen::Success ||
            !(K0f.vectorD().cwiseAbs().minCoeff() > 1e-13 * K0f.vectorD().cwiseAbs().maxCoeff()))
          throw std::runtime_error(singular_message);
        Jinv.resize(0, 0);
        K0inv.resize(0, 0);
        return;
      }
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n_dof, n_dof);
    for (const auto &e : el)
      for (unsigned a = 0; a < 8; ++a)
        for (unsigned b = 0; b < 8; ++b)
          for (unsigned i = 0; i < 3; ++i)
            for (unsigned k = 0; k < 3; ++k)
              K(3 * e[a] + i, 3 * e[b] + k) += element_entry(a, b, i, k);
    Eigen::MatrixXd Kf = Eigen::MatrixXd::Zero(nf, nf);
    for (unsigned i = 0; i < nf; ++i)
      for (unsigned j = 0; j < nf; ++j)
        for (const unsigned a : unknowns[i])
          for (const unsigned b : unknowns[j])
            Kf(i, j) += K(a, b);
    if (nf)
      {
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Kf);
        if (!(lu.rcond() > 1e-13))
          throw std::runtime_error(singular_message);
        Jinv = lu.inverse();
      }
    else
      Jinv = Eigen::MatrixXd();
    K0inv = Jinv;
  }

  Eigen::VectorXd QuasiStaticBox::apply_inverse(const Eigen::VectorXd &v) const
  {
    if (!sparse)
      return Jinv * v;
    Eigen::VectorXd w = K0f.solve(v);
    for (std::size_t i = 0; i < qa.size(); ++i)
      w += qa[i] * qb[i].dot(v);
    return w;
  }

  void QuasiStaticBox::broyden_update(const Eigen::VectorXd &s, const Eigen::VectorXd &y)
  {
    // good Broyden update of the inverse: J += (s - J y) (s^T J) / (s^T J y)
    const Eigen::VectorXd Jy  = apply_inverse(y);
    const double          den = s.dot(Jy);
    if (!(std::abs(den) > 1e-300))
      return;
    if (!sparse)
      {
        Jinv += (s - Jy) * (s.transpose() * Jinv) / den;
        return;
      }
    if (qa.size() >= update_limit()) // the pairs would outgrow their memory budget: restart
      {                                // from K_0 (the dense path keeps its matrix instead)
        qa.clear();
        qb.clear();
        broyden_update(s, y);
        return;
      }
    Eigen::VectorXd b = K0f.solve(s); // J^T s, K_0 symmetric
    for (std::size_t i = 0; i < qa.size(); ++i)
      b += qb[i] * qa[i].dot(s);
    qa.push_back((s - Jy) / den);
    qb.push_back(std::move(b));
  }

  void QuasiStaticBox::reset_inverse()
  {
    if (sparse)
      {
        qa.clear();
        qb.clear();
      }
    else
      Jinv = K0inv;
  }

  Eigen::VectorXd QuasiStaticBox::internal_force(const Eigen::VectorXd &un)
  {
    MaterialInputs<3>  in(n_el);
    MaterialOutputs<3> out(n_el);
    for (unsigned e = 0; e < n_el; ++e)
      {
        dealii::SymmetricTensor<2, 3> eps;
        for (unsigned a = 0; a < 8; ++a)
          for (unsigned i = 0; i < 3; ++i)
            for (unsigned j = i; j < 3; ++j)
              eps[i][j] += 0.5 * (un[3 * el[e][a] + i] * dN[a][j] + un[3 * el[e][a] + j] * dN[a][i]);
        eps_trial[e]           = eps;
        in.strain[e]           = eps;
        in.strain_increment[e] = eps - eps_c[e];
        in.position[e]         = centres[e];
        q_trial[e]             = q_committed[e];
        in.committed[e]        = dealii::ArrayView<const double>(q_committed[e].data(), q_committed[e].size());
        in.state[e]            = dealii::ArrayView<double>(q_trial[e].data(), q_trial[e].size());
      }
    in.element_size = std::cbrt(V);
    in.time         = 0.;
    in.time_step    = 1.;
    material.evaluate(in, out);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n_dof);
    for (unsigned e = 0; e < n_el; ++e)
      {
        sig_trial[e] = out.stress[e];
        for (unsigned i = 0; i < 3; ++i)
          for (unsigned j = 0; j < 3; ++j)
            if (!std::isfinite(out.stress[e][i][j]))
              throw NumericalFailure("FEM x DEM: non-finite stress at point " + std::to_string(e), 0, 0.);
        for (unsigned a = 0; a < 8; ++a)
          for (unsigned i = 0; i < 3; ++i)
            {
              double fi = 0.;
              for (unsigned j = 0; j < 3; ++j)
                fi += out.stress[e][i][j] * dN[a][j];
              double hg = 0.;
              for (unsigned m = 0; m < 4; ++m)
                {
                  double q = 0.;
                  for (unsigned b = 0; b < 8; ++b)
                    q += gam[m][b] * un[3 * el[e][b] + i];
                  hg += k_hg * gam[m][a] * q;
                }
              f[3 * el[e][a] + i] += V * fi + hg;
            }
      }
    return f;
  }

  bool QuasiStaticBox::increment(const double lambda)
  {
    unsigned int it = 0;
    const bool   ok = reach(lambda, 0, it);
    iterations      = it; // every attempt of this increment, cut-back ones included
    ++n_inc;
    return ok;
  }

  bool QuasiStaticBox::reach(const double lambda, const unsigned int depth, unsigned int &it)
  {
    // Cutback (max_cutbacks > 0): an attempt that ends far from equilibrium (residual above
    // cutback_factor x the tolerance; a stall on the DEM noise just above the tolerance is
    // accepted as before) is discarded, and the load is applied in two halves from the committed
    // state, each again cut if needed, at most max_cutbacks levels deep. Committing a state far
    // from equilibrium instead feeds the DEM cells a strain path they cannot come back from.
    const bool ok = solve(lambda);
    it += iterations;
    if (ok || depth >= max_cutbacks || last_residual <= cutback_factor * force_limit())
      {
        commit(lambda);
        return ok;
      }
    ++n_cutbacks; // (the attempt's Broyden updates are kept: they still describe this state)
    const double mid    = 0.5 * (lambda_c + lambda);
    const bool   ok_mid = reach(mid, depth + 1, it);
    return reach(lambda, depth + 1, it) && ok_mid;
  }

  double QuasiStaticBox::force_limit() const
  {
    return tol * sigma_ref * std::min({h[0] * h[1], h[1] * h[2], h[0] * h[2]});
  }

  bool QuasiStaticBox::solve(const double lambda)
  {
    u = u_c;
    double du_prescribed = 0.;
    for (unsigned i = 0; i < n_dof; ++i)
      if (prescribed[i] >= 0)
        {
          const auto  &bc = disp[prescribed[i]];
          const auto  &p  = x[i / 3];
          u[i]            = lambda * (bc.c + bc.g[0] * p[0] + bc.g[1] * p[1] + bc.g[2] * p[2]);
          du_prescribed   = std::max(du_prescribed, std::abs(u[i] - u_c[i]));
        }
    // Safeguards of the quasi-Newton iteration on a noisy, path-dependent (DEM) response: a step
    // is at most 3x the largest prescribed displacement change of the increment (a diverging
    // iterate would otherwise blow a DEM cell up), and K_0^-1 is restored when the residual grows.
    const double step_cap = 3. * std::max(du_prescribed, 1e-5 * std::min({h[0], h[1], h[2]}));
    const unsigned  nf    = unknowns.size();
    const double    limit = force_limit();
    Eigen::VectorXd r(nf), r_prev(nf), du(nf);
    Eigen::VectorXd Fv;
    bool            converged = false;
    iterations                = 0;
    for (unsigned it = 0;; ++it)
      {
        Fv = internal_force(u) - f_ext;
        ++iterations;
        for (unsigned k = 0; k < nf; ++k)
          {
            r[k] = 0.;
            for (const unsigned i : unknowns[k])
              r[k] += Fv[i];
          }
        last_residual = nf ? r.lpNorm<Eigen::Infinity>() : 0.;
        if (last_residual <= limit)
          {
            converged = true;
            break;
          }
        if (it >= max_it)
          break;
        if (it > 0 && last_residual > 2. * r_prev.lpNorm<Eigen::Infinity>())
          reset_inverse(); // diverging: start again from the elastic stiffness
        else if (it > 0)
          broyden_update(du, r - r_prev); // s = du, y = r - r_prev
        du                = -apply_inverse(r);
        const double step = du.lpNorm<Eigen::Infinity>();
        if (step > step_cap)
          du *= step_cap / step;
        for (unsigned k = 0; k < nf; ++k)
          for (const unsigned i : unknowns[k])
            u[i] += du[k];
        r_prev = r;
      }
    all_iterations += iterations;
    F_trial = Fv;
    return converged;
  }

  void QuasiStaticBox::commit(const double lambda)
  {
    // also when not converged: reported by the caller
    q_committed = q_trial;
    eps_c       = eps_trial;
    sig         = sig_trial;
    u_c         = u;
    F           = F_trial;
    lambda_c    = lambda;
  }

  dealii::SymmetricTensor<2, 3> QuasiStaticBox::average_stress() const
  {
    dealii::SymmetricTensor<2, 3> s;
    for (const auto &t : sig)
      s += t;
    return s / double(n_el);
  }

  dealii::SymmetricTensor<2, 3> QuasiStaticBox::average_strain() const
  {
    dealii::SymmetricTensor<2, 3> s;
    for (const auto &t : eps_c)
      s += t;
    return s / double(n_el);
  }

  double QuasiStaticBox::reaction(const Face f, const unsigned int c) const
  {
    double r = 0.;
    for (unsigned v = 0; v < n_nodes; ++v)
      if (on_face(v, f))
        r += F[3 * v + c];
    return r;
  }

  double QuasiStaticBox::support_force(const unsigned int b) const
  {
    double r = 0.;
    for (unsigned i = 0; i < n_dof; ++i)
      if (prescribed[i] == int(b))
        r += F[i] + f_ext[i];
    return r;
  }

  // ------------------------------------------------------------------------- checkpoint
  namespace
  {
    constexpr std::uint64_t magic = 0x6665646d32636b70ULL;
    template <class T>
    void put(std::ostream &o, const T &v)
    {
      o.write(reinterpret_cast<const char *>(&v), sizeof(T));
    }
    void put_vec(std::ostream &o, const double *p, std::uint64_t n)
    {
      put(o, n);
      o.write(reinterpret_cast<const char *>(p), static_cast<std::streamsize>(n * sizeof(double)));
    }
    template <class T>
    void get(std::istream &i, T &v)
    {
      i.read(reinterpret_cast<char *>(&v), sizeof(T));
    }
    std::vector<double> get_vec(std::istream &i)
    {
      std::uint64_t n = 0;
      get(i, n);
      if (!i || n > (1ULL << 34))
        throw std::runtime_error("FEM x DEM checkpoint: corrupt file");
      std::vector<double> v(n);
      i.read(reinterpret_cast<char *>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
      return v;
    }
  } // namespace

  void QuasiStaticBox::save(const std::string &file) const
  {
    std::ofstream o(file, std::ios::binary);
    if (!o)
      throw std::runtime_error("FEM x DEM checkpoint: cannot write " + file);
    put(o, magic);
    put<std::uint64_t>(o, n_dof);
    put<std::uint64_t>(o, n_el);
    put<std::uint64_t>(o, n_inc);
    put<std::uint64_t>(o, all_iterations);
    put<std::uint64_t>(o, sparse ? 1 : 0); // the quasi-Newton matrix: dense, or update pairs
    put(o, lambda_c);
    put_vec(o, u_c.data(), u_c.size());
    put_vec(o, F.data(), F.size());
    if (sparse) // the update pairs a_0, b_0, a_1, b_1, ... (K_0 is refactorized on restore)
      {
        std::vector<double> pairs;
        pairs.reserve(2 * qa.size() * unknowns.size());
        for (std::size_t i = 0; i < qa.size(); ++i)
          {
            pairs.insert(pairs.end(), qa[i].data(), qa[i].data() + qa[i].size());
            pairs.insert(pairs.end(), qb[i].data(), qb[i].data() + qb[i].size());
          }
        put_vec(o, pairs.data(), pairs.size());
      }
    else
      put_vec(o, Jinv.data(), Jinv.size());
    const auto *rd = rve_driven(material);
    for (unsigned e = 0; e < n_el; ++e)
      {
        put_vec(o, q_committed[e].data(), q_committed[e].size());
        put_vec(o, &eps_c[e].access_raw_entry(0), 6);
        put_vec(o, &sig[e].access_raw_entry(0), 6);
        std::vector<double> extra;
        if (rd)
          extra = rd->save_point(dealii::ArrayView<const double>(q_committed[e].data(), q_committed[e].size()));
        put_vec(o, extra.data(), extra.size());
      }
    if (!o)
      throw std::runtime_error("FEM x DEM checkpoint: write failed for " + file);
  }

  void QuasiStaticBox::restore(const std::string &file)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw std::runtime_error("FEM x DEM checkpoint: cannot open " + file);
    std::uint64_t mg = 0, nd = 0, ne = 0, ni = 0, na = 0;
    std::uint64_t mode = 0;
    get(in, mg), get(in, nd), get(in, ne), get(in, ni), get(in, na), get(in, mode);
    if (mg != magic || nd != n_dof || ne != n_el)
      throw std::runtime_error("FEM x DEM checkpoint: " + file + " does not belong to this mesh");
    if (mode != (sparse ? 1u : 0u))
      throw std::runtime_error("FEM x DEM checkpoint: " + file + " was written with the " +
                               (mode ? "sparse" : "dense") + " quasi-Newton matrix, this problem uses the " +
                               (sparse ? "sparse" : "dense") + " one (another dense limit?)");
    n_inc          = ni;
    all_iterations = na;
    get(in, lambda_c);
    auto uv = get_vec(in), Fv = get_vec(in), Jv = get_vec(in);
    const std::size_t nf = unknowns.size();
    if (uv.size() != n_dof || Fv.size() != n_dof ||
        (sparse ? (nf == 0 || Jv.size() % (2 * nf) != 0) : Jv.size() != std::size_t(Jinv.size())))
      throw std::runtime_error("FEM x DEM checkpoint: sizes differ (other boundary conditions?)");
    u_c = Eigen::Map<Eigen::VectorXd>(uv.data(), n_dof);
    u   = u_c;
    F   = Eigen::Map<Eigen::VectorXd>(Fv.data(), n_dof);
    if (sparse)
      {
        qa.clear();
        qb.clear();
        for (std::size_t off = 0; off < Jv.size(); off += 2 * nf)
          {
            qa.emplace_back(Eigen::Map<Eigen::VectorXd>(Jv.data() + off, nf));
            qb.emplace_back(Eigen::Map<Eigen::VectorXd>(Jv.data() + off + nf, nf));
          }
      }
    else
      Jinv = Eigen::Map<Eigen::MatrixXd>(Jv.data(), Jinv.rows(), Jinv.cols());
    const auto *rd = rve_driven(material);
    for (unsigned e = 0; e < n_el; ++e)
      {
        q_committed[e] = get_vec(in);
        const auto es = get_vec(in), ss = get_vec(in);
        for (unsigned k = 0; k < 6; ++k)
          {
            eps_c[e].access_raw_entry(k) = es.at(k);
            sig[e].access_raw_entry(k)   = ss.at(k);
          }
        const auto extra = get_vec(in);
        if (rd)
          rd->restore_point(static_cast<unsigned>(q_committed[e].at(1)), extra);
      }
    if (!in)
      throw std::runtime_error("FEM x DEM checkpoint: truncated file " + file);
    q_trial   = q_committed;
    eps_trial = eps_c;
    sig_trial = sig;
  }
} // namespace fracas::femdem
