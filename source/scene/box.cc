// Scene "box": a rectangle or box (or a gmsh mesh) whose loading comes entirely from the
// "Boundary conditions" section and an initial velocity field. Used for patch and stability
// tests and as the simplest way to set up a problem from a .prm.
#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/scene/box.h>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  void BoxMesh<dim>::declare_parameters(ParameterHandler &prm, const std::string &lengths,
                                        const std::string &cells)
  {
    prm.declare_entry("Lengths", lengths, Patterns::List(Patterns::Double(0.), 2, 3),
                      "Edge lengths Lx, Ly[, Lz] of the structured box (m).");
    prm.declare_entry("Cells", cells, Patterns::List(Patterns::Integer(1), 2, 3),
                      "Cells along x, y[, z] of the coarse structured mesh.");
    prm.declare_entry("Global refinements", "0", Patterns::Integer(0, 12),
                      "Uniform refinements of the coarse mesh.");
    prm.declare_entry("Distortion", "0", Patterns::Double(0., 0.4),
                      "Random displacement of interior coarse vertices, as a fraction of the "
                      "cell size (reproducible from Seed).");
    prm.declare_entry("Seed", "1", Patterns::Integer(0), "Random seed of the distortion.");
    prm.declare_entry("Mesh file", "", Patterns::Anything(),
                      "A gmsh .msh file to use instead of the structured box.");
    prm.declare_entry("Boundary names", "", Patterns::Anything(),
                      "With a mesh file: 'name: physical tag' pairs, e.g. 'left: 1, right: 2'.");
    prm.declare_entry("Probes", "", Patterns::Anything(),
                      "Nodal probes 'name: x, y[, z]' separated by ';' (m).");
  }

  template <int dim>
  void BoxMesh<dim>::parse_parameters(ParameterHandler &prm, const std::string &sec)
  {
    section       = sec;
    const auto L  = Utilities::string_to_double(Utilities::split_string_list(prm.get("Lengths")));
    const auto N  = Utilities::string_to_int(Utilities::split_string_list(prm.get("Cells")));
    require(L.size() >= dim, section + "Lengths", "needs " + std::to_string(dim) + " values");
    require(N.size() >= dim, section + "Cells", "needs " + std::to_string(dim) + " values");
    for (unsigned int d = 0; d < dim; ++d)
      {
        require(L[d] > 0, section + "Lengths", "must be positive");
        spec.lengths[d] = L[d];
        spec.cells[d]   = N[d];
      }
    refinements     = prm.get_integer("Global refinements");
    spec.distortion = prm.get_double("Distortion");
    spec.seed       = prm.get_integer("Seed");
    mesh_file       = prm.get("Mesh file");
    gmsh_names.clear();
    for (const auto &e : Utilities::split_string_list(prm.get("Boundary names"), ','))
      {
        const auto kv = Utilities::split_string_list(e, ':');
        require(kv.size() == 2, section + "Boundary names", "expected 'name: tag', got '" + e + "'");
        gmsh_names[kv[0]] = Utilities::string_to_int(kv[1]);
      }
    probes.clear();
    for (const auto &e : Utilities::split_string_list(prm.get("Probes"), ';'))
      {
        const auto colon = e.find(':');
        require(colon != std::string::npos, section + "Probes",
                "expected 'name: x, y[, z]', got '" + e + "'");
        const auto x = Utilities::split_string_list(e.substr(colon + 1), ',');
        require(x.size() == dim, section + "Probes",
                "probe '" + e + "' needs " + std::to_string(dim) + " coordinates");
        Probe<dim> p;
        p.name = Utilities::trim(e.substr(0, colon));
        for (unsigned int d = 0; d < dim; ++d)
          p.location[d] = Utilities::string_to_double(x[d]);
        probes.push_back(p);
      }
  }

  template <int dim>
  void BoxMesh<dim>::create(parallel::distributed::Triangulation<dim> &tria) const
  {
    if (!mesh_file.empty())
      read_gmsh(tria, mesh_file, section + "Mesh file");
    else
      make_structured_box(tria, spec);
    if (refinements > 0)
      tria.refine_global(refinements);
  }

  template <int dim>
  std::map<std::string, types::boundary_id> BoxMesh<dim>::names() const
  {
    if (!mesh_file.empty())
      return gmsh_names;
    return box_boundary_names<dim>(spec.slit.enabled);
  }

  template struct BoxMesh<2>;
  template struct BoxMesh<3>;

  template <int dim>
  class BoxScene : public MeshScene<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &prm)
    {
      BoxMesh<dim>::declare_parameters(prm, "1, 1, 1", "10, 10, 10");
      prm.declare_entry("Initial velocity", "0; 0; 0", Patterns::Anything(),
                        "Initial velocity components as functions of x, y, z (m/s), separated "
                        "by ';' (muparser syntax).");
      prm.declare_entry("End time", "0", Patterns::Double(0.),
                        "Default end time (s) if the integrator's is 0.");
    }
    void parse_parameters(ParameterHandler &prm) override
    {
      mesh.parse_parameters(prm, "Scene/Box/");
      end_time  = prm.get_double("End time");
      auto expr = Utilities::split_string_list(prm.get("Initial velocity"), ';');
      require(expr.size() >= dim, "Scene/Box/Initial velocity",
              "needs " + std::to_string(dim) + " expressions separated by ';'");
      expr.resize(dim);
      velocity = std::make_unique<FunctionParser<dim>>(dim);
      try
        {
          velocity->initialize(dim == 2 ? "x,y" : "x,y,z", expr, {});
        }
      catch (const ExceptionBase &e)
        {
          throw InputError("Scene/Box/Initial velocity", "cannot parse the expressions");
        }
    }
    void create_mesh(parallel::distributed::Triangulation<dim> &tria) const override
    {
      mesh.create(tria);
    }
    std::map<std::string, types::boundary_id> boundary_names() const override
    {
      return mesh.names();
    }
    std::vector<Probe<dim>> probes() const override { return mesh.probes; }
    Tensor<1, dim>          initial_velocity(const Point<dim> &x) const override
    {
      Tensor<1, dim> v;
      for (unsigned int d = 0; d < dim; ++d)
        v[d] = velocity->value(x, d);
      return v;
    }
    double default_end_time() const override { return end_time; }

  private:
    BoxMesh<dim>                         mesh;
    double                               end_time = 0;
    std::unique_ptr<FunctionParser<dim>> velocity;
  };
} // namespace fracas

FRACAS_REGISTER_MESH_SCENE(fracas::BoxScene, "box",
                           "A rectangle/box or gmsh mesh loaded by the Boundary conditions "
                           "section and an initial velocity field.")
