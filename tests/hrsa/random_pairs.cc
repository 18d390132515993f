// The hierarchy against the exact check on 10^5 random pairs (issue #9, "Must show"): a false
// "no overlap" (hierarchy says apart, exact shapes interpenetrate) is a failure. Also: the
// hierarchy never disagrees with the separating-axis check alone on the same envelopes.
#define BOOST_TEST_MODULE hrsa random pairs
#include <boost/test/unit_test.hpp>

#include <fracas/hrsa/exact_overlap.h>
#include <fracas/hrsa/packing.h>

#include <iostream>

using namespace fracas::hrsa;

namespace
{
  Inclusion random_shape(Shape s, const Vec3 &c, Rng &rng)
  {
    std::uniform_real_distribution<double> U(0.2, 1.0);
    Vec3                                   ax;
    switch (s)
      {
        case Shape::sphere: ax = Vec3::Constant(U(rng)); break;
        case Shape::ellipsoid: ax = Vec3(U(rng) * 3., U(rng), U(rng)); break;
        default: ax = Vec3(U(rng) * 5., 0.1 + 0.4 * U(rng), 0); break;
      }
    return make_inclusion(s, c, random_rotation(rng), ax);
  }

  struct Tally
  {
    long pairs = 0, false_no_overlap = 0, hierarchy_vs_sat = 0, exact_overlaps = 0, conservative = 0;
  };

  void run_pairs(Shape sa, Shape sb, long n, double gap, Tally &t, Rng &rng)
  {
    std::uniform_real_distribution<double> U(0., 1.);
    OverlapChecker                         h(gap), s(gap, CheckMode::sat_only);
    for (long k = 0; k < n; ++k)
      {
        const Inclusion A = random_shape(sa, Vec3::Zero(), rng);
        // B's centre at a random direction, distance up to the sum of bounding radii (most
        // pairs are in the ambiguous band where levels 2 and 3 work; 1.2 so that some spheres
        // miss each other).
        Inclusion  B   = random_shape(sb, Vec3::Zero(), rng);
        const Vec3 dir = random_rotation(rng).col(0);
        B.translate(dir * U(rng) * 1.2 * (A.bounding_radius + B.bounding_radius + gap));
        const bool ho = h.overlap(A, B);
        const bool ex = gjk_overlap(A, B, gap);
        ++t.pairs;
        t.exact_overlaps += ex;
        if (!ho && ex)
          ++t.false_no_overlap;
        if (ho && !ex)
          ++t.conservative;
        if (A.envelope && B.envelope && sa != Shape::spherocylinder && sb != Shape::spherocylinder)
          {
            // For gap = 0 the hierarchy is exactly SAT on the envelopes; for gap > 0 level 1 may
            // accept a pair that the (conservative) SAT-with-gap refuses, never the reverse.
            const bool so = s.overlap(A, B);
            if (gap == 0 ? so != ho : (ho && !so))
              ++t.hierarchy_vs_sat;
          }
      }
  }
} // namespace

BOOST_AUTO_TEST_CASE(one_hundred_thousand_random_pairs)
{
  Rng   rng(12345);
  Tally t;
  const std::vector<std::pair<Shape, Shape>> kinds = {
    {Shape::sphere, Shape::sphere},       {Shape::ellipsoid, Shape::ellipsoid},
    {Shape::cylinder, Shape::cylinder},   {Shape::ellipsoid, Shape::cylinder},
    {Shape::sphere, Shape::ellipsoid},    {Shape::spherocylinder, Shape::spherocylinder},
    {Shape::sphere, Shape::cylinder},     {Shape::ellipsoid, Shape::ellipsoid}};
  long total = 0;
  for (double gap : {0.0, 0.1})
    for (const auto &k : kinds)
      {
        Tally tk;
        run_pairs(k.first, k.second, 6250, gap, tk, rng);
        std::cout << shape_name(k.first) << "-" << shape_name(k.second) << " gap " << gap << ": pairs " << tk.pairs
                  << " exact overlaps " << tk.exact_overlaps << " conservative refusals " << tk.conservative
                  << " false no-overlap " << tk.false_no_overlap << " hierarchy/SAT disagreements "
                  << tk.hierarchy_vs_sat << "\n";
        BOOST_TEST(tk.false_no_overlap == 0);
        BOOST_TEST(tk.hierarchy_vs_sat == 0);
        BOOST_TEST(tk.exact_overlaps > tk.pairs / 10); // the sample really probes contact
        BOOST_TEST(tk.exact_overlaps < tk.pairs);
        total += tk.pairs;
      }
  BOOST_TEST(total == 100000);
}

BOOST_AUTO_TEST_CASE(gjk_agrees_with_perram_wertheim_on_ellipsoids)
{
  Rng                                    rng(7);
  std::uniform_real_distribution<double> U(0., 1.);
  long                                   disagree = 0, ambiguous = 0;
  for (int k = 0; k < 5000; ++k)
    {
      const Inclusion A = random_shape(Shape::ellipsoid, Vec3::Zero(), rng);
      Inclusion       B = random_shape(Shape::ellipsoid, Vec3::Zero(), rng);
      B.translate(random_rotation(rng).col(0) * U(rng) * (A.semi_axes.maxCoeff() + B.semi_axes.maxCoeff()));
      const double F = perram_wertheim(A, B);
      if (std::abs(F - 1.) < 1e-6)
        {
          ++ambiguous;
          continue;
        }
      disagree += (F < 1.) != gjk_overlap(A, B);
    }
  BOOST_TEST(disagree == 0);
  BOOST_TEST(ambiguous < 5);
}
