// Point-level tests of the corotational decorator (issue 6; seed Box 2.1, eqs. 2.60-2.62) with
// prescribed deformation-gradient histories, no mesh: polar decomposition, rigid rotation of a
// pre-stressed (and of a damaged orthotropic) point, simple shear against the closed-form
// Green-Naghdi solution, the small-strain limit, singular / inverted F, the geometric stiffness.
#define BOOST_TEST_MODULE corotational point
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/geometric_stiffness.h>
#include <fracas/material/corotational.h>

#include <boost/test/unit_test.hpp>

#include "material_point.h"

#include <cmath>
#include <random>

using namespace dealii;
using namespace fracas;
using corotational_test::make_material;
using corotational_test::MaterialPoint;
using corotational_test::rotate;
using corotational_test::rotation;

namespace
{
  const double pi = std::acos(-1.);

  const std::string elastic = R"(
    subsection Material model
      set Model name = corotational
      subsection Corotational
        set Base model = linear elastic
      end
      subsection Linear elastic
        set Young's modulus = 200e9
        set Poisson's ratio = 0.3
      end
    end)";

  std::string orthotropic(const double angle_deg)
  {
    return R"(
    subsection Material model
      set Model name = corotational
      subsection Corotational
        set Base model = orthotropic damage
      end
      subsection Orthotropic damage
        set Young's moduli = 40e9, 10e9, 10e9
        set Poisson's ratios = 0.25, 0.25, 0.3
        set Shear moduli = 4e9, 5e9, 5e9
        set Onset effective strains = 1e-4, 2e-4, 2e-4
        set Failure effective strains = 2e-3, 4e-3, 4e-3
        set Material axis angle = )" +
           std::to_string(angle_deg) + R"(
        set Material axis 1 = 1, 1, 0
        set Material axis 2 = -1, 1, 1
      end
    end)";
  }

  /** Pre-stretch to U0 in 10 steps, then rotate rigidly by `angle` in 100 steps. Returns the
      largest relative errors of the stress (vs R sigma_0 R^T), of its invariants and of the
      internal variables (vs their values after pre-stretch). */
  template <int dim>
  std::array<double, 3> rigid_rotation(const std::string &prm, const SymmetricTensor<2, dim> &E0,
                                       const double angle, bool *damaged = nullptr)
  {
    MaterialPoint<dim>   p(make_material<dim>(prm));
    const Tensor<2, dim> I = unit_symmetric_tensor<dim>();
    for (unsigned int k = 1; k <= 10; ++k)
      p.step(I + (k / 10.) * Tensor<2, dim>(E0));
    const Tensor<2, dim>          U0 = p.F;
    const SymmetricTensor<2, dim> s0 = p.stress;
    const std::vector<double>     z0 = p.state;
    const double                  n0 = s0.norm();
    const double i1 = first_invariant(s0), i2 = second_invariant(s0), i3 = third_invariant(s0);
    if (damaged)
      {
        *damaged = false;
        const auto names = p.m->state_variable_names();
        for (unsigned int k = 0; k < names.size(); ++k)
          if (names[k].rfind("damage ", 0) == 0 && names[k].find("surface") == std::string::npos &&
              std::abs(z0[k]) > 1e-3)
            *damaged = true;
      }
    std::array<double, 3> err = {{0, 0, 0}};
    for (unsigned int k = 1; k <= 100; ++k)
      {
        const Tensor<2, dim> R = rotation<dim>(angle * k / 100.);
        p.step(R * U0);
        err[0] = std::max(err[0], (p.stress - rotate<dim>(R, s0)).norm() / n0);
        err[1] = std::max({err[1], std::abs(first_invariant(p.stress) - i1) / n0,
                           std::abs(second_invariant(p.stress) - i2) / (n0 * n0),
                           std::abs(third_invariant(p.stress) - i3) / (n0 * n0 * n0)});
        // Internal variables: eps^R (tensor norm, relative), damage variables (absolute, they
        // are in [0, 1]), the base model's whole state vector (norm, relative).
        const auto &cr = dynamic_cast<const Corotational<dim> &>(*p.m);
        const auto  e  = cr.corotational_strain(make_array_view(std::as_const(p.state)));
        const auto  e0 = cr.corotational_strain(make_array_view(z0));
        err[2]         = std::max(err[2], (e - e0).norm() / e0.norm());
        const auto names = p.m->state_variable_names();
        double     dz = 0, nz = 0;
        for (unsigned int j = 0; j < z0.size() - dim * (dim + 1) / 2; ++j)
          {
            dz += (p.state[j] - z0[j]) * (p.state[j] - z0[j]);
            nz += z0[j] * z0[j];
            if (names[j].rfind("damage ", 0) == 0)
              err[2] = std::max(err[2], std::abs(p.state[j] - z0[j]));
          }
        if (nz > 0)
          err[2] = std::max(err[2], std::sqrt(dz / nz));
        BOOST_REQUIRE(std::isfinite(p.stress.norm()));
      }
    return err;
  }
} // namespace

