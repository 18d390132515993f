// The staggered nonlocal operator (include/fracas/fe/staggered_nonlocal.h, seed eqs. 4.41-4.45)
// on the Gauss points of a distributed mesh. Run with 1 rank (unit) and 2 ranks (mpi): every
// check holds on each rank's points, and the distributed values are compared with a serial
// operator over all points of the mesh built on every rank.
#define BOOST_TEST_MODULE staggered nonlocal operator
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <fracas/fe/staggered_nonlocal.h>
#include <fracas/material/nonlocal_kernel.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

using namespace dealii;

namespace
{
  struct MPIFixture
  {
    MPIFixture()
    {
      static int    argc    = 1;
      static char   name[]  = "nonlocal_operator";
      static char  *argv_[] = {name, nullptr};
      static char **argv    = argv_;
      static Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    }
  };

  /** Gauss points (2 x 2, or 1: the centres) of the owned cells of the rectangle [0,2]x[0,1]
      on a 20 x 10 mesh, optionally distorted by a smooth mapping (irregular point sets). */
  std::vector<Point<2>> gauss_points(MPI_Comm comm, const bool owned_only, const unsigned int n_gauss = 2,
                                     const bool distorted = true)
  {
    Triangulation<2> serial;
    GridGenerator::subdivided_hyper_rectangle(serial, {20, 10}, Point<2>(0, 0), Point<2>(2, 1));
    if (distorted)
      GridTools::transform([](const Point<2> &p) { return Point<2>(p[0] + 0.03 * std::sin(3 * p[1]), p[1] + 0.02 * std::sin(5 * p[0])); }, serial);
    parallel::distributed::Triangulation<2> tria(comm);
    tria.copy_triangulation(serial);
    FE_Q<2>       fe(1);
    QGauss<2>     q(n_gauss);
    FEValues<2>   fv(fe, q, update_quadrature_points);
    std::vector<Point<2>> x;
    for (const auto &cell : tria.active_cell_iterators())
      if (!owned_only || cell->is_locally_owned())
        {
          fv.reinit(cell);
          for (unsigned int k = 0; k < q.size(); ++k)
            x.push_back(fv.quadrature_point(k));
        }
    return x;
  }

  const double R = 0.27;
} // namespace

BOOST_GLOBAL_FIXTURE(MPIFixture);

