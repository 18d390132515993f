// Scene "four point bending": the beam of seed §4.4.2 with the assumed geometry of
// /work/shared/reference/four_point_bending.md. A 2D (plane stress) rectangle of length
// "Length" and depth "Depth"; rollers under the bottom face at the supports x_s = (Length -
// Support span)/2 and Length - x_s, loading points on the top face at the third points of the
// span. Supports and loads act on short flat patches ("Plate width", a rigid plate: every node
// of the patch gets the same vertical displacement), which avoids the singular stress of a point
// load. The mesh is structured with breakpoints at every patch edge, so that the patches and
// the third points are resolved exactly on every mesh: the spacing is the nearest to "Element
// size" that fits each interval (cells are close to, not exactly, square).
//
// Boundaries: left 0, right 1, bottom 2, top 3 (outside the patches), load 4 (both loading
// plates), support_left 5, support_right 6. A typical .prm: support_left fixed in x and y,
// support_right fixed in y, load prescribed y displacement (downwards): statically determinate.
// Hinged plates instead (Boundary conditions/Hinged plate, quasi-static newton): 'load: y = -d;
// support_left: y = 0, pin x; support_right: y = 0' makes each of the four patches a rigid plate
// that rotates freely about its centre (the two loading plates are the two pieces load_1 and
// load_2 of the boundary 'load'); on the coarse mesh a plate is one element wide, so its centre
// is not a node and the load_point probe sits at a plate end: use the load factor (the plates'
// prescribed mean) as the load-point displacement (scripts/four_point_bending.py --plates).
// Probes: load_point (left loading point), midspan_bottom, opening_left / opening_right (bottom,
// 5 mm outside the loading plates: the opening for Quasi-static newton/Control = opening).
//
// postprocess(): forces in the history are per unit thickness (plane stress); the metrics give
// the crack zone: the x extent of the cells whose largest damage variable exceeds 0.5 and the
// position of the most damaged cell; damage_cells.csv (x, y, damage, dissipated) for contour
// plots, where dissipated is the cell's dissipated energy (J per unit thickness: the points'
// dissipated energy densities times h_e^2 / n_points, exact for the rectangular cells of this mesh
// with the 2 x 2 Gauss rule). The metrics split the dissipation between the cracked cells (largest
// damage > 0.9) and the rest (diffuse damage), and give the width in cells of each of the two
// widest crack columns at mid-depth (cells with damage > 0.9 in the middle row, grouped into
// contiguous runs), to tell a crack band one element wide from a wider one.
//
// Imperfection (optional, "Imperfection depth fraction" > 0): the beam is made shallower by that
// fraction of its depth in a smooth bump, the cosine 0.5 (1 + cos(pi (x - x_i) / w)) for
// |x - x_i| < w (x_i "Imperfection position", w "Imperfection half width"); the bottom face rises
// and every node moves up in proportion to its distance from the top, so the loading plates are
// untouched. The bump is a function of x, the same on every mesh, and decides where in the
// constant-moment zone the crack localizes instead of leaving it to round-off and to the solver's
// path (with rescaling on fine meshes the diffuse damage before localization depends on it).
// The cells in the bump are slightly trapezoidal, so damage_cells.csv's dissipated (h_e^2 / n
// points) is exact there only to the imperfection's order.
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/scene/mesh_scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  class FourPointBending : public MeshScene<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Length", "0.11", Patterns::Double(0.), "Beam length (m).");
      prm.declare_entry("Depth", "0.015", Patterns::Double(0.), "Beam depth d (m).");
      prm.declare_entry("Thickness", "0.015", Patterns::Double(0.),
                        "Out-of-plane width b (m); used only to convert the per-unit-thickness "
                        "forces and energies of the 2D run (metrics).");
      prm.declare_entry("Support span", "0.1", Patterns::Double(0.),
                        "Distance L between the supports (m), centred on the beam.");
      prm.declare_entry("Load span", "0.0333333333333333", Patterns::Double(0.),
                        "Distance between the two loading points (m), centred (L/3: third points).");
      prm.declare_entry("Plate width", "0.0025", Patterns::Double(0.),
                        "Width of the support and loading patches (m).");
      prm.declare_entry("Mesh", "coarse", Patterns::Selection("coarse|medium|fine|extra fine|custom"),
                        "Element size: coarse 2.5 mm, medium 1.25 mm, fine 0.625 mm, extra fine "
                        "0.3125 mm (R/h = 8.3 for the nonlocal studies), custom: 'Element size'.");
      prm.declare_entry("Element size", "0.0025", Patterns::Double(0.),
                        "Target element edge (m) with Mesh = custom.");
      prm.declare_entry("Imperfection depth fraction", "0", Patterns::Double(0., 0.2),
                        "Reduction of the depth at the imperfection's centre, as a fraction of "
                        "the depth (0: none). A smooth cosine bump on the bottom face.");
      prm.declare_entry("Imperfection position", "-1", Patterns::Double(),
                        "x of the imperfection's centre (m); negative: midspan.");
      prm.declare_entry("Imperfection half width", "0.005", Patterns::Double(0.),
                        "Half width w of the cosine bump (m).");
    }
    void parse_parameters(ParameterHandler &prm) override
    {
      const std::string sec = "Scene/Four point bending/";
      length    = prm.get_double("Length");
      depth     = prm.get_double("Depth");
      thickness = prm.get_double("Thickness");
      span      = prm.get_double("Support span");
      load_span = prm.get_double("Load span");
      plate     = prm.get_double("Plate width");
      const std::string mesh = prm.get("Mesh");
      h = mesh == "coarse" ? 2.5e-3 : mesh == "medium" ? 1.25e-3 : mesh == "fine" ? 0.625e-3 :
          mesh == "extra fine" ? 0.3125e-3 : prm.get_double("Element size");
      require(dim == 2, "Dimension", "four point bending is a 2D scene (set Dimension = 2)");
      require(length > 0 && depth > 0 && thickness > 0, sec + "Length", "dimensions must be positive");
      require(span < length, sec + "Support span", "must be shorter than the beam");
      require(load_span < span, sec + "Load span", "must be shorter than the support span");
      require(plate > 0 && plate < 0.5 * (span - load_span) && 0.5 * (length - span) >= 0.5 * plate,
              sec + "Plate width", "the patches must fit between the supports and loads and on the beam");
      require(h > 0 && h <= depth, sec + "Element size", "must be positive and at most the depth");
      imp_depth = prm.get_double("Imperfection depth fraction");
      imp_x     = prm.get_double("Imperfection position");
      if (imp_x < 0.)
        imp_x = 0.5 * length;
      imp_w = prm.get_double("Imperfection half width");
      if (imp_depth > 0.)
        {
          require(imp_w > 0., sec + "Imperfection half width", "must be positive");
          require(imp_x - imp_w >= x_load() + 0.5 * plate - 1e-12 * length &&
                    imp_x + imp_w <= length - x_load() - 0.5 * plate + 1e-12 * length,
                  sec + "Imperfection position",
                  "the bump (position +- half width) must lie between the loading plates");
        }
    }
    double x_support() const { return 0.5 * (length - span); }
    double x_load() const { return 0.5 * (length - load_span); }

    void create_mesh(parallel::distributed::Triangulation<dim> &tria) const override
    {
      // Breakpoints: beam ends and the edges of the four patches.
      std::vector<double> x = {0., length};
      for (const double c : {x_support(), x_load(), length - x_load(), length - x_support()})
        {
          x.push_back(c - 0.5 * plate);
          x.push_back(c + 0.5 * plate);
        }
      std::sort(x.begin(), x.end());
      x.erase(std::unique(x.begin(), x.end(),
                          [](double a, double b) { return std::abs(a - b) < 1e-12; }),
              x.end());
      std::vector<std::vector<double>> steps(dim);
      for (unsigned int k = 0; k + 1 < x.size(); ++k)
        {
          const double       len = x[k + 1] - x[k];
          const unsigned int n   = std::max(1, static_cast<int>(std::lround(len / h)));
          for (unsigned int i = 0; i < n; ++i)
            steps[0].push_back(len / n);
        }
      const unsigned int ny = std::max(1, static_cast<int>(std::lround(depth / h)));
      steps[1].assign(ny, depth / ny);
      Triangulation<dim> serial;
      Point<dim>         p0, p1;
      p1[0] = length;
      p1[1] = depth;
      GridGenerator::subdivided_hyper_rectangle(serial, steps, p0, p1, true);
      const double tol = 1e-9 * length;
      const auto   in_patch = [&](const double xc, const double c) {
        return std::abs(xc - c) < 0.5 * plate - tol;
      };
      for (auto &cell : serial.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto   face = cell->face(f);
              const double xc   = face->center()[0];
              if (face->boundary_id() == 3 && (in_patch(xc, x_load()) || in_patch(xc, length - x_load())))
                face->set_boundary_id(4);
              else if (face->boundary_id() == 2 && in_patch(xc, x_support()))
                face->set_boundary_id(5);
              else if (face->boundary_id() == 2 && in_patch(xc, length - x_support()))
                face->set_boundary_id(6);
            }
      if (imp_depth > 0.)
        GridTools::transform(
          [&](const Point<dim> &p) {
            Point<dim>   q = p;
            const double s = (p[0] - imp_x) / imp_w;
            if (std::abs(s) < 1.)
              q[1] += imp_depth * 0.5 * (1. + std::cos(M_PI * s)) * (depth - p[1]);
            return q;
          },
          serial);
      tria.copy_triangulation(serial);
    }
    std::map<std::string, types::boundary_id> boundary_names() const override
    {
      return {{"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3},
              {"load", 4}, {"support_left", 5}, {"support_right", 6}};
    }
    std::vector<Probe<dim>> probes() const override
    {
      Probe<dim> a, b;
      a.name        = "load_point";
      a.location[0] = x_load();
      a.location[1] = depth;
      b.name        = "midspan_bottom";
      b.location[0] = 0.5 * length;
      // The bottom nodes nearest 5 mm outside the loading plates (x_load - plate/2 - 5 mm and
      // symmetric): their x-displacement difference is the elongation of the bottom fibre over
      // the constant-moment zone and both cracks (Quasi-static newton/Control = opening).
      Probe<dim> c, d;
      c.name        = "opening_left";
      c.location[0] = x_load() - 0.5 * plate - 5e-3;
      d.name        = "opening_right";
      d.location[0] = length - c.location[0];
      return {a, b, c, d};
    }
    void postprocess(const SolidProblem<dim> &P, Json &metrics) const override
    {
      // Largest damage variable of each cell (the state variables "damage I/II/III" of the
      // orthotropic damage model).
      const auto                names = P.material->state_variable_names();
      std::vector<unsigned int> damage_index;
      for (unsigned int s = 0; s < names.size(); ++s)
        if (names[s].rfind("damage ", 0) == 0 && names[s].find("surface") == std::string::npos)
          damage_index.push_back(s);
      std::vector<double> local; // x, y, damage, dissipated per cell
      P.for_each_cell([&](const Point<dim> &c, double h_e, bool eroded,
                          const std::vector<QuadraturePointState<dim> *> &pts) {
        double w = eroded ? 1. : 0., D = 0.;
        for (const auto *p : pts)
          {
            for (const unsigned int s : damage_index)
              w = std::max(w, p->state[s]);
            D += p->dissipated_energy;
          }
        local.push_back(c[0]);
        local.push_back(c[1]);
        local.push_back(w);
        local.push_back(pts.empty() ? 0. : D * h_e * h_e / pts.size());
      });
      const auto all = Utilities::MPI::all_gather(P.comm, local);
      double     x_min = 1e300, x_max = -1e300, w_max = -1, x_at_max = 0, y_at_max = 0;
      unsigned long n_damaged = 0;
      std::ofstream out;
      if (Utilities::MPI::this_mpi_process(P.comm) == 0)
        {
          out.open(P.output_directory + "/damage_cells.csv");
          out << "x,y,damage,dissipated\n";
        }
      double D_cracked = 0., D_other = 0.;
      std::vector<std::pair<double, double>> middle_row; // (x, damage) of the cells at mid-depth
      const long   ny = std::max(1L, std::lround(depth / h)); // the rows of create_mesh()
      const double dy = depth / ny;
      for (const auto &v : all)
        for (std::size_t i = 0; i + 3 < v.size(); i += 4)
          {
            if (out.is_open())
              out << v[i] << ',' << v[i + 1] << ',' << v[i + 2] << ',' << v[i + 3] << '\n';
            (v[i + 2] > 0.9 ? D_cracked : D_other) += v[i + 3];
            if (std::lround(v[i + 1] / dy - 0.5) == ny / 2) // the row at (or just above) mid-depth
              middle_row.emplace_back(v[i], v[i + 2]);
            if (v[i + 2] > 0.5)
              {
                ++n_damaged;
                x_min = std::min(x_min, v[i]);
                x_max = std::max(x_max, v[i]);
              }
            if (v[i + 2] > w_max)
              {
                w_max    = v[i + 2];
                x_at_max = v[i];
                y_at_max = v[i + 1];
              }
          }
      // Crack widths at mid-depth: contiguous runs of cells with damage > 0.9 along x.
      std::sort(middle_row.begin(), middle_row.end());
      std::vector<unsigned int> runs;
      unsigned int              run = 0;
      for (const auto &xw : middle_row)
        if (xw.second > 0.9)
          ++run;
        else if (run > 0)
          {
            runs.push_back(run);
            run = 0;
          }
      if (run > 0)
        runs.push_back(run);
      std::sort(runs.rbegin(), runs.rend());
      metrics.set("dissipated_cracked_cells", D_cracked); // J per unit thickness
      metrics.set("dissipated_other_cells", D_other);
      metrics.set("cracks_at_mid_depth", static_cast<unsigned long>(runs.size()));
      metrics.set("widest_crack_cells", runs.empty() ? 0UL : static_cast<unsigned long>(runs[0]));
      metrics.set("second_crack_cells", runs.size() < 2 ? 0UL : static_cast<unsigned long>(runs[1]));
      metrics.set("thickness", thickness);
      metrics.set("imperfection_depth_fraction", imp_depth);
      metrics.set("element_size_target", h);
      metrics.set("x_support", x_support());
      metrics.set("x_load_left", x_load());
      metrics.set("x_load_right", length - x_load());
      metrics.set("damaged_cells_over_half", n_damaged);
      metrics.set("crack_zone_x_min", n_damaged ? x_min : 0.);
      metrics.set("crack_zone_x_max", n_damaged ? x_max : 0.);
      metrics.set("max_damage", w_max);
      metrics.set("max_damage_x", x_at_max);
      metrics.set("max_damage_y", y_at_max);
    }

  private:
    double length = 0.11, depth = 0.015, thickness = 0.015, span = 0.1, load_span = 0.1 / 3,
           plate = 2.5e-3, h = 2.5e-3, imp_depth = 0., imp_x = 0.055, imp_w = 5e-3;
  };
} // namespace fracas

FRACAS_REGISTER_MESH_SCENE(fracas::FourPointBending, "four point bending",
                           "Four-point bending beam of seed §4.4.2 (assumed geometry of the "
                           "reference file): rollers at the supports, rigid loading plates at "
                           "the third points, three meshes by a parameter.")
