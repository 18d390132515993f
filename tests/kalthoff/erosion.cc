// Element erosion (issue 3 item 3) in SolidProblem, and the crack measurement of the Kalthoff
// scene on synthetic cell sets.
//
// Erosion: three cells in a row, orthotropic damage (tension only, no regularization). The middle
// cell is stretched along x to 0.05 (> eps_f = 0.0175): after commit_state() it is eroded, the
// others are not, and n_eroded_cells() == 1. A small strain eps_yy = 1e-4 (elastic for the intact
// cells; the eroded cell is damaged along x only, so it would still carry sigma_yy) then gives a
// total y force on the top nodes of (lambda + 2 mu) eps_yy * 2 cell widths: the eroded cell
// contributes nothing. Before erosion the same field gives more (the middle cell's share).
#define BOOST_TEST_MODULE kalthoff erosion
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/driver.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/scene/kalthoff.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>

using namespace dealii;

namespace
{
  struct MPIFixture
  {
    MPIFixture()
    {
      static int    argc    = 1;
      static char   name[]  = "kalthoff_erosion";
      static char  *argv_[] = {name, nullptr};
      static char **argv    = argv_;
      static Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
    }
  };

  const char *material = R"(
subsection Material model
  set Model name = orthotropic damage
  subsection Orthotropic damage
    set Density                   = 8000
    set Young's moduli            = 190e9, 190e9, 190e9
    set Poisson's ratios          = 0.3, 0.3, 0.3
    set Shear moduli              = 73.076923076923e9, 73.076923076923e9, 73.076923076923e9
    set Effective strain          = principal strains
    set Tension weights           = 1, 1, 1
    set Compression weights       = 0, 0, 0
    set Shear weights             = 1, 1, 1
    set Onset effective strains   = 4.44e-3, 4.44e-3, 4.44e-3
    set Failure effective strains = 0.017489, 0.017489, 0.017489
    set Damage law                = bilinear
    set Isotropic damage          = false
    set Regularization            = none
    set Erosion threshold         = 0.95
  end
end
)";

  struct Bar
  {
    ParameterHandler                          prm;
    std::unique_ptr<fracas::MeshScene<2>>     scene;
    std::unique_ptr<fracas::SolidProblem<2>>  P;
    Bar()
    {
      fracas::declare_parameters(prm);
      prm.parse_input_from_string(std::string("set Dimension = 2\nsubsection Scene\n set Model name = box\n"
                                              " subsection Box\n  set Lengths = 0.03, 0.01\n  set Cells = 3, 1\n"
                                              " end\nend\n") + material);
      scene = fracas::MeshSceneRegistry<2>::instance().create("box", "test");
      prm.enter_subsection("Scene");
      prm.enter_subsection("Box");
      scene->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
      P = std::make_unique<fracas::SolidProblem<2>>(MPI_COMM_WORLD);
      P->setup(prm, *scene, fracas::PlaneCondition::plane_strain);
    }
    /** u_x stretches the middle cell by stretch, u_y = eps_y y everywhere. */
    fracas::VectorType field(const double stretch, const double eps_y) const
    {
      fracas::VectorType u(P->owned_dofs, MPI_COMM_WORLD);
      P->interpolate_nodal(
        [&](const Point<2> &x) {
          Tensor<1, 2> v;
          v[0] = std::min(std::max((x[0] - 0.01) / 0.01, 0.), 1.) * stretch * 0.01;
          v[1] = eps_y * x[1];
          return v;
        },
        u);
      return u;
    }
    /** Total y internal force on the nodes of y = 0.01. */
    double top_force(const fracas::VectorType &u_owned, const fracas::VectorType &u_old_owned)
    {
      fracas::VectorType u(P->owned_dofs, P->relevant_dofs, MPI_COMM_WORLD),
        uo(P->owned_dofs, P->relevant_dofs, MPI_COMM_WORLD), f(P->owned_dofs, MPI_COMM_WORLD);
      u  = u_owned;
      uo = u_old_owned;
      P->internal_force(u, uo, f, 0., 1e-8);
      double                 sum = 0;
      std::set<unsigned int> seen;
      for (const auto &cell : P->dof_handler.active_cell_iterators())
        for (unsigned int v = 0; v < 4; ++v)
          if (std::abs(cell->vertex(v)[1] - 0.01) < 1e-12)
            {
              const auto dof = cell->vertex_dof_index(v, 1);
              if (seen.insert(dof).second)
                sum += f(dof);
            }
      return sum;
    }
  };
} // namespace

BOOST_GLOBAL_FIXTURE(MPIFixture);