BOOST_AUTO_TEST_CASE(polar_decomposition_random)
{
  std::mt19937                           gen(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (unsigned int trial = 0; trial < 200; ++trial)
    {
      Tensor<2, 3> F = rotation<3>(6. * u(gen)) * Tensor<2, 3>(unit_symmetric_tensor<3>());
      Tensor<2, 3> A;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          A[i][j] = 0.6 * u(gen);
      F = F * (Tensor<2, 3>(unit_symmetric_tensor<3>()) + A);
      if (determinant(F) < 0.05)
        continue;
      const auto p = polar_decomposition<3>(F);
      BOOST_TEST((transpose(p.R) * p.R - Tensor<2, 3>(unit_symmetric_tensor<3>())).norm() < 1e-13);
      BOOST_TEST(std::abs(determinant(p.R) - 1.) < 1e-13);
      BOOST_TEST((p.R * Tensor<2, 3>(p.U) - F).norm() < 1e-13 * F.norm());
      const auto ev = eigenvalues(p.U);
      BOOST_TEST(ev[2] > 0.);
      // 2D closed form against the same rotation embedded in 3D.
      Tensor<2, 2> F2;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          F2[i][j] = F[i][j];
      if (determinant(F2) > 0.05)
        {
          const auto   p2 = polar_decomposition<2>(F2);
          Tensor<2, 3> F3;
          for (unsigned int i = 0; i < 2; ++i)
            for (unsigned int j = 0; j < 2; ++j)
              F3[i][j] = F2[i][j];
          F3[2][2]       = 1.;
          const auto p3 = polar_decomposition<3>(F3);
          for (unsigned int i = 0; i < 2; ++i)
            for (unsigned int j = 0; j < 2; ++j)
              BOOST_TEST(std::abs(p2.R[i][j] - p3.R[i][j]) < 1e-13);
        }
    }
}

BOOST_AUTO_TEST_CASE(rigid_rotation_prestressed_elastic)
{
  for (const double deg : {90., 180., 360.})
    {
      SymmetricTensor<2, 2> e2;
      e2[0][0] = 1e-3;
      e2[1][1] = -4e-4;
      e2[0][1] = 3e-4;
      const auto a = rigid_rotation<2>(elastic, e2, deg * pi / 180.);
      SymmetricTensor<2, 3> e3;
      e3[0][0] = 1e-3;
      e3[1][1] = -4e-4;
      e3[2][2] = 2e-4;
      e3[0][1] = 3e-4;
      e3[1][2] = -1e-4;
      const auto b = rigid_rotation<3>(elastic, e3, deg * pi / 180.);
      BOOST_TEST_MESSAGE("elastic " << deg << " deg: 2D stress " << a[0] << " invariants " << a[1]
                                    << " state " << a[2] << "; 3D " << b[0] << " " << b[1] << " "
                                    << b[2]);
      for (const auto &e : {a, b})
        {
          BOOST_TEST(e[0] < 1e-10);
          BOOST_TEST(e[1] < 1e-10);
          BOOST_TEST(e[2] < 1e-10); // no spurious corotational strain
        }
    }
}

BOOST_AUTO_TEST_CASE(rigid_rotation_orthotropic_damage)
{
  // Elastic pre-stress (below onset) and a damaged point (beyond onset): the stress rotates with
  // the body and neither the corotational strain nor the damage variables change.
  for (const double deg : {90., 180., 360.})
    for (const double level : {0.5e-4, 4e-4})
      {
        SymmetricTensor<2, 2> e2;
        e2[0][0] = level;
        e2[1][1] = -0.3 * level;
        e2[0][1] = 0.4 * level;
        bool       damaged2 = false, damaged3 = false;
        const auto a = rigid_rotation<2>(orthotropic(30.), e2, deg * pi / 180., &damaged2);
        SymmetricTensor<2, 3> e3;
        e3[0][0] = level;
        e3[1][1] = -0.3 * level;
        e3[2][2] = 0.2 * level;
        e3[0][1] = 0.4 * level;
        e3[0][2] = -0.2 * level;
        const auto b = rigid_rotation<3>(orthotropic(30.), e3, deg * pi / 180., &damaged3);
        BOOST_TEST_MESSAGE("orthotropic damage " << deg << " deg, strain " << level << " (damaged "
                                                 << damaged2 << damaged3 << "): 2D " << a[0] << " "
                                                 << a[1] << " " << a[2] << "; 3D " << b[0] << " "
                                                 << b[1] << " " << b[2]);
        BOOST_TEST(damaged2 == (level > 1e-4));
        BOOST_TEST(damaged3 == (level > 1e-4));
        for (const auto &e : {a, b})
          {
            BOOST_TEST(e[0] < 1e-10);
            BOOST_TEST(e[1] < 1e-10);
            BOOST_TEST(e[2] < 1e-10); // no spurious strain or damage
          }
      }
}

BOOST_AUTO_TEST_CASE(orthotropic_axes_follow_rotation)
{
  // Axis 1 (E1 = 40 GPa) along global x. A: stretch by d along x. B: rotate by 90 deg in 100
  // steps, then stretch by d along global y, where axis 1 now points: sigma_yy(B) must equal
  // sigma_xx(A); with axes fixed in space it would be the (four times softer) axis-2 response.
  const double          d = 5e-5;
  const Tensor<2, 2>    I = unit_symmetric_tensor<2>();
  Tensor<2, 2>          ex, ey;
  ex[0][0] = 1.;
  ey[1][1] = 1.;
  MaterialPoint<2> A(make_material<2>(orthotropic(0.)));
  A.step(I + d * ex);
  MaterialPoint<2> B(make_material<2>(orthotropic(0.)));
  for (unsigned int k = 1; k <= 100; ++k)
    B.step(rotation<2>(0.5 * pi * k / 100.));
  B.step((I + d * ey) * rotation<2>(0.5 * pi));
  MaterialPoint<2> C(make_material<2>(orthotropic(0.)));
  C.step(I + d * ey); // the axis-2 response, for contrast
  BOOST_TEST_MESSAGE("axis-1 stretch: A sigma_xx " << A.stress[0][0] << ", B sigma_yy "
                                                   << B.stress[1][1] << ", axis-2 " << C.stress[1][1]);
  BOOST_TEST(std::abs(B.stress[1][1] - A.stress[0][0]) < 1e-10 * std::abs(A.stress[0][0]));
  BOOST_TEST(std::abs(B.stress[0][0] - A.stress[1][1]) < 1e-10 * std::abs(A.stress[0][0]));
  BOOST_TEST(A.stress[0][0] > 2. * C.stress[1][1]);
}

namespace
{
  /** Closed-form simple shear F = I + gamma e1 (x) e2 of the hypoelastic law with the
      Green-Naghdi rate (Dienes 1979): with tan(beta) = gamma / 2,
        sigma_11 = -sigma_22 = 4 G [cos 2b ln cos b + b sin 2b - sin^2 b],
        sigma_12 = 2 G cos 2b [2 b - 2 tan 2b ln cos b - tan b].
      Derivation: D = (gamma'/2)(e1 e2 + e2 e1) is deviatoric; R is the rotation by -beta, so
      R^T D R = (gamma'/2)[[-sin 2b, cos 2b], [cos 2b, sin 2b]]; with d gamma = 2 sec^2 b db,
      sigma^R = 2 G int R^T D R dt = G [[4 ln cos b, 4 b - 2 tan b], [., -4 ln cos b]], and
      sigma = R sigma^R R^T. */
  std::array<double, 3> green_naghdi_shear(const double gamma, const double G)
  {
    const double b = std::atan(0.5 * gamma);
    const double s11 =
      4. * G * (std::cos(2 * b) * std::log(std::cos(b)) + b * std::sin(2 * b) - std::sin(b) * std::sin(b));
    const double s12 = 2. * G * std::cos(2 * b) *
                       (2 * b - 2 * std::tan(2 * b) * std::log(std::cos(b)) - std::tan(b));
    return {{s11, -s11, s12}};
  }

  template <int dim>
  double simple_shear_error(const unsigned int n_steps)
  {
    MaterialPoint<dim> p(make_material<dim>(elastic));
    const double       G   = 200e9 / (2. * 1.3);
    double             err = 0;
    for (unsigned int k = 1; k <= n_steps; ++k)
      {
        const double   gamma = double(k) / n_steps;
        Tensor<2, dim> F     = unit_symmetric_tensor<dim>();
        F[0][1]              = gamma;
        p.step(F);
        const auto ref = green_naghdi_shear(gamma, G);
        const double e = std::max({std::abs(p.stress[0][0] - ref[0]), std::abs(p.stress[1][1] - ref[1]),
                                   std::abs(p.stress[0][1] - ref[2])});
        err = std::max(err, e / std::abs(green_naghdi_shear(1., G)[2]));
        if (dim == 3) // sigma_33 = 0: D is deviatoric with D_33 = 0
          err = std::max(err, std::abs(p.stress[2][2]) / std::abs(green_naghdi_shear(1., G)[2]));
      }
    const auto ref = green_naghdi_shear(1., G);
    BOOST_TEST_MESSAGE("simple shear gamma = 1 (" << dim << "D, " << n_steps << " steps): sigma_11/G = "
                                                  << p.stress[0][0] / G << " (exact " << ref[0] / G
                                                  << "), sigma_12/G = " << p.stress[0][1] / G
                                                  << " (exact " << ref[2] / G << ")");
    return err;
  }
} // namespace

BOOST_AUTO_TEST_CASE(simple_shear_green_naghdi)
{
  // Relative to |sigma_12(gamma = 1)|, over the whole history; mid-point rule: error ~ h^2.
  const double e2 = simple_shear_error<2>(2000), e3 = simple_shear_error<3>(2000);
  const double coarse = simple_shear_error<2>(200);
  BOOST_TEST_MESSAGE("max error: 2D " << e2 << ", 3D " << e3 << ", 2D with 200 steps " << coarse);
  BOOST_TEST(e2 < 1e-6);
  BOOST_TEST(e3 < 1e-6);
  // Second-order convergence of the mid-point rule (not a coincidence of one step count).
  BOOST_TEST(coarse / e2 > 50.);
  BOOST_TEST(coarse / e2 < 200.);
}

BOOST_AUTO_TEST_CASE(small_strain_limit)
{
  // A general displacement gradient (stretch + rotation) of size h applied in 10 steps: the
  // corotational and small-strain stresses differ by a term of first order in h (rotation of
  // the stress, and eps^R = sym(H) + O(H^2)), so the relative difference is c h with c of order
  // one. It is below 1e-8 for h = 1e-8 and about h for h = 1e-6.
  std::mt19937                           gen(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  Tensor<2, 3>                           H0;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      H0[i][j] = u(gen);
  H0 /= H0.norm();
  const auto C = make_material<3>(elastic)->elastic_stiffness();
  std::vector<double> ratio;
  for (const double h : {1e-4, 1e-6, 1e-8})
    {
      MaterialPoint<3> p(make_material<3>(elastic));
      for (unsigned int k = 1; k <= 10; ++k)
        p.step(Tensor<2, 3>(unit_symmetric_tensor<3>()) + (h * k / 10.) * H0);
      const SymmetricTensor<2, 3> small = C * symmetrize(h * H0);
      const double                rel   = (p.stress - small).norm() / small.norm();
      BOOST_TEST_MESSAGE("|grad u| = " << h << ": relative difference corotational vs small strain "
                                       << rel << " (ratio to |grad u| " << rel / h << ")");
      // At h = 1e-8 the round-off of F = I + H (1e-16 / 1e-8) is itself 1e-8 relative.
      BOOST_TEST(rel < 2. * h + 1e-7);
      ratio.push_back(rel / h);
    }
  BOOST_TEST(std::abs(ratio[1] / ratio[0] - 1.) < 0.05); // first order: c is constant
  // The measured scaling (issue 6, item 3 of the third session): the difference falls
  // linearly with |grad u| (0.48 |grad u| at 1e-4 and 1e-6; at 1e-8 the round-off of
  // F = I + H adds to it) and is below 1e-8 relative only at |grad u| = 1e-8: the issue's
  // "1e-8 at strains of 1e-6" would need c = 0.01, which no consistent finite-strain
  // formulation gives (see results/corotational.md).
  BOOST_TEST(ratio[0] > 0.3);
  BOOST_TEST(ratio[0] < 0.7);
  BOOST_TEST(ratio[1] * 1e-6 > 1e-7); // at strains of 1e-6 the difference is 5e-7 > 1e-8
  BOOST_TEST(ratio[2] * 1e-8 < 1e-8); // below 1e-8 at |grad u| = 1e-8
  BOOST_TEST(std::abs(ratio[2] / ratio[0] - 1.) < 0.3);
}

BOOST_AUTO_TEST_CASE(singular_and_inverted_F)
{
  for (const double J : {1e-5, 0., -0.5})
    {
      MaterialPoint<2> p(make_material<2>(elastic));
      Tensor<2, 2>     F = unit_symmetric_tensor<2>();
      F[1][1]            = J;
      bool thrown        = false;
      try
        {
          p.step(F);
        }
      catch (const NumericalFailure &e)
        {
          thrown = true;
          BOOST_TEST_MESSAGE(e.what());
          BOOST_TEST(std::string(e.what()).find("det F") != std::string::npos);
        }
      BOOST_TEST(thrown);
      BOOST_TEST(std::isfinite(p.stress.norm()));
    }
  MaterialPoint<3> p(make_material<3>(elastic));
  Tensor<2, 3>     F = unit_symmetric_tensor<3>();
  F[0][2]            = std::nan("");
  BOOST_CHECK_THROW(p.step(F), NumericalFailure);
}

BOOST_AUTO_TEST_CASE(bad_base_model)
{
  const auto text = [](const std::string &b) {
    return "subsection Material model\n set Model name = corotational\n subsection Corotational\n"
           "  set Base model = " + b + "\n end\nend\n";
  };
  for (const std::string b : {"corotational", "no such material"})
    {
      bool thrown = false;
      try
        {
          make_material<2>(text(b));
        }
      catch (const InputError &e)
        {
          thrown = true;
          BOOST_TEST(e.parameter() == "Material model/Corotational/Base model");
        }
      BOOST_TEST(thrown);
    }
}

BOOST_AUTO_TEST_CASE(geometric_stiffness_is_dfint_at_fixed_S)
{
  // A distorted, deformed Q1 cell in 2D: f_I(u) = int F S grad_X N_I dV at fixed S is linear in
  // u, so its central difference is exact and must equal the geometric stiffness.
  const unsigned int        nv = 4, nd = 8;
  std::vector<unsigned int> vertex(nd), comp(nd);
  for (unsigned int i = 0; i < nd; ++i)
    {
      vertex[i] = i / 2;
      comp[i]   = i % 2;
    }
  std::vector<Tensor<1, 2>> gX = {Tensor<1, 2>({-0.6, -0.4}), Tensor<1, 2>({0.5, -0.55}),
                                  Tensor<1, 2>({-0.45, 0.5}), Tensor<1, 2>({0.55, 0.45})};
  std::vector<double> u = {0.01, -0.02, 0.2, 0.05, -0.1, 0.15, 0.3, 0.25};
  const auto F_of = [&](const std::vector<double> &x) {
    Tensor<2, 2> F = unit_symmetric_tensor<2>();
    for (unsigned int i = 0; i < nd; ++i)
      for (unsigned int b = 0; b < 2; ++b)
        F[comp[i]][b] += x[i] * gX[vertex[i]][b];
    return F;
  };
  SymmetricTensor<2, 2> sigma;
  sigma[0][0]             = 3e6;
  sigma[1][1]             = -1e6;
  sigma[0][1]             = 2e6;
  const double       dV   = 0.7;
  const Tensor<2, 2> F    = F_of(u);
  const Tensor<2, 2> Finv = invert(F);
  const Tensor<2, 2> S    = determinant(F) * Finv * Tensor<2, 2>(sigma) * transpose(Finv);
  const auto f_of = [&](const std::vector<double> &x) {
    const Tensor<2, 2>  P = F_of(x) * S;
    std::vector<double> f(nd, 0.);
    for (unsigned int i = 0; i < nd; ++i)
      f[i] = (P[comp[i]] * gX[vertex[i]]) * dV;
    return f;
  };
  FullMatrix<double> K(nd, nd);
  add_geometric_stiffness<2>(gX, F, sigma, dV, vertex, comp, K);
  double err = 0, scale = 0;
  for (unsigned int j = 0; j < nd; ++j)
    {
      auto up = u, um = u;
      up[j] += 1e-4;
      um[j] -= 1e-4;
      const auto fp = f_of(up), fm = f_of(um);
      for (unsigned int i = 0; i < nd; ++i)
        {
          err   = std::max(err, std::abs((fp[i] - fm[i]) / 2e-4 - K(i, j)));
          scale = std::max(scale, std::abs(K(i, j)));
        }
    }
  BOOST_TEST(err < 1e-8 * scale);
  BOOST_TEST(scale > 0.);
  (void)nv;
}
