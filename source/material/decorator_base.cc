// The base model of a material decorator (see include/fracas/material/decorator_base.h).
#include <fracas/core/input_error.h>
#include <fracas/material/decorator_base.h>

namespace fracas
{
  template <int dim>
  std::unique_ptr<Material<dim>> create_base_material(dealii::ParameterHandler &prm, const std::string &own_subsection,
                                                      const std::string &name, const std::string &parameter)
  {
    require(MaterialRegistry<dim>::instance().has(name), parameter,
            "no material named '" + name + "'; known: " + MaterialRegistry<dim>::instance().selection());
    auto m = MaterialRegistry<dim>::instance().create(name, parameter);
    // The base model's parameters are in its own subsection, a sibling of the decorator's.
    prm.leave_subsection();
    prm.enter_subsection(MaterialRegistry<dim>::subsection_name(name));
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection(own_subsection);
    return m;
  }

  template std::unique_ptr<Material<2>> create_base_material<2>(dealii::ParameterHandler &, const std::string &,
                                                                const std::string &, const std::string &);
  template std::unique_ptr<Material<3>> create_base_material<3>(dealii::ParameterHandler &, const std::string &,
                                                                const std::string &, const std::string &);
} // namespace fracas
