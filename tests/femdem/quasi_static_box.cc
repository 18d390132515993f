// The quasi-Newton solver of the FEM x DEM box (QuasiStaticBox) has two linear-algebra paths: a
// dense inverse of K_0 with dense Broyden updates (up to dense_limit() free dofs) and a sparse
// LDL^T factorization of K_0 with the updates kept in product form (above it). They are the same
// iteration, so on a nonlinear footing problem both must give the same iterates (to rounding),
// and a sparse-path run stopped halfway and restarted from its checkpoint must continue bit for
// bit. The material is a softening nonlinear elasticity (no DEM) so that Broyden has work to do.
#define BOOST_TEST_MODULE femdem_quasi_static_box
#include <boost/test/unit_test.hpp>

#include <fracas/femdem/quasi_static_box.h>

#include <cmath>
#include <fstream>
#include <iterator>

using namespace fracas;
using namespace fracas::femdem;
using QB = QuasiStaticBox;

namespace
{
  // sigma = K tr(eps) I + 2 G(gamma) dev(eps), G = G0 / (1 + gamma / gamma_r): a secant shear
  // modulus that halves at gamma_r = 1e-3, like a granular layer leaving its small-strain stiffness.
  class SofteningElastic : public Material<3>
  {
  public:
    void   parse_parameters(dealii::ParameterHandler &) override {}
    double density() const override { return 1600.; }
    dealii::SymmetricTensor<4, 3> elastic_stiffness() const override
    {
      dealii::SymmetricTensor<4, 3> C;
      const auto I = dealii::unit_symmetric_tensor<3>();
      C = K * dealii::outer_product(I, I) + 2. * G0 * dealii::deviator_tensor<3>();
      return C;
    }
    void evaluate(const MaterialInputs<3> &in, MaterialOutputs<3> &out) const override
    {
      for (unsigned q = 0; q < in.strain.size(); ++q)
        {
          const auto   e     = in.strain[q];
          const auto   d     = dealii::deviator(e);
          const double gamma = std::sqrt(2. / 3. * (d * d));
          out.stress[q] = K * dealii::trace(e) * dealii::unit_symmetric_tensor<3>() + 2. * G0 / (1. + gamma / 1e-3) * d;
        }
    }
    const double K = 300e6, G0 = 200e6;
  };