BOOST_AUTO_TEST_CASE(middle_cell_erodes_and_carries_no_force)
{
  Bar        b;
  const auto zero = b.field(0., 0.);
  BOOST_TEST(b.P->n_eroded_cells() == 0UL);

  // Before any failure: eps_yy alone, all three cells carry sigma_yy.
  const double E = 190e9, nu = 0.3;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double eps_y  = 1e-4;
  const double intact = b.top_force(b.field(0., eps_y), zero);
  BOOST_TEST(std::abs(intact - (lambda + 2 * mu) * eps_y * 0.03) < 1e-9 * std::abs(intact));

  // Stretch the middle cell past failure, commit: it erodes, the others do not.
  const auto stretched = b.field(0.05, 0.);
  b.top_force(stretched, zero);
  b.P->commit_state();
  BOOST_TEST(b.P->n_eroded_cells() == 1UL);
  unsigned int n_eroded = 0;
  b.P->for_each_cell([&](const Point<2> &c, double, bool eroded, const auto &) {
    if (eroded)
      {
        ++n_eroded;
        BOOST_TEST(std::abs(c[0] - 0.015) < 1e-12);
      }
  });
  BOOST_TEST(n_eroded == 1U);

  // The eroded cell, damaged along x only, would still carry sigma_yy; eroded, it carries none.
  const double after = b.top_force(b.field(0.05, eps_y), stretched);
  BOOST_TEST(std::abs(after - (lambda + 2 * mu) * eps_y * 0.02) < 1e-9 * std::abs(after));

  // Erosion is permanent: unloading does not bring the cell back.
  b.top_force(zero, stretched);
  b.P->commit_state();
  BOOST_TEST(b.P->n_eroded_cells() == 1UL);
}

