// Bounds (Voigt/Reuss, Hashin-Shtrikman), rotation, influence functions, the gmsh source, caching
// and bad input of the periodic unit-cell homogenization.
#define BOOST_TEST_MODULE rve_bounds_and_input
#include <boost/test/unit_test.hpp>

#include <fracas/core/input_error.h>
#include <fracas/rve/periodic_homogenization.h>

#include "rve_test_util.h"

#include <iostream>

using namespace fracas::rve;

namespace
{
  const std::string two_phases = "set Phases = matrix: isotropic E=10, nu=0.3; stiff: isotropic E=100, nu=0.2";
  const std::string three_phases =
    "set Phases = matrix: isotropic E=10, nu=0.3; stiff: isotropic E=100, nu=0.2; soft: isotropic E=1, nu=0.45";

  void check_bounds(const UnitCellDescription &d, const std::string &label)
  {
    const auto                   r = compute_homogenization(d);
    std::vector<Eigen::MatrixXd> Cp;
    std::vector<IsotropicModuli> iso;
    for (const auto &p : d.phases)
      {
        Cp.push_back(phase_stiffness_full(p, d.dim));
        iso.push_back(isotropic_moduli(p.E, p.nu));
      }
    const double    s  = r.C_full.cwiseAbs().maxCoeff();
    const double    mv = min_eigenvalue(voigt_bound(Cp, r.volume_fractions) - r.C_full) / s;
    const double    mr = min_eigenvalue(r.C_full - reuss_bound(Cp, r.volume_fractions)) / s;
    double          K;
    Bounds          hs;
    if (d.dim == 3)
      {
        K = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            K += r.C_full(a, b) / 9;
        hs = hs_bulk_3d(iso, r.volume_fractions);
      }
    else
      {
        K  = 0.25 * (r.C_full(0, 0) + r.C_full(1, 1) + 2 * r.C_full(0, 1));
        hs = hs_transverse_bulk(iso, r.volume_fractions);
      }
    std::cout << label << ": Voigt margin " << mv << ", Reuss margin " << mr << ", bulk " << K << " in HS [" << hs.lower
              << ", " << hs.upper << "], SPD min eig " << r.min_eigenvalue() << ", asymmetry " << r.asymmetry() << "\n";
    BOOST_TEST(mv > -1e-12);
    BOOST_TEST(mr > -1e-12);
    BOOST_TEST(K >= hs.lower * (1 - 1e-12));
    BOOST_TEST(K <= hs.upper * (1 + 1e-12));
    BOOST_TEST(r.min_eigenvalue() > 0);
    BOOST_TEST(r.asymmetry() < 1e-8);
  }
} // namespace

BOOST_AUTO_TEST_CASE(every_cell_between_voigt_reuss_and_inside_hashin_shtrikman)
{
  check_bounds(cell_from(2, "set Cell type = laminate\nset Elements per side = 8\n" + two_phases), "laminate 2D");
  check_bounds(cell_from(2, "set Cell type = inclusion\nset Inclusion volume fraction = 0.4\nset Elements per side = 16\n" + two_phases),
               "circle 40% 2D");
  check_bounds(cell_from(2, "set Cell type = inclusion\nset Inclusion volume fraction = 0.3\nset Inclusion phase = 2\n"
                            "set Elements per side = 16\n" + three_phases),
               "soft circle 30% 2D");
  check_bounds(cell_from(2, "set Cell type = inclusions\nset Inclusions = 0.25,0.25,0.2,1; 0.75,0.7,0.15,2; 0.0,0.9,0.1,1\n"
                            "set Elements per side = 16\n" + three_phases),
               "three inclusions 2D");
  check_bounds(cell_from(2, "set Cell type = voxels\nset Voxel counts = 4, 3\nset Voxel phases = 0 1 2 0  1 1 0 2  0 0 2 1\n" +
                              three_phases),
               "voxels 2D");
  check_bounds(cell_from(3, "set Cell type = inclusion\nset Inclusion volume fraction = 0.2\nset Elements per side = 6\n" + two_phases),
               "sphere 20% 3D");
  check_bounds(cell_from(3, "set Cell type = fibres\nset Fibres = 0, 0.5, 0.25, 0.15, 1; 1, 0.5, 0.75, 0.15, 1\n"
                            "set Elements per side = 6\n" + two_phases),
               "wire mesh 3D");
  check_bounds(cell_from(3, "set Cell type = fibre\nset Fibre axis = 0\nset Inclusion volume fraction = 0.2\nset Elements per side = 6\n" +
                              two_phases),
               "fibre 20% 3D");
}

