// Patch test: a linear displacement field u = eps . x on a distorted mesh gives the constant
// strain eps at every quadrature point, zero internal force at every interior node, and (with
// one-point quadrature) zero hourglass energy — to 1e-10 relative. 2D and 3D, full and
// one-point integration.
#define BOOST_TEST_MODULE patch test
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/driver.h>
#include <fracas/fe/solid_problem.h>

#include <boost/test/unit_test.hpp>

using namespace dealii;

namespace
{
  struct MPIFixture
  {
    MPIFixture()
    {
      static int    argc = 1;
      static char   name[] = "patch_test";
      static char  *argv_[] = {name, nullptr};
      static char **argv   = argv_;
      static Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    }
  };

  template <int dim>
  void patch_test(const std::string &quadrature)
  {
    ParameterHandler prm;
    fracas::declare_parameters(prm);
    prm.parse_input_from_string(std::string("set Dimension = ") + std::to_string(dim) +
                                "\nsubsection Scene\n set Model name = box\n subsection Box\n"
                                "  set Lengths = 1, 2, 1.5\n  set Cells = 4, 5, 3\n"
                                "  set Distortion = 0.3\n end\nend\n"
                                "subsection Finite elements\n set Quadrature = " +
                                quadrature + "\nend\n");
    auto scene = fracas::MeshSceneRegistry<dim>::instance().create("box", "test");
    prm.enter_subsection("Scene");
    prm.enter_subsection("Box");
    scene->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    fracas::SolidProblem<dim> P(MPI_COMM_WORLD);
    P.setup(prm, *scene,
            dim == 2 ? fracas::PlaneCondition::plane_strain : fracas::PlaneCondition::three_d);

    SymmetricTensor<2, dim> eps;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        eps[i][j] = 1e-3 * (1 + i + 2 * j) * (i == j ? 1 : -0.5);
    fracas::VectorType u(P.owned_dofs, MPI_COMM_WORLD), f(P.owned_dofs, MPI_COMM_WORLD);
    P.interpolate_nodal([&](const Point<dim> &x) { return Tensor<1, dim>(eps * x); }, u);
    fracas::VectorType ug(P.owned_dofs, P.relevant_dofs, MPI_COMM_WORLD);
    ug                   = u;
    const auto totals    = P.internal_force(ug, ug, f, 0., 1.);
    const auto sigma_ref = P.material->elastic_stiffness() * eps;

    double max_strain_error = 0, max_stress_error = 0;
    P.for_each_point([&](const Point<dim> &, double, const fracas::QuadraturePointState<dim> &p) {
      max_strain_error = std::max(max_strain_error, (p.strain - eps).norm() / eps.norm());
      max_stress_error = std::max(max_stress_error, (p.stress - sigma_ref).norm() / sigma_ref.norm());
    });
    BOOST_TEST(max_strain_error < 1e-10);
    BOOST_TEST(max_stress_error < 1e-10);

    // Interior nodal forces vanish; the boundary ones do not.
    const double L[3] = {1, 2, 1.5};
    double       f_interior = 0, f_max = 0;
    for (const auto &cell : P.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int v = 0; v < cell->n_vertices(); ++v)
          {
            bool interior = true;
            for (unsigned int d = 0; d < dim; ++d)
              interior = interior && cell->vertex(v)[d] > 1e-12 && cell->vertex(v)[d] < L[d] - 1e-12;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const double fv = std::abs(f(cell->vertex_dof_index(v, d)));
                f_max           = std::max(f_max, fv);
                if (interior)
                  f_interior = std::max(f_interior, fv);
              }
          }
    BOOST_TEST(f_max > 0.);
    BOOST_TEST(f_interior < 1e-10 * f_max);

    // Stored energy = 1/2 sigma : eps * volume; hourglass modes are not excited.
    double volume = 1;
    for (unsigned int d = 0; d < dim; ++d)
      volume *= L[d];
    const double W = 0.5 * (sigma_ref * eps) * volume;
    BOOST_TEST(std::abs(totals.stored_energy - W) < 1e-10 * W);
    BOOST_TEST(totals.hourglass_energy < 1e-10 * W);
  }
} // namespace

BOOST_GLOBAL_FIXTURE(MPIFixture);

BOOST_AUTO_TEST_CASE(patch_2d_full) { patch_test<2>("full"); }
BOOST_AUTO_TEST_CASE(patch_2d_one_point) { patch_test<2>("one point"); }
BOOST_AUTO_TEST_CASE(patch_3d_full) { patch_test<3>("full"); }
BOOST_AUTO_TEST_CASE(patch_3d_one_point) { patch_test<3>("one point"); }

// Hourglass control resists the hourglass mode that one-point quadrature cannot see.
BOOST_AUTO_TEST_CASE(hourglass_mode_resisted)
{
  ParameterHandler prm;
  fracas::declare_parameters(prm);
  prm.parse_input_from_string("set Dimension = 2\nsubsection Scene\n set Model name = box\n"
                              " subsection Box\n  set Lengths = 1, 1\n  set Cells = 1, 1\n end\n"
                              "end\nsubsection Finite elements\n set Quadrature = one point\nend\n");
  auto scene = fracas::MeshSceneRegistry<2>::instance().create("box", "test");
  prm.enter_subsection("Scene");
  prm.enter_subsection("Box");
  scene->parse_parameters(prm);
  prm.leave_subsection();
  prm.leave_subsection();
  fracas::SolidProblem<2> P(MPI_COMM_WORLD);
  P.setup(prm, *scene, fracas::PlaneCondition::plane_strain);
  fracas::VectorType u(P.owned_dofs, MPI_COMM_WORLD), f(P.owned_dofs, MPI_COMM_WORLD);
  // u_x = 1e-3 (x - 1/2)(y - 1/2): zero strain at the centroid.
  P.interpolate_nodal([](const Point<2> &x) {
    return Tensor<1, 2>({1e-3 * (x[0] - 0.5) * (x[1] - 0.5), 0.});
  }, u);
  fracas::VectorType ug(P.owned_dofs, P.relevant_dofs, MPI_COMM_WORLD);
  ug               = u;
  const auto t     = P.internal_force(ug, ug, f, 0., 1.);
  BOOST_TEST(t.hourglass_energy > 0.);
  BOOST_TEST(std::abs(t.stored_energy - t.hourglass_energy) < 1e-12 * t.stored_energy);
  BOOST_TEST(f.l2_norm() > 0.);
}
