#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_reordering.h>
#include <deal.II/grid/tria_description.h>

#include <fracas/core/input_error.h>
#include <fracas/mesh/structured.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  void make_structured_box(Triangulation<dim> &tria, BoxSpec &spec)
  {
    const unsigned int nx = spec.cells[0], ny = spec.cells[1], nz = dim == 3 ? spec.cells[2] : 1;
    const unsigned int nvx = nx + 1, nvy = ny + 1, nvz = dim == 3 ? nz + 1 : 1;
    const double       hx = spec.lengths[0] / nx, hy = spec.lengths[1] / ny,
                 hz = dim == 3 ? spec.lengths[2] / nz : 1.;
    std::vector<Point<dim>> vertices(nvx * nvy * nvz);
    const auto id = [&](unsigned int i, unsigned int j, unsigned int k) {
      return (k * nvy + j) * nvx + i;
    };
    std::mt19937                           rng(spec.seed);
    std::uniform_real_distribution<double> U(-1., 1.);
    for (unsigned int k = 0; k < nvz; ++k)
      for (unsigned int j = 0; j < nvy; ++j)
        for (unsigned int i = 0; i < nvx; ++i)
          {
            Point<dim> p;
            p[0] = i * hx;
            p[1] = j * hy;
            if (dim == 3)
              p[dim - 1] = k * hz;
            const bool interior =
              i > 0 && i < nx && j > 0 && j < ny && (dim == 2 || (k > 0 && k < nz));
            if (spec.distortion > 0 && interior)
              {
                // Draw all components, so the sequence is independent of dim-specific skips.
                const double d0 = U(rng), d1 = U(rng), d2 = U(rng);
                p[0] += spec.distortion * hx * d0;
                p[1] += spec.distortion * hy * d1;
                if (dim == 3)
                  p[2] += spec.distortion * hz * d2;
              }
            vertices[id(i, j, k)] = p;
          }

    // Slit: duplicate the vertices of grid line j_s for i in [i_a, i_b) (i_a included only if
    // it lies on the boundary); cells above the line use the duplicates.
    unsigned int                           js = 0, ia = 0, ib = 0;
    std::map<unsigned int, unsigned int>   duplicate;
    if (spec.slit.enabled)
      {
        require(dim == 2, "Scene/Slit", "slits are implemented for 2D meshes only");
        require(spec.distortion == 0., "Scene/Slit", "a slit cannot be combined with distortion");
        js = static_cast<unsigned int>(std::lround(spec.slit.y / hy));
        ia = static_cast<unsigned int>(std::lround(spec.slit.x_begin / hx));
        ib = static_cast<unsigned int>(std::lround(spec.slit.x_end / hx));
        require(js > 0 && js < ny, "Scene/Slit/y",
                "the slit must lie strictly inside the box (it snapped to grid line " +
                  std::to_string(js) + " of " + std::to_string(ny) + ")");
        require(ib > ia && ib <= nx, "Scene/Slit/x end",
                "the slit must have positive length inside the box after snapping to the grid");
        spec.slit.y       = js * hy;
        spec.slit.x_begin = ia * hx;
        spec.slit.x_end   = ib * hx;
        for (unsigned int i = ia; i < ib + (ib == nx ? 1 : 0); ++i)
          {
            if (i == ia && ia != 0)
              continue;
            duplicate[id(i, js, 0)] = vertices.size();
            vertices.push_back(vertices[id(i, js, 0)]);
          }
      }

    std::vector<CellData<dim>> cells;
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int j = 0; j < ny; ++j)
        for (unsigned int i = 0; i < nx; ++i)
          {
            CellData<dim> c;
            unsigned int  n = 0;
            for (unsigned int dk = 0; dk < (dim == 3 ? 2U : 1U); ++dk)
              for (unsigned int dj = 0; dj < 2; ++dj)
                for (unsigned int di = 0; di < 2; ++di)
                  {
                    unsigned int v = id(i + di, j + dj, k + dk);
                    if (spec.slit.enabled && j == js && dj == 0 && duplicate.count(v))
                      v = duplicate[v];
                    c.vertices[n++] = v;
                  }
            cells.push_back(c);
          }
    tria.create_triangulation(vertices, cells, SubCellData());

    // Boundary ids by face position.
    const double tol = 1e-8 * std::min(hx, hy);
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const Point<dim> c = cell->face(f)->center();
            types::boundary_id b = 6; // slit
            if (std::abs(c[0]) < tol)
              b = 0;
            else if (std::abs(c[0] - spec.lengths[0]) < tol)
              b = 1;
            else if (std::abs(c[1]) < tol)
              b = 2;
            else if (std::abs(c[1] - spec.lengths[1]) < tol)
              b = 3;
            else if (dim == 3 && std::abs(c[dim - 1]) < tol)
              b = 4;
            else if (dim == 3 && std::abs(c[dim - 1] - spec.lengths[2]) < tol)
              b = 5;
            cell->face(f)->set_boundary_id(b);
          }
  }

  template <int dim>
  std::map<std::string, types::boundary_id> box_boundary_names(const bool with_slit)
  {
    std::map<std::string, types::boundary_id> names = {
      {"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3}};
    if (dim == 3)
      {
        names["back"]  = 4;
        names["front"] = 5;
      }
    if (with_slit)
      names["slit"] = 6;
    return names;
  }

  template <int dim>
  void read_gmsh(Triangulation<dim> &tria, const std::string &file, const std::string &parameter)
  {
    std::ifstream in(file);
    require(static_cast<bool>(in), parameter, "cannot open mesh file '" + file + "'");
    GridIn<dim> grid_in;
    grid_in.attach_triangulation(tria);
    try
      {
        grid_in.read_msh(in);
      }
    catch (const ExceptionBase &e)
      {
        std::ostringstream o;
        e.print_info(o);
        throw InputError(parameter, "cannot read gmsh file '" + file + "': " + o.str());
      }
  }

  template void make_structured_box<2>(Triangulation<2> &, BoxSpec &);
  template void make_structured_box<3>(Triangulation<3> &, BoxSpec &);
  template std::map<std::string, types::boundary_id> box_boundary_names<2>(bool);
  template std::map<std::string, types::boundary_id> box_boundary_names<3>(bool);
  template void read_gmsh<2>(Triangulation<2> &, const std::string &, const std::string &);
  template void read_gmsh<3>(Triangulation<3> &, const std::string &, const std::string &);
} // namespace fracas