BOOST_AUTO_TEST_CASE(rotating_the_cell_rotates_the_tensor)
{
  // 2D: an asymmetric voxel pattern turned by +90 degrees about axis 3: (i, j) -> (n-1-j, i).
  const unsigned int        n   = 5;
  std::vector<unsigned int> vox = {0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 2, 0, 0, 0, 2, 2, 0, 1, 0, 0, 0, 0};
  std::vector<unsigned int> rot(n * n);
  for (unsigned int j = 0; j < n; ++j)
    for (unsigned int i = 0; i < n; ++i)
      rot[(n - 1 - j) + n * i] = vox[i + n * j];
  auto text = [&](const std::vector<unsigned int> &v) {
    std::string s = "set Cell type = voxels\nset Voxel counts = 5, 5\nset Global refinements = 1\nset Voxel phases =";
    for (const auto x : v)
      s += " " + std::to_string(x);
    return s + "\n" + three_phases;
  };
  const auto   a   = compute_homogenization(cell_from(2, text(vox)));
  const auto   b   = compute_homogenization(cell_from(2, text(rot)));
  const Voigt6 Ra  = rotate(as6(a.C_full), rotation_about_axis(2, M_PI / 2));
  const double e2d = rel_diff(b.C_full, as4(Ra));
  std::cout << "2D voxel cell turned by 90 deg: C12,66 coupling before " << a.C_full(0, 3) << ", after " << b.C_full(0, 3)
            << "; max rel. difference to the rotated tensor " << e2d << "\n";
  BOOST_TEST(std::abs(a.C_full(0, 3)) > 1e-3 * a.C_full(0, 0)); // the cell is really anisotropic
  BOOST_TEST(e2d < 1e-10);

  // 3D: the same fibre along axis 0 and along axis 1 (a rotation by 90 degrees about axis 2).
  const auto   f0  = compute_homogenization(cell_from(3, "set Cell type = fibre\nset Fibre axis = 0\nset Inclusion volume fraction = 0.2\n"
                                                         "set Elements per side = 4\n" + two_phases));
  const auto   f1  = compute_homogenization(cell_from(3, "set Cell type = fibre\nset Fibre axis = 1\nset Inclusion volume fraction = 0.2\n"
                                                         "set Elements per side = 4\n" + two_phases));
  const double e3d = rel_diff(f1.C_full, rotate(f0.C_full, rotation_about_axis(2, M_PI / 2)));
  std::cout << "3D fibre along axis 0 -> 1: E1 " << f0.constants.E[0] << " -> E2 " << f1.constants.E[1]
            << "; rel. difference " << e3d << "\n";
  BOOST_TEST(e3d < 1e-8);

  // Any angle: an orthotropic phase turned by 30 degrees in a laminate (layers normal to axis 2
  // of the 2D cell stay put under a rotation about axis 3 only for the homogeneous cell).
  const std::string ortho = "m: orthotropic E1=10 E2=4 E3=3 nu12=0.3 nu13=0.25 nu23=0.35 G12=2 G13=1.5 G23=1.2";
  const auto        h0 = compute_homogenization(cell_from(3, "set Elements per side = 2\nset Phases = " + ortho));
  const auto        h1 = compute_homogenization(cell_from(3, "set Elements per side = 2\nset Phases = " + ortho + " angle=30"));
  BOOST_TEST(rel_diff(h1.C_full, rotate(h0.C_full, rotation_about_axis(2, M_PI / 6))) < 1e-12);
}

BOOST_AUTO_TEST_CASE(influence_functions_sum_to_identity)
{
  for (const unsigned int dim : {2u, 3u})
    {
      const auto d = cell_from(dim, "set Cell type = inclusion\nset Inclusion volume fraction = 0.2\nset Elements per side = " +
                                      std::string(dim == 2 ? "12" : "4") + "\n" + two_phases);
      const auto r = compute_homogenization(d);
      const auto n = r.C_full.rows();
      Eigen::MatrixXd sumM = Eigen::MatrixXd::Zero(n, n), sumA = sumM;
      for (unsigned int b = 0; b < 2; ++b)
        {
          sumM += r.volume_fractions[b] * r.stress_influence[b];
          sumA += r.volume_fractions[b] * r.strain_concentration[b];
        }
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
      std::cout << "dim " << dim << ": |sum f M - I| " << (sumM - I).cwiseAbs().maxCoeff() << ", |sum f A - I| "
                << (sumA - I).cwiseAbs().maxCoeff() << ", M^incl_11,11 " << r.stress_influence[1](0, 0) << "\n";
      BOOST_TEST((sumM - I).cwiseAbs().maxCoeff() < 1e-10); // eq. (4.8): sum of M^el = I
      BOOST_TEST((sumA - I).cwiseAbs().maxCoeff() < 1e-10);
      BOOST_TEST(r.stress_influence[1](0, 0) > 1.); // the stiff inclusion carries more stress
    }
}

