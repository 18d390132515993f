// Direct homogenization of periodic unit cells (seed §4.2) against closed forms.
#define BOOST_TEST_MODULE rve_homogenization
#include <boost/test/unit_test.hpp>

#include <fracas/core/input_error.h>
#include <fracas/rve/periodic_homogenization.h>

#include "rve_test_util.h"

#include <iostream>

using namespace fracas::rve;

namespace
{
  const std::string two_phases = "set Phases = matrix: isotropic E=10, nu=0.3; stiff: isotropic E=100, nu=0.2";
}

BOOST_AUTO_TEST_CASE(homogeneous_cell_returns_its_own_stiffness)
{
  for (const unsigned int dim : {2u, 3u})
    for (const std::string phase :
         {"m: isotropic E=7, nu=0.25",
          "m: orthotropic E1=10 E2=4 E3=3 nu12=0.3 nu13=0.25 nu23=0.35 G12=2 G13=1.5 G23=1.2 angle=30"})
      {
        const auto d = cell_from(dim, "set Cell type = homogeneous\nset Elements per side = 3\nset Phases = " + phase);
        const auto r = compute_homogenization(d);
        const Eigen::MatrixXd expected = phase_stiffness_full(d.phases[0], dim);
        const double          e        = rel_diff(r.C_full, expected);
        std::cout << "homogeneous dim " << dim << " " << phase.substr(3, 11) << ": rel. error " << e << "\n";
        BOOST_TEST(e < 1e-12);
        BOOST_TEST(std::abs(r.volume_fractions[0] - 1) < 1e-14);
        BOOST_TEST(rel_diff(r.stress_influence[0], Eigen::MatrixXd::Identity(r.C_full.rows(), r.C_full.rows())) < 1e-12);
      }
}

BOOST_AUTO_TEST_CASE(laminate_matches_exact_in_plane_and_normal_moduli)
{
  for (const unsigned int dim : {2u, 3u})
    for (const unsigned int normal : {0u, 1u})
      {
        const auto d = cell_from(dim, "set Cell type = laminate\nset Elements per side = " + std::string(dim == 2 ? "8" : "4") +
                                        "\nset Layer normal = " + std::to_string(normal) +
                                        "\nset Layer fractions = 0.25, 0.75\nset Layer phases = 1, 0\n" + two_phases);
        const auto            r     = compute_homogenization(d);
        const Voigt6          exact = laminate_exact({d.phases[1].C, d.phases[0].C}, {0.25, 0.75}, normal);
        const Eigen::MatrixXd ex    = dim == 3 ? Eigen::MatrixXd(exact) : as4(exact);
        const double          e     = rel_diff(r.C_full, ex);
        const auto            ec    = engineering_constants(exact);
        std::cout << "laminate dim " << dim << " normal " << normal << ": E_in-plane " << r.constants.E[1 - normal]
                  << " (exact " << ec.E[1 - normal] << "), E_normal " << r.constants.E[normal] << " (exact "
                  << ec.E[normal] << "), G12 " << r.constants.G12 << " (exact " << ec.G12 << "), max rel. error " << e << "\n";
        BOOST_TEST(e < 1e-10);
        BOOST_TEST(std::abs(r.constants.E[normal] - ec.E[normal]) < 1e-10 * ec.E[normal]);
        BOOST_TEST(std::abs(r.constants.E[1 - normal] - ec.E[1 - normal]) < 1e-10 * ec.E[1 - normal]);
        // The layers' volume fractions are integrated exactly.
        BOOST_TEST(std::abs(r.volume_fractions[1] - 0.25) < 1e-12);
      }
}

namespace
{
  // Relative error of the stiffening (FE - matrix) against the estimate's (estimate - matrix).
  double increment_error(const double fe, const double estimate, const double matrix)
  {
    return std::abs((fe - matrix) / (estimate - matrix) - 1);
  }
} // namespace

