// The RVE interface through the `rve-driven` material: homogenized-elastic points, commit and
// Newton re-evaluation, switching fidelity during a run, save/restore, and the homogenize scene.
#define BOOST_TEST_MODULE rve_interface
#include <boost/test/unit_test.hpp>

#include <fracas/core/input_error.h>
#include <fracas/core/json.h>
#include <fracas/rve/homogenize_scene.h>
#include <fracas/rve/homogenized_elastic.h>
#include <fracas/rve/rve_driven.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

using namespace fracas;
using namespace fracas::rve;

namespace
{
  /** A test RVE with history of varying length, driven by the strain increment (the shape of a
      DEM cell): stress += k * increment, and every update appends one value to its state. */
  template <int dim>
  class HistoryState : public RVEPointState<dim>
  {
  public:
    std::vector<double>                 history;
    std::unique_ptr<RVEPointState<dim>> clone() const override { return std::make_unique<HistoryState<dim>>(*this); }
    std::vector<double>                 save() const override
    {
      std::vector<double> v;
      for (unsigned int k = 0; k < this->strain.n_independent_components; ++k)
        v.push_back(this->strain.access_raw_entry(k));
      for (unsigned int k = 0; k < this->stress.n_independent_components; ++k)
        v.push_back(this->stress.access_raw_entry(k));
      v.insert(v.end(), history.begin(), history.end());
      return v;
    }
    void restore(const std::vector<double> &v) override
    {
      const unsigned int n = this->strain.n_independent_components;
      for (unsigned int k = 0; k < n; ++k)
        {
          this->strain.access_raw_entry(k) = v[k];
          this->stress.access_raw_entry(k) = v[n + k];
        }
      history.assign(v.begin() + 2 * n, v.end());
    }
  };

  template <int dim>
  class HistoryRVE : public RVE<dim>
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Stiffness", "100", dealii::Patterns::Double(0));
    }
    void parse_parameters(dealii::ParameterHandler &prm) override { k = prm.get_double("Stiffness"); }
    std::unique_ptr<RVEPointState<dim>> create_state(const dealii::Point<dim> &) const override
    {
      return std::make_unique<HistoryState<dim>>();
    }
    std::unique_ptr<RVEPointState<dim>> adopt(const dealii::Point<dim> &, const dealii::SymmetricTensor<2, dim> &e,
                                              const dealii::SymmetricTensor<2, dim> &s) const override
    {
      auto st    = std::make_unique<HistoryState<dim>>();
      st->strain = e;
      st->stress = s; // keeps the stress it was handed (a DEM cell would be prestrained to it)
      return st;
    }
    void update(const RVEInput<dim> &in, const RVEPointState<dim> &c, RVEPointState<dim> &u, RVEOutput<dim> &out) const override
    {
      u.strain = c.strain + in.strain_increment;
      u.stress = c.stress + k * in.strain_increment;
      dynamic_cast<HistoryState<dim> &>(u).history.push_back(in.strain_increment[0][0]);
      out.stress  = u.stress;
      out.tangent = k * dealii::identity_tensor<dim>();
    }
    dealii::SymmetricTensor<4, dim> elastic_stiffness() const override { return k * dealii::identity_tensor<dim>(); }
    double                          density() const override { return 1.; }
    double                          k = 100;
  };
} // namespace

FRACAS_REGISTER_RVE(HistoryRVE, "test history", "Test only: increment-driven with a growing history.")

namespace
{
  /** One material point driven like the integrator does: committed / trial flat states. */
  struct PointDriver
  {
    const Material<2>  &m;
    std::vector<double> committed, trial;
    dealii::SymmetricTensor<2, 2> strain;
    explicit PointDriver(const Material<2> &mat)
      : m(mat)
      , committed(mat.n_state_variables())
      , trial(mat.n_state_variables())
    {
      m.initialize_state(dealii::make_array_view(committed));
    }
    MaterialOutputs<2> step(const dealii::SymmetricTensor<2, 2> &new_strain, const bool commit = true)
    {
      MaterialInputs<2> in(1);
      in.strain[0]           = new_strain;
      in.strain_increment[0] = new_strain - strain;
      in.committed[0]        = dealii::ArrayView<const double>(committed.data(), committed.size());
      in.state[0]            = dealii::make_array_view(trial);
      in.need_tangent        = true;
      MaterialOutputs<2> out(1);
      m.evaluate(in, out);
      if (commit)
        {
          committed = trial;
          strain    = new_strain;
        }
      return out;
    }
  };

