#pragma once
// Structured meshes of a rectangle or box, built cell by cell so that they can carry an internal
// traction-free slit along element edges (for notches) and a reproducible random distortion of
// interior vertices (for patch tests). Boundary ids follow deal.II's colorize convention:
// 0 x = 0 (left), 1 x = Lx (right), 2 y = 0 (bottom), 3 y = Ly (top), 4 z = 0 (back),
// 5 z = Lz (front); the two faces of a slit get id 6 (slit).
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <map>
#include <string>

namespace fracas
{
  struct SlitSpec
  {
    bool   enabled = false;
    double y       = 0;      // height of the slit line (m)
    double x_begin = 0;      // from (m)
    double x_end   = 0;      // to (m): the tip
  };

  struct BoxSpec
  {
    std::array<double, 3>       lengths{{1., 1., 1.}};
    std::array<unsigned int, 3> cells{{1, 1, 1}};
    SlitSpec                    slit;
    double                      distortion = 0.; // fraction of the cell size, interior vertices
    unsigned int                seed       = 1;
  };

  /** Fills tria (must be empty). A slit is snapped to the nearest grid lines; the snapped
      position is written back into spec.slit. Throws InputError for a slit outside the box. */
  template <int dim>
  void make_structured_box(dealii::Triangulation<dim> &tria, BoxSpec &spec);

  /** The boundary names of make_structured_box. */
  template <int dim>
  std::map<std::string, dealii::types::boundary_id> box_boundary_names(bool with_slit);

  /** Reads a gmsh .msh file (physical tags become boundary ids); throws InputError naming
      parameter if the file is missing or unreadable. */
  template <int dim>
  void read_gmsh(dealii::Triangulation<dim> &tria, const std::string &file,
                 const std::string &parameter);
} // namespace fracas
