// The over-nonlocal mixture of the staggered nonlocal operator at one material point (issue 5;
// Vermeer & Brinkgreve 1994, Jirasek & Rolshoven 2003; not in the seed):
//   ]k_s[ = (1 - m) k_s + m <k_s>,  <k_s> = alpha*_II k_s + share (seed eq. 4.45),
// i.e. a = 1 - m + m alpha*_II and c = m share in the affine operator of
// effective_softening_strain.h. Checks: m = 1 (set or left at its default) is the seed's operator
// bit for bit; m > 1 is the formula; a <= 0 (small self weight) keeps the point at the peak while
// a k_s + c <= 0 and solves g(x) = 0 past it otherwise; bad m is refused naming the parameter.
// Also the optional cap on the averaged field ('Averaged softening strain cap = failure strain'):
// the point itself is unchanged, the softening strain it passes on is min(k_s, k1).
#define BOOST_TEST_MODULE material_over_nonlocal
#include <boost/test/unit_test.hpp>

#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>
#include <fracas/material/effective_softening_strain.h>
#include <fracas/material/orthotropic_damage.h>

#include "../damage/damage_point.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace fracas;
using dealii::SymmetricTensor;
using Model = damage::OrthotropicDamageModel;

namespace
{
  // The beam's material (prm/four_point_bending.prm): Table 4.2's three-segment law.
  const std::string beam = "set Young's moduli = 8.5e9, 8.49e9, 8.49e9\n"
                           "set Poisson's ratios = 0.199, 0.199, 0.199\n"
                           "set Shear moduli = 3.54e9, 3.54e9, 3.54e9\n"
                           "set Compression weights = 0, 0, 0\n"
                           "set Onset effective strains = 7.6470588235294e-4, 7.6470588235294e-4, 7.6470588235294e-4\n"
                           "set Failure effective strains = 0.144, 0.144, 0.144\n"
                           "set Damage law = piecewise linear\n"
                           "set Piecewise linear law = 7.6470588235294e-4:6.5e6, 0.0109:2.15e6, 0.144:0\n"
                           "set Regularization = staggered nonlocal\n";
  const double k0 = 7.6470588235294e-4, k1 = 0.144;

  std::unique_ptr<OrthotropicDamage<2>> make(const std::string &settings)
  {
    return damage_point::make<2>(settings, PlaneCondition::plane_stress);
  }

  /** One material point whose committed self weight and share an operator would write. */
  struct Point : damage_point::Point<2>
  {
    using damage_point::Point<2>::Point;
    const MaterialOutputs<2> &step(const double eps_xx, const double self, const double share)
    {
      committed[Model::nonlocal_self_weight]     = self;
      committed[Model::nonlocal_neighbour_share] = share;
      SymmetricTensor<2, 2> e;
      e[0][0] = eps_xx;
      return damage_point::Point<2>::step(e, 1e-3);
    }
  };

  /** A uniaxial strain history into the tail of the law (loading, a partial unloading, reloading). */
  std::vector<double> history()
  {
    std::vector<double> e;
    for (int k = 1; k <= 60; ++k)
      e.push_back(0.03 * k / 60.);
    for (int k = 1; k <= 10; ++k)
      e.push_back(0.03 - 0.01 * k / 10.);
    for (int k = 1; k <= 30; ++k)
      e.push_back(0.02 + 0.04 * k / 30.);
    return e;
  }

  /** The neighbours' share of step k: grows with the loading, as a crack's neighbours do. */
  double share_of(const unsigned int k) { return 2e-3 * std::sqrt(double(k)); }
} // namespace

// m = 1, whether set or left at the default, is the seed's operator: the same state, bit for
// bit, and the regularized strain is split_effective_strain at a = alpha*_II, c = share.
BOOST_AUTO_TEST_CASE(m_one_is_the_seed_operator)
{
  auto  m_default = make(beam);
  auto  m_one     = make(beam + "set Over-nonlocal factor = 1\n");
  Point pd(*m_default), p1(*m_one);
  const auto &law = *m_default->model().parameters().law;
  const std::vector<double> e = history();
  unsigned int n_softening    = 0;
  for (unsigned int k = 0; k < e.size(); ++k)
    {
      pd.step(e[k], 0.3, share_of(k));
      p1.step(e[k], 0.3, share_of(k));
      BOOST_TEST(pd.committed == p1.committed); // bit for bit
      const damage::SofteningSplit sp =
        damage::split_effective_strain(law, pd.s(Model::radius), k0, k1, 0.3, share_of(k));
      BOOST_TEST(pd.s(Model::regularized) == sp.regularized); // bit for bit
      BOOST_TEST(pd.s(Model::softening) == sp.softening);
      if (pd.s(Model::radius) > k0)
        ++n_softening;
    }
  BOOST_TEST(n_softening > 80u); // the history does reach the softening branch
  BOOST_TEST(pd.s(Model::damage_variable) > 0.9);
}