  std::unique_ptr<Material<2>> material_from(const std::string &text, const PlaneCondition plane = PlaneCondition::plane_strain)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Rve-driven");
    RveDriven<2>::declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Rve-driven\n" + text + "\nend\n");
    auto m = MaterialRegistry<2>::instance().create("rve-driven", "Material model/Model name");
    prm.enter_subsection("Rve-driven");
    m->parse_parameters(prm);
    prm.leave_subsection();
    MaterialContext ctx;
    ctx.dim   = 2;
    ctx.plane = plane;
    m->initialize(ctx);
    return m;
  }

  dealii::SymmetricTensor<2, 2> strain(const double e11, const double e22, const double e12)
  {
    dealii::SymmetricTensor<2, 2> e;
    e[0][0] = e11;
    e[1][1] = e22;
    e[0][1] = e12;
    return e;
  }

  const std::string laminate_slot = "subsection RVE 1\n set Model name = homogenized elastic\n subsection Homogenized elastic\n"
                                    "  set Cell type = laminate\n  set Elements per side = 4\n"
                                    "  set Phases = a: isotropic E=10, nu=0.3, rho=1000; b: isotropic E=100, nu=0.2, rho=3000\n end\nend\n";
} // namespace

BOOST_AUTO_TEST_CASE(rve_driven_homogenized_elastic_point)
{
  for (const auto plane : {PlaneCondition::plane_strain, PlaneCondition::plane_stress})
    {
      auto        m = material_from(laminate_slot, plane);
      PointDriver p(*m);
      const auto  e   = strain(1e-3, -2e-4, 5e-4);
      const auto  out = p.step(e);
      const auto &r   = dynamic_cast<const RveDriven<2> &>(*m);
      const auto &H   = dynamic_cast<const HomogenizedElastic<2> &>(r.rve(0)).homogenization();
      const Eigen::MatrixXd &C = plane == PlaneCondition::plane_stress ? H.C_plane_stress : H.C;
      // Voigt: sigma = C [e11, e22, 2 e12]
      const Eigen::Vector3d ev(1e-3, -2e-4, 1e-3);
      const Eigen::Vector3d s = C * ev;
      BOOST_TEST(std::abs(out.stress[0][0][0] - s(0)) < 1e-12 * s.norm());
      BOOST_TEST(std::abs(out.stress[0][1][1] - s(1)) < 1e-12 * s.norm());
      BOOST_TEST(std::abs(out.stress[0][0][1] - s(2)) < 1e-12 * s.norm());
      BOOST_TEST(std::abs(out.tangent[0][0][0][1][1] - C(0, 1)) < 1e-12 * C(0, 0));
      BOOST_TEST(std::abs(m->density() - 2000.) < 1e-9);
      BOOST_TEST((m->elastic_stiffness() - out.tangent[0]).norm() < 1e-12 * out.tangent[0].norm());
    }
}

BOOST_AUTO_TEST_CASE(newton_reevaluation_and_commit)
{
  auto        m = material_from("subsection RVE 1\n set Model name = test history\nend\n");
  PointDriver p(*m);
  const auto  a = p.step(strain(1e-3, 0, 0), false);
  const auto  b = p.step(strain(1e-3, 0, 0), false); // Newton: again from the same committed state
  BOOST_TEST(a.stress[0][0][0] == b.stress[0][0][0]);
  BOOST_TEST(std::abs(a.stress[0][0][0] - 0.1) < 1e-14);
  p.step(strain(1e-3, 0, 0));
  const auto c = p.step(strain(3e-3, 0, 0));
  BOOST_TEST(std::abs(c.stress[0][0][0] - 0.3) < 1e-14);
  const auto &r = dynamic_cast<const RveDriven<2> &>(*m);
  BOOST_TEST(r.save_point(dealii::ArrayView<const double>(p.committed.data(), p.committed.size())).size() == 2u + 6u + 2u); // slot, generation, strain, stress, 2 committed updates
}

