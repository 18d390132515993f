// Scene "wave bar": a longitudinal wave in a bar under uniaxial strain (lateral faces on
// symmetry rollers), driven by a ramped velocity at x = 0; the far end is free. Until the
// reflection returns, d'Alembert's solution at x is v(x, t) = v0 ramp(t - x / c) with
// c = sqrt(C_xxxx / rho): the probe velocity reaches v0 / 2 at t = x / c + t_ramp / 2.
// postprocess() measures that arrival and the plateau amplitude and reports their errors.
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/scene/mesh_scene.h>
#include <fracas/mesh/structured.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  class WaveBar : public MeshScene<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Length", "1", Patterns::Double(0.), "Bar length along x (m).");
      prm.declare_entry("Width", "0.01", Patterns::Double(0.), "Cross-section edge (m).");
      prm.declare_entry("Cells along", "400", Patterns::Integer(1), "Cells along the bar.");
      prm.declare_entry("Cells across", "1", Patterns::Integer(1), "Cells across the bar.");
      prm.declare_entry("Velocity", "1", Patterns::Double(), "Impact velocity v0 at x = 0 (m/s).");
      prm.declare_entry("Ramp time", "2e-5", Patterns::Double(0.), "Velocity ramp duration (s).");
      prm.declare_entry("Probe position", "0.5", Patterns::Double(0., 1.),
                        "Probe location as a fraction of the length.");
    }
    void parse_parameters(ParameterHandler &prm) override
    {
      L      = prm.get_double("Length");
      W      = prm.get_double("Width");
      n_long = prm.get_integer("Cells along");
      n_wide = prm.get_integer("Cells across");
      v0     = prm.get_double("Velocity");
      t_ramp = prm.get_double("Ramp time");
      xi     = prm.get_double("Probe position");
      require(L > 0 && W > 0, "Scene/Wave bar/Length", "length and width must be positive");
    }
    void create_mesh(parallel::distributed::Triangulation<dim> &tria) const override
    {
      BoxSpec spec;
      spec.lengths = {{L, W, W}};
      spec.cells   = {{n_long, n_wide, n_wide}};
      make_structured_box(tria, spec);
    }
    std::map<std::string, types::boundary_id> boundary_names() const override
    {
      return box_boundary_names<dim>(false);
    }
    std::vector<BoundaryCondition> scene_boundary_conditions() const override
    {
      std::vector<BoundaryCondition> bcs;
      BoundaryCondition              impact;
      impact.type          = BoundaryCondition::Type::velocity;
      impact.boundary      = "left";
      impact.components[0] = true;
      impact.value[0]      = v0;
      impact.ramp_time     = t_ramp;
      bcs.push_back(impact);
      for (const char *side : {"bottom", "top", "back", "front"})
        if (dim == 3 || std::string(side) == "bottom" || std::string(side) == "top")
          {
            BoundaryCondition s;
            s.type     = BoundaryCondition::Type::symmetry;
            s.boundary = side;
            bcs.push_back(s);
          }
      return bcs;
    }
    std::vector<Probe<dim>> probes() const override
    {
      Probe<dim> p;
      p.name        = "probe";
      p.location[0] = xi * L;
      return {p};
    }

    void postprocess(const SolidProblem<dim> &P, Json &metrics) const override
    {
      if (Utilities::MPI::this_mpi_process(P.comm) != 0)
        return;
      const double c  = std::sqrt(P.material->elastic_stiffness()[0][0][0][0] / P.material->density());
      const double x  = xi * L; // the probe node lies on a grid line
      const double ta = x / c + 0.5 * t_ramp;
      // Read time and probe_vx back from history.csv.
      std::ifstream in(P.output_directory + "/history.csv");
      std::string   line;
      std::getline(in, line);
      const auto header = Utilities::split_string_list(line, ',');
      int        it = -1, iv = -1;
      for (unsigned int i = 0; i < header.size(); ++i)
        {
          if (header[i] == "time")
            it = i;
          if (header[i] == "probe_vx")
            iv = i;
        }
      std::vector<double> t, v;
      while (std::getline(in, line))
        {
          const auto f = Utilities::split_string_list(line, ',');
          t.push_back(std::stod(f[it]));
          v.push_back(std::stod(f[iv]));
        }
      double arrival = -1;
      for (std::size_t i = 1; i < t.size(); ++i)
        if (v[i - 1] < 0.5 * v0 && v[i] >= 0.5 * v0)
          {
            arrival = t[i - 1] + (0.5 * v0 - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1]);
            break;
          }
      // Plateau: after the front has passed, before the reflection from the free end returns.
      const double t0 = ta + t_ramp, t1 = (2 * L - x) / c - t_ramp;
      double       sum = 0;
      unsigned int n   = 0;
      for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= t0 && t[i] <= t1)
          {
            sum += v[i];
            ++n;
          }
      const double amplitude = n > 0 ? sum / n : 0.;
      metrics.set("wave_speed", c);
      metrics.set("arrival_time_exact", ta);
      metrics.set("arrival_time", arrival);
      metrics.set("arrival_time_rel_error", std::abs(arrival - ta) / ta);
      metrics.set("amplitude_exact", v0);
      metrics.set("amplitude", amplitude);
      metrics.set("amplitude_rel_error", std::abs(amplitude - v0) / std::abs(v0));
      metrics.set("plateau_samples", n);
    }

  private:
    double       L = 1, W = 0.01, v0 = 1, t_ramp = 2e-5, xi = 0.5;
    unsigned int n_long = 400, n_wide = 1;
  };
} // namespace fracas

FRACAS_REGISTER_MESH_SCENE(fracas::WaveBar, "wave bar",
                           "Longitudinal wave in a bar under uniaxial strain, compared with "
                           "d'Alembert's solution at a probe.")
