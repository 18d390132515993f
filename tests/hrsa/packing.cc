// Packing strategies, periodic wrap and outputs (seed §5.2.2, §5.2.4, eqs. 5.1, 5.6).
#define BOOST_TEST_MODULE hrsa packing
#include <boost/test/unit_test.hpp>

#include <fracas/hrsa/exact_overlap.h>
#include <fracas/hrsa/generator.h>
#include <fracas/hrsa/output.h>

#include <cmath>

using namespace fracas::hrsa;
namespace tt = boost::test_tools;

namespace
{
  // Brute force: every pair, every periodic image, exact GJK (or the sphere formula).
  long count_exact_overlaps(const UnitCell &c, double gap)
  {
    long n = 0;
    for (std::size_t i = 0; i < c.inclusions.size(); ++i)
      for (std::size_t j = i + 1; j < c.inclusions.size(); ++j)
        for (int sx = -1; sx <= 1; ++sx)
          for (int sy = -1; sy <= 1; ++sy)
            for (int sz = -1; sz <= 1; ++sz)
              {
                if (!c.periodic && (sx || sy || sz))
                  continue;
                Inclusion B = c.inclusions[j];
                B.center += c.L * Vec3(sx, sy, sz);
                const Inclusion &A = c.inclusions[i];
                if ((A.center - B.center).norm() >= A.bounding_radius + B.bounding_radius + gap)
                  continue;
                n += gjk_overlap(A, B, gap * (1 - 1e-9));
              }
    return n;
  }
} // namespace

