#pragma once
// A scene is what a .prm runs: "Scene/Model name" selects one registered scene. Finite-element
// scenes (include/fracas/scene/mesh_scene.h) are run by a time integrator on a distributed mesh;
// other scenes (unit-cell generation, a DEM laboratory test, a single-material-point test) run
// themselves. Each scene declares its parameters inside "Scene/<Its name>".
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/json.h>
#include <fracas/core/plugin_registry.h>

#include <string>

namespace fracas
{
  /** What a scene is given to run. */
  struct RunContext
  {
    MPI_Comm    comm;
    std::string prm_file;
    std::string output_directory; // exists and is empty-or-ours when run() is called
    /** The whole parameter tree (at top level), for global entries such as Dimension. */
    dealii::ParameterHandler *prm = nullptr;
    /** summary.json: the scene adds its metrics under "metrics" and costs under "timers". */
    Json *summary = nullptr;
  };

  class Scene
  {
  public:
    virtual ~Scene() = default;
    /** Called with prm inside "Scene/<Name>". Throw InputError on bad values. */
    virtual void parse_parameters(dealii::ParameterHandler &prm) = 0;
    /**
     * Checks that need the whole tree (e.g. Dimension versus plane condition). Called after
     * parse_parameters and before any output is written. Throw InputError on a bad combination.
     */
    virtual void check_consistency(const RunContext &) const {}
    /** Run. Throw NumericalFailure on NaN or blow-up (after writing the last good output). */
    virtual void run(RunContext &context) = 0;
  };

  using SceneRegistry = PluginRegistry<Scene>;
} // namespace fracas

/** Register a scene: FRACAS_REGISTER_SCENE(MyScene, "my scene", "What it does.") */
#define FRACAS_REGISTER_SCENE(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::Scene, Class, name, description)
