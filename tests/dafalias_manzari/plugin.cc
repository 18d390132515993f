// The "dafalias manzari" material plugin (signs, units, plane strain, tangent) and the
// "dm lab test" scene (runs from a .prm string, writes CSVs and metrics, rejects bad input).
#define BOOST_TEST_MODULE dafalias_manzari_plugin
#include <fracas/core/scene.h>
#include <fracas/dafalias_manzari/lab_test.h>
#include <fracas/material/interface.h>

#include <deal.II/base/mpi.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>

using namespace fracas;

namespace
{
  struct MpiFixture
  {
    MpiFixture()
    {
      static int    argc = 1;
      static char   name[] = "t";
      static char  *args[] = {name, nullptr};
      static char **argv   = args;
      static dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    }
  };

  template <int dim>
  std::unique_ptr<Material<dim>> make_material(const std::string &text)
  {
    auto                    &reg = MaterialRegistry<dim>::instance();
    dealii::ParameterHandler prm;
    prm.enter_subsection("Dafalias manzari");
    reg.all().at("dafalias manzari").declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(text);
    auto m = reg.create("dafalias manzari", "Material model/Model name");
    prm.enter_subsection("Dafalias manzari");
    m->parse_parameters(prm);
    prm.leave_subsection();
    MaterialContext ctx;
    ctx.dim   = dim;
    ctx.plane = dim == 2 ? PlaneCondition::plane_strain : PlaneCondition::three_d;
    m->initialize(ctx);
    return m;
  }

  const std::string material_prm = "subsection Dafalias manzari\n set Initial void ratio = 0.80\n"
                                   " set Initial mean effective stress = 100\nend\n";

  /** Undrained triaxial compression through the plugin (tension-positive strain, Pa). */
  template <int dim>
  std::vector<double> run_plugin(Material<dim> &m, unsigned int steps, double strain, dealii::SymmetricTensor<2, dim> *last = nullptr)
  {
    std::vector<double> state(m.n_state_variables()), next(state.size());
    m.initialize_state(dealii::make_array_view(state));
    MaterialInputs<dim>  in(1);
    MaterialOutputs<dim> out(1);
    dealii::SymmetricTensor<2, dim> eps;
    for (unsigned int k = 0; k < steps; ++k)
      {
        dealii::SymmetricTensor<2, dim> d;
        d[0][0] = -strain / steps; // axial compression
        d[1][1] = 0.5 * strain / steps;
        if (dim == 3)
          d[dim - 1][dim - 1] = 0.5 * strain / steps;
        eps += d;
        in.strain[0]           = eps;
        in.strain_increment[0] = d;
        in.committed[0]        = dealii::make_array_view(std::as_const(state));
        in.state[0]            = dealii::make_array_view(next);
        m.evaluate(in, out);
        state = next;
      }
    if (last)
      *last = out.stress[0];
    return state;
  }
} // namespace

BOOST_GLOBAL_FIXTURE(MpiFixture);

