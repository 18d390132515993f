// The registries and parameter declarations: every plugin appears in --print-parameters, and
// each has its own subsection.
#define BOOST_TEST_MODULE parameters
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/driver.h>
#include <fracas/core/scene.h>
#include <fracas/material/interface.h>

#include <boost/test/unit_test.hpp>

#include <sstream>

BOOST_AUTO_TEST_CASE(every_plugin_declares_its_section)
{
  dealii::ParameterHandler prm;
  fracas::declare_parameters(prm);
  std::ostringstream out;
  prm.print_parameters(out, dealii::ParameterHandler::PRM);
  const std::string s = out.str();
  for (const char *section : {"subsection Wave bar", "subsection Box", "subsection Linear elastic",
                              "subsection Linear orthotropic", "subsection Explicit central difference",
                              "subsection Boundary conditions", "subsection Output"})
    BOOST_TEST(s.find(section) != std::string::npos, section);
}

BOOST_AUTO_TEST_CASE(registry_rejects_unknown_names)
{
  BOOST_CHECK_THROW(fracas::SceneRegistry::instance().create("no such scene", "Scene/Model name"),
                    fracas::InputError);
  BOOST_CHECK_THROW(fracas::MaterialRegistry<2>::instance().create("unobtainium", "Material model/Model name"),
                    fracas::InputError);
}
