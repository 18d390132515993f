// 'Regularization = staggered nonlocal strain' at one material point (issue 5, session 24; not
// in the seed): the damage is that of the local law driven by the nonlocal strain
// alpha*_II eps + share, the stress is the damaged stiffness times the point's own strain, no
// gate on the point's own onset; with the defaults (alpha*_II = 1, share 0) it is the local
// model. Plane strain, plane stress and 3D; the input errors it brings.
#define BOOST_TEST_MODULE damage_nonlocal_strain_point
#include <boost/test/unit_test.hpp>

#include <fracas/core/input_error.h>
#include <fracas/material/orthotropic_damage.h>

#include "damage_point.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace fracas;
using dealii::SymmetricTensor;
using Model = damage::OrthotropicDamageModel;
using damage_point::make;
using damage_point::ortho;
using damage_point::Point;

namespace
{
  const std::string nonlocal_strain = "set Regularization = staggered nonlocal strain\n";

  /** A strain path with tension along both axes and shear, scaled by s. */
  template <int dim>
  SymmetricTensor<2, dim> path(double s)
  {
    SymmetricTensor<2, dim> e;
    e[0][0] = 0.6e-3 * s;
    e[1][1] = 0.25e-3 * s;
    e[0][1] = 0.15e-3 * s;
    if (dim == 3)
      {
        e[2][2] = 0.2e-3 * s;
        e[1][2] = -0.1e-3 * s;
        e[0][2] = 0.05e-3 * s;
      }
    return e;
  }

  /** The Mandel components the model keeps for the state's strain (the share's layout): in 2D
      components 0, 1, 5 (11, 22, sqrt 2 * 12), in 3D all six (11, 22, 33, sqrt 2 * {23, 13, 12}). */
  template <int dim>
  std::vector<double> mandel(const SymmetricTensor<2, dim> &e)
  {
    const double r2 = std::sqrt(2.);
    if (dim == 2)
      return {e[0][0], e[1][1], r2 * e[0][1]};
    return {e[0][0], e[1][1], e[dim - 1][dim - 1], r2 * e[1][dim - 1], r2 * e[0][dim - 1], r2 * e[0][1]};
  }

  /** The largest of the three damage variables (their order follows the principal values). */
  template <int dim>
  double max_damage(const Point<dim> &p)
  {
    return std::max({p.s(Model::damage_variable), p.s(Model::damage_variable + 1), p.s(Model::damage_variable + 2)});
  }

  template <int dim>
  void check_plane(PlaneCondition plane)
  {
    auto ml = make<dim>(ortho, plane);
    auto mn = make<dim>(ortho + nonlocal_strain, plane);
    const unsigned int s0 = Model::strain_share_index(mn->model().parameters());
    BOOST_TEST(mn->n_state_variables() == ml->n_state_variables() + 6);

    // (i) Alone (the defaults alpha*_II = 1, share 0): the local model, to round-off.
    {
      Point<dim> pl(*ml), pn(*mn);
      for (int k = 1; k <= 40; ++k)
        {
          const auto sl = pl.step(path<dim>(k / 40.)).stress[0];
          const auto sn = pn.step(path<dim>(k / 40.)).stress[0];
          BOOST_TEST((sl - sn).norm() <= 1e-12 * sl.norm());
        }
      for (unsigned int d = 0; d < 3; ++d)
        BOOST_TEST(std::abs(pl.s(Model::damage_variable + d) - pn.s(Model::damage_variable + d)) <= 1e-12);
      BOOST_TEST(max_damage(pl) > 0.5); // the path does damage it
    }

    // (ii) With a neighbourhood: alpha*_II = 0.3 and a share of 0.7 times a neighbours' strain
    // eps_n. The damage is the local model's at the nonlocal strain 0.3 eps + 0.7 eps_n, the
    // stress that damaged (secant) stiffness times the point's own eps.
    {
      Point<dim> pn(*mn), pbar(*ml);
      for (int k = 1; k <= 40; ++k)
        {
          const SymmetricTensor<2, dim> e  = path<dim>(0.6 * k / 40.);
          const SymmetricTensor<2, dim> en = path<dim>(1.1 * k / 40.);
          pn.committed[Model::nonlocal_self_weight] = 0.3;
          const std::vector<double> mn_en = mandel<dim>(en);
          for (unsigned int c = 0; c < mn_en.size(); ++c)
            pn.committed[s0 + c] = 0.7 * mn_en[c];
          const auto sn = pn.step(e).stress[0];
          const auto &ob = pbar.step(0.3 * e + 0.7 * en);
          for (unsigned int d = 0; d < 3; ++d)
            BOOST_TEST(std::abs(pn.s(Model::damage_variable + d) - pbar.s(Model::damage_variable + d)) <= 1e-12);
          const SymmetricTensor<2, dim> expect = ob.tangent[0] * e; // secant of the damage at the average
          BOOST_TEST((sn - expect).norm() <= 1e-10 * expect.norm());
          BOOST_TEST(pn.s(Model::nonlocal_self_weight) == 0.3); // copied through
        }
      BOOST_TEST(max_damage(pn) > 0.5);
      // The point's own strain (0.6 of the path) alone would have damaged it less.
      Point<dim> pown(*ml);
      pown.step(path<dim>(0.6));
      BOOST_TEST(max_damage(pn) > max_damage(pown) + 0.1);
    }

    // (iii) No gate: a point at rest whose neighbours have passed the onset is damaged, and
    // carries no stress (its own strain is zero).
    {
      Point<dim>                   p(*mn);
      const std::vector<double>    m = mandel<dim>(path<dim>(1.));
      p.committed[Model::nonlocal_self_weight] = 0.2;
      for (unsigned int c = 0; c < m.size(); ++c)
        p.committed[s0 + c] = 0.8 * m[c];
      const auto s = p.step(SymmetricTensor<2, dim>()).stress[0];
      BOOST_TEST(max_damage(p) > 0.);
      BOOST_TEST(s.norm() == 0.);
      BOOST_TEST(p.out.dissipated_energy_density[0] == 0.); // damaged at zero strain: no work
    }
  }
} // namespace

