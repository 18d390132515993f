#pragma once
// Shared by the material decorators ("corotational", "nonlocal strain increment"): create the
// decorator's "Base model" by name and parse it in the base model's own subsection of "Material
// model", a sibling of the decorator's (as ASPECT's wrapper models do).
#include <fracas/material/interface.h>

#include <memory>
#include <string>

namespace fracas
{
  /**
   * Called with prm inside "Material model/<own_subsection>". Refuses an unknown name (InputError
   * naming `parameter`, e.g. "Material model/Corotational/Base model"), creates the model, leaves
   * the decorator's subsection, parses the base model in its own sibling subsection and comes back:
   * prm is inside "Material model/<own_subsection>" again on return.
   */
  template <int dim>
  std::unique_ptr<Material<dim>> create_base_material(dealii::ParameterHandler &prm, const std::string &own_subsection,
                                                      const std::string &name, const std::string &parameter);
} // namespace fracas
