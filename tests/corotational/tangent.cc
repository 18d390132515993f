// The finite-strain (corotational) branch of SolidProblem::assemble_implicit (issue 6), on a
// small distorted mesh with a large, non-uniform rotation and stretch and a stressed committed
// state:
//  * its residual is the explicit path's internal_force_finite_strain() bit for bit (one copy
//    of the cell loop);
//  * its tangent (material part on the current configuration + the geometric stiffness of
//    include/fracas/fe/geometric_stiffness.h) equals the central difference of the residual,
//    column by column, to ~1e-6 relative of its largest entry, while the stress is ~10 % of E,
//    so that the geometric term (relative size |sigma| / E) is 1e5 times the tolerance;
//  * each evaluation restarts from the committed state (evaluating twice gives the same force).
// 2D full and one-point quadrature, 3D full.
#define BOOST_TEST_MODULE corotational tangent
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <fracas/core/driver.h>
#include <fracas/fe/solid_problem.h>

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace dealii;

namespace
{
  struct MPIFixture
  {
    MPIFixture()
    {
      static int    argc    = 1;
      static char   name[]  = "corotational_tangent";
      static char  *argv_[] = {name, nullptr};
      static char **argv    = argv_;
      static Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    }
  };

  /** A large deformation: stretch (1 + s y)(1 + s x / 2), then a rotation by theta0 + k x. */
  template <int dim>
  Tensor<1, dim> deformation(const Point<dim> &X, const double theta0, const double k, const double s)
  {
    Tensor<1, dim> y;
    for (unsigned int d = 0; d < dim; ++d)
      y[d] = X[d] * (1. + s * X[1]) * (1. + 0.5 * s * X[0]);
    const double   th = theta0 + k * X[0];
    Tensor<1, dim> r  = y;
    r[0]              = std::cos(th) * y[0] - std::sin(th) * y[1];
    r[1]              = std::sin(th) * y[0] + std::cos(th) * y[1];
    if (dim == 3)
      r[dim - 1] += 0.05 * s * X[0] * X[1];
    return r - Tensor<1, dim>(X);
  }

  template <int dim>
  void check_tangent(const std::string &quadrature, const double tolerance)
  {
    ParameterHandler prm;
    fracas::declare_parameters(prm);
    prm.parse_input_from_string(
      std::string("set Dimension = ") + std::to_string(dim) +
      "\nsubsection Scene\n set Model name = box\n subsection Box\n"
      "  set Lengths = 1, 0.6, 0.4\n  set Cells = " +
      (dim == 2 ? std::string("3, 2") : std::string("2, 2, 1")) +
      "\n  set Distortion = 0.25\n end\nend\n"
      "subsection Finite elements\n set Quadrature = " +
      quadrature +
      "\n set Kinematics = corotational\nend\n"
      "subsection Material model\n set Model name = linear elastic\n subsection Linear elastic\n"
      "  set Young's modulus = 1e8\n  set Poisson's ratio = 0.3\n end\nend\n");
    auto scene = fracas::MeshSceneRegistry<dim>::instance().create("box", "test");
    prm.enter_subsection("Scene");
    prm.enter_subsection("Box");
    scene->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    fracas::SolidProblem<dim> P(MPI_COMM_WORLD);
    P.setup(prm, *scene, dim == 2 ? fracas::PlaneCondition::plane_strain : fracas::PlaneCondition::three_d);
    BOOST_REQUIRE(P.material->finite_strain());

    const MPI_Comm     comm = MPI_COMM_WORLD;
    fracas::VectorType u1(P.owned_dofs, comm), u2(P.owned_dofs, comm), f(P.owned_dofs, comm),
      f2(P.owned_dofs, comm), fp(P.owned_dofs, comm), fm(P.owned_dofs, comm);
    fracas::VectorType g1(P.owned_dofs, P.relevant_dofs, comm), g2(P.owned_dofs, P.relevant_dofs, comm),
      gz(P.owned_dofs, P.relevant_dofs, comm);
    // Step 1 (committed): 0 -> u1, rotation 0.5 rad + 0.3 x, stretch 8 %; step 2 (the Newton
    // iterate): u1 -> u2, rotation 0.9 rad + 0.5 x, stretch 12 %.
    P.interpolate_nodal([](const Point<dim> &X) { return deformation<dim>(X, 0.5, 0.3, 0.08); }, u1);
    P.interpolate_nodal([](const Point<dim> &X) { return deformation<dim>(X, 0.9, 0.5, 0.12); }, u2);
    g1 = u1;
    g2 = u2;
    P.assemble_implicit(g1, gz, f, nullptr, 1., 1., 0.);
    P.commit_state();

    dealii::TrilinosWrappers::SparseMatrix K;
    P.setup_tangent(K);
    P.assemble_implicit(g2, g1, f, &K, 2., 1., 0.);
    // The explicit path gives the same force, bit for bit (shared cell-loop pieces).
    P.internal_force(g2, g1, f2, 2., 1.);
    f2 -= f;
    BOOST_TEST(f2.linfty_norm() == 0.);
    BOOST_TEST(f.linfty_norm() > 1e5); // stressed
    // Restart from the committed state: a second evaluation repeats the first.
    P.assemble_implicit(g2, g1, f2, nullptr, 2., 1., 0.);
    f2 -= f;
    BOOST_TEST(f2.linfty_norm() == 0.);

    // Central differences, column by column.
    const unsigned int n     = P.dof_handler.n_dofs();
    const double       h     = 1e-6;
    double             K_max = 0, err = 0, geo = 0;
    std::vector<std::vector<double>> KD(n, std::vector<double>(n));
    for (unsigned int j = 0; j < n; ++j)
      {
        fracas::VectorType up(u2);
        up(j) += h;
        up.compress(VectorOperation::insert);
        g2 = up;
        P.assemble_implicit(g2, g1, fp, nullptr, 2., 1., 0.);
        up(j) -= 2 * h;
        up.compress(VectorOperation::insert);
        g2 = up;
        P.assemble_implicit(g2, g1, fm, nullptr, 2., 1., 0.);
        for (unsigned int i = 0; i < n; ++i)
          {
            KD[i][j] = (fp(i) - fm(i)) / (2 * h);
            K_max    = std::max(K_max, std::abs(K.el(i, j)));
          }
      }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        err = std::max(err, std::abs(K.el(i, j) - KD[i][j]));
    // The check has teeth: the geometric stiffness is of relative size |sigma| / E against the
    // material part (same gradients, stress instead of modulus), here far above the tolerance.
    double sigma_max = 0;
    P.for_each_point([&](const Point<dim> &, double, const fracas::QuadraturePointState<dim> &p) {
      sigma_max = std::max(sigma_max, p.stress.norm());
    });
    geo = sigma_max / 1e8;
    BOOST_TEST_MESSAGE(quadrature << " " << dim << "D: |K|max = " << K_max
                                  << ", max |K - df/du (central differences)| / |K|max = " << err / K_max
                                  << "; |sigma|max / E = " << geo);
    BOOST_TEST(err / K_max < tolerance);
    BOOST_TEST(geo > 1e3 * tolerance);
  }
} // namespace

BOOST_GLOBAL_FIXTURE(MPIFixture);

BOOST_AUTO_TEST_CASE(tangent_2d_full) { check_tangent<2>("full", 1e-6); }
BOOST_AUTO_TEST_CASE(tangent_2d_one_point) { check_tangent<2>("one point", 1e-6); }
BOOST_AUTO_TEST_CASE(tangent_3d_full) { check_tangent<3>("full", 1e-6); }