BOOST_AUTO_TEST_CASE(plugin_matches_lab_driver_3d)
{
  auto                            m = make_material<3>(material_prm);
  dealii::SymmetricTensor<2, 3>   s;
  run_plugin<3>(*m, 400, 0.1, &s);
  dafalias_manzari::LabTest t;
  t.type       = dafalias_manzari::TestType::undrained_triaxial_compression;
  t.e0         = 0.80;
  t.p0         = 100;
  t.max_strain = 0.1;
  t.n_steps    = 400;
  const auto r = dafalias_manzari::run_lab_test(dafalias_manzari::table_3_3("case 12b"), {}, t);
  // Tension positive in Pa on the FE side: q = σ_lateral - σ_axial > 0 in compression.
  const double q_fe = (s[1][1] - s[0][0]) / 1000.;
  const double p_fe = -trace(s) / 3. / 1000.;
  BOOST_TEST(q_fe == r.records.back().q, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(p_fe == r.records.back().p, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(plane_strain_embedding)
{
  // 2D plane strain: the same in-plane stress as a 3D point with ε_zz = 0.
  auto m2 = make_material<2>(material_prm);
  auto m3 = make_material<3>(material_prm);
  std::vector<double> s2(m2->n_state_variables()), s3(m3->n_state_variables()), n2(s2.size()), n3(s3.size());
  m2->initialize_state(dealii::make_array_view(s2));
  m3->initialize_state(dealii::make_array_view(s3));
  MaterialInputs<2>  i2(1);
  MaterialOutputs<2> o2(1);
  MaterialInputs<3>  i3(1);
  MaterialOutputs<3> o3(1);
  for (int k = 0; k < 200; ++k)
    {
      dealii::SymmetricTensor<2, 2> d2;
      dealii::SymmetricTensor<2, 3> d3;
      d2[0][0] = d3[0][0] = -1e-4;
      d2[0][1] = d3[0][1] = 0.3e-4;
      i2.strain_increment[0] = d2;
      i3.strain_increment[0] = d3;
      i2.committed[0] = dealii::make_array_view(std::as_const(s2));
      i2.state[0]     = dealii::make_array_view(n2);
      i3.committed[0] = dealii::make_array_view(std::as_const(s3));
      i3.state[0]     = dealii::make_array_view(n3);
      m2->evaluate(i2, o2);
      m3->evaluate(i3, o3);
      s2 = n2;
      s3 = n3;
    }
  for (unsigned int i = 0; i < 2; ++i)
    for (unsigned int j = 0; j < 2; ++j)
      BOOST_TEST(o2.stress[0][i][j] == o3.stress[0][i][j], boost::test_tools::tolerance(1e-12));
  BOOST_TEST(o3.stress[0][2][2] < 0.); // the out-of-plane stress exists (compressive)
}

BOOST_AUTO_TEST_CASE(tangent_matches_finite_difference)
{
  // Loading from a plastic state: the continuum tangent predicts a small strain increment
  // in the loading direction to first order.
  // The local error control is relative to |σ|, so the reference increment is integrated with a
  // tight tolerance to resolve the small stress increment itself.
  auto m = make_material<3>("subsection Dafalias manzari\n set Initial void ratio = 0.74\n"
                            " set Initial mean effective stress = 100\n set Substep tolerance = 1e-10\nend\n");
  std::vector<double>          state = run_plugin<3>(*m, 100, 0.01);
  std::vector<double>          next(state.size());
  MaterialInputs<3>            in(1);
  MaterialOutputs<3>           out(1), out0(1);
  dealii::SymmetricTensor<2, 3> zero;
  in.committed[0]        = dealii::make_array_view(std::as_const(state));
  in.state[0]            = dealii::make_array_view(next);
  in.strain_increment[0] = zero;
  in.need_tangent        = true;
  m->evaluate(in, out0);
  // The yield cone is tiny (m = 0.02): its normal n turns by O(Δs / (m p)), so the response is
  // strongly nonlinear even at 1e-6 strain; the tangent must be exact to first order: the error
  // falls tenfold per tenfold smaller increment.
  dealii::SymmetricTensor<2, 3> d0;
  d0[0][0] = -1.;
  d0[1][1] = 0.45;
  d0[2][2] = 0.55;
  d0[0][1] = 0.1;
  std::vector<double> err;
  dealii::SymmetricTensor<2, 3> d, actual;
  for (const double h : {1e-7, 1e-8, 1e-9})
    {
      d                      = h * d0;
      in.strain_increment[0] = d;
      in.need_tangent        = false;
      m->evaluate(in, out);
      const dealii::SymmetricTensor<2, 3> predicted = out0.tangent[0] * d;
      actual                                        = out.stress[0] - out0.stress[0];
      err.push_back((predicted - actual).norm() / actual.norm());
      BOOST_TEST_MESSAGE("increment " << h << ": tangent rel. error " << err.back());
    }
  BOOST_TEST(err[1] < 0.2 * err[0]);
  BOOST_TEST(err[2] < 0.2 * err[1]);
  BOOST_TEST(err[2] < 1e-3);
  // Not elastic: the elastic stiffness would predict a different increment.
  const dealii::SymmetricTensor<2, 3> el = m->elastic_stiffness() * d;
  BOOST_TEST((el - actual).norm() / actual.norm() > 0.05);
}

BOOST_AUTO_TEST_CASE(material_rejects_bad_input)
{
  BOOST_CHECK_THROW(make_material<3>("subsection Dafalias manzari\n set Initial mean effective stress = 0\nend\n"),
                    InputError);
  BOOST_CHECK_THROW(make_material<3>("subsection Dafalias manzari\n set Parameter set = custom\n set m = 5\nend\n"),
                    InputError);
}

namespace
{
  void run_scene(const std::string &text, const std::string &dir, Json &summary)
  {
    auto                    &reg = SceneRegistry::instance();
    dealii::ParameterHandler prm;
    prm.enter_subsection("Dm lab test");
    reg.all().at("dm lab test").declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(text);
    auto scene = reg.create("dm lab test", "Scene/Model name");
    prm.enter_subsection("Dm lab test");
    scene->parse_parameters(prm);
    prm.leave_subsection();
    std::filesystem::create_directories(dir);
    RunContext ctx{MPI_COMM_SELF, "", dir, &prm, &summary};
    scene->run(ctx);
  }
} // namespace

BOOST_AUTO_TEST_CASE(lab_test_scene_writes_csv)
{
  const std::string dir = "dm_scene_output";
  std::filesystem::remove_all(dir);
  Json summary;
  run_scene("subsection Dm lab test\n set Tests = undrained triaxial compression, drained triaxial compression\n"
            " set Initial void ratios = 0.8\n set Initial mean effective stresses = 80\n set Number of steps = 100\nend\n",
            dir, summary);
  std::ifstream f(dir + "/undrained_triaxial_compression_e0_0.800_p0_80.csv");
  BOOST_REQUIRE(f.good());
  std::string header;
  std::getline(f, header);
  BOOST_TEST(header == dafalias_manzari::csv_header());
  unsigned int lines = 0;
  for (std::string l; std::getline(f, l);)
    ++lines;
  BOOST_TEST(lines == 101u);
  BOOST_TEST(std::filesystem::exists(dir + "/drained_triaxial_compression_e0_0.800_p0_80.csv"));
  BOOST_TEST(summary.dump().find("\"final eta\"") != std::string::npos);
  Json s2;
  BOOST_CHECK_THROW(run_scene("subsection Dm lab test\n set Maximum strain = 2\nend\n", dir, s2), InputError);
  BOOST_CHECK_THROW(run_scene("subsection Dm lab test\n set Pressure floor = 500\nend\n", dir, s2), InputError);
}