BOOST_AUTO_TEST_CASE(eq51_coefficients)
{
  BOOST_TEST(eq51_predefined_fraction(0.50) == 0.);
  BOOST_TEST(eq51_predefined_fraction(0.58) == (4.4 - 2.34 / 0.58) * 0.58, tt::tolerance(1e-14));
  BOOST_TEST(eq51_predefined_fraction(0.68) == 3.0 * 0.68 - 1.5, tt::tolerance(1e-14));
  BOOST_TEST(eq51_predefined_fraction(0.72) == 2.0 * 0.72 - 0.8, tt::tolerance(1e-14));
  BOOST_TEST(eq51_predefined_fraction(0.76) == 0.74);
  // The seed's ranges join continuously at 0.60 and 0.70.
  BOOST_TEST(eq51_predefined_fraction(0.60) == 3.0 * 0.60 - 1.5, tt::tolerance(1e-12));
  BOOST_TEST(eq51_predefined_fraction(0.70) == 2.0 * 0.70 - 0.8, tt::tolerance(1e-12));
  BOOST_TEST(eq56_generated_fraction(0.3, 0.07) == 0.321, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(periodic_wrap_keeps_the_volume_fraction_exact)
{
  // One sphere in the middle and the same sphere moved by half a cell (cut by the three faces
  // into eight pieces): the voxel maps count the same voxels, and both are close to the exact
  // fraction, which is the same number for both.
  const double L = 10, r = 2.3;
  const int    n = 50; // voxel h = 0.2: a shift of 5 = 25 voxels
  UnitCell     a, b;
  a.L = b.L = L;
  a.inclusions.push_back(make_inclusion(Shape::sphere, Vec3(5.03, 4.91, 5.07), Mat3::Identity(), Vec3::Constant(r)));
  b.inclusions.push_back(make_inclusion(Shape::sphere, Vec3(0.03, 9.91, 0.07), Mat3::Identity(), Vec3::Constant(r)));
  const auto va = voxelize(a, n), vb = voxelize(b, n);
  BOOST_TEST(voxel_fraction(va, 1) == voxel_fraction(vb, 1));
  BOOST_TEST(a.volume_fraction() == b.volume_fraction());
  BOOST_TEST(voxel_fraction(vb, 1) == a.volume_fraction(), tt::tolerance(0.03));
  // A packed periodic cell: voxel fraction converges on the exact sum of volumes / L^3 although
  // many inclusions cross faces.
  GeneratorParameters p;
  p.L = 10, p.seed = 3, p.rsa.target_fraction = 0.25;
  p.spec.shape         = Shape::ellipsoid;
  p.spec.semi_axes_min = p.spec.semi_axes_max = Vec3(1.5, 0.8, 0.6);
  const auto r1        = generate(p);
  long       crossing  = 0;
  for (const auto &I : r1.cell.inclusions)
    for (int d = 0; d < 3; ++d)
      crossing += (I.center[d] < I.bounding_radius || I.center[d] > p.L - I.bounding_radius) ? 1 : 0;
  BOOST_TEST(crossing > 10);
  const double f1 = voxel_fraction(voxelize(r1.cell, 100), 1), f2 = voxel_fraction(voxelize(r1.cell, 200), 1);
  BOOST_TEST(std::abs(f2 - r1.rsa.fraction) < std::abs(f1 - r1.rsa.fraction) + 1e-4);
  BOOST_TEST(f2 == r1.rsa.fraction, tt::tolerance(0.01));
  // Eq. (5.6) on this cell at 20 voxels per side: regenerate with V_gen = V_act (1 + V_err).
  const double err = voxel_volume_error(r1.cell, 20);
  BOOST_TEST(std::abs(err) < 0.2);
}

BOOST_AUTO_TEST_CASE(rsa_cells_have_no_overlap_and_reach_target)
{
  for (Shape s : {Shape::sphere, Shape::ellipsoid, Shape::cylinder, Shape::spherocylinder})
    for (bool periodic : {true, false})
      {
        GeneratorParameters p;
        p.L = 12, p.seed = 11, p.periodic = periodic, p.gap = 0.05;
        p.spec.shape         = s;
        p.spec.semi_axes_min = s == Shape::sphere ? Vec3(0.8, 0.8, 0.8) : Vec3(1.2, 0.5, 0.5);
        p.spec.semi_axes_max = s == Shape::sphere ? Vec3(1.0, 1.0, 1.0) : Vec3(2.0, 0.7, 0.6);
        p.rsa.target_fraction = 0.15;
        const auto r = generate(p);
        BOOST_TEST(r.rsa.fraction >= 0.15);
        BOOST_TEST(!r.rsa.jammed);
        BOOST_TEST(count_exact_overlaps(r.cell, p.gap) == 0);
        if (!periodic)
          for (const auto &I : r.cell.inclusions)
            for (int d = 0; d < 3; ++d)
              {
                BOOST_TEST(I.support(Vec3::Unit(d))[d] <= p.L);
                BOOST_TEST(I.support(-Vec3::Unit(d))[d] >= 0.);
              }
        // Reproducible from the seed.
        const auto r2 = generate(p);
        BOOST_TEST(r2.cell.inclusions.size() == r.cell.inclusions.size());
        BOOST_TEST((r2.cell.inclusions.back().center - r.cell.inclusions.back().center).norm() == 0.);
      }
}

BOOST_AUTO_TEST_CASE(hierarchy_and_sat_alone_build_the_same_cell)
{
  GeneratorParameters p;
  p.L = 10, p.seed = 5, p.rsa.target_fraction = 0.12;
  p.spec.shape         = Shape::ellipsoid;
  p.spec.semi_axes_min = p.spec.semi_axes_max = Vec3(1.5, 0.7, 0.7);
  const auto h         = generate(p);
  p.mode               = CheckMode::sat_only;
  p.use_grid           = false;
  const auto s         = generate(p);
  BOOST_TEST(h.cell.inclusions.size() == s.cell.inclusions.size());
  BOOST_TEST(h.rsa.trials == s.rsa.trials);
  double dmax = 0;
  for (std::size_t k = 0; k < std::min(h.cell.inclusions.size(), s.cell.inclusions.size()); ++k)
    dmax = std::max(dmax, (h.cell.inclusions[k].center - s.cell.inclusions[k].center).norm());
  BOOST_TEST(dmax == 0.);
  // SAT alone settles every pair at level 3; the hierarchy sends few pairs there.
  BOOST_TEST(s.counters.level3_separated + s.counters.level3_overlap == s.counters.pairs);
  BOOST_TEST(h.counters.level3_separated + h.counters.level3_overlap < h.counters.pairs / 10);
}

BOOST_AUTO_TEST_CASE(jamming_and_forced_packing)
{
  GeneratorParameters p;
  p.L = 8, p.seed = 2, p.rsa.target_fraction = 0.6;
  p.rsa.trials_per_inclusion = 300, p.rsa.max_failed_inclusions = 5;
  p.spec.shape         = Shape::sphere;
  p.spec.semi_axes_min = p.spec.semi_axes_max = Vec3::Constant(1.0);
  const auto rsa       = generate(p);
  BOOST_TEST(rsa.rsa.jammed);
  BOOST_TEST(rsa.rsa.fraction < 0.40); // monodisperse RSA jams near 0.38
  BOOST_TEST(rsa.rsa.fraction > 0.20);
  p.strategy      = Strategy::forced;
  p.forced_stages = 5, p.forced_factor = 0.7;
  const auto forced = generate(p);
  BOOST_TEST(forced.rsa.fraction > rsa.rsa.fraction + 0.05);
  BOOST_TEST(count_exact_overlaps(forced.cell, 0.) == 0);
}

BOOST_AUTO_TEST_CASE(semi_random_fcc_seed)
{
  GeneratorParameters p;
  p.strategy = Strategy::semi_random;
  p.L = 8, p.seed = 4, p.fcc_cells = 2, p.rsa.target_fraction = 0.62;
  p.rsa.trials_per_inclusion = 200, p.rsa.max_failed_inclusions = 5;
  p.forced_stages = 4, p.forced_factor = 0.8;
  const auto r    = generate(p);
  BOOST_TEST(r.predefined_fraction == 3.0 * 0.62 - 1.5, tt::tolerance(1e-12));
  // The 32 FCC spheres carry exactly phi_pre.
  double V = 0;
  for (int k = 0; k < 32; ++k)
    V += r.cell.inclusions[k].volume();
  BOOST_TEST(V / (p.L * p.L * p.L) == r.predefined_fraction, tt::tolerance(1e-12));
  BOOST_TEST(r.cell.inclusions.size() > 32u);
  BOOST_TEST(r.rsa.fraction > r.predefined_fraction);
  BOOST_TEST(count_exact_overlaps(r.cell, 0.) == 0);
}

BOOST_AUTO_TEST_CASE(fiberform_binders)
{
  GeneratorParameters p;
  p.strategy = Strategy::fiberform;
  p.L = 20, p.seed = 9, p.rsa.target_fraction = 0.05;
  p.spec.shape         = Shape::cylinder;
  p.spec.semi_axes_min = p.spec.semi_axes_max = Vec3(4, 0.4, 0.4);
  p.fiberform.binder_length = 1.0, p.fiberform.binder_radius = 0.2;
  const auto r = generate(p);
  BOOST_TEST(r.fiberform.binders > 0);
  long       binders = 0;
  for (const auto &I : r.cell.inclusions)
    if (I.phase == 2)
      {
        ++binders;
        BOOST_TEST(2 * I.semi_axes[0] < 1.0 + 0.8 + 0.8 + 1e-9); // at most binder length + 2 radii
      }
  BOOST_TEST(binders == r.fiberform.binders);
  BOOST_TEST(r.cell.volume_fraction(1) >= 0.05);
  const auto v = voxelize(r.cell, 60);
  BOOST_TEST(voxel_fraction(v, 2) > 0.);
}

BOOST_AUTO_TEST_CASE(sieve_curve_pack)
{
  const SieveCurve c = lognormal_sieve_curve(0.165, 2.0);
  BOOST_TEST(c.D50() == 0.165, tt::tolerance(0.01));
  BOOST_TEST(c.Cu() == 2.0, tt::tolerance(0.02));
  GeneratorParameters p;
  p.strategy = Strategy::sieve;
  p.L = 2.0, p.seed = 1, p.rsa.target_fraction = 0.30;
  p.rsa.trials_per_inclusion = 2000;
  const auto r = generate(p);
  BOOST_TEST(r.placed_diameters.size() > 500u);
  const auto m = measured_passing(r.sieve, r.placed_diameters);
  // Percent passing at D10, D50, D60 within 5 points of the target curve.
  for (double q : {0.1, 0.5, 0.6})
    {
      const double D = c.size_at(q);
      SieveCurve   mc{c.size, m};
      BOOST_TEST(std::abs(mc.passing_at(D) - q) < 0.05);
    }
  BOOST_TEST(r.rsa.fraction > 0.28);
  BOOST_TEST(count_exact_overlaps(r.cell, 0.) == 0);
}