  void footing(QB &box)
  {
    // bottom fixed, rollers on x = 0 / x = L and z = 0 / z = T, a footing on the first third of
    // the top pressed down by lambda, 100 kPa on the top
    std::vector<QB::Displacement> d = {{QB::y_min, 0}, {QB::y_min, 1}, {QB::y_min, 2}, {QB::x_min, 0},
                                       {QB::x_max, 0}, {QB::z_min, 2}, {QB::z_max, 2}};
    QB::Displacement f{QB::y_max, 1, -1.};
    f.range_axis = 0;
    f.lo         = 0.;
    f.hi         = 0.01;
    d.push_back(f);
    box.set_boundary_conditions(d, {{QB::y_max, 100e3}});
    box.set_tolerance(1e-4, 100e3, 60);
  }
  std::string read(const std::string &f)
  {
    std::ifstream in(f, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  const std::array<double, 3>   L{{0.03, 0.015, 0.005}};
  const std::array<unsigned, 3> N{{6, 3, 1}};
} // namespace

BOOST_AUTO_TEST_CASE(dense_and_sparse_paths_give_the_same_iterates)
{
  SofteningElastic m;
  QB               dense(m, L, N), sparse(m, L, N);
  sparse.set_dense_limit(0);
  footing(dense);
  footing(sparse);
  BOOST_TEST(!dense.uses_sparse_factorization()); // 6 x 3 x 1 is far below the default limit
  BOOST_TEST(sparse.uses_sparse_factorization());
  unsigned long broyden_work = 0;
  for (int k = 1; k <= 4; ++k)
    {
      const double lambda = k * 2e-5; // 0.08 mm settlement of a 15 mm layer at k = 4
      BOOST_TEST(dense.increment(lambda));
      BOOST_TEST(sparse.increment(lambda));
      BOOST_TEST(dense.last_iterations() == sparse.last_iterations());
      broyden_work += dense.last_iterations();
      double emax = 0., diff = 0.;
      for (unsigned e = 0; e < dense.n_points(); ++e)
        {
          emax = std::max(emax, dense.strain(e).norm());
          diff = std::max(diff, (dense.strain(e) - sparse.strain(e)).norm());
        }
      BOOST_TEST_MESSAGE("increment " << k << ": " << dense.last_iterations() << " iterations, strain difference "
                                      << diff / emax);
      BOOST_TEST(diff <= 1e-10 * emax); // measured 1e-15 .. 1.4e-13
      BOOST_TEST(sparse.support_force(7) == dense.support_force(7), boost::test_tools::tolerance(1e-10));
    }
  BOOST_TEST(broyden_work > 30u); // the nonlinearity made it iterate (measured 58; linear: 2 per increment)
}

BOOST_AUTO_TEST_CASE(sparse_path_with_few_update_pairs_reaches_the_same_equilibrium)
{
  // With at most 3 update pairs the sparse iteration restarts from K_0 every 3 updates: another
  // path (more iterations), the same equilibrium to within the force tolerance.
  SofteningElastic m;
  QB               dense(m, L, N), few(m, L, N);
  few.set_dense_limit(0);
  few.set_update_limit(3);
  footing(dense);
  footing(few);
  BOOST_TEST(few.update_limit() == 3u);
  unsigned long extra = 0;
  for (int k = 1; k <= 4; ++k)
    {
      BOOST_TEST(dense.increment(k * 2e-5));
      BOOST_TEST(few.increment(k * 2e-5));
      extra += few.last_iterations() - std::min(few.last_iterations(), dense.last_iterations());
      BOOST_TEST(few.support_force(7) == dense.support_force(7), boost::test_tools::tolerance(1e-4));
    }
  BOOST_TEST_MESSAGE("iterations beyond the dense path's: " << extra);
  BOOST_TEST(extra > 0u); // the restarts happened
}

BOOST_AUTO_TEST_CASE(cutbacks_bring_a_failed_increment_back_to_equilibrium)
{
  // One increment to 0.08 mm with at most 12 iterations: without cutbacks the attempt is committed
  // about 500x the tolerance away from equilibrium. With cutbacks (factor 2) it is re-applied in
  // parts from the committed state; every committed part ends within 2x the tolerance, and the
  // footing force is that of four small converged increments (the material is path-independent).
  SofteningElastic m;
  QB               ref(m, L, N), plain(m, L, N), cut(m, L, N);
  for (QB *b : {&ref, &plain, &cut})
    footing(*b);
  for (int k = 1; k <= 4; ++k)
    BOOST_TEST(ref.increment(k * 2e-5));
  plain.set_tolerance(1e-4, 100e3, 12);
  cut.set_tolerance(1e-4, 100e3, 12);
  cut.set_cutbacks(4, 2.);
  const double limit = 1e-4 * 100e3 * 0.005 * 0.005;
  BOOST_TEST(!plain.increment(8e-5));
  BOOST_TEST_MESSAGE("without cutbacks: residual " << plain.residual_norm() / limit << " x the tolerance");
  BOOST_TEST(plain.residual_norm() > 100. * limit); // measured 497
  BOOST_TEST(plain.n_cutbacks_made() == 0u);
  cut.increment(8e-5);
  BOOST_TEST_MESSAGE("with cutbacks: " << cut.n_cutbacks_made() << " cutbacks, " << cut.last_iterations()
                                       << " iterations, residual " << cut.residual_norm() / limit);
  BOOST_TEST(cut.n_cutbacks_made() > 0u); // measured 4
  BOOST_TEST(cut.n_increments() == 1u);
  BOOST_TEST(cut.load_factor() == 8e-5);
  BOOST_TEST(cut.residual_norm() <= 2. * limit); // measured 0.97
  BOOST_TEST(cut.support_force(7) == ref.support_force(7), boost::test_tools::tolerance(1e-3));
  // (the footing force hides much of the local imbalance: without cutbacks it is off by 0.18 %)
  BOOST_TEST(std::abs(cut.support_force(7) - ref.support_force(7)) < std::abs(plain.support_force(7) - ref.support_force(7)));
}

BOOST_AUTO_TEST_CASE(sparse_path_restarts_bit_identically)
{
  SofteningElastic m;
  auto run_to = [&](const int k_end, const std::string &file) {
    QB b(m, L, N);
    b.set_dense_limit(0);
    footing(b);
    for (int k = 1; k <= k_end; ++k)
      b.increment(k * 2e-5);
    b.save(file);
  };
  run_to(4, "qsbox_full.ckpt");
  run_to(2, "qsbox_half.ckpt");
  QB rest(m, L, N);
  rest.set_dense_limit(0);
  footing(rest);
  rest.restore("qsbox_half.ckpt");
  for (int k = 3; k <= 4; ++k)
    rest.increment(k * 2e-5);
  rest.save("qsbox_rest.ckpt");
  BOOST_TEST((read("qsbox_rest.ckpt") == read("qsbox_full.ckpt")));
  BOOST_TEST((read("qsbox_half.ckpt") != read("qsbox_full.ckpt")));

  // a dense-path checkpoint does not fit a sparse-path box of the same mesh
  {
    QB d(m, L, N);
    footing(d);
    d.increment(2e-5);
    d.save("qsbox_dense.ckpt");
  }
  QB s(m, L, N);
  s.set_dense_limit(0);
  footing(s);
  BOOST_CHECK_THROW(s.restore("qsbox_dense.ckpt"), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(a_free_rigid_body_motion_is_refused_on_both_paths)
{
  // Only the bottom's vertical displacement fixed: the box can slide in x and z and rotate about y,
  // so K_0 is singular. Both paths must say so instead of handing back an unchecked inverse.
  SofteningElastic m;
  for (const unsigned limit : {3000u, 0u})
    {
      QB box(m, L, N);
      box.set_dense_limit(limit);
      try
        {
          box.set_boundary_conditions({{QB::y_min, 1}}, {{QB::y_max, 100e3}});
          BOOST_FAIL("a singular K_0 was accepted (dense limit " << limit << ")");
        }
      catch (const std::runtime_error &e)
        {
          BOOST_TEST_MESSAGE(e.what());
          BOOST_TEST(std::string(e.what()).find("rigid-body") != std::string::npos);
        }
    }
}

