// Shared by the point-level tests of the corotational decorator (tests/corotational/point.cc)
// and of the corotational frame around a DEM point (tests/femdem/corotational_point.cc): a
// material parsed from a .prm text, one material point driven by a prescribed deformation-
// gradient history, and rigid rotations.
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <fracas/material/corotational.h>
#include <fracas/material/interface.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace corotational_test
{
  using namespace dealii;
  using namespace fracas;

  template <int dim>
  std::unique_ptr<Material<dim>> make_material(const std::string &text)
  {
    ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.declare_entry("Model name", "corotational", Patterns::Anything());
    MaterialRegistry<dim>::instance().declare_all(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(text);
    prm.enter_subsection("Material model");
    const std::string name = prm.get("Model name");
    auto              m    = MaterialRegistry<dim>::instance().create(name, "Material model/Model name");
    prm.enter_subsection(MaterialRegistry<dim>::subsection_name(name));
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    MaterialContext c;
    c.dim   = dim;
    c.plane = dim == 2 ? PlaneCondition::plane_strain : PlaneCondition::three_d;
    m->initialize(c);
    return m;
  }

  /** One material point driven by a prescribed F history (explicit: every step commits). */
  template <int dim>
  struct MaterialPoint
  {
    std::unique_ptr<Material<dim>> m;
    std::vector<double>            committed, state;
    Tensor<2, dim>                 F = unit_symmetric_tensor<dim>();
    SymmetricTensor<2, dim>        stress;
    double                         t = 0;
    /** true: the small-strain increment sym(F1 - F), no frame (a material without corotational
        kinematics driven by the same history); false: the midpoint increment of Box 2.1. */
    bool small_strain_increment = false;

    explicit MaterialPoint(std::unique_ptr<Material<dim>> mat)
      : m(std::move(mat))
    {
      committed.resize(m->n_state_variables());
      m->initialize_state(make_array_view(committed));
      state = committed;
    }
    void step(const Tensor<2, dim> &F1)
    {
      MaterialInputs<dim>  in(1);
      MaterialOutputs<dim> out(1);
      in.F[0]                = F1;
      in.F_mid[0]            = 0.5 * (F + F1);
      in.strain_increment[0] = small_strain_increment ? symmetrize(Tensor<2, dim>(F1 - F)) :
                                                        midpoint_strain_increment<dim>(F, F1);
      in.strain[0]           = symmetrize(Tensor<2, dim>(F1 - unit_symmetric_tensor<dim>()));
      in.committed[0]        = make_array_view(std::as_const(committed));
      in.state[0]            = make_array_view(state);
      in.time                = (t += 1.);
      in.time_step           = 1.;
      m->evaluate(in, out);
      committed = state;
      F         = F1;
      stress    = out.stress[0];
    }
  };

  template <int dim>
  Tensor<2, dim> rotation(const double angle)
  {
    // 2D: in-plane; 3D: about the axis (1, 2, 3) / sqrt(14) (Rodrigues).
    Tensor<2, dim> R;
    if constexpr (dim == 2)
      {
        R[0][0] = R[1][1] = std::cos(angle);
        R[1][0]           = std::sin(angle);
        R[0][1]           = -std::sin(angle);
      }
    else
      {
        Tensor<1, 3> n({1., 2., 3.});
        n /= n.norm();
        Tensor<2, 3> K;
        K[0][1] = -n[2];
        K[0][2] = n[1];
        K[1][0] = n[2];
        K[1][2] = -n[0];
        K[2][0] = -n[1];
        K[2][1] = n[0];
        R       = Tensor<2, 3>(unit_symmetric_tensor<3>()) + std::sin(angle) * K +
            (1. - std::cos(angle)) * K * K;
      }
    return R;
  }

  template <int dim>
  SymmetricTensor<2, dim> rotate(const Tensor<2, dim> &R, const SymmetricTensor<2, dim> &S)
  {
    return symmetrize(Tensor<2, dim>(R * Tensor<2, dim>(S) * transpose(R)));
  }

} // namespace corotational_test
