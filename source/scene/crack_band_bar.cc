// Scene "crack band bar": the crack-band test of the regularization (seed §4.3, eq. 4.47). A
// 2D bar of length L along x, one element thick, N square elements (width W = L / N, so that
// the element size h_e = sqrt(area) of eq. 4.52 is the band width h = L / N), in uniaxial
// tension: x = 0 and y = 0 on symmetry rollers, x = L pulled at velocity v. The element with
// its left edge at x = L/2 is weakened geometrically: its top edge is lowered by the fraction
// "Neck reduction" of W (a rectangle of width (1 - delta) W; its neighbours taper to it), so
// its stress is the largest and the crack localizes there. The load is quasi-static: the
// initial velocity is the uniform-strain field v x / L (no wave is launched) and the run is
// long compared with the wave transit L / c (mass damping is set in the integrator section).
// The dissipated energy per unit crack section, W_diss / ((1 - delta) W), is what the
// crack-band test compares with G_f; postprocess() reports it as dissipated_per_area.
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/scene/mesh_scene.h>

#include <algorithm>
#include <cmath>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  class CrackBandBar : public MeshScene<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Length", "0.1", Patterns::Double(0.), "Bar length L along x (m).");
      prm.declare_entry("Elements", "20", Patterns::Integer(2),
                        "Number N of square elements along the bar (one element thick, width L/N).");
      prm.declare_entry("Neck reduction", "0.01", Patterns::Double(0., 0.5),
                        "Fraction by which the width of the weakened element (left edge at L/2) "
                        "is reduced.");
      prm.declare_entry("Velocity", "0.03", Patterns::Double(0.),
                        "Velocity of the end x = L (m/s); the initial velocity is v x / L.");
    }
    void parse_parameters(ParameterHandler &prm) override
    {
      L     = prm.get_double("Length");
      N     = prm.get_integer("Elements");
      delta = prm.get_double("Neck reduction");
      v     = prm.get_double("Velocity");
      require(L > 0., "Scene/Crack band bar/Length", "must be positive");
      require(N % 2 == 0, "Scene/Crack band bar/Elements", "must be even (the weakened element starts at L/2)");
      require(dim == 2, "Dimension", "the crack band bar is a 2D scene (set Dimension = 2)");
    }
    void create_mesh(parallel::distributed::Triangulation<dim> &tria) const override
    {
      const double       W = L / N;
      Triangulation<dim> serial;
      Point<dim>         p0, p1;
      p1[0] = L;
      for (unsigned int d = 1; d < dim; ++d)
        p1[d] = W;
      std::vector<unsigned int> reps(dim, 1);
      reps[0] = N;
      GridGenerator::subdivided_hyper_rectangle(serial, reps, p0, p1, true);
      // Lower the top vertices of the weakened element (x = L/2 and L/2 + W).
      const double xa = 0.5 * L, xb = 0.5 * L + W;
      for (auto &cell : serial.active_cell_iterators())
        for (unsigned int k = 0; k < cell->n_vertices(); ++k)
          {
            Point<dim> &x = cell->vertex(k);
            if (std::abs(x[1] - W) < 1e-9 * W &&
                (std::abs(x[0] - xa) < 1e-9 * L || std::abs(x[0] - xb) < 1e-9 * L))
              x[1] = (1. - delta) * W;
          }
      tria.copy_triangulation(serial);
    }
    std::map<std::string, types::boundary_id> boundary_names() const override
    {
      return {{"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3}};
    }
    std::vector<BoundaryCondition> scene_boundary_conditions() const override
    {
      std::vector<BoundaryCondition> bcs;
      for (const char *side : {"left", "bottom"})
        {
          BoundaryCondition s;
          s.type     = BoundaryCondition::Type::symmetry;
          s.boundary = side;
          bcs.push_back(s);
        }
      BoundaryCondition pull;
      pull.type          = BoundaryCondition::Type::velocity;
      pull.boundary      = "right";
      pull.components[0] = true;
      pull.value[0]      = v;
      bcs.push_back(pull);
      return bcs;
    }
    Tensor<1, dim> initial_velocity(const Point<dim> &x) const override
    {
      Tensor<1, dim> u;
      u[0] = v * x[0] / L;
      return u;
    }
    void postprocess(const SolidProblem<dim> &P, Json &metrics) const override
    {
      // Dissipated energy per unit crack section (per unit thickness in 2D), and how many
      // points dissipated at all (the band).
      const double W = L / N;
      double        dissipated = 0., outside = 0., largest = 0.;
      const double  n_q = P.n_quadrature_points();
      P.for_each_point([&](const Point<dim> &, const double, const QuadraturePointState<dim> &p) {
        largest = std::max(largest, p.dissipated_energy);
      });
      largest = Utilities::MPI::max(largest, P.comm);
      unsigned long dissipating = 0;
      P.for_each_point([&](const Point<dim> &c, const double h_e, const QuadraturePointState<dim> &p) {
        // Points of one cell share its volume h_e^dim equally.
        const double e = p.dissipated_energy * std::pow(h_e, dim) / n_q;
        dissipated += e;
        if (c[0] < 0.5 * L || c[0] > 0.5 * L + W)
          outside += e;
        if (p.dissipated_energy > 1e-3 * largest)
          ++dissipating;
      });
      dissipated  = Utilities::MPI::sum(dissipated, P.comm);
      outside     = Utilities::MPI::sum(outside, P.comm);
      dissipating = Utilities::MPI::sum(dissipating, P.comm);
      metrics.set("dissipated_outside_weakened_element", outside);
      const double section = (1. - delta) * W;
      metrics.set("element_length", W);
      metrics.set("crack_section", section);
      metrics.set("dissipated_energy", dissipated);
      metrics.set("dissipated_per_area", dissipated / section);
      metrics.set("dissipating_points", dissipating);
    }

  private:
    double       L = 0.1, delta = 0.01, v = 0.03;
    unsigned int N = 20;
  };
} // namespace fracas

FRACAS_REGISTER_MESH_SCENE(fracas::CrackBandBar, "crack band bar",
                           "Crack-band test: a bar of N square elements in slow uniaxial tension "
                           "with one geometrically weakened element; reports the dissipated "
                           "energy per unit crack section.")