// m > 1 is the formula a = 1 - m + m alpha*_II, c = m share: a point with m = 1.5 and weights
// (alpha, share) has the stress and damage, bit for bit, of a seed point (m = 1) given the self
// weight 1 - m + m alpha and the share m share; its regularized strain is k_h + a k_s + c.
BOOST_AUTO_TEST_CASE(m_above_one_is_the_formula)
{
  const double m = 1.5, alpha = 0.6;
  auto         m_over = make(beam + "set Over-nonlocal factor = 1.5\n");
  auto         m_one  = make(beam);
  Point        po(*m_over), p1(*m_one);
  const std::vector<double> e = history();
  for (unsigned int k = 0; k < e.size(); ++k)
    {
      const auto so = po.step(e[k], alpha, share_of(k)).stress[0];
      const auto s1 = p1.step(e[k], 1. - m + m * alpha, m * share_of(k)).stress[0];
      BOOST_TEST(so == s1); // bit for bit
      for (unsigned int d = 0; d < 3; ++d)
        BOOST_TEST(po.s(Model::damage_variable + d) == p1.s(Model::damage_variable + d));
      if (po.s(Model::radius) > k0)
        {
          const double kh = po.s(Model::radius) - po.s(Model::softening);
          const double a  = 1. - m + m * alpha;
          BOOST_TEST(std::abs(po.s(Model::regularized) - (kh + a * po.s(Model::softening) + m * share_of(k))) <=
                     1e-15);
        }
      BOOST_TEST(po.s(Model::nonlocal_self_weight) == alpha); // copied through, unmixed
    }
  // The mixture changes the answer: m = 1 with the same (alpha, share) softens differently.
  Point p_seed(*m_one);
  for (unsigned int k = 0; k < e.size(); ++k)
    p_seed.step(e[k], alpha, share_of(k));
  BOOST_TEST(p_seed.s(Model::damage_variable) != po.s(Model::damage_variable));
}

// A small self weight makes a = 1 - m + m alpha negative (m = 2, alpha = 0.1: a = -0.8). While
// a k_s + c <= 0 the point stays at the peak of the law (x = k0, k_h = k0); past that, x is the
// root of g(x) = x - (1 - a) k_h(x) - a rho - c, continuous across the switch.
BOOST_AUTO_TEST_CASE(negative_self_coefficient)
{
  auto        mo  = make(beam + "set Over-nonlocal factor = 2\n");
  const auto &law = *mo->model().parameters().law;
  const double a  = 1. - 2. + 2. * 0.1;
  BOOST_TEST(a < 0.);
  unsigned int n_peak = 0, n_root = 0;
  double       previous_x = -1.;
  for (int k = 0; k <= 400; ++k)
    {
      const double rho = k0 * 1.01 + 0.01 * k / 400.; // own strain past the onset
      const double c   = 0.004;                       // m share
      const damage::SofteningSplit sp = damage::split_effective_strain(law, rho, k0, k1, a, c);
      const double ks_mixed = a * sp.softening + c;
      BOOST_TEST(sp.regularized >= k0);
      BOOST_TEST(std::abs(sp.hardening + sp.softening - rho) <= 1e-15);
      if (a * (rho - k0) + c <= 0.) // a k_s + c <= 0 at k_s = rho - k0: the peak
        {
          ++n_peak;
          BOOST_TEST(sp.regularized == k0);
          BOOST_TEST(sp.hardening == k0);
        }
      else
        {
          ++n_root;
          BOOST_TEST(std::abs(sp.regularized - (sp.hardening + ks_mixed)) <= 1e-15); // g(x) = 0
          BOOST_TEST(sp.hardening == std::min(rho, k0 * law.peak_ratio(sp.regularized, k0, k1)));
        }
      if (previous_x >= 0.) // continuous and non-increasing in the own strain (a < 0)
        BOOST_TEST(sp.regularized <= previous_x + 1e-15);
      previous_x = sp.regularized;
    }
  BOOST_TEST(n_peak > 10u);
  BOOST_TEST(n_root > 10u);

  // At the material point: a crack point (large own strain, small share) is held at the peak,
  // its neighbour (small own strain, large share) softens further than with m = 1.
  auto  m1 = make(beam);
  Point crack_over(*mo), crack_seed(*m1), nb_over(*mo), nb_seed(*m1);
  for (int k = 1; k <= 40; ++k)
    {
      crack_over.step(0.02 * k / 40., 0.1, 1e-4 * k / 40.);
      crack_seed.step(0.02 * k / 40., 0.1, 1e-4 * k / 40.);
      nb_over.step(2e-3 * k / 40., 0.1, 8e-3 * k / 40.);
      nb_seed.step(2e-3 * k / 40., 0.1, 8e-3 * k / 40.);
    }
  BOOST_TEST(crack_over.s(Model::regularized) == k0);
  BOOST_TEST(crack_seed.s(Model::regularized) > 2. * k0);
  BOOST_TEST(std::abs(crack_over.s(Model::damage_variable) - (1. - k0 / crack_over.s(Model::radius))) <= 1e-12);
  BOOST_TEST(nb_over.s(Model::regularized) > nb_seed.s(Model::regularized));
  BOOST_TEST(nb_over.s(Model::damage_variable) > nb_seed.s(Model::damage_variable));
}

