// Point-level tests of the "nonlocal strain increment" decorator (seed eq. 2.58), no mesh: with
// no pre-pass (self weight 1, share 0) it is its base model; with a self weight and a share set
// as the nonlocal pre-pass would, the base sees <de> = w de + share, the state keeps the point's
// own increment (the field its neighbours read) and the accumulated nonlocal strain, and the
// tangent is w times the base tangent. Bad input: a base that is itself nonlocal, R = 0.
#define BOOST_TEST_MODULE nonlocal strain increment point
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>
#include <fracas/material/nonlocal_strain_increment.h>

#include <boost/test/unit_test.hpp>

using namespace dealii;
using namespace fracas;

namespace
{
  const std::string elastic = "subsection Material model\n"
                              "  set Model name = nonlocal strain increment\n"
                              "  subsection Nonlocal strain increment\n"
                              "    set Base model = linear elastic\n"
                              "    set Nonlocal radius = 2e-3\n"
                              "  end\n"
                              "  subsection Linear elastic\n"
                              "    set Density = 2000\n"
                              "    set Young's modulus = 1e9\n"
                              "    set Poisson's ratio = 0.25\n"
                              "  end\n"
                              "end\n";

  std::unique_ptr<Material<2>> make_material(const std::string &text)
  {
    // Name a symbol of libfracas_core, so that the link keeps the library whose static
    // initializers register the materials (the registry itself is a header template).
    volatile auto keep = &NonlocalStrainIncrement<2>::declare_parameters;
    (void)keep;
    ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.declare_entry("Model name", "nonlocal strain increment", Patterns::Anything());
    MaterialRegistry<2>::instance().declare_all(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(text);
    prm.enter_subsection("Material model");
    const std::string name = prm.get("Model name");
    auto              m    = MaterialRegistry<2>::instance().create(name, "Material model/Model name");
    prm.enter_subsection(MaterialRegistry<2>::subsection_name(name));
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    MaterialContext c;
    c.dim   = 2;
    c.plane = PlaneCondition::plane_strain;
    m->initialize(c);
    return m;
  }

  SymmetricTensor<2, 2> tensor(const double xx, const double yy, const double xy)
  {
    SymmetricTensor<2, 2> e;
    e[0][0] = xx, e[1][1] = yy, e[0][1] = xy;
    return e;
  }
} // namespace

BOOST_AUTO_TEST_CASE(transparent_without_pre_pass_then_driven_by_the_average)
{
  auto m = make_material(elastic);
  const auto &d = dynamic_cast<const NonlocalStrainIncrement<2> &>(*m);
  const SymmetricTensor<4, 2> C = d.base_model().elastic_stiffness();
  BOOST_TEST(m->nonlocal_request().enabled);
  BOOST_TEST(m->nonlocal_request().current_strain_increment);
  BOOST_TEST(m->nonlocal_request().radius == 2e-3);

  std::vector<double> committed(m->n_state_variables()), state;
  m->initialize_state(make_array_view(committed));
  state = committed;
  MaterialInputs<2>  in(1);
  MaterialOutputs<2> out(1);
  const auto         de = tensor(1e-4, -3e-5, 2e-5);
  in.strain[0]           = de;
  in.strain_increment[0] = de;
  in.committed[0]        = make_array_view(std::as_const(committed));
  in.state[0]            = make_array_view(state);
  in.need_tangent        = true;
  m->evaluate(in, out);
  BOOST_TEST((out.stress[0] - C * de).norm() <= 1e-12 * (C * de).norm()); // the base itself
  BOOST_TEST((out.tangent[0] - C).norm() <= 1e-12 * C.norm());
  committed = state;

  // As the pre-pass would: self weight 0.25, neighbours' share s.
  const auto s = tensor(5e-5, 1e-5, -1e-5);
  committed[d.self_weight_index()] = 0.25;
  committed[d.share_index() + 0]   = s[0][0];
  committed[d.share_index() + 1]   = s[0][1];
  committed[d.share_index() + 2]   = s[1][1];
  const auto de2 = tensor(-2e-5, 4e-5, 3e-5);
  in.strain[0]           = de + de2;
  in.strain_increment[0] = de2;
  m->evaluate(in, out);
  const SymmetricTensor<2, 2> seen = de + 0.25 * de2 + s; // accumulated nonlocal strain
  BOOST_TEST((out.stress[0] - C * seen).norm() <= 1e-12 * (C * seen).norm());
  BOOST_TEST((out.tangent[0] - 0.25 * C).norm() <= 1e-12 * C.norm());
  BOOST_TEST(state[d.increment_index() + 0] == de2[0][0]); // the field the neighbours read
  BOOST_TEST(state[d.increment_index() + 1] == de2[0][1]);
  BOOST_TEST(state[d.increment_index() + 2] == de2[1][1]);
  BOOST_TEST(std::abs(state[d.strain_index() + 0] - seen[0][0]) <= 1e-18);
}

BOOST_AUTO_TEST_CASE(nonlocal_fraction_mixes_the_own_increment_in)
{
  // Nonlocal fraction m (not in the seed): the base sees (1 - m) de + m (w de + share), and the
  // tangent is (1 - m + m w) times the base's; the request carries m for the eigenvalue check.
  std::string text = elastic;
  text.replace(text.find("    set Nonlocal radius"), 0, "    set Nonlocal fraction = 0.8\n");
  auto        m = make_material(text);
  const auto &d = dynamic_cast<const NonlocalStrainIncrement<2> &>(*m);
  const SymmetricTensor<4, 2> C = d.base_model().elastic_stiffness();
  BOOST_TEST(m->nonlocal_request().average_fraction == 0.8);
  std::vector<double> committed(m->n_state_variables()), state;
  m->initialize_state(make_array_view(committed));
  const auto s = tensor(5e-5, 1e-5, -1e-5);
  committed[d.self_weight_index()] = 0.25;
  committed[d.share_index() + 0]   = s[0][0];
  committed[d.share_index() + 1]   = s[0][1];
  committed[d.share_index() + 2]   = s[1][1];
  state                            = committed;
  MaterialInputs<2>  in(1);
  MaterialOutputs<2> out(1);
  const auto         de = tensor(-2e-5, 4e-5, 3e-5);
  in.strain[0]           = de;
  in.strain_increment[0] = de;
  in.committed[0]        = make_array_view(std::as_const(committed));
  in.state[0]            = make_array_view(state);
  in.need_tangent        = true;
  m->evaluate(in, out);
  const SymmetricTensor<2, 2> seen = 0.2 * de + 0.8 * (0.25 * de + s);
  BOOST_TEST((out.stress[0] - C * seen).norm() <= 1e-12 * (C * seen).norm());
  BOOST_TEST((out.tangent[0] - (0.2 + 0.8 * 0.25) * C).norm() <= 1e-12 * C.norm());
  BOOST_TEST(state[d.increment_index() + 0] == de[0][0]); // the neighbours still read the own increment
  std::string zero = elastic;
  zero.replace(zero.find("    set Nonlocal radius"), 0, "    set Nonlocal fraction = 0\n");
  BOOST_CHECK_THROW(make_material(zero), InputError);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused)
{
  std::string nonlocal_base = elastic;
  nonlocal_base.replace(nonlocal_base.find("linear elastic\n"), 15, "nonlocal strain increment\n");
  BOOST_CHECK_THROW(make_material(nonlocal_base), InputError);
  std::string zero = elastic;
  zero.replace(zero.find("2e-3"), 4, "0");
  BOOST_CHECK_THROW(make_material(zero), InputError);
}
