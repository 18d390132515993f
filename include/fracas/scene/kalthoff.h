#pragma once
// Crack measurement of the Kalthoff scene (source/scene/kalthoff.cc), plain C++ so that it can be
// unit tested without a mesh: the crack is the set of failed (eroded) cells connected to the
// notch tip; its path, angles and length; the peak speed of a tip history.
#include <cstddef>
#include <utility>
#include <vector>

namespace fracas
{
  namespace kalthoff
  {
    struct Point2
    {
      double x = 0, y = 0;
    };
    struct FailedCell
    {
      double x = 0, y = 0, h = 0; // centre (m), size h_e (m)
    };
    struct CrackPath
    {
      std::vector<Point2> path;                  // notch tip first, then bin means (m)
      Point2              end;                   // last point of the path
      double              length            = 0; // polyline length (m)
      double              angle_initial_deg = 0; // line fit within the fit radius, from +x
      double              angle_chord_deg   = 0; // tip to end, from +x
      unsigned int        fit_cells         = 0;
      std::size_t         cells             = 0; // cells connected to the tip
      std::vector<unsigned int> main_index;        // of those, the main-branch cells (indices into the input)
      std::vector<double>       main_position;     // their position along the spine (m)
    };
    struct LineFit
    {
      double       angle_deg = 0; // from +x, oriented away from the tip
      unsigned int cells     = 0; // cells in the fit (no fit below 2)
    };
    struct TipSample
    {
      double      t = 0, x = 0, y = 0, length = 0;
      std::size_t crack_cells = 0, eroded = 0;
    };

    /** Cells within connection * h of the tip seed a flood fill that joins cells closer than
        connection * max(h_i, h_j). The main branch: the cells within connection * h_max of the
        spine, the shortest way through the crack (same neighbour relation, Euclidean steps) from
        the tip to the cell farthest from it along the crack. The path bins the main-branch cells
        by the position of their nearest spine cell along the spine (bin width: the mean cell
        size); the line fit and the chord use the main branch only. */
    CrackPath measure_crack(const std::vector<FailedCell> &failed, const Point2 &tip,
                            double connection, double fit_radius);
    /** Total-least-squares line through the cells (indices into failed) within radius of the tip:
        the initial angle of measure_crack, and the near-tip angle on its main branch. */
    LineFit fit_line(const std::vector<FailedCell> &failed, const std::vector<unsigned int> &cells,
                     const Point2 &tip, double radius);
    /** Crack front along the final main branch: from (erosion time, spine position) of its cells,
        the history of the farthest position eroded so far (a TipSample track whose length is that
        position, starting at (0, 0)). Unlike the length of the crack connected to the tip, it
        grows when a segment erodes ahead of the tip, not when that segment later joins. */
    std::vector<TipSample> front_track(std::vector<std::pair<double, double>> time_position);
    /** Largest (length(t_j) - length(t_i)) / (t_j - t_i) over pairs at least window apart. */
    double peak_speed(const std::vector<TipSample> &track, double window);
    /** The window over which a front made of cells of size h is read to within resolution * c_R:
        max(window, h / (resolution * c_R)). The front is known only to within about one cell (a
        cell erodes when the damage front has crossed it), so its growth over a time dt carries an
        error of up to h / dt; over 3 us that is 0.24 c_R on 2 mm cells. */
    double resolved_window(double window, double h, double c_R, double resolution);
  } // namespace kalthoff
} // namespace fracas