BOOST_AUTO_TEST_CASE(gmsh_cell_with_physical_groups)
{
  const std::string data = FRACAS_RVE_TEST_DATA;
  const auto        d    = cell_from(2, "set Cell type = gmsh\nset Mesh file = " + data + "/inclusion_periodic.msh\n"
                                   "set Physical groups = 1: 0, 2: 1\n" + two_phases);
  const auto   r  = compute_homogenization(d);
  const auto   mt = mori_tanaka_fibre_transverse(isotropic_moduli(10, 0.3), isotropic_moduli(100, 0.2), r.volume_fractions[1]);
  const double kT = 0.5 * (r.C(0, 0) + r.C(0, 1));
  std::cout << "gmsh cell: f " << r.volume_fractions[1] << " (circle pi/16 = " << M_PI / 16 << "), k_T " << kT << " MT "
            << mt.K << ", " << r.n_dofs << " dofs\n";
  BOOST_TEST(std::abs(r.volume_fractions[1] - M_PI / 16) < 0.01);
  // A conforming mesh: close to MT already at this size (f = 0.2: MT is not exact, a few %).
  BOOST_TEST(std::abs(kT / mt.K - 1) < 0.02);
}

BOOST_AUTO_TEST_CASE(computed_once_per_distinct_cell)
{
  clear_homogenization_cache();
  const unsigned long before = homogenization_computations();
  const auto          d1 = cell_from(2, "set Cell type = inclusion\nset Elements per side = 8\n" + two_phases);
  const auto          d2 = cell_from(2, "set Cell type = inclusion\nset Elements per side = 10\n" + two_phases);
  const auto          a  = homogenize(d1);
  const auto          b  = homogenize(d1);
  const auto          c  = homogenize(d2);
  BOOST_TEST(a.get() == b.get());
  BOOST_TEST(a.get() != c.get());
  BOOST_TEST(homogenization_computations() - before == 2u);
}

namespace
{
  void expect_input_error(const unsigned int dim, const std::string &text, const std::string &needle)
  {
    try
      {
        const auto d = cell_from(dim, text);
        compute_homogenization(d);
        BOOST_ERROR("no InputError for: " + text);
      }
    catch (const fracas::InputError &e)
      {
        std::cout << "InputError: " << e.what() << "\n";
        BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos, "message '" << e.what() << "' lacks '" << needle << "'");
      }
  }
} // namespace

BOOST_AUTO_TEST_CASE(bad_input_gives_clear_messages)
{
  const std::string data = FRACAS_RVE_TEST_DATA;
  expect_input_error(2, "set Cell type = inclusions\nset Inclusions = 0.3,0.5,0.2,1; 0.6,0.5,0.2,1\n" + two_phases,
                     "overlapping phases");
  expect_input_error(2, "set Cell type = inclusions\nset Inclusions = 0.05,0.5,0.2,1; 0.8,0.5,0.2,1\n" + two_phases,
                     "periodic images");
  expect_input_error(3, "set Cell type = inclusion\nset Inclusion volume fraction = 0.6\n" + two_phases, "overlaps its periodic images");
  expect_input_error(2, "set Cell type = laminate\nset Layer fractions = 0.6, 0.6\n" + two_phases, "not 1");
  expect_input_error(2, "set Cell type = voxels\nset Voxel counts = 2, 2\nset Voxel phases = 0 1 1\n" + two_phases, "exactly one phase");
  expect_input_error(2, "set Cell type = gmsh\nset Mesh file = " + data + "/inclusion_nonperiodic.msh\nset Physical groups = 1:0, 2:1\n" +
                          two_phases,
                     "non-periodic mesh");
  expect_input_error(2, "set Cell type = gmsh\nset Mesh file = " + data + "/no_such_file.msh\n" + two_phases, "cannot open");
  expect_input_error(2, "set Phases = matrix: isotropic E=0, nu=0.3", "E > 0");
  expect_input_error(2, "set Phases = a: isotropic E=0, nu=0.3; b: isotropic E=0, nu=0.2\nset Cell type = laminate", "E > 0");
  expect_input_error(3, "set Phases = a: orthotropic E1=0 E2=1 E3=1 nu12=0.3 nu13=0.3 nu23=0.3 G12=1 G13=1 G23=1", "E3 > 0");
  expect_input_error(2, "set Phases = a: isotropic E=1", "needs nu");
  expect_input_error(2, "set Cell type = inclusion\nset Inclusion phase = 3\n" + two_phases, "only 2 phases");
  expect_input_error(3, "set Cell type = fibres\nset Fibres = 0, 0.5, 0.4, 0.1, 1; 1, 0.5, 0.5, 0.1, 1\n" + two_phases,
                     "overlapping phases: fibres 0 and 1");
  expect_input_error(2, "set Cell type = fibres\nset Fibres = 0, 0.5, 0.4, 0.1, 1\n" + two_phases, "needs a 3D cell");
}
