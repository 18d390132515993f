#pragma once
// Shared pieces of rectangle/box scenes: the structured-or-gmsh mesh parameters and probes.
#include <deal.II/base/parameter_handler.h>

#include <fracas/mesh/structured.h>
#include <fracas/scene/mesh_scene.h>

namespace fracas
{
  /** "Lengths", "Cells", "Global refinements", "Distortion", "Seed", "Mesh file",
      "Boundary names", "Probes". */
  template <int dim>
  struct BoxMesh
  {
    static void declare_parameters(dealii::ParameterHandler &prm, const std::string &lengths,
                                   const std::string &cells);
    /** section: the scene's path for messages, e.g. "Scene/Box/". */
    void parse_parameters(dealii::ParameterHandler &prm, const std::string &section);
    void create(dealii::parallel::distributed::Triangulation<dim> &tria) const;
    std::map<std::string, dealii::types::boundary_id> names() const;

    mutable BoxSpec                                   spec;
    unsigned int                                      refinements = 0;
    std::string                                       mesh_file, section;
    std::map<std::string, dealii::types::boundary_id> gmsh_names;
    std::vector<Probe<dim>>                           probes;
  };
} // namespace fracas