BOOST_AUTO_TEST_CASE(dilute_circular_inclusion_against_mori_tanaka)
{
  // A fibre cross-section at 5 %: transverse bulk k_T = (C11+C12)/2 and the two transverse shears,
  // on two meshes: the phase is evaluated per quadrature point in elements the interface cuts,
  // which converges slowly (O(h)) from above.
  const auto   m = isotropic_moduli(10, 0.3), i = isotropic_moduli(100, 0.2);
  const double km = m.K + m.G / 3;
  double       previous = 1e300;
  for (const unsigned int n : {32u, 64u})
    {
      const auto d = cell_from(2, "set Cell type = inclusion\nset Inclusion volume fraction = 0.05\n"
                                  "set Elements per side = " + std::to_string(n) + "\n" + two_phases);
      const auto   r  = compute_homogenization(d);
      const double f  = r.volume_fractions[1];
      const auto   mt = mori_tanaka_fibre_transverse(m, i, f);
      const double kT = 0.5 * (r.C(0, 0) + r.C(0, 1)), G66 = r.C(2, 2), Gd = 0.5 * (r.C(0, 0) - r.C(0, 1));
      const double ek = increment_error(kT, mt.K, km);
      std::cout << "circular n=" << n << " f=" << f << ": k_T FE " << kT << " MT " << mt.K << " (matrix " << km
                << ", stiffening error " << ek << "); G66 FE " << G66 << " (C11-C12)/2 FE " << Gd << " MT " << mt.G
                << " (matrix " << m.G << ", errors " << increment_error(G66, mt.G, m.G) << ", "
                << increment_error(Gd, mt.G, m.G) << ")\n";
      BOOST_TEST(ek < previous); // converging towards MT
      previous = ek;
      if (n == 64)
        {
          BOOST_TEST(std::abs(kT / mt.K - 1) < 0.005);
          BOOST_TEST(ek < 0.08);
          BOOST_TEST(increment_error(G66, mt.G, m.G) < 0.08);
          BOOST_TEST(increment_error(Gd, mt.G, m.G) < 0.25);
        }
    }
}

BOOST_AUTO_TEST_CASE(dilute_spherical_inclusion_against_mori_tanaka)
{
  const auto m = isotropic_moduli(10, 0.3), i = isotropic_moduli(100, 0.2);
  double     previous = 1e300;
  for (const unsigned int n : {8u, 12u})
    {
      const auto d = cell_from(3, "set Cell type = inclusion\nset Inclusion volume fraction = 0.05\n"
                                  "set Quadrature subdivisions = 2\nset Elements per side = " + std::to_string(n) + "\n" + two_phases);
      const auto   r   = compute_homogenization(d);
      const double f   = r.volume_fractions[1];
      const auto   mt  = mori_tanaka_sphere(m, i, f);
      const double dil = dilute_sphere_bulk(m, i, f);
      double       K   = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          K += r.C(a, b) / 9;
      const double G44 = r.C(3, 3), Gd = 0.5 * (r.C(0, 0) - r.C(0, 1));
      const double eK  = increment_error(K, mt.K, m.K);
      std::cout << "spherical n=" << n << " f=" << f << " (" << r.n_dofs << " dofs, " << r.wall_seconds << " s): K FE " << K
                << " MT " << mt.K << " dilute " << dil << " (matrix " << m.K << ", stiffening error " << eK << "); G44 FE "
                << G44 << " (C11-C12)/2 FE " << Gd << " MT " << mt.G << " (matrix " << m.G << ")\n";
      BOOST_TEST(eK < previous);
      previous = eK;
      if (n == 12)
        {
          // Coarse for a sphere (r = 2.7 elements): the modulus is within 2 %, its stiffening within 30 %.
          BOOST_TEST(std::abs(K / mt.K - 1) < 0.02);
          BOOST_TEST(std::abs(G44 / mt.G - 1) < 0.03);
          BOOST_TEST(std::abs(Gd / mt.G - 1) < 0.05);
          BOOST_TEST(eK < 0.3);
        }
    }
}