BOOST_AUTO_TEST_CASE(crack_measurement_on_synthetic_cells)
{
  using namespace fracas::kalthoff;
  // A straight line of cells at 70 degrees from the tip (0.05, 0.025), h = 1 mm, plus a
  // disconnected blob near the impact corner that must not count.
  const double        h = 1e-3, a = 70. * M_PI / 180.;
  std::vector<FailedCell> cells;
  for (int k = 0; k < 60; ++k)
    cells.push_back({0.05 + (0.5 + k) * h * std::cos(a), 0.025 + (0.5 + k) * h * std::sin(a), h});
  for (int k = 0; k < 5; ++k)
    cells.push_back({0.002 + k * h, 0.002, h});
  const auto c = measure_crack(cells, {0.05, 0.025}, 2.5, 0.02);
  BOOST_TEST(c.cells == 60U);
  BOOST_TEST(std::abs(c.angle_initial_deg - 70.) < 0.1);
  BOOST_TEST(std::abs(c.angle_chord_deg - 70.) < 1.);
  BOOST_TEST(std::abs(c.length - 59.5 * h) < 1.5 * h);
  // A kinked crack: 60 degrees for 15 mm, then 90 degrees; the initial fit sees mostly 60.
  std::vector<FailedCell> kinked;
  Point2                  p{0.05, 0.025};
  for (int k = 0; k < 50; ++k)
    {
      const double b = (k < 15 ? 60. : 90.) * M_PI / 180.;
      p.x += h * std::cos(b);
      p.y += h * std::sin(b);
      kinked.push_back({p.x, p.y, h});
    }
  const auto ck = measure_crack(kinked, {0.05, 0.025}, 2.5, 0.015);
  BOOST_TEST(std::abs(ck.angle_initial_deg - 60.) < 2.);
  BOOST_TEST(ck.angle_chord_deg > 75.);
  // A branched crack: the 70-degree line above plus a 30 mm branch at -60 degrees leaving it
  // 4 mm from the tip (as a mode-II tip's second, compressive-side branch would). The main
  // branch is the longer line; the branch enters neither the angles nor the length.
  std::vector<FailedCell> branched(cells.begin(), cells.begin() + 60);
  const Point2            fork{0.05 + 4.5 * h * std::cos(a), 0.025 + 4.5 * h * std::sin(a)};
  for (int k = 1; k <= 30; ++k)
    branched.push_back({fork.x + k * h * std::cos(-M_PI / 3.), fork.y + k * h * std::sin(-M_PI / 3.), h});
  const auto cb = measure_crack(branched, {0.05, 0.025}, 2.5, 0.02);
  BOOST_TEST(cb.cells == 90U);
  BOOST_TEST(cb.main_index.size() < 66U);
  BOOST_TEST(cb.main_index.size() >= 60U);
  BOOST_TEST(std::abs(cb.angle_initial_deg - 70.) < 3.);
  BOOST_TEST(std::abs(cb.angle_chord_deg - 70.) < 1.);
  BOOST_TEST(std::abs(cb.length - 59.5 * h) < 2.5 * h);
  BOOST_TEST(c.main_index.size() == c.cells); // an unbranched crack is all main branch
  // Nothing near the tip: no crack.
  BOOST_TEST(measure_crack({{0.002, 0.002, h}}, {0.05, 0.025}, 2.5, 0.02).cells == 0U);

  // Peak speed of a tip history growing at 1000 m/s and then 2000 m/s.
  std::vector<TipSample> track;
  for (int i = 0; i <= 40; ++i)
    {
      const double t = i * 0.25e-6;
      const double L = t < 5e-6 ? 1000 * t : 5e-3 + 2000 * (t - 5e-6);
      track.push_back({t, 0, 0, L, 0, 0});
    }
  BOOST_TEST(std::abs(peak_speed(track, 2e-6) - 2000.) < 1e-6);

  // Crack front: a crack grows from the tip at 1000 m/s to 10 mm (10 us); a segment erodes ahead
  // of it from 20 to 30 mm, both ends growing at 1000 m/s from 12 us (so it starts at 25 mm), and
  // joins at 17 us. The connected length would jump by 20 mm at the join; the front moves at
  // most 1000 m/s, and jumps 15 mm once, when the segment nucleates.
  std::vector<std::pair<double, double>> events;
  for (int k = 1; k <= 10; ++k)
    events.push_back({k * 1e-6, k * 1e-3});
  for (int k = 0; k <= 5; ++k)
    {
      events.push_back({12e-6 + k * 1e-6, 25e-3 + k * 1e-3});
      events.push_back({12e-6 + k * 1e-6, 25e-3 - k * 1e-3});
    }
  const auto f = front_track(events);
  BOOST_TEST(f.front().t == 0.);
  BOOST_TEST(std::abs(f.back().length - 30e-3) < 1e-12);
  for (std::size_t i = 1; i < f.size(); ++i)
    BOOST_TEST(f[i].length >= f[i - 1].length); // the front never recedes
  // Over 10 us windows: 3 -> 13 us, (26 - 3) mm / 10 us, the nucleation included; the join at
  // 17 us adds nothing.
  BOOST_TEST(std::abs(peak_speed(f, 10e-6) - 2300.) < 1e-6);
  BOOST_TEST(std::abs(peak_speed(f, 1e-6) - 15e-3 / 2e-6) < 1e-6); // the nucleation jump, 10 -> 25 mm in 2 us

  // Line fit on its own (the near-tip angle): cells on a ray at 70 deg from the tip, one more far
  // off it outside the radius; under two cells inside the radius, no fit.
  {
    const Point2            tip{0.05, 0.025};
    std::vector<FailedCell> ray;
    std::vector<unsigned int> all;
    for (int k = 1; k <= 8; ++k)
      {
        ray.push_back({tip.x + k * 1e-3 * std::cos(70 * M_PI / 180), tip.y + k * 1e-3 * std::sin(70 * M_PI / 180), 1e-3});
        all.push_back(k - 1);
      }
    ray.push_back({tip.x + 0.03, tip.y, 1e-3});
    all.push_back(8);
    const LineFit fit = fit_line(ray, all, tip, 0.01);
    BOOST_TEST(fit.cells == 8U);
    BOOST_TEST(std::abs(fit.angle_deg - 70.) < 1e-9);
    BOOST_TEST(fit_line(ray, all, tip, 1.5e-3).cells == 0U); // one cell inside: no fit, count 0
  }

  // Resolved window: a front running steadily at 0.9 c_R through 2 mm cells. Cell i erodes once
  // the tip has passed its position i h, after a pseudo-random delay of up to one cell transit,
  // and is seen at the next 0.25 us sample. Over 3 us the cell quantization reads above c_R;
  // over the resolved window (h / (0.1 c_R) = 7.1 us) the reading is within the stated error
  // (0.1 c_R from the cells, 2 samples of the time quantization) of the true speed.
  {
    const double cR = 2803, v = 0.9 * cR, h = 2e-3, dt_sample = 0.25e-6;
    std::vector<std::pair<double, double>> quantized;
    unsigned long long                     seed = 12345;
    for (int i = 1; i < 40; ++i)
      {
        seed = (1103515245ULL * seed + 12345ULL) % (1ULL << 31);
        const double delay = static_cast<double>(seed) / static_cast<double>(1ULL << 31) * h / v;
        quantized.push_back({std::ceil((i * h / v + delay) / dt_sample) * dt_sample, i * h});
      }
    const auto   q = front_track(quantized);
    const double w = resolved_window(3e-6, h, cR, 0.1);
    BOOST_TEST(std::abs(w - h / (0.1 * cR)) < 1e-15);
    BOOST_TEST(resolved_window(3e-6, 0.25e-3, cR, 0.1) == 3e-6); // fine cells keep the base window
    BOOST_TEST(peak_speed(q, 3e-6) > cR);
    BOOST_TEST(peak_speed(q, w) < cR);
    BOOST_TEST(std::abs(peak_speed(q, w) - v) <= 0.1 * cR + 2 * dt_sample / w * v);
  }
}
