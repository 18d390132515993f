// The corotational frame around a DEM-driven point (issue 11 item 1; seed eqs. 2.60-2.62), at
// one material point without a mesh: `corotational` around `rve-driven` with a periodic DEM cell.
// The point is compressed along y (an anisotropic stress), then rotated rigidly by 90 degrees
// about the axis (1, 2, 3) in 30 steps. In the corotational frame a rigid rotation is no strain,
// so the DEM cell must see exactly what a second point sees that is held at the compressed
// state for the same 30 updates: the rotated point's stress rotated back, R^T sigma R, is that
// point's stress, and both cells ran the same DEM steps. The same history given to the bare
// rve-driven material (its strain increment the symmetric part of dF, no frame) drives the cell
// far from the held state within 9 degrees: the frame is what keeps a rotating DEM point objective.
#define BOOST_TEST_MODULE femdem_corotational_point
#include <boost/test/unit_test.hpp>

#include <deal.II/base/parameter_handler.h>

#include "femdem_test_support.h"

#include <fracas/femdem/explicit_box.h>
#include <fracas/material/corotational.h>
#include <fracas/material/interface.h>

#include <cmath>
#include <string>
#include <utility>

using namespace dealii;
using namespace fracas;

namespace
{
  const std::string &dem_point = femdem_test::small_dem_rve;

  std::unique_ptr<Material<3>> make_material(const bool corotational)
  {
    ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.declare_entry("Model name", "rve-driven", Patterns::Anything());
    MaterialRegistry<3>::instance().declare_all(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(
      std::string("subsection Material model\n") +
      (corotational ? "  set Model name = corotational\n  subsection Corotational\n"
                      "    set Base model = rve-driven\n  end\n" :
                      "  set Model name = rve-driven\n") +
      dem_point + "end\n");
    prm.enter_subsection("Material model");
    const std::string name = prm.get("Model name");
    auto              m    = MaterialRegistry<3>::instance().create(name, "Material model/Model name");
    prm.enter_subsection(MaterialRegistry<3>::subsection_name(name));
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    MaterialContext c;
    c.dim   = 3;
    c.plane = PlaneCondition::three_d;
    m->initialize(c);
    return m;
  }

  /** One point driven by a prescribed F history; every step commits (explicit). */
  struct DemPoint
  {
    std::unique_ptr<Material<3>> m;
    std::vector<double>          committed, state;
    Tensor<2, 3>                 F = unit_symmetric_tensor<3>();
    SymmetricTensor<2, 3>        stress;
    double                       t = 0;
    bool                         frame;

    explicit DemPoint(const bool corotational)
      : m(make_material(corotational))
      , frame(corotational)
    {
      committed.resize(m->n_state_variables());
      m->initialize_state(make_array_view(committed));
      state = committed;
    }
    void step(const Tensor<2, 3> &F1)
    {
      MaterialInputs<3>  in(1);
      MaterialOutputs<3> out(1);
      in.F[0]     = F1;
      in.F_mid[0] = 0.5 * (F + F1);
      // With the frame: the midpoint increment of Box 2.1; without: the small-strain increment.
      in.strain_increment[0] =
        frame ? midpoint_strain_increment<3>(F, F1) : symmetrize(Tensor<2, 3>(F1 - F));
      in.strain[0]    = symmetrize(Tensor<2, 3>(F1 - unit_symmetric_tensor<3>()));
      in.committed[0] = make_array_view(std::as_const(committed));
      in.state[0]     = make_array_view(state);
      in.time         = (t += 1.);
      in.time_step    = 1.;
      m->evaluate(in, out);
      BOOST_REQUIRE(std::isfinite(out.stress[0].norm()));
      committed = state;
      F         = F1;
      stress    = out.stress[0];
    }
  };

  Tensor<2, 3> rotation(const double angle)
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
    return Tensor<2, 3>(unit_symmetric_tensor<3>()) + std::sin(angle) * K + (1. - std::cos(angle)) * K * K;
  }

  SymmetricTensor<2, 3> rotate_back(const Tensor<2, 3> &R, const SymmetricTensor<2, 3> &s)
  {
    return symmetrize(Tensor<2, 3>(transpose(R) * Tensor<2, 3>(s) * R));
  }
} // namespace

BOOST_AUTO_TEST_CASE(rigid_rotation_of_a_compressed_dem_point_is_no_strain_for_its_cell)
{
  const double pi = std::acos(-1.);
  DemPoint     rotated(true), held(true), bare(false);
  // Compression along y, 2e-4 in 4 steps, the same on the three points.
  Tensor<2, 3> U0 = unit_symmetric_tensor<3>();
  for (unsigned k = 1; k <= 4; ++k)
    {
      U0[1][1] = 1. - 5e-5 * k;
      for (DemPoint *p : {&rotated, &held, &bare})
        p->step(U0);
    }
  const SymmetricTensor<2, 3> s0 = rotated.stress;
  const double                dev0 = deviator(s0).norm();
  BOOST_TEST_MESSAGE("after compression: sigma_xx " << s0[0][0] << " sigma_yy " << s0[1][1] << " |dev| " << dev0);
  BOOST_TEST(s0[1][1] < s0[0][0] - 20e3); // anisotropic: y more compressed (DEM cells are compressive negative)
  double frame_err = 0., bare_err = 0.;
  for (unsigned k = 1; k <= 30; ++k)
    {
      const Tensor<2, 3> R = rotation(0.5 * pi * k / 30.);
      rotated.step(R * U0);
      held.step(U0);
      frame_err = std::max(frame_err, (rotate_back(R, rotated.stress) - held.stress).norm() / dev0);
      if (k <= 3) // the bare point to 9 degrees only: further on, its cell is crushed (1 - cos)
        {
          bare.step(R * U0);
          bare_err = std::max(bare_err, (rotate_back(R, bare.stress) - held.stress).norm() / dev0);
        }
    }
  BOOST_TEST_MESSAGE("90 deg rigid rotation: |R^T sigma R - sigma_held| / |dev sigma_0|: corotational "
                     << frame_err << ", no frame " << bare_err << "; held sigma_yy " << held.stress[1][1]
                     << ", rotated back " << rotate_back(rotation(0.5 * pi), rotated.stress)[1][1]);
  BOOST_TEST(frame_err < 1e-6); // the cell saw what the held cell saw
  BOOST_TEST(bare_err > 0.5);   // without the frame, 9 degrees already strain the cell
  // The corotational strain (the decorator's internal variable) is unchanged by the rotation.
  const auto &cr = dynamic_cast<const Corotational<3> &>(*rotated.m);
  const auto  er = cr.corotational_strain(make_array_view(std::as_const(rotated.state)));
  const auto  eh = cr.corotational_strain(make_array_view(std::as_const(held.state)));
  BOOST_TEST((er - eh).norm() < 1e-9 * eh.norm());
  // The DEM cells behind the decorator (found as the FEM x DEM scenes find them) ran the same steps.
  const auto dr = femdem::dem_rves(femdem::rve_driven(*rotated.m));
  const auto dh = femdem::dem_rves(femdem::rve_driven(*held.m));
  BOOST_REQUIRE(dr.size() == 1u);
  BOOST_REQUIRE(dh.size() == 1u);
  BOOST_TEST_MESSAGE("DEM steps: rotated " << femdem::dem_steps(dr) << ", held " << femdem::dem_steps(dh));
  BOOST_TEST(femdem::dem_steps(dr) > 0u);
  BOOST_TEST(femdem::dem_steps(dr) == femdem::dem_steps(dh));
}
