// Scene "kalthoff": the Kalthoff-Winkler edge-cracked plate (seed §4.4.1,
// /work/shared/reference/kalthoff.md). Half model, plane strain, 100 mm x 100 mm; the notch is a
// traction-free slit along element edges from (0, 25 mm) to the tip (50 mm, 25 mm); symmetry
// u_y = 0 on y = 0; a prescribed velocity u_x = v0 t / t_ramp (seed eq. 4.54) on the part of
// x = 0 below the notch (boundary 'impact'); all other edges free.
//
// Crack measurement: monitor() gathers the centres of the eroded cells on rank 0 at every
// sample (History interval, thinned to "Crack sample interval") and records the crack tip;
// postprocess() writes the final crack path and the tip history as CSV files and puts the crack
// angles, initiation time and peak speed into summary.json. The crack is the set of eroded
// cells connected (within "Connection distance" cell sizes) to a cell next to the notch tip;
// its main branch is the set of crack cells near the geodesically longest way through the crack
// from the tip, and the path is the polyline of the main-branch cell centres binned along it.
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/solid_problem.h>
#include <fracas/mesh/structured.h>
#include <fracas/scene/kalthoff.h>
#include <fracas/scene/mesh_scene.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <map>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  namespace kalthoff
  {
    LineFit fit_line(const std::vector<FailedCell> &failed, const std::vector<unsigned int> &cells,
                     const Point2 &tip, const double radius)
    {
      // Total-least-squares line through those cells within radius of the tip, oriented away from it.
      LineFit fit;
      double       sx = 0, sy = 0, n = 0;
      for (const unsigned int i : cells)
        if (std::hypot(failed[i].x - tip.x, failed[i].y - tip.y) <= radius)
          {
            sx += failed[i].x;
            sy += failed[i].y;
            ++n;
          }
      if (n >= 2)
        {
          const double mx = sx / n, my = sy / n;
          double       cxx = 0, cxy = 0, cyy = 0;
          for (const unsigned int i : cells)
            if (std::hypot(failed[i].x - tip.x, failed[i].y - tip.y) <= radius)
              {
                const double dx = failed[i].x - mx, dy = failed[i].y - my;
                cxx += dx * dx;
                cxy += dx * dy;
                cyy += dy * dy;
              }
          const double theta = 0.5 * std::atan2(2 * cxy, cxx - cyy); // principal axis
          double       ex = std::cos(theta), ey = std::sin(theta);
          if (ex * (mx - tip.x) + ey * (my - tip.y) < 0)
            {
              ex = -ex;
              ey = -ey;
            }
          fit.angle_deg = std::atan2(ey, ex) * 180. / M_PI;
          fit.cells     = static_cast<unsigned int>(n);
        }
      return fit;
    }

    CrackPath measure_crack(const std::vector<FailedCell> &failed, const Point2 &tip,
                            const double connection, const double fit_radius)
    {
      CrackPath r;
      if (failed.empty())
        return r;
      // Flood fill from the cells next to the notch tip, with a bucket grid of the largest size.
      double hmax = 0;
      for (const auto &c : failed)
        hmax = std::max(hmax, c.h);
      const double       reach = connection * hmax;
      std::map<std::pair<long, long>, std::vector<unsigned int>> grid;
      const auto key = [reach](const double x, const double y) {
        return std::make_pair(static_cast<long>(std::floor(x / reach)),
                              static_cast<long>(std::floor(y / reach)));
      };
      for (unsigned int i = 0; i < failed.size(); ++i)
        grid[key(failed[i].x, failed[i].y)].push_back(i);
      std::vector<char>         in(failed.size(), 0);
      std::vector<unsigned int> queue;
      for (unsigned int i = 0; i < failed.size(); ++i)
        if (std::hypot(failed[i].x - tip.x, failed[i].y - tip.y) <= connection * failed[i].h)
          {
            in[i] = 1;
            queue.push_back(i);
          }
      // Calls visit(j, distance) for every failed cell j in the 3 x 3 bins around c (every cell
      // within 'reach' of c is there).
      const auto for_each_in_bins = [&](const FailedCell &c, const auto &visit) {
        const auto kk = key(c.x, c.y);
        for (long di = -1; di <= 1; ++di)
          for (long dj = -1; dj <= 1; ++dj)
            {
              const auto it = grid.find({kk.first + di, kk.second + dj});
              if (it == grid.end())
                continue;
              for (const unsigned int j : it->second)
                visit(j, std::hypot(failed[j].x - c.x, failed[j].y - c.y));
            }
      };
      // The crack's neighbour relation: failed cells closer to c than connection * max(h).
      const auto for_each_neighbour = [&](const FailedCell &c, const auto &visit) {
        for_each_in_bins(c, [&](const unsigned int j, const double d) {
          if (d <= connection * std::max(c.h, failed[j].h))
            visit(j, d);
        });
      };
      const std::size_t n_seeds = queue.size(); // the cells next to the tip
      for (std::size_t k = 0; k < queue.size(); ++k)
        for_each_neighbour(failed[queue[k]], [&](const unsigned int j, double) {
          if (!in[j])
            {
              in[j] = 1;
              queue.push_back(j);
            }
        });
      if (queue.empty())
        return r;
      r.cells = queue.size();

      // Main branch. Geodesic distances through the crack (Dijkstra over the same neighbour
      // relation as the flood fill, from the tip); the main crack is the shortest way from the tip
      // to the geodesically farthest cell (the spine), widened to the cells within 'reach' of it.
      // An unbranched crack is all main branch; a branch that leaves the main crack (both sides of
      // a mode-II tip, or a crack from a reflected wave joining it) no longer enters the path, the
      // fit and the length.
      const std::size_t   nc = queue.size();
      std::vector<double> g(nc, std::numeric_limits<double>::infinity());
      std::vector<long>   pred(nc, -1);
      std::vector<long>   local(failed.size(), -1); // failed index -> crack index
      for (std::size_t k = 0; k < nc; ++k)
        local[queue[k]] = static_cast<long>(k);
      using Item = std::pair<double, std::size_t>;
      std::vector<Item> heap;
      for (std::size_t k = 0; k < n_seeds; ++k)
        {
          g[k] = std::hypot(failed[queue[k]].x - tip.x, failed[queue[k]].y - tip.y);
          heap.push_back({g[k], k});
        }
      const auto later = [](const Item &a, const Item &b) { return a.first > b.first; };
      std::make_heap(heap.begin(), heap.end(), later);
      while (!heap.empty())
        {
          std::pop_heap(heap.begin(), heap.end(), later);
          const double      gk = heap.back().first;
          const std::size_t k  = heap.back().second;
          heap.pop_back();
          if (gk > g[k])
            continue;
          for_each_neighbour(failed[queue[k]], [&](const unsigned int j, const double d) {
            const long lj = local[j];
            if (lj < 0 || gk + d >= g[lj])
              return;
            g[lj]    = gk + d;
            pred[lj] = static_cast<long>(k);
            heap.push_back({gk + d, static_cast<std::size_t>(lj)});
            std::push_heap(heap.begin(), heap.end(), later);
          });
        }
      std::size_t far = 0;
      for (std::size_t k = 1; k < nc; ++k)
        if (g[k] > g[far])
          far = k;
      std::vector<std::size_t> spine; // tip side first
      for (long k = static_cast<long>(far); k >= 0; k = pred[k])
        spine.push_back(static_cast<std::size_t>(k));
      std::reverse(spine.begin(), spine.end());
      // Every crack cell: its nearest spine cell (first in spine order on a tie); main branch if
      // within 'reach' of the spine. Cells within reach of a spine cell lie in its 3 x 3 bins.
      std::vector<double>      best(nc, std::numeric_limits<double>::infinity());
      std::vector<std::size_t> nearest(nc, 0);
      for (const std::size_t q : spine)
        for_each_in_bins(failed[queue[q]], [&](const unsigned int j, const double d) {
          const long lj = local[j];
          if (lj >= 0 && d < best[lj])
            {
              best[lj]    = d;
              nearest[lj] = q;
            }
        });
      std::vector<unsigned int> &main_cells = r.main_index;
      std::vector<double>       &position   = r.main_position; // geodesic distance of the nearest spine cell
      for (std::size_t k = 0; k < nc; ++k)
        if (best[k] <= reach)
          {
            main_cells.push_back(queue[k]);
            position.push_back(g[nearest[k]]);
          }

      // Polyline: mean centres of the main-branch cells in bins of position along the spine, bin
      // width = the mean size.
      double hmean = 0;
      for (const unsigned int i : main_cells)
        hmean += failed[i].h / main_cells.size();
      std::map<long, std::array<double, 3>> bins; // sum x, sum y, count
      for (std::size_t m = 0; m < main_cells.size(); ++m)
        {
          auto &b = bins[static_cast<long>(std::floor(position[m] / hmean))];
          b[0] += failed[main_cells[m]].x;
          b[1] += failed[main_cells[m]].y;
          b[2] += 1;
        }
      r.path.push_back(tip);
      for (const auto &[k, b] : bins)
        r.path.push_back(Point2{b[0] / b[2], b[1] / b[2]});
      for (std::size_t i = 1; i < r.path.size(); ++i)
        r.length += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
      r.end = r.path.back();
      // Initial angle: the line fit of the main branch within fit_radius of the tip.
      const LineFit fit   = fit_line(failed, main_cells, tip, fit_radius);
      r.angle_initial_deg = fit.angle_deg;
      r.fit_cells         = fit.cells;
      r.angle_chord_deg = std::atan2(r.end.y - tip.y, r.end.x - tip.x) * 180. / M_PI;
      return r;
    }

    std::vector<TipSample> front_track(std::vector<std::pair<double, double>> time_position)
    {
      std::sort(time_position.begin(), time_position.end());
      std::vector<TipSample> track{TipSample{}};
      double                 farthest = 0;
      for (const auto &[t, s] : time_position)
        {
          farthest = std::max(farthest, s);
          if (t == track.back().t)
            track.back().length = farthest;
          else
            track.push_back(TipSample{t, 0, 0, farthest, 0, 0});
        }
      return track;
    }

    double peak_speed(const std::vector<TipSample> &track, const double window)
    {
      // Largest growth of the path length over any interval of at least 'window'.
      double best = 0;
      for (std::size_t i = 0, j = 0; i < track.size(); ++i)
        {
          while (j < track.size() && track[j].t - track[i].t < window)
            ++j;
          if (j == track.size())
            break;
          best = std::max(best, (track[j].length - track[i].length) / (track[j].t - track[i].t));
        }
      return best;
    }

    double resolved_window(const double window, const double h, const double c_R, const double resolution)
    {
      return std::max(window, h / (resolution * c_R));
    }
  } // namespace kalthoff

  template <int dim>
  class Kalthoff : public MeshScene<dim>
  {
  public:
    static constexpr types::boundary_id impact_id = 7;

    static void declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Cells", "50", Patterns::Integer(4, 2000),
                        "n: structured n x n cells (the notch snaps to the nearest grid lines; "
                        "exact for n a multiple of 20 or 25 with n/4 even, e.g. 40, 100, 200).");
      prm.declare_entry("Mesh file", "", Patterns::Anything(),
                        "A gmsh .msh quad mesh of [0, 0.1]^2 with the slit (duplicated nodes) "
                        "instead of the structured mesh; boundaries are labelled by position.");
      prm.declare_entry("Impact velocity", "16.5", Patterns::Double(),
                        "v0 (m/s) on x = 0 below the notch.");
      prm.declare_entry("Ramp time", "1e-7", Patterns::Double(0.),
                        "t_ramp (s) of v = v0 t / t_ramp (seed eq. 4.54).");
      prm.declare_entry("End time", "9e-5", Patterns::Double(0.),
                        "Default end time (s) if the integrator's is 0.");
      prm.declare_entry("Crack sample interval", "2.5e-7", Patterns::Double(0.),
                        "Least time between two crack-tip samples (s); samples are taken at "
                        "history rows.");
      prm.declare_entry("Connection distance", "2.5", Patterns::Double(1., 10.),
                        "Eroded cells closer than this many cell sizes belong to the same crack.");
      prm.declare_entry("Fit radius", "0.02", Patterns::Double(0.),
                        "Initial crack angle: line fit of the crack cells within this distance of "
                        "the notch tip (m).");
      prm.declare_entry("Near fit radius", "0.01", Patterns::Double(0.),
                        "Near-tip crack angle (crack_angle_near_deg): the same line fit within "
                        "this smaller distance of the notch tip (m), the kink angle proper.");
      prm.declare_entry("Speed window", "3e-6", Patterns::Double(0.),
                        "Crack speed: growth of the path length over at least this time (s).");
      prm.declare_entry("Smoothing window", "1e-5", Patterns::Double(0.),
                        "Smoothed crack speed (peak_crack_speed_smoothed): the same growth "
                        "measure over at least this longer time (s); it averages out the jumps "
                        "of rows of cells that erode within one sample.");
      prm.declare_entry("Speed resolution", "0.1", Patterns::Double(0.01, 1.),
                        "Resolved front speed (peak_front_speed_resolved_over_cR): the front's "
                        "growth over at least max(Speed window, h / (this * c_R)), h the mean "
                        "main-branch cell size, so that one cell of quantization is at most this "
                        "fraction of c_R.");
      prm.declare_entry("Rayleigh speed", "2803", Patterns::Double(0.),
                        "c_R (m/s) for the crack-speed ratio (reference: 2803 m/s).");
    }

    void parse_parameters(ParameterHandler &prm) override
    {
      wall_start   = std::chrono::steady_clock::now();
      n            = prm.get_integer("Cells");
      mesh_file    = prm.get("Mesh file");
      v0           = prm.get_double("Impact velocity");
      t_ramp       = prm.get_double("Ramp time");
      end_time     = prm.get_double("End time");
      sample_dt    = prm.get_double("Crack sample interval");
      connection   = prm.get_double("Connection distance");
      fit_radius   = prm.get_double("Fit radius");
      speed_window = prm.get_double("Speed window");
      near_radius  = prm.get_double("Near fit radius");
      smooth_window = prm.get_double("Smoothing window");
      speed_resolution = prm.get_double("Speed resolution");
      c_R          = prm.get_double("Rayleigh speed");
      require(c_R > 0, "Scene/Kalthoff/Rayleigh speed", "must be positive");
    }

    void create_mesh(parallel::distributed::Triangulation<dim> &tria) const override
    {
      require(dim == 2, "Dimension", "the Kalthoff scene is a 2D plane-strain model (set Dimension = 2)");
      if (!mesh_file.empty())
        read_gmsh(tria, mesh_file, "Scene/Kalthoff/Mesh file");
      else
        {
          BoxSpec spec;
          spec.lengths      = {{L, L, L}};
          spec.cells        = {{n, n, 1}};
          spec.slit.enabled = true;
          spec.slit.y       = notch_y;
          spec.slit.x_begin = 0;
          spec.slit.x_end   = notch_x;
          make_structured_box(tria, spec);
          notch_y = spec.slit.y; // snapped to the grid
          notch_x = spec.slit.x_end;
        }
      // Label every boundary face by position: left/impact on x = 0 (below / above the notch),
      // right, bottom, top; anything else (the two faces of the slit) is 'slit'.
      double hmin = std::numeric_limits<double>::max();
      for (const auto &cell : tria.active_cell_iterators())
        hmin = std::min(hmin, cell->minimum_vertex_distance());
      const double tol = 1e-6 * hmin;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const Point<dim>   c = cell->face(f)->center();
              types::boundary_id b = 6;
              if (std::abs(c[0]) < tol)
                b = c[1] < notch_y ? impact_id : 0;
              else if (std::abs(c[0] - L) < tol)
                b = 1;
              else if (std::abs(c[1]) < tol)
                b = 2;
              else if (std::abs(c[1] - L) < tol)
                b = 3;
              cell->face(f)->set_boundary_id(b);
            }
    }

    std::map<std::string, types::boundary_id> boundary_names() const override
    {
      auto names      = box_boundary_names<dim>(true);
      names["impact"] = impact_id;
      return names;
    }

    std::vector<BoundaryCondition> scene_boundary_conditions() const override
    {
      BoundaryCondition impact;
      impact.type          = BoundaryCondition::Type::velocity;
      impact.boundary      = "impact";
      impact.components[0] = true;
      impact.value[0]      = v0;
      impact.ramp_time     = t_ramp;
      BoundaryCondition symmetry;
      symmetry.type     = BoundaryCondition::Type::symmetry;
      symmetry.boundary = "bottom";
      return {impact, symmetry};
    }

    std::vector<Probe<dim>> probes() const override
    {
      Probe<dim> p;
      p.name        = "tip";
      p.location[0] = notch_x;
      p.location[1] = notch_y;
      return {p};
    }

    double default_end_time() const override { return end_time; }

    void monitor(const SolidProblem<dim> &P, const double t) const override
    {
      if (!track.empty() && t - track.back().t < sample_dt * (1 - 1e-9))
        return;
      const auto failed = gather_failed(P);
      if (Utilities::MPI::this_mpi_process(P.comm) != 0)
        {
          track.push_back(kalthoff::TipSample{t, 0, 0, 0, 0, 0});
          return;
        }
      for (const auto &c : failed)
        eroded_at.emplace(cell_key(c), t); // keeps the first sample that saw the cell eroded
      const auto           crack = kalthoff::measure_crack(failed, {notch_x, notch_y}, connection, fit_radius);
      kalthoff::TipSample  s{t, crack.end.x, crack.end.y, crack.length, crack.cells, failed.size()};
      if (crack.cells == 0)
        {
          s.x = notch_x;
          s.y = notch_y;
        }
      track.push_back(s);
    }

    void postprocess(const SolidProblem<dim> &P, Json &metrics) const override
    {
      const auto failed = gather_failed(P); // collective
      if (Utilities::MPI::this_mpi_process(P.comm) != 0)
        return;
      const kalthoff::Point2 tip{notch_x, notch_y};
      const auto crack = kalthoff::measure_crack(failed, tip, connection, fit_radius);
      {
        std::ofstream f(P.output_directory + "/crack_path.csv");
        f << "x,y\n" << std::setprecision(8);
        for (const auto &p : crack.path)
          f << p.x << ',' << p.y << '\n';
      }
      // Every eroded cell: the first crack sample that saw it eroded (the end time if none did).
      std::vector<double> eroded_time(failed.size(), end_time);
      for (std::size_t i = 0; i < failed.size(); ++i)
        if (const auto it = eroded_at.find(cell_key(failed[i])); it != eroded_at.end())
          eroded_time[i] = it->second;
      {
        // Its erosion time and, on the main branch, its position along the spine (-1 elsewhere).
        std::vector<double> position(failed.size(), -1.);
        for (std::size_t m = 0; m < crack.main_index.size(); ++m)
          position[crack.main_index[m]] = crack.main_position[m];
        std::ofstream f(P.output_directory + "/crack_cells.csv");
        f << "x,y,h,eroded_at,main_branch_position\n" << std::setprecision(8);
        for (std::size_t i = 0; i < failed.size(); ++i)
          f << failed[i].x << ',' << failed[i].y << ',' << failed[i].h << ',' << eroded_time[i] << ','
            << position[i] << '\n';
      }
      {
        std::ofstream f(P.output_directory + "/crack_tip.csv");
        f << "time,tip_x,tip_y,length,crack_cells,eroded_cells\n" << std::setprecision(8);
        for (const auto &s : track)
          f << s.t << ',' << s.x << ',' << s.y << ',' << s.length << ',' << s.crack_cells << ','
            << s.eroded << '\n';
      }
      double initiation = -1;
      for (const auto &s : track)
        if (s.crack_cells > 0)
          {
            initiation = s.t;
            break;
          }
      const double v_peak   = kalthoff::peak_speed(track, speed_window);
      const double v_smooth = kalthoff::peak_speed(track, smooth_window);
      // The same two windows on the crack front along the final main branch.
      std::vector<std::pair<double, double>> time_position;
      for (std::size_t m = 0; m < crack.main_index.size(); ++m)
        time_position.emplace_back(eroded_time[crack.main_index[m]], crack.main_position[m]);
      const auto   front          = kalthoff::front_track(time_position);
      const double v_front        = kalthoff::peak_speed(front, speed_window);
      const double v_front_smooth = kalthoff::peak_speed(front, smooth_window);
      double       h_main         = 0;
      for (const unsigned int i : crack.main_index)
        h_main += failed[i].h / crack.main_index.size();
      const double resolved_window =
        kalthoff::resolved_window(speed_window, h_main, c_R, speed_resolution);
      const double v_front_resolved = kalthoff::peak_speed(front, resolved_window);
      const auto   near     = kalthoff::fit_line(failed, crack.main_index, tip, near_radius);
      // Where the crack ends: on the boundary if its last bin lies within two cell sizes of it.
      double hmax = 0;
      for (const auto &c : failed)
        hmax = std::max(hmax, c.h);
      const bool exited = crack.cells > 0 &&
                          (crack.end.x > L - 2 * hmax || crack.end.y > L - 2 * hmax ||
                           crack.end.x < 2 * hmax);
      // Dissipated energy: the last row of history.csv.
      double dissipated = 0;
      {
        std::ifstream in(P.output_directory + "/history.csv");
        std::string   line, last;
        std::getline(in, line);
        const auto header = Utilities::split_string_list(line, ',');
        while (std::getline(in, line))
          if (!line.empty())
            last = line;
        const auto f = Utilities::split_string_list(last, ',');
        for (unsigned int i = 0; i < header.size() && i < f.size(); ++i)
          if (header[i] == "dissipated")
            dissipated = std::stod(f[i]);
      }
      metrics.set("notch_tip_x", notch_x);
      metrics.set("notch_y", notch_y);
      metrics.set("crack_cells", static_cast<unsigned long>(crack.cells));
      metrics.set("crack_main_branch_cells", static_cast<unsigned long>(crack.main_index.size()));
      metrics.set("eroded_cells", static_cast<unsigned long>(failed.size()));
      metrics.set("crack_angle_initial_deg", crack.fit_cells >= 2 ? crack.angle_initial_deg : -1.);
      metrics.set("crack_angle_fit_cells", crack.fit_cells);
      metrics.set("crack_angle_near_deg", near.cells >= 2 ? near.angle_deg : -1.);
      metrics.set("crack_angle_near_fit_cells", near.cells);
      metrics.set("crack_angle_near_fit_radius", near_radius);
      metrics.set("crack_angle_chord_deg", crack.cells > 0 ? crack.angle_chord_deg : -1.);
      metrics.set("crack_end_x", crack.end.x);
      metrics.set("crack_end_y", crack.end.y);
      metrics.set("crack_exited", exited);
      metrics.set("crack_length", crack.length);
      metrics.set("crack_initiation_time", initiation);
      metrics.set("crack_sample_interval", sample_dt);
      metrics.set("peak_crack_speed", v_peak);
      metrics.set("peak_crack_speed_over_cR", v_peak / c_R);
      metrics.set("peak_crack_speed_window", speed_window);
      metrics.set("peak_crack_speed_smoothed", v_smooth);
      metrics.set("peak_crack_speed_smoothed_over_cR", v_smooth / c_R);
      metrics.set("peak_crack_speed_smoothing_window", smooth_window);
      metrics.set("peak_front_speed_over_cR", v_front / c_R);
      metrics.set("peak_front_speed_smoothed_over_cR", v_front_smooth / c_R);
      metrics.set("peak_front_speed_resolved_over_cR", v_front_resolved / c_R);
      metrics.set("peak_front_speed_resolved_window", resolved_window);
      metrics.set("peak_front_speed_resolution_over_cR", speed_resolution);
      metrics.set("rayleigh_speed", c_R);
      metrics.set("dissipated_energy", dissipated);
      metrics.set("wall_time", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    }

  private:
    const double L = 0.1;
    mutable double notch_x = 0.05, notch_y = 0.025;
    unsigned int   n = 50;
    std::string    mesh_file;
    double v0 = 16.5, t_ramp = 1e-7, end_time = 9e-5, sample_dt = 2.5e-7, connection = 2.5,
           fit_radius = 0.02, speed_window = 3e-6, near_radius = 0.01, smooth_window = 1e-5,
           speed_resolution = 0.1, c_R = 2803;
    std::chrono::steady_clock::time_point wall_start;
    mutable std::vector<kalthoff::TipSample> track;
    /** Rank 0: first sample time at which each eroded cell (by its centre) was seen eroded. */
    mutable std::map<std::pair<long long, long long>, double> eroded_at;
    static std::pair<long long, long long> cell_key(const kalthoff::FailedCell &c)
    {
      return {std::llround(c.x * 1e9), std::llround(c.y * 1e9)};
    }

    /** Centres and sizes of the eroded cells of all ranks, on rank 0 (collective). */
    std::vector<kalthoff::FailedCell> gather_failed(const SolidProblem<dim> &P) const
    {
      std::vector<double> local;
      P.for_each_cell([&](const Point<dim> &c, const double h, const bool eroded, const auto &) {
        if (eroded)
          {
            local.push_back(c[0]);
            local.push_back(c[1]);
            local.push_back(h);
          }
      });
      const auto                        all = Utilities::MPI::gather(P.comm, local, 0);
      std::vector<kalthoff::FailedCell> cells;
      for (const auto &v : all)
        for (std::size_t i = 0; i + 2 < v.size(); i += 3)
          cells.push_back({v[i], v[i + 1], v[i + 2]});
      // Rank order must not matter: sort by position.
      std::sort(cells.begin(), cells.end(), [](const auto &a, const auto &b) {
        return a.x != b.x ? a.x < b.x : a.y < b.y;
      });
      return cells;
    }
  };
} // namespace fracas

FRACAS_REGISTER_MESH_SCENE(fracas::Kalthoff, "kalthoff",
                           "Kalthoff-Winkler edge-cracked plate (half model, plane strain) with "
                           "crack-path, angle and speed measurement.")
