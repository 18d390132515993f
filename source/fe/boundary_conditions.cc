#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/fe/boundary_conditions.h>

namespace fracas
{
  namespace
  {
    using dealii::Utilities::split_string_list;
    using dealii::Utilities::trim;

    unsigned int component_index(const std::string &c, const std::string &parameter,
                                 const unsigned int dim)
    {
      const std::string s = trim(c);
      unsigned int      k = 99;
      if (s == "x")
        k = 0;
      else if (s == "y")
        k = 1;
      else if (s == "z")
        k = 2;
      require(k < dim, parameter,
              "'" + s + "' is not a displacement component in " + std::to_string(dim) +
                "D (use x, y" + (dim == 3 ? ", z" : "") + ")");
      return k;
    }

    /** Splits "name: rest" and checks the name. */
    std::pair<std::string, std::string>
    split_entry(const std::string &entry, const std::string &parameter,
                const std::map<std::string, dealii::types::boundary_id> &names, bool need_rest)
    {
      const auto  colon = entry.find(':');
      std::string name  = trim(entry.substr(0, colon));
      std::string rest  = colon == std::string::npos ? "" : trim(entry.substr(colon + 1));
      if (names.count(name) == 0)
        {
          std::string known;
          for (const auto &n : names)
            known += (known.empty() ? "" : ", ") + n.first;
          throw InputError(parameter, "unknown boundary '" + name + "' (this scene has: " +
                                        known + ")");
        }
      require(!need_rest || !rest.empty(), parameter,
              "entry '" + entry + "' needs 'boundary: ...' with values after the colon");
      return {name, rest};
    }

    double to_double(const std::string &s, const std::string &parameter)
    {
      try
        {
          std::size_t  pos = 0;
          const double v   = std::stod(trim(s), &pos);
          if (pos != trim(s).size())
            throw std::invalid_argument("trailing");
          return v;
        }
      catch (...)
        {
          throw InputError(parameter, "'" + trim(s) + "' is not a number");
        }
    }

    /** "x = 1.5, y = 0" */
    void parse_assignments(const std::string &rest, BoundaryCondition &bc,
                           const std::string &parameter, const unsigned int dim)
    {
      for (const auto &a : split_string_list(rest, ','))
        {
          const auto eq = a.find('=');
          require(eq != std::string::npos, parameter,
                  "expected 'component = value', got '" + a + "'");
          const unsigned int k = component_index(a.substr(0, eq), parameter, dim);
          bc.components[k]     = true;
          bc.value[k]          = to_double(a.substr(eq + 1), parameter);
        }
    }
  } // namespace