BOOST_AUTO_TEST_CASE(plane_strain)
{
  check_plane<2>(PlaneCondition::plane_strain);
}

BOOST_AUTO_TEST_CASE(plane_stress)
{
  check_plane<2>(PlaneCondition::plane_stress);
}

BOOST_AUTO_TEST_CASE(three_d)
{
  check_plane<3>(PlaneCondition::three_d);
}

// The operator is asked for on the strain (in 2D its 3 in-plane components, in 3D all 6) into
// the appended share slots; with IMPL-EX the slots follow the IMPL-EX state.
BOOST_AUTO_TEST_CASE(nonlocal_request)
{
  auto m2 = make<2>(ortho + nonlocal_strain + "set Nonlocal radius = 2e-3\n");
  auto r2 = m2->nonlocal_request();
  BOOST_TEST(r2.enabled);
  BOOST_TEST(r2.radius == 2e-3);
  BOOST_TEST((r2.field == std::vector<unsigned int>{Model::strain, Model::strain + 1, Model::strain + 5}));
  BOOST_TEST(r2.share == (unsigned int)Model::n_state);
  BOOST_TEST(r2.self_weight == (unsigned int)Model::nonlocal_self_weight);
  auto m3 = make<3>(ortho + nonlocal_strain + "set Nonlocal radius = 2e-3\nset Stress integration = impl-ex\n");
  auto r3 = m3->nonlocal_request();
  BOOST_TEST(r3.field.size() == 6u);
  BOOST_TEST(r3.share == (unsigned int)Model::n_state_implex);
  BOOST_TEST(m3->n_state_variables() == (unsigned int)Model::n_state_implex + 6);
  BOOST_TEST(m3->state_variable_names().size() == m3->n_state_variables());
}

BOOST_AUTO_TEST_CASE(input_errors)
{
  const std::string p = "Material model/Orthotropic damage/";
  const auto param = [](const std::string &s) -> std::string {
    try
      {
        auto m = make<2>(s);
        m->nonlocal_request(); // where a mesh asks for the operator (the radius is checked there)
      }
    catch (const InputError &e)
      {
        return e.parameter();
      }
    return "";
  };
  BOOST_TEST(param(ortho + nonlocal_strain) == p + "Nonlocal radius"); // R = 0
  BOOST_TEST(param(ortho + nonlocal_strain + "set Nonlocal radius = 1e-3\nset Over-nonlocal factor = 2\n") ==
             p + "Over-nonlocal factor");
  BOOST_TEST(param(ortho + nonlocal_strain +
                   "set Nonlocal radius = 1e-3\nset Averaged softening strain cap = failure strain\n") ==
             p + "Averaged softening strain cap");
  BOOST_TEST(param(ortho + nonlocal_strain + "set Nonlocal radius = 1e-3\n") == "");
}