BOOST_AUTO_TEST_CASE(weights_sum_to_one_and_vanish_beyond_R)
{
  const auto                           x = gauss_points(MPI_COMM_WORLD, true);
  const fracas::StaggeredNonlocal<2>   op(MPI_COMM_WORLD, x, R);
  // Brute-force reference over all points of the mesh (built serially on this rank).
  const auto                           all = gauss_points(MPI_COMM_SELF, false);
  std::vector<unsigned int>            idx;
  std::vector<double>                  w;
  unsigned int                         n_ghost_used = 0;
  for (unsigned int i = 0; i < op.n_owned(); ++i)
    {
      op.neighbours(i, idx, w);
      double sum = op.self_weight(i);
      for (const double a : w)
        sum += a;
      BOOST_TEST(std::abs(sum - 1.) < 1e-12);
      // Exactly the points of the mesh within R (eq. 4.43), with weights alpha / sum alpha.
      unsigned int n_within = 0;
      double       total    = 0;
      for (const auto &y : all)
        if (x[i].distance(y) < R)
          {
            ++n_within;
            total += fracas::damage::bell_weight(x[i].distance(y), R);
          }
      BOOST_TEST(idx.size() + 1 == n_within);
      BOOST_TEST(std::abs(op.self_weight(i) - 1. / total) < 1e-12);
      for (unsigned int k = 0; k < idx.size(); ++k)
        {
          BOOST_TEST(w[k] > 0.);
          n_ghost_used += idx[k] >= op.n_owned();
        }
    }
  // With 2 ranks some neighbours are ghosts: the exchange is exercised.
  if (Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
    BOOST_TEST(Utilities::MPI::sum(n_ghost_used, MPI_COMM_WORLD) > 0u);
  // A point beyond R of all others: it is its own neighbourhood (weight 1).
  const fracas::StaggeredNonlocal<2> lone(MPI_COMM_SELF, {Point<2>(0, 0), Point<2>(R, 0)}, R);
  BOOST_TEST(lone.self_weight(0) == 1.);
  BOOST_TEST(lone.self_weight(1) == 1.);
}

BOOST_AUTO_TEST_CASE(linear_field_is_reproduced_away_from_boundaries)
{
  // Cell centres of a uniform mesh: the neighbourhood of an interior point is point-symmetric,
  // so the normalized weights reproduce a linear field exactly.
  const auto                         x = gauss_points(MPI_COMM_WORLD, true, 1, false);
  const fracas::StaggeredNonlocal<2> op(MPI_COMM_WORLD, x, R);
  // A two-component field (as for a tensor): f = (1 + 2x - 3y, -0.5 + x + 4y).
  std::vector<double> f;
  for (const auto &p : x)
    {
      f.push_back(1. + 2. * p[0] - 3. * p[1]);
      f.push_back(-0.5 + p[0] + 4. * p[1]);
    }
  const auto   avg = op.average(f, 2);
  unsigned int interior = 0, boundary_off = 0;
  for (unsigned int i = 0; i < x.size(); ++i)
    {
      const double d = std::min({x[i][0], 2. - x[i][0], x[i][1], 1. - x[i][1]});
      const double e = std::max(std::abs(avg[2 * i] - f[2 * i]), std::abs(avg[2 * i + 1] - f[2 * i + 1]));
      if (d > R)
        {
          ++interior;
          BOOST_TEST(e < 1e-12);
        }
      else if (d < 0.06 && e > 1e-2)
        ++boundary_off; // one-sided neighbourhood: the average is biased (weights renormalized)
    }
  BOOST_TEST(Utilities::MPI::sum(interior, MPI_COMM_WORLD) >= 50u);
  BOOST_TEST(Utilities::MPI::sum(boundary_off, MPI_COMM_WORLD) > 0u);
}

BOOST_AUTO_TEST_CASE(distributed_equals_serial)
{
  // Distributed operator on the owned points vs one serial operator over all points.
  const auto                         x   = gauss_points(MPI_COMM_WORLD, true);
  const auto                         all = gauss_points(MPI_COMM_SELF, false);
  const fracas::StaggeredNonlocal<2> op(MPI_COMM_WORLD, x, R);
  const fracas::StaggeredNonlocal<2> serial(MPI_COMM_SELF, all, R);
  const auto field = [](const Point<2> &p) { return std::sin(4 * p[0]) * std::exp(p[1]) + p[0] * p[1]; };
  std::vector<double> f, g, s, share, s_all, share_all;
  for (const auto &p : x)
    f.push_back(field(p));
  for (const auto &p : all)
    g.push_back(field(p));
  op.apply(f, 1, s, share);
  serial.apply(g, 1, s_all, share_all);
  double worst = 0;
  for (unsigned int i = 0; i < x.size(); ++i)
    {
      unsigned int j = 0;
      while (j < all.size() && all[j].distance(x[i]) > 1e-12)
        ++j;
      BOOST_REQUIRE(j < all.size());
      worst = std::max({worst, std::abs(s[i] - s_all[j]), std::abs(share[i] - share_all[j])});
    }
  worst = Utilities::MPI::max(worst, MPI_COMM_WORLD);
  BOOST_TEST(worst < 1e-13);
  BOOST_TEST(Utilities::MPI::sum(static_cast<unsigned int>(x.size()), MPI_COMM_WORLD) == all.size());
}

BOOST_AUTO_TEST_CASE(sparse_field_sums_only_the_rows_it_touches_and_equals_the_full_sum)
{
  // A field that is zero except in a narrow band (as the softening strains of a crack): apply()
  // sums only the rows within R of the band, and must give exactly (bit for bit) the full sum
  // over every row, which is recomputed here from neighbours() with ghost values from exchange().
  const auto                         x = gauss_points(MPI_COMM_WORLD, true);
  const fracas::StaggeredNonlocal<2> op(MPI_COMM_WORLD, x, R);
  const unsigned int                 nc = 3;
  for (const double band : {0.05, 0.2, 5.0}) // a thin band, a wider one, the whole mesh
    {
      std::vector<double> f(x.size() * nc, 0.);
      for (unsigned int i = 0; i < x.size(); ++i)
        if (std::abs(x[i][0] - 1.1 - 0.3 * x[i][1]) < band)
          for (unsigned int c = 0; c < nc; ++c)
            f[i * nc + c] = std::sin(7 * x[i][0] + c) * std::exp(x[i][1]) + 0.1 * c;
      std::vector<double> s, share;
      op.apply(f, nc, s, share);
      const std::vector<double> ghosts = op.exchange(f, nc);
      std::vector<unsigned int> idx;
      std::vector<double>       w;
      unsigned int              mismatches = 0, nonzero_rows = 0;
      for (unsigned int i = 0; i < x.size(); ++i)
        {
          op.neighbours(i, idx, w);
          double full[nc] = {0., 0., 0.};
          for (unsigned int k = 0; k < idx.size(); ++k)
            for (unsigned int c = 0; c < nc; ++c)
              full[c] += w[k] * (idx[k] < x.size() ? f[idx[k] * nc + c] : ghosts[(idx[k] - x.size()) * nc + c]);
          for (unsigned int c = 0; c < nc; ++c)
            mismatches += (full[c] != share[i * nc + c]); // exact: same terms, same order
          nonzero_rows += (full[0] != 0. || full[1] != 0. || full[2] != 0.);
        }
      BOOST_TEST(Utilities::MPI::sum(mismatches, MPI_COMM_WORLD) == 0u);
      // Every row with a non-zero share was summed; a thin band leaves most rows out.
      BOOST_TEST(op.rows_visited() >= nonzero_rows);
      const unsigned int visited = Utilities::MPI::sum(op.rows_visited(), MPI_COMM_WORLD);
      const unsigned int n_all   = Utilities::MPI::sum(static_cast<unsigned int>(x.size()), MPI_COMM_WORLD);
      if (band < 0.1)
        BOOST_TEST(visited < n_all / 2);
      if (band > 1.)
        BOOST_TEST(visited == n_all);
    }
}

BOOST_AUTO_TEST_CASE(point_field_refresh_averages_the_trial_values)
{
  // NonlocalPointField bound to committed and trial state vectors (slot 0: the field, 1: self
  // weight, 2: share). update() averages the committed values; refresh() (the quasi-static
  // integrator's 'Nonlocal iterations') the trial ones, reports the relative change of the
  // shares, and leaves the self weights and the committed field alone.
  const auto                         x = gauss_points(MPI_COMM_WORLD, true);
  std::vector<std::vector<double>>   committed(x.size(), std::vector<double>(3, 0.)), trial = committed;
  std::vector<std::vector<double> *> c, t;
  const auto f0 = [](const Point<2> &p) { return std::sin(4 * p[0]) * std::exp(p[1]); };
  const auto f1 = [](const Point<2> &p) { return std::sin(4 * p[0]) * std::exp(p[1]) + 0.1 * p[0]; };
  for (unsigned int i = 0; i < x.size(); ++i)
    {
      committed[i][0] = f0(x[i]);
      trial[i][0]     = f1(x[i]);
      c.push_back(&committed[i]);
      t.push_back(&trial[i]);
    }
  fracas::NonlocalRequest request;
  request.enabled     = true;
  request.radius      = R;
  request.field       = {0};
  request.self_weight = 1;
  request.share       = 2;
  fracas::NonlocalPointField<2> field(MPI_COMM_WORLD, x, c, request, t);
  field.update();
  std::vector<double> v0, v1, s, share0, share1;
  for (unsigned int i = 0; i < x.size(); ++i)
    {
      v0.push_back(f0(x[i]));
      v1.push_back(f1(x[i]));
    }
  field.op().apply(v0, 1, s, share0);
  field.op().apply(v1, 1, s, share1);
  double worst = 0, change = 0, scale = 0;
  for (unsigned int i = 0; i < x.size(); ++i)
    worst = std::max({worst, std::abs(committed[i][2] - share0[i]), std::abs(committed[i][1] - s[i])});
  const double r = field.refresh();
  for (unsigned int i = 0; i < x.size(); ++i)
    {
      worst  = std::max({worst, std::abs(committed[i][2] - share1[i]), std::abs(committed[i][1] - s[i]),
                         std::abs(committed[i][0] - f0(x[i]))});
      change = std::max(change, std::abs(share1[i] - share0[i]));
      scale  = std::max(scale, std::abs(share1[i]));
    }
  worst  = Utilities::MPI::max(worst, MPI_COMM_WORLD);
  change = Utilities::MPI::max(change, MPI_COMM_WORLD);
  scale  = Utilities::MPI::max(scale, MPI_COMM_WORLD);
  BOOST_TEST(worst < 1e-14);
  BOOST_TEST(change > 0.);
  BOOST_TEST(std::abs(r - change / scale) < 1e-14);
  // Again with the same trial values: nothing changes.
  BOOST_TEST(field.refresh() == 0.);
  // Built without trial states, refresh() is refused.
  fracas::NonlocalPointField<2> no_trial(MPI_COMM_WORLD, x, c, request);
  BOOST_CHECK_THROW(no_trial.refresh(), std::logic_error);
}

namespace
{
  /** Centres and areas of the owned cells (or all) of [0,2]x[0,1], 40 x 10 cells graded in x
      (x -> 2 (x/2)^2: cells 0.0025 wide at x = 0, 0.0975 at x = 2). */
  void graded_cells(MPI_Comm comm, const bool owned_only, std::vector<Point<2>> &x, std::vector<double> &v)
  {
    Triangulation<2> serial;
    GridGenerator::subdivided_hyper_rectangle(serial, {40, 10}, Point<2>(0, 0), Point<2>(2, 1));
    GridTools::transform([](const Point<2> &p) { return Point<2>(2. * (p[0] / 2.) * (p[0] / 2.), p[1]); }, serial);
    parallel::distributed::Triangulation<2> tria(comm);
    tria.copy_triangulation(serial);
    FE_Q<2>     fe(1);
    QGauss<2>   q(1);
    FEValues<2> fv(fe, q, update_quadrature_points | update_JxW_values);
    x.clear();
    v.clear();
    for (const auto &cell : tria.active_cell_iterators())
      if (!owned_only || cell->is_locally_owned())
        {
          fv.reinit(cell);
          x.push_back(fv.quadrature_point(0));
          v.push_back(fv.JxW(0));
        }
  }
} // namespace

BOOST_AUTO_TEST_CASE(volume_weights_on_a_graded_mesh)
{
  // 'Nonlocal volume weights' (not in the seed): alpha*_IJ = alpha(r_IJ) V_J / sum_K alpha(r_IK) V_K.
  std::vector<Point<2>> x, all;
  std::vector<double>   v, v_all;
  graded_cells(MPI_COMM_WORLD, true, x, v);
  graded_cells(MPI_COMM_SELF, false, all, v_all);
  const double                       Rg = 0.35;
  const fracas::StaggeredNonlocal<2> seed(MPI_COMM_WORLD, x, Rg);
  const fracas::StaggeredNonlocal<2> weighted(MPI_COMM_WORLD, x, Rg, 0., v);
  // Weights: brute force over all cells (volumes of ghosts exchanged with 2 ranks).
  std::vector<unsigned int> idx;
  std::vector<double>       w;
  double                    worst_weight = 0.;
  for (unsigned int i = 0; i < weighted.n_owned(); ++i)
    {
      double total = 0.;
      for (unsigned int j = 0; j < all.size(); ++j)
        if (x[i].distance(all[j]) < Rg)
          total += fracas::damage::bell_weight(x[i].distance(all[j]), Rg) * v_all[j];
      worst_weight = std::max(worst_weight, std::abs(weighted.self_weight(i) - v[i] / total));
      weighted.neighbours(i, idx, w);
      double sum = weighted.self_weight(i);
      for (const double a : w)
        sum += a;
      BOOST_TEST(std::abs(sum - 1.) < 1e-12);
    }
  BOOST_TEST(Utilities::MPI::max(worst_weight, MPI_COMM_WORLD) < 1e-12);
  // A linear field at the interior points, whose continuum average (eq. 4.39) is the field
  // itself: the seed's weights are biased towards the finer cells (the side of smaller x), the
  // volume weights are the quadrature of the integral and nearly exact.
  std::vector<double> f;
  for (const auto &p : x)
    f.push_back(p[0]);
  const auto a_seed = seed.average(f, 1), a_weighted = weighted.average(f, 1);
  double     e_seed = 0., e_weighted = 0.;
  for (unsigned int i = 0; i < x.size(); ++i)
    if (std::min({x[i][0], 2. - x[i][0], x[i][1], 1. - x[i][1]}) > Rg)
      {
        e_seed     = std::max(e_seed, std::abs(a_seed[i] - f[i]));
        e_weighted = std::max(e_weighted, std::abs(a_weighted[i] - f[i]));
      }
  e_seed     = Utilities::MPI::max(e_seed, MPI_COMM_WORLD);
  e_weighted = Utilities::MPI::max(e_weighted, MPI_COMM_WORLD);
  BOOST_TEST_MESSAGE("linear field, interior: seed weights error " << e_seed << ", volume weights " << e_weighted);
  BOOST_TEST(e_seed > 0.01);             // a visible bias, above 3 % of R (measured 0.023)
  BOOST_TEST(e_weighted < 0.1 * e_seed); // the quadrature error only (measured 3e-4)
  // Uniform volumes give the seed's weights exactly.
  const std::vector<double>          ones(x.size(), 0.25);
  const fracas::StaggeredNonlocal<2> uniform(MPI_COMM_WORLD, x, Rg, 0., ones);
  double                             worst_uniform = 0.;
  for (unsigned int i = 0; i < x.size(); ++i)
    worst_uniform = std::max(worst_uniform, std::abs(uniform.self_weight(i) - seed.self_weight(i)));
  BOOST_TEST(Utilities::MPI::max(worst_uniform, MPI_COMM_WORLD) < 1e-14);
}

namespace
{
  /** Centres of the owned (or all) cells of the biaxial specimen's 40 mm x 105 mm on an nx x ny mesh. */
  std::vector<Point<2>> specimen_centres(MPI_Comm comm, const bool owned_only, const unsigned int nx, const unsigned int ny)
  {
    Triangulation<2> serial;
    GridGenerator::subdivided_hyper_rectangle(serial, {nx, ny}, Point<2>(0, 0), Point<2>(0.04, 0.105));
    parallel::distributed::Triangulation<2> tria(comm);
    tria.copy_triangulation(serial);
    std::vector<Point<2>> x;
    for (const auto &cell : tria.active_cell_iterators())
      if (!owned_only || cell->is_locally_owned())
        x.push_back(cell->center());
    return x;
  }

  /** The exact smallest eigenvalue of the normalized Gaussian weights on the points, from the
      symmetric form a_IJ / sqrt(D_I D_J) (dense, LAPACK). */
  double exact_smallest_eigenvalue(const std::vector<Point<2>> &x, const double R, const double l)
  {
    const unsigned int       n = x.size();
    LAPACKFullMatrix<double> A(n, n);
    std::vector<double>      D(n, 0.);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        {
          const double r = x[i].distance(x[j]);
          A(i, j)        = r < R ? std::exp(-r * r / (l * l)) : 0.;
          D[i] += A(i, j);
        }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        A(i, j) /= std::sqrt(D[i] * D[j]);
    Vector<double>     ev;
    FullMatrix<double> vec;
    A.compute_eigenvalues_symmetric(-1., 0.1, 1e-13, ev, vec);
    double lo = 1.;
    for (const double e : ev)
      lo = std::min(lo, e);
    return lo;
  }
} // namespace

BOOST_AUTO_TEST_CASE(smallest_eigenvalue_bound_finds_the_negative_mode_of_a_gaussian_cut_at_2l)
{
  // The biaxial specimen's 16 x 42 mesh (h = 2.5 mm): a Gaussian of l = 3.375 mm cut at R = 2 l
  // (prm/fem_dem_biaxial.prm's kernel) has a negative eigenvalue there (-0.0074); cut at 3 l it
  // has none below -1e-4. The bound is an upper bound of the exact value and finds it.
  const double l = 3.375e-3;
  const auto   x = specimen_centres(MPI_COMM_WORLD, true, 16, 42);
  const auto   all = specimen_centres(MPI_COMM_SELF, false, 16, 42);
  for (const double R : {2 * l, 3 * l})
    {
      const fracas::StaggeredNonlocal<2> op(MPI_COMM_WORLD, x, R, l);
      const double                       bound = op.smallest_eigenvalue_bound();
      const double                       exact = exact_smallest_eigenvalue(all, R, l);
      BOOST_TEST_MESSAGE("R = " << R / l << " l: bound " << bound << ", exact " << exact);
      BOOST_TEST(bound >= exact - 1e-12);
      BOOST_TEST(bound - exact < 2e-3);
      if (R < 2.5 * l)
        BOOST_TEST(bound < -5e-3); // the warning's -1e-3 is passed (measured -0.0074)
      else
        BOOST_TEST(bound > -1e-3);
    }
  // The strong average of the seed's bell kernel on a 1D row (scripts/nonlocal_kernel_spectrum.py:
  // -0.04 with 2 Gauss points per cell) is negative too; on the specimen's centres at R = 2.7 h:
  const fracas::StaggeredNonlocal<2> bell(MPI_COMM_WORLD, x, 6.75e-3);
  BOOST_TEST(bell.smallest_eigenvalue_bound() < -1e-3);
}
