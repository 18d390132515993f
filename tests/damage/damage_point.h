#pragma once
// Shared by the material-point tests of the orthotropic damage plugin (orthotropic_point.cc,
// nonlocal_strain_point.cc): an orthotropic parameter set, the plugin made from prm text, and one
// material point with a committed and a trial state.
#include <deal.II/base/parameter_handler.h>

#include <fracas/material/orthotropic_damage.h>

#include <memory>
#include <string>
#include <vector>

namespace damage_point
{
  using namespace fracas;
  using dealii::SymmetricTensor;
  inline const std::string ortho = "set Young's moduli = 30e9, 10e9, 12e9\n"
                            "set Poisson's ratios = 0.25, 0.2, 0.3\n"
                            "set Shear moduli = 4e9, 5e9, 6e9\n"
                            "set Onset effective strains = 1e-4, 2e-4, 3e-4\n"
                            "set Failure effective strains = 1e-3, 2.5e-3, 4e-3\n";

  template <int dim>
  std::unique_ptr<OrthotropicDamage<dim>> make(const std::string &settings,
                                                PlaneCondition plane = dim == 2 ? PlaneCondition::plane_strain :
                                                                                  PlaneCondition::three_d)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.enter_subsection("Orthotropic damage");
    OrthotropicDamage<dim>::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Material model\nsubsection Orthotropic damage\n" + settings +
                                "end\nend\n");
    prm.enter_subsection("Material model");
    prm.enter_subsection("Orthotropic damage");
    auto m = std::make_unique<OrthotropicDamage<dim>>();
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    MaterialContext ctx;
    ctx.dim   = dim;
    ctx.plane = plane;
    m->initialize(ctx);
    return m;
  }

  /** One material point: committed and trial state, evaluate, commit. */
  template <int dim>
  struct Point
  {
    explicit Point(const Material<dim> &m)
      : mat(m)
      , committed(m.n_state_variables())
      , state(m.n_state_variables())
      , in(1)
      , out(1)
    {
      m.initialize_state(dealii::make_array_view(committed));
      state = committed;
    }
    const MaterialOutputs<dim> &step(const SymmetricTensor<2, dim> &eps, double h = 1., bool commit = true)
    {
      in.strain[0]    = eps;
      in.committed[0] = dealii::ArrayView<const double>(committed.data(), committed.size());
      in.state[0]     = dealii::make_array_view(state);
      in.element_size = h;
      in.need_tangent = true;
      mat.evaluate(in, out);
      if (commit)
        committed = state;
      return out;
    }
    double s(unsigned int i) const { return committed[i]; }

    const Material<dim> &mat;
    std::vector<double>  committed, state;
    MaterialInputs<dim>  in;
    MaterialOutputs<dim> out;
  };

} // namespace damage_point