BOOST_AUTO_TEST_CASE(switching_fidelity_during_a_run)
{
  // Slot 1: soft homogeneous cell; slot 2: stiff one; points move to 2 beyond |eps| = 1.5e-3.
  const std::string text =
    "set Switch to RVE = 2\nset Switch strain = 1.5e-3\n"
    "subsection RVE 1\n set Model name = homogenized elastic\n subsection Homogenized elastic\n"
    "  set Elements per side = 2\n  set Phases = a: isotropic E=10, nu=0.25\n end\nend\n"
    "subsection RVE 2\n set Model name = homogenized elastic\n subsection Homogenized elastic\n"
    "  set Elements per side = 2\n  set Phases = a: isotropic E=20, nu=0.25\n end\nend\n"
    "subsection RVE 3\n set Model name = test history\n subsection Test history\n  set Stiffness = 7\n end\nend\n";
  auto        m = material_from(text);
  const auto &r = dynamic_cast<const RveDriven<2> &>(*m);
  PointDriver p(*m);
  const auto  s1 = p.step(strain(1e-3, 0, 0));
  BOOST_TEST(r.slot_of(0) == 0u);
  const auto s2 = p.step(strain(2e-3, 0, 0)); // still decided on the committed strain 1e-3
  p.step(strain(2e-3, 0, 0));                 // committed 2e-3 > 1.5e-3: this step is served by slot 2
  const auto s3 = p.step(strain(2e-3, 0, 0));
  BOOST_TEST(r.slot_of(0) == 1u);
  BOOST_TEST(std::abs(s2.stress[0][0][0] / s1.stress[0][0][0] - 2.) < 1e-12);
  BOOST_TEST(std::abs(s3.stress[0][0][0] / s2.stress[0][0][0] - 2.) < 1e-12);

  // Hand it to the increment-driven history RVE: it adopts strain and stress and goes on from there.
  const double before = s3.stress[0][0][0];
  r.request_switch(0, 2);
  const auto s4 = p.step(strain(3e-3, 0, 0));
  BOOST_TEST(r.slot_of(0) == 2u);
  BOOST_TEST(std::abs(s4.stress[0][0][0] - (before + 7 * 1e-3)) < 1e-12);

  // Save, advance, restore: the same answer as before the advance.
  const auto saved     = r.save_point(dealii::ArrayView<const double>(p.committed.data(), p.committed.size()));
  const auto flat      = p.committed;
  const auto s5        = p.step(strain(4e-3, 0, 0));
  p.step(strain(6e-3, 0, 0));
  r.restore_point(0, saved);
  p.committed = flat;
  p.strain    = strain(3e-3, 0, 0);
  const auto s5b = p.step(strain(4e-3, 0, 0));
  BOOST_TEST(s5b.stress[0][0][0] == s5.stress[0][0][0]);
}

BOOST_AUTO_TEST_CASE(rve_driven_bad_input)
{
  BOOST_CHECK_THROW(material_from("set Initial RVE = 2\n" + laminate_slot), InputError);
  BOOST_CHECK_THROW(material_from("subsection RVE 1\n set Model name = no such rve\nend\n"), InputError);
  try
    {
      material_from("subsection RVE 1\n set Model name = homogenized elastic\n subsection Homogenized elastic\n"
                    "  set Phases = a: isotropic E=0, nu=0.3\n end\nend\n");
      BOOST_ERROR("no InputError");
    }
  catch (const InputError &e)
    {
      std::cout << e.what() << "\n";
      BOOST_TEST(e.parameter() == "Material model/Rve-driven/RVE 1/Homogenized elastic/Phases");
    }
}

BOOST_AUTO_TEST_CASE(homogenize_scene_writes_tensor_and_constants)
{
  dealii::ParameterHandler prm;
  prm.enter_subsection("Homogenize");
  HomogenizeScene::declare_parameters(prm);
  prm.leave_subsection();
  prm.parse_input_from_string("subsection Homogenize\n set Dimension = 2\n set Cell type = laminate\n"
                              " set Elements per side = 4\n set Write influence functions = true\n"
                              " set Phases = a: isotropic E=10, nu=0.3; b: isotropic E=100, nu=0.2\nend\n");
  auto scene = SceneRegistry::instance().create("homogenize", "Scene/Model name");
  prm.enter_subsection("Homogenize");
  scene->parse_parameters(prm);
  prm.leave_subsection();
  const std::string dir = std::filesystem::temp_directory_path() / "fracas_rve_scene_test";
  std::filesystem::create_directories(dir);
  Json       summary;
  RunContext ctx{MPI_COMM_SELF, "", dir, &prm, &summary};
  scene->run(ctx);
  for (const char *f : {"homogenization.txt", "effective_stiffness.csv", "influence_functions.csv"})
    BOOST_TEST(std::filesystem::exists(dir + "/" + f), f);
  const std::string js = summary.dump();
  BOOST_TEST(js.find("\"symmetric_positive_definite\": true") != std::string::npos, js);
  BOOST_TEST(js.find("\"E1\"") != std::string::npos);
  const auto &res   = dynamic_cast<const HomogenizeScene &>(*scene).result();
  const auto  exact = engineering_constants(laminate_exact({isotropic_stiffness(10, 0.3), isotropic_stiffness(100, 0.2)}, {0.5, 0.5}, 1));
  BOOST_TEST(std::abs(res.constants.E[1] - exact.E[1]) < 1e-10 * exact.E[1]);
  std::filesystem::remove_all(dir);

  // Bad input is an InputError naming the parameter (the driver exits 2).
  prm.parse_input_from_string("subsection Homogenize\n set Phases = a: isotropic E=0, nu=0.3\nend\n");
  prm.enter_subsection("Homogenize");
  try
    {
      scene->parse_parameters(prm);
      BOOST_ERROR("no InputError");
    }
  catch (const InputError &e)
    {
      BOOST_TEST(e.parameter() == "Scene/Homogenize/Phases");
    }
  prm.leave_subsection();
}