// The cap on the averaged field: 'none' is the default bit for bit; 'failure strain' leaves the
// point's own update (stress, damage, regularized strain) bit-identical and passes on
// min(k_s, k1) (the history goes to an own strain of 0.06 < k1 and, with a large share, the
// point's own k_s beyond k1 below).
BOOST_AUTO_TEST_CASE(averaged_softening_cap)
{
  auto  m_default = make(beam);
  auto  m_none    = make(beam + "set Averaged softening strain cap = none\n");
  auto  m_cap     = make(beam + "set Averaged softening strain cap = failure strain\n");
  Point pd(*m_default), pn(*m_none), pc(*m_cap);
  std::vector<double> e = history();
  for (int k = 1; k <= 20; ++k)
    e.push_back(0.06 + 0.3 * k / 20.); // own strain to 0.36 > k1
  unsigned int n_capped = 0;
  for (unsigned int k = 0; k < e.size(); ++k)
    {
      const auto sd = pd.step(e[k], 0.05, share_of(k)).stress[0];
      pn.step(e[k], 0.05, share_of(k));
      const auto sc = pc.step(e[k], 0.05, share_of(k)).stress[0];
      BOOST_TEST(pd.committed == pn.committed); // 'none' is the default, bit for bit
      BOOST_TEST(sc == sd);                     // the point itself is unchanged
      for (unsigned int d = 0; d < 3; ++d)
        BOOST_TEST(pc.s(Model::damage_variable + d) == pd.s(Model::damage_variable + d));
      BOOST_TEST(pc.s(Model::regularized) == pd.s(Model::regularized));
      BOOST_TEST(pc.s(Model::softening) == std::min(pd.s(Model::softening), k1)); // what neighbours average
      if (pd.s(Model::softening) > k1)
        ++n_capped;
    }
  BOOST_TEST(n_capped > 5u);
  BOOST_TEST(pc.s(Model::softening) == k1);
}

BOOST_AUTO_TEST_CASE(bad_factor_refused)
{
  const std::string name = "Material model/Orthotropic damage/Over-nonlocal factor";
  const auto        refused = [&](const std::string &s) {
    try
      {
        make(s);
      }
    catch (const InputError &e)
      {
        BOOST_TEST_MESSAGE(e.what());
        return e.parameter() == name;
      }
    return false;
  };
  BOOST_TEST(refused(beam + "set Over-nonlocal factor = 0.5\n"));  // m < 1: under-nonlocal
  BOOST_TEST(refused(beam + "set Over-nonlocal factor = -2\n"));
  BOOST_TEST(refused(beam + "set Over-nonlocal factor = 11\n"));   // absurd
  BOOST_TEST(refused(beam + "set Over-nonlocal factor = 1e300\n"));
  BOOST_TEST(refused(beam + "set Regularization = rescaling\nset Reference element size = 2.6e-3\n"
                            "set Over-nonlocal factor = 2\n")); // only with staggered nonlocal
  BOOST_CHECK_NO_THROW(make(beam + "set Over-nonlocal factor = 2\n"));
  BOOST_CHECK_NO_THROW(make(beam + "set Over-nonlocal factor = 10\n"));
  // the cap, likewise, only with staggered nonlocal
  try
    {
      make(beam + "set Regularization = none\nset Averaged softening strain cap = failure strain\n");
      BOOST_FAIL("cap without staggered nonlocal not refused");
    }
  catch (const InputError &e)
    {
      BOOST_TEST(e.parameter() == "Material model/Orthotropic damage/Averaged softening strain cap");
    }
}
