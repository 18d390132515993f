#pragma once
// A finite-element scene: geometry, named boundaries, probes and the scene's own metrics. The
// material, the integrator, boundary conditions and output are chosen by their own sections of
// the .prm; a scene may impose boundary conditions of its own (Kalthoff's impact, say).
//
// Register with FRACAS_REGISTER_MESH_SCENE(ClassTemplate, "name", "description"): the class
// template is instantiated for dim = 2 and 3, and a Scene of that name is registered that runs
// it with the chosen time integrator.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>

#include <fracas/core/json.h>
#include <fracas/core/plugin_registry.h>
#include <fracas/fe/boundary_conditions.h>

#include <map>
#include <string>
#include <vector>

namespace fracas
{
  template <int dim>
  class SolidProblem;

  template <int dim>
  struct Probe
  {
    std::string       name;
    dealii::Point<dim> location;
  };

  template <int dim>
  class MeshScene
  {
  public:
    virtual ~MeshScene() = default;
    /** Called with prm inside "Scene/<Name>". */
    virtual void parse_parameters(dealii::ParameterHandler &prm) = 0;
    /** Build the coarse mesh and refine it; may read files (throw InputError if missing). */
    virtual void create_mesh(dealii::parallel::distributed::Triangulation<dim> &tria) const = 0;
    /** Boundary names used by "Boundary conditions" and by the reaction columns. */
    virtual std::map<std::string, dealii::types::boundary_id> boundary_names() const = 0;
    /** Boundary conditions the scene imposes itself, added to those of the .prm. */
    virtual std::vector<BoundaryCondition> scene_boundary_conditions() const { return {}; }
    /** Nodal probes written to history.csv (displacement and velocity of the nearest node). */
    virtual std::vector<Probe<dim>> probes() const { return {}; }
    /** Initial velocity at a node (m/s); zero by default. */
    virtual dealii::Tensor<1, dim> initial_velocity(const dealii::Point<dim> &) const { return {}; }
    /** Default end time if the integrator's "End time" is 0 (s). */
    virtual double default_end_time() const { return 0.; }
    /** Called by the explicit integrator at every history row (collective: on every rank, with
        the same t), after the step's state has been committed; e.g. to track a crack tip. */
    virtual void monitor(const SolidProblem<dim> &, double /*t*/) const {}
    /** After the run: add the scene's metrics (e.g. arrival time, crack angle). */
    virtual void postprocess(const SolidProblem<dim> &, Json & /*metrics*/) const {}
  };

  template <int dim>
  using MeshSceneRegistry = PluginRegistry<MeshScene<dim>>;

  /** Registers the scene "name" that runs MeshScene<dim> with the time integrator; defined in
      source/fe/finite_element_scene.cc. */
  bool register_finite_element_scene(const std::string &name, const std::string &description);
} // namespace fracas

#define FRACAS_REGISTER_MESH_SCENE(SceneClass, name, description)                    \
  FRACAS_REGISTER_PLUGIN(::fracas::MeshScene<2>, SceneClass<2>, name, description)   \
  FRACAS_REGISTER_PLUGIN(::fracas::MeshScene<3>, SceneClass<3>, name, description)   \
  namespace                                                                          \
  {                                                                                  \
    const bool FRACAS_PLUGIN_CAT(fracas_fe_scene_, __COUNTER__) =                    \
      ::fracas::register_finite_element_scene(name, description);                    \
  }
