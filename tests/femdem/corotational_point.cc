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

#include "../corotational/material_point.h"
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

  std::unique_ptr<Material<3>> make_dem_point(const bool corotational)
  {
    return corotational_test::make_material<3>(
      std::string("subsection Material model\n") +
      (corotational ? "  set Model name = corotational\n  subsection Corotational\n"
                      "    set Base model = rve-driven\n  end\n" :
                      "  set Model name = rve-driven\n") +
      dem_point + "end\n");
  }

  using DemPoint = corotational_test::MaterialPoint<3>;
  using corotational_test::rotate;
  using corotational_test::rotation;

  SymmetricTensor<2, 3> rotate_back(const Tensor<2, 3> &R, const SymmetricTensor<2, 3> &s)
  {
    return rotate<3>(transpose(R), s);
  }
} // namespace

BOOST_AUTO_TEST_CASE(rigid_rotation_of_a_compressed_dem_point_is_no_strain_for_its_cell)
{
  const double pi = std::acos(-1.);
  DemPoint rotated(make_dem_point(true)), held(make_dem_point(true)), bare(make_dem_point(false));
  bare.small_strain_increment = true;
  // Compression along y, 2e-4 in 4 steps, the same on the three points.
  Tensor<2, 3> U0 = unit_symmetric_tensor<3>();
  for (unsigned k = 1; k <= 4; ++k)
    {
      U0[1][1] = 1. - 5e-5 * k;
      for (DemPoint *p : {&rotated, &held, &bare})
        {
          p->step(U0);
          BOOST_REQUIRE(std::isfinite(p->stress.norm()));
        }
    }
  const SymmetricTensor<2, 3> s0 = rotated.stress;
  const double                dev0 = deviator(s0).norm();
  BOOST_TEST_MESSAGE("after compression: sigma_xx " << s0[0][0] << " sigma_yy " << s0[1][1] << " |dev| " << dev0);
  BOOST_TEST(s0[1][1] < s0[0][0] - 20e3); // anisotropic: y more compressed (DEM cells are compressive negative)
  double frame_err = 0., bare_err = 0.;
  for (unsigned k = 1; k <= 30; ++k)
    {
      const Tensor<2, 3> R = rotation<3>(0.5 * pi * k / 30.);
      rotated.step(R * U0);
      held.step(U0);
      BOOST_REQUIRE(std::isfinite(rotated.stress.norm()) && std::isfinite(held.stress.norm()));
      frame_err = std::max(frame_err, (rotate_back(R, rotated.stress) - held.stress).norm() / dev0);
      if (k <= 3) // the bare point to 9 degrees only: further on, its cell is crushed (1 - cos)
        {
          bare.step(R * U0);
          BOOST_REQUIRE(std::isfinite(bare.stress.norm()));
          bare_err = std::max(bare_err, (rotate_back(R, bare.stress) - held.stress).norm() / dev0);
        }
    }
  BOOST_TEST_MESSAGE("90 deg rigid rotation: |R^T sigma R - sigma_held| / |dev sigma_0|: corotational "
                     << frame_err << ", no frame " << bare_err << "; held sigma_yy " << held.stress[1][1]
                     << ", rotated back " << rotate_back(rotation<3>(0.5 * pi), rotated.stress)[1][1]);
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