  void declare_boundary_condition_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    prm.enter_subsection("Boundary conditions");
    prm.declare_entry("Fixed", "", Anything(),
                      "Zero displacement components, e.g. 'left: x y; bottom: y'.");
    prm.declare_entry("Symmetry", "", Anything(),
                      "Boundaries whose normal displacement is zero (axis-aligned), e.g. "
                      "'bottom; left'.");
    prm.declare_entry("Prescribed velocity", "", Anything(),
                      "Velocity components in m/s, ramped over 'Ramp time' (seed eq. 4.54), "
                      "e.g. 'left: x = 16.5'.");
    prm.declare_entry("Prescribed displacement", "", Anything(),
                      "Displacement components in m, ramped linearly over 'Ramp time', e.g. "
                      "'right: x = 1e-4'.");
    prm.declare_entry("Traction", "", Anything(),
                      "Traction vector in Pa, ramped over 'Ramp time', e.g. 'top: 0, -1e6'.");
    prm.declare_entry("Hinged plate", "", Anything(),
                      "Rigid plates on a hinge (issue 5; quasi-static newton only, "
                      "2D): each connected piece of the boundary keeps the given displacement "
                      "component affine along the other axis, u_y(x) = a + b (x - x_c), with the "
                      "mean a prescribed (m, ramped like a prescribed displacement) and the "
                      "rotation b free, so the plate carries no moment; 'pin x' fixes the other "
                      "component at the node nearest the hinge x_c. 'spreader [b]' (a boundary of "
                      "two pieces at x_1 < x_2): the two plates hang from a rigid beam pinned at "
                      "x_1 + b (x_2 - x_1) (b = 0.5 unless given); the value is the pivot's, "
                      "(1 - b) a_1 + b a_2, so the plates carry F_1 / F_2 = (1 - b) / b. E.g. 'load: y = -5e-4; "
                      "support_left: y = 0, pin x; support_right: y = 0'.");
    prm.declare_entry("Ramp time", "0", dealii::Patterns::Double(0.),
                      "Duration of the linear ramp of prescribed velocities, displacements and "
                      "tractions (s). 0: applied at once.");
    prm.leave_subsection();
  }

  std::vector<BoundaryCondition>
  parse_boundary_conditions(dealii::ParameterHandler &prm,
                            const std::map<std::string, dealii::types::boundary_id> &names,
                            const unsigned int dim)
  {
    std::vector<BoundaryCondition> bcs;
    prm.enter_subsection("Boundary conditions");
    const double ramp = prm.get_double("Ramp time");
    const std::string base = "Boundary conditions/";

    for (const auto &e : split_string_list(prm.get("Fixed"), ';'))
      {
        const std::string p    = base + "Fixed";
        const auto        nr   = split_entry(e, p, names, true);
        BoundaryCondition bc;
        bc.type     = BoundaryCondition::Type::fixed;
        bc.boundary = nr.first;
        for (const auto &c : split_string_list(nr.second, ' '))
          if (!c.empty())
            bc.components[component_index(c, p, dim)] = true;
        bcs.push_back(bc);
      }
    for (const auto &e : split_string_list(prm.get("Symmetry"), ';'))
      {
        BoundaryCondition bc;
        bc.type     = BoundaryCondition::Type::symmetry;
        bc.boundary = split_entry(e, base + "Symmetry", names, false).first;
        bcs.push_back(bc);
      }
    const std::pair<const char *, BoundaryCondition::Type> assigned[] = {
      {"Prescribed velocity", BoundaryCondition::Type::velocity},
      {"Prescribed displacement", BoundaryCondition::Type::displacement}};
    for (const auto &[entry, type] : assigned)
      for (const auto &e : split_string_list(prm.get(entry), ';'))
        {
          const std::string p  = base + entry;
          const auto        nr = split_entry(e, p, names, true);
          BoundaryCondition bc;
          bc.type      = type;
          bc.boundary  = nr.first;
          bc.ramp_time = ramp;
          parse_assignments(nr.second, bc, p, dim);
          bcs.push_back(bc);
        }
    for (const auto &e : split_string_list(prm.get("Traction"), ';'))
      {
        const std::string p  = base + "Traction";
        const auto        nr = split_entry(e, p, names, true);
        BoundaryCondition bc;
        bc.type      = BoundaryCondition::Type::traction;
        bc.boundary  = nr.first;
        bc.ramp_time = ramp;
        const auto v = split_string_list(nr.second, ',');
        require(v.size() == dim, p,
                "traction on '" + nr.first + "' needs " + std::to_string(dim) + " components");
        for (unsigned int k = 0; k < dim; ++k)
          bc.value[k] = to_double(v[k], p);
        bcs.push_back(bc);
      }
    // Hinged plates (issue 5): 'name: y = value[, pin x]', one component per boundary.
    for (const auto &e : split_string_list(prm.get("Hinged plate"), ';'))
      {
        const std::string p  = base + "Hinged plate";
        const auto        nr = split_entry(e, p, names, true);
        BoundaryCondition bc;
        bc.type      = BoundaryCondition::Type::hinged;
        bc.boundary  = nr.first;
        bc.ramp_time = ramp;
        unsigned int n_assigned = 0;
        for (const auto &a : split_string_list(nr.second, ','))
          if (a.rfind("pin", 0) == 0)
            {
              require(bc.pin_component < 0, p, "entry '" + e + "' pins more than one component");
              bc.pin_component = int(component_index(a.substr(3), p, dim));
            }
          else if (a.rfind("spreader", 0) == 0)
            {
              bc.spreader    = true;
              const auto b = dealii::Utilities::trim(a.substr(8));
              if (!b.empty())
                {
                  bc.spreader_pivot = to_double(b, p);
                  require(bc.spreader_pivot > 0. && bc.spreader_pivot < 1., p,
                          "entry '" + e + "': the spreader's pivot fraction must lie in (0, 1)");
                }
            }
          else
            {
              parse_assignments(a, bc, p, dim);
              ++n_assigned;
            }
        require(n_assigned == 1, p,
                "entry '" + e + "' needs exactly one 'component = mean displacement' (e.g. 'y = 0')");
        require(bc.pin_component < 0 || !bc.components[bc.pin_component], p,
                "entry '" + e + "' pins the component the plate prescribes");
        bcs.push_back(bc);
      }
    prm.leave_subsection();
    return bcs;
  }
} // namespace fracas
