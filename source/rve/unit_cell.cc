#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/rve/unit_cell.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fracas
{
  namespace rve
  {
    namespace
    {
      std::string trim(const std::string &s) { return dealii::Utilities::trim(s); }

      std::vector<std::string> split(const std::string &s, const char sep)
      {
        std::vector<std::string> out;
        std::string              cur;
        for (const char c : s)
          if (c == sep)
            {
              out.push_back(trim(cur));
              cur.clear();
            }
          else
            cur += c;
        out.push_back(trim(cur));
        return out;
      }

      double to_double(const std::string &s, const std::string &parameter, const std::string &what)
      {
        try
          {
            std::size_t  pos = 0;
            const double v   = std::stod(s, &pos);
            if (trim(s.substr(pos)).empty() && std::isfinite(v))
              return v;
          }
        catch (...)
          {}
        throw InputError(parameter, "cannot read a number from '" + s + "' (" + what + ")");
      }

      std::vector<double> doubles(const std::string &s, const std::string &parameter)
      {
        std::vector<double> out;
        for (const auto &t : split(s, ','))
          if (!t.empty())
            out.push_back(to_double(t, parameter, "a comma-separated list of numbers"));
        return out;
      }

      std::vector<unsigned int> unsigneds(const std::string &s, const std::string &parameter)
      {
        std::vector<unsigned int> out;
        std::istringstream        in(s);
        std::string               tok;
        std::string               t = s;
        for (auto &c : t)
          if (c == ',')
            c = ' ';
        std::istringstream words(t);
        while (words >> tok)
          {
            const double v = to_double(tok, parameter, "a list of non-negative integers");
            if (v < 0 || v != std::floor(v))
              throw InputError(parameter, "'" + tok + "' is not a non-negative integer");
            out.push_back(static_cast<unsigned int>(v));
          }
        return out;
      }
    } // namespace

    std::vector<Phase> parse_phases(const std::string &text, const std::string &parameter)
    {
      std::vector<Phase> phases;
      for (const auto &entry : split(text, ';'))
        {
          if (entry.empty())
            continue;
          const auto colon = entry.find(':');
          if (colon == std::string::npos)
            throw InputError(parameter, "phase entry '" + entry +
                                          "' must read 'name: isotropic E=.., nu=..' or "
                                          "'name: orthotropic E1=.. ... G23=..'");
          Phase p;
          p.name = trim(entry.substr(0, colon));
          std::string rest = entry.substr(colon + 1);
          for (auto &c : rest)
            if (c == ',')
              c = ' ';
          std::istringstream            words(rest);
          std::string                   kind, tok;
          std::map<std::string, double> v;
          words >> kind;
          while (words >> tok)
            {
              const auto eq = tok.find('=');
              if (eq == std::string::npos)
                throw InputError(parameter, "phase '" + p.name + "': expected key=value, got '" + tok + "'");
              v[tok.substr(0, eq)] = to_double(tok.substr(eq + 1), parameter, "phase " + p.name);
            }
          auto get = [&](const std::string &k) {
            if (v.count(k) == 0)
              throw InputError(parameter, "phase '" + p.name + "' (" + kind + ") needs " + k + "=...");
            const double x = v[k];
            v.erase(k);
            return x;
          };
          p.density = v.count("rho") ? get("rho") : 0.;
          const double angle = v.count("angle") ? get("angle") : 0.;
          if (p.density < 0)
            throw InputError(parameter, "phase '" + p.name + "': rho must be >= 0");
          if (kind == "isotropic")
            {
              p.E  = get("E");
              p.nu = get("nu");
              if (!(p.E > 0))
                throw InputError(parameter, "phase '" + p.name + "' has E = " + std::to_string(p.E) +
                                              ": every phase needs E > 0 (a phase with no stiffness "
                                              "makes the unit-cell problem singular; voids are not "
                                              "supported, give them a small positive E)");
              if (!(p.nu > -1 && p.nu < 0.5))
                throw InputError(parameter, "phase '" + p.name + "': nu must lie in (-1, 0.5)");
              p.C = isotropic_stiffness(p.E, p.nu);
            }
          else if (kind == "orthotropic")
            {
              p.isotropic   = false;
              const double E1 = get("E1"), E2 = get("E2"), E3 = get("E3");
              if (!(E1 > 0 && E2 > 0 && E3 > 0))
                throw InputError(parameter, "phase '" + p.name + "': every phase needs E1, E2, E3 > 0 "
                                            "(a phase with no stiffness makes the unit-cell problem singular)");
              try
                {
                  p.C = orthotropic_stiffness(E1, E2, E3, get("nu12"), get("nu13"), get("nu23"),
                                              get("G12"), get("G13"), get("G23"));
                }
              catch (const std::invalid_argument &e)
                {
                  throw InputError(parameter, "phase '" + p.name + "': " + e.what());
                }
              if (angle != 0.)
                p.C = rotate(p.C, rotation_about_axis(2, angle * M_PI / 180.));
            }
          else
            throw InputError(parameter, "phase '" + p.name + "': kind must be isotropic or orthotropic, not '" + kind + "'");
          if (!v.empty())
            throw InputError(parameter, "phase '" + p.name + "': unknown key '" + v.begin()->first + "'");
          phases.push_back(p);
        }
      if (phases.empty())
        throw InputError(parameter, "no phase given");
      return phases;
    }

    double fibre_coordinate(const Fibre &f, const unsigned int d)
    {
      // c[0], c[1] are the coordinates in the two axes other than f.axis, in increasing order.
      unsigned int k = 0;
      for (unsigned int a = 0; a < 3; ++a)
        if (a != f.axis)
          {
            if (a == d)
              return f.c[k];
            ++k;
          }
      return 0.;
    }

    std::string to_string(const CellType t)
    {
      switch (t)
        {
          case CellType::homogeneous: return "homogeneous";
          case CellType::laminate: return "laminate";
          case CellType::inclusion: return "inclusion";
          case CellType::inclusions: return "inclusions";
          case CellType::fibre: return "fibre";
          case CellType::fibres: return "fibres";
          case CellType::voxels: return "voxels";
          case CellType::gmsh: return "gmsh";
        }
      return "?";
    }

    void UnitCellDescription::declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Anything;
      using dealii::Patterns::Double;
      using dealii::Patterns::Integer;
      prm.declare_entry("Cell type", "homogeneous",
                        dealii::Patterns::Selection("homogeneous|laminate|inclusion|inclusions|fibre|fibres|voxels|gmsh"),
                        "Where the phases are: homogeneous (phase 0), laminate, inclusion (one centred "
                        "circle/sphere of phase 'Inclusion phase'), inclusions (a list), fibre (a "
                        "cylinder along 'Fibre axis'), fibres (3D: a list of cylinders), voxels (phase per cell), gmsh (physical groups).");
      prm.declare_entry("Cell size", "1, 1, 1", dealii::Patterns::List(Double(0)),
                        "Edge lengths l1, l2 (, l3) of the cell (seed eq. 4.1), any consistent unit.");
      prm.declare_entry("Elements per side", "16", Integer(1, 512),
                        "Elements along each edge of parametric cells before refinement.");
      prm.declare_entry("Global refinements", "0", Integer(0, 8), "Uniform refinements of the cell mesh.");
      prm.declare_entry("Polynomial degree", "1", Integer(1, 3), "Degree of the FE_Q fluctuation field.");
      prm.declare_entry("Quadrature subdivisions", "4", Integer(1, 16),
                        "Parametric cells: each element is integrated with a QIterated Gauss rule of this "
                        "many subintervals per direction and the phase is evaluated at each point.");
      prm.declare_entry("Linear solver", "auto", dealii::Patterns::Selection("auto|direct|cg"),
                        "direct: UMFPACK; cg: CG with SSOR; auto: direct in 2D, cg in 3D.");
      prm.declare_entry("Phases", "matrix: isotropic E=1, nu=0.3", Anything(),
                        "Semicolon-separated phases, index 0 first: 'name: isotropic E=.., nu=.. "
                        "[rho=..]' or 'name: orthotropic E1=.. E2=.. E3=.. nu12=.. nu13=.. nu23=.. G12=.. "
                        "G13=.. G23=.. [angle=deg about axis 3] [rho=..]' (Pa, kg/m^3).");
      prm.declare_entry("Layer normal", "1", Integer(0, 2), "Laminate: axis normal to the layers.");
      prm.declare_entry("Layer fractions", "0.5, 0.5", dealii::Patterns::List(Double(0, 1)),
                        "Laminate: thickness fractions of the layers, summing to 1.");
      prm.declare_entry("Layer phases", "0, 1", dealii::Patterns::List(Integer(0)),
                        "Laminate: phase index of each layer.");
      prm.declare_entry("Inclusion volume fraction", "0.1", Double(0, 1),
                        "Inclusion / fibre: volume (area) fraction of the centred inclusion or fibre.");
      prm.declare_entry("Inclusion phase", "1", Integer(0), "Inclusion / fibre: its phase index.");
      prm.declare_entry("Fibre axis", "0", Integer(0, 2), "Fibre: the axis it runs along (2 in 2D).");
      prm.declare_entry("Inclusions", "", Anything(),
                        "Inclusions: 'x, y, (z,) radius, phase; ...' circles (2D) or spheres (3D).");
      prm.declare_entry("Fibres", "", Anything(),
                        "Fibres (3D): 'axis, c1, c2, radius, phase; ...': a cylinder along axis through "
                        "(c1, c2) in the other two axes taken in increasing order.");
      prm.declare_entry("Voxel counts", "", Anything(), "Voxels: nx, ny (, nz).");
      prm.declare_entry("Voxel phases", "", Anything(),
                        "Voxels: phase ids, x fastest then y then z (or use Voxel file).");
      prm.declare_entry("Voxel file", "", Anything(),
                        "Voxels: a text file 'nx ny [nz]' then the phase ids (overrides the two above).");
      prm.declare_entry("Mesh file", "", Anything(), "Gmsh: a .msh file (quads/hexes) of the box cell.");
      prm.declare_entry("Physical groups", "", Anything(),
                        "Gmsh: 'physical id: phase index, ...'. Empty: physical id = phase index.");
    }

    void UnitCellDescription::parse_parameters(dealii::ParameterHandler &prm, const unsigned int dim_,
                                               const std::string &path)
    {
      dim            = dim_;
      parameter_path = path;
      const std::string t = prm.get("Cell type");
      type = t == "homogeneous" ? CellType::homogeneous :
             t == "laminate"    ? CellType::laminate :
             t == "inclusion"   ? CellType::inclusion :
             t == "inclusions"  ? CellType::inclusions :
             t == "fibre"       ? CellType::fibre :
             t == "fibres"      ? CellType::fibres :
             t == "voxels"      ? CellType::voxels :
                                  CellType::gmsh;
      phases = parse_phases(prm.get("Phases"), parameter("Phases"));
      const auto s = doubles(prm.get("Cell size"), parameter("Cell size"));
      require(s.size() >= dim, parameter("Cell size"), "needs " + std::to_string(dim) + " lengths");
      for (unsigned int d = 0; d < dim; ++d)
        size[d] = s[d];
      elements_per_side       = prm.get_integer("Elements per side");
      global_refinements      = prm.get_integer("Global refinements");
      degree                  = prm.get_integer("Polynomial degree");
      quadrature_subdivisions = prm.get_integer("Quadrature subdivisions");
      solver                  = prm.get("Linear solver");
      normal_axis             = prm.get_integer("Layer normal");
      layer_fractions         = doubles(prm.get("Layer fractions"), parameter("Layer fractions"));
      layer_phases            = unsigneds(prm.get("Layer phases"), parameter("Layer phases"));
      volume_fraction         = prm.get_double("Inclusion volume fraction");
      inclusion_phase         = prm.get_integer("Inclusion phase");
      fibre_axis              = prm.get_integer("Fibre axis");
      inclusions.clear();
      for (const auto &e : split(prm.get("Inclusions"), ';'))
        if (!e.empty())
          {
            const auto v = doubles(e, parameter("Inclusions"));
            require(v.size() == dim + 2, parameter("Inclusions"),
                    "each inclusion needs " + std::to_string(dim) + " centre coordinates, a radius and a phase: '" + e + "'");
            Inclusion inc;
            for (unsigned int d = 0; d < dim; ++d)
              inc.centre[d] = v[d];
            inc.radius = v[dim];
            inc.phase  = static_cast<unsigned int>(v[dim + 1]);
            inclusions.push_back(inc);
          }
      fibres.clear();
      for (const auto &e : split(prm.get("Fibres"), ';'))
        if (!e.empty())
          {
            const auto v = doubles(e, parameter("Fibres"));
            require(v.size() == 5 && v[0] >= 0 && v[0] <= 2 && v[0] == std::floor(v[0]), parameter("Fibres"),
                    "each fibre reads 'axis (0..2), c1, c2, radius, phase': '" + e + "'");
            Fibre fb;
            fb.axis   = static_cast<unsigned int>(v[0]);
            fb.c      = {{v[1], v[2]}};
            fb.radius = v[3];
            fb.phase  = static_cast<unsigned int>(v[4]);
            fibres.push_back(fb);
          }
      voxels.clear();
      if (type == CellType::voxels)
        {
          std::string counts = prm.get("Voxel counts"), ids = prm.get("Voxel phases");
          const std::string file = prm.get("Voxel file");
          if (!file.empty())
            {
              std::ifstream in(file);
              require(bool(in), parameter("Voxel file"), "cannot open '" + file + "'");
              std::stringstream all;
              all << in.rdbuf();
              std::string line;
              std::getline(all, line);
              counts = line;
              ids    = all.str().substr(line.size());
            }
          const auto c = unsigneds(counts, parameter("Voxel counts"));
          require(c.size() == dim, parameter("Voxel counts"), "needs " + std::to_string(dim) + " counts");
          for (unsigned int d = 0; d < dim; ++d)
            {
              require(c[d] > 0, parameter("Voxel counts"), "counts must be positive");
              voxel_counts[d] = c[d];
            }
          voxels = unsigneds(ids, parameter("Voxel phases"));
        }
      mesh_file = prm.get("Mesh file");
      physical_to_phase.clear();
      for (const auto &e : split(prm.get("Physical groups"), ','))
        if (!e.empty())
          {
            const auto kv = split(e, ':');
            require(kv.size() == 2, parameter("Physical groups"), "entries read 'physical id: phase', got '" + e + "'");
            physical_to_phase[static_cast<unsigned int>(to_double(kv[0], parameter("Physical groups"), "id"))] =
              static_cast<unsigned int>(to_double(kv[1], parameter("Physical groups"), "phase"));
          }
      check();
    }

    void UnitCellDescription::check() const
    {
      const unsigned int np = phases.size();
      require(np > 0, parameter("Phases"), "no phase given");
      require(dim == 2 || dim == 3, parameter("Cell type"), "dimension must be 2 or 3");
      for (unsigned int d = 0; d < dim; ++d)
        require(size[d] > 0, parameter("Cell size"), "lengths must be positive");
      double lmin = size[0];
      for (unsigned int d = 1; d < dim; ++d)
        lmin = std::min(lmin, size[d]);
      auto phase_ok = [&](const unsigned int p, const std::string &name) {
        require(p < np, parameter(name),
                "phase index " + std::to_string(p) + " but only " + std::to_string(np) + " phases are given in Phases");
      };
      switch (type)
        {
          case CellType::homogeneous: break;
          case CellType::laminate:
            {
              require(normal_axis < dim, parameter("Layer normal"), "must be an axis of the cell");
              require(!layer_fractions.empty() && layer_fractions.size() == layer_phases.size(),
                      parameter("Layer fractions"), "needs one fraction per entry of Layer phases");
              double sum = 0;
              for (unsigned int k = 0; k < layer_fractions.size(); ++k)
                {
                  require(layer_fractions[k] > 0, parameter("Layer fractions"), "fractions must be positive");
                  phase_ok(layer_phases[k], "Layer phases");
                  sum += layer_fractions[k];
                }
              require(std::abs(sum - 1) < 1e-9, parameter("Layer fractions"),
                      "fractions sum to " + std::to_string(sum) + ", not 1 (layers would overlap or leave a gap)");
              break;
            }
          case CellType::inclusion:
          case CellType::fibre:
            {
              phase_ok(inclusion_phase, "Inclusion phase");
              require(volume_fraction > 0 && volume_fraction < 1, parameter("Inclusion volume fraction"),
                      "must lie in (0, 1)");
              if (type == CellType::fibre)
                require(dim == 3 ? fibre_axis < 3 : fibre_axis == 2, parameter("Fibre axis"),
                        dim == 3 ? "must be 0, 1 or 2" :
                                   "a 2D cell is the cross-section of fibres along axis 2 (a fibre along an "
                                   "in-plane axis is a laminate: use Cell type = laminate)");
              // The inclusion must not overlap its periodic images.
              double half = 1e300;
              for (unsigned int d = 0; d < dim; ++d)
                if (!(type == CellType::fibre && d == fibre_axis))
                  half = std::min(half, size[d] / 2);
              require(inclusion_radius() <= half * (1 + 1e-12), parameter("Inclusion volume fraction"),
                      "the inclusion (radius " + std::to_string(inclusion_radius()) +
                        ") overlaps its periodic images: the largest fraction with this cell is smaller");
              break;
            }
          case CellType::inclusions:
            {
              require(!inclusions.empty(), parameter("Inclusions"), "no inclusion given");
              for (unsigned int a = 0; a < inclusions.size(); ++a)
                {
                  const auto &A = inclusions[a];
                  phase_ok(A.phase, "Inclusions");
                  require(A.radius > 0, parameter("Inclusions"), "radii must be positive");
                  require(2 * A.radius < lmin, parameter("Inclusions"),
                          "inclusion " + std::to_string(a) + " overlaps its own periodic image (diameter >= cell)");
                  for (unsigned int b = a + 1; b < inclusions.size(); ++b)
                    {
                      const auto &B  = inclusions[b];
                      double      d2 = 0;
                      for (unsigned int d = 0; d < dim; ++d)
                        {
                          double dx = A.centre[d] - B.centre[d];
                          dx -= size[d] * std::round(dx / size[d]); // nearest periodic image
                          d2 += dx * dx;
                        }
                      require(std::sqrt(d2) >= A.radius + B.radius, parameter("Inclusions"),
                              "overlapping phases: inclusions " + std::to_string(a) + " and " +
                                std::to_string(b) + " (or their periodic images) overlap");
                    }
                }
              break;
            }
          case CellType::fibres:
            {
              require(dim == 3, parameter("Cell type"), "fibres needs a 3D cell (in 2D use inclusions or laminate)");
              require(!fibres.empty(), parameter("Fibres"), "no fibre given");
              for (unsigned int a = 0; a < fibres.size(); ++a)
                {
                  const auto &A = fibres[a];
                  phase_ok(A.phase, "Fibres");
                  require(A.radius > 0, parameter("Fibres"), "radii must be positive");
                  for (unsigned int b = a + 1; b < fibres.size(); ++b)
                    {
                      const auto &B = fibres[b];
                      double      d2 = 0;
                      for (unsigned int d = 0; d < 3; ++d)
                        if (d != A.axis && d != B.axis)
                          {
                            double dx = fibre_coordinate(A, d) - fibre_coordinate(B, d);
                            dx -= size[d] * std::round(dx / size[d]);
                            d2 += dx * dx;
                          }
                      require(std::sqrt(d2) >= A.radius + B.radius, parameter("Fibres"),
                              "overlapping phases: fibres " + std::to_string(a) + " and " + std::to_string(b) +
                                " (or their periodic images) overlap");
                    }
                  for (unsigned int d = 0; d < 3; ++d)
                    if (d != A.axis)
                      require(2 * A.radius < size[d], parameter("Fibres"),
                              "fibre " + std::to_string(a) + " overlaps its own periodic image");
                }
              break;
            }
          case CellType::voxels:
            {
              unsigned int n = 1;
              for (unsigned int d = 0; d < dim; ++d)
                n *= voxel_counts[d];
              require(voxels.size() == n, parameter("Voxel phases"),
                      std::to_string(voxels.size()) + " phase ids for " + std::to_string(n) +
                        " voxels: each voxel has exactly one phase");
              for (const auto v : voxels)
                phase_ok(v, "Voxel phases");
              break;
            }
          case CellType::gmsh:
            {
              require(!mesh_file.empty(), parameter("Mesh file"), "no mesh file given");
              for (const auto &kv : physical_to_phase)
                phase_ok(kv.second, "Physical groups");
              break;
            }
        }
    }

    bool UnitCellDescription::phase_per_point() const
    {
      return type == CellType::laminate || type == CellType::inclusion || type == CellType::inclusions ||
             type == CellType::fibre || type == CellType::fibres;
    }

    double UnitCellDescription::inclusion_radius() const
    {
      if (type == CellType::fibre && dim == 3)
        {
          double area = 1;
          for (unsigned int d = 0; d < 3; ++d)
            if (d != fibre_axis)
              area *= size[d];
          return std::sqrt(volume_fraction * area / M_PI);
        }
      if (dim == 2)
        return std::sqrt(volume_fraction * size[0] * size[1] / M_PI);
      return std::cbrt(volume_fraction * size[0] * size[1] * size[2] * 3. / (4. * M_PI));
    }

    unsigned int UnitCellDescription::phase_at(const std::array<double, 3> &y) const
    {
      switch (type)
        {
          case CellType::laminate:
            {
              const double s   = y[normal_axis] / size[normal_axis];
              double       cum = 0;
              for (unsigned int k = 0; k < layer_fractions.size(); ++k)
                {
                  cum += layer_fractions[k];
                  if (s < cum || k + 1 == layer_fractions.size())
                    return layer_phases[k];
                }
              return layer_phases.back();
            }
          case CellType::inclusion:
          case CellType::fibre:
            {
              double r2 = 0;
              for (unsigned int d = 0; d < dim; ++d)
                if (!(type == CellType::fibre && d == fibre_axis))
                  r2 += (y[d] - size[d] / 2) * (y[d] - size[d] / 2);
              const double r = inclusion_radius();
              return r2 < r * r ? inclusion_phase : 0;
            }
          case CellType::inclusions:
            for (const auto &inc : inclusions)
              {
                double r2 = 0;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    double dx = y[d] - inc.centre[d];
                    dx -= size[d] * std::round(dx / size[d]);
                    r2 += dx * dx;
                  }
                if (r2 < inc.radius * inc.radius)
                  return inc.phase;
              }
            return 0;
          case CellType::fibres:
            for (const auto &fb : fibres)
              {
                double r2 = 0;
                for (unsigned int d = 0; d < 3; ++d)
                  if (d != fb.axis)
                    {
                      double dx = y[d] - fibre_coordinate(fb, d);
                      dx -= size[d] * std::round(dx / size[d]);
                      r2 += dx * dx;
                    }
                if (r2 < fb.radius * fb.radius)
                  return fb.phase;
              }
            return 0;
          default: return 0;
        }
    }

    std::vector<double> UnitCellDescription::nominal_volume_fractions() const
    {
      std::vector<double> f(phases.size(), 0.);
      switch (type)
        {
          case CellType::homogeneous: f[0] = 1; break;
          case CellType::laminate:
            for (unsigned int k = 0; k < layer_fractions.size(); ++k)
              f[layer_phases[k]] += layer_fractions[k];
            break;
          case CellType::inclusion:
          case CellType::fibre:
            f[0] += 1 - volume_fraction;
            f[inclusion_phase] += volume_fraction;
            break;
          case CellType::inclusions:
            {
              double V = 1;
              for (unsigned int d = 0; d < dim; ++d)
                V *= size[d];
              f[0] = 1;
              for (const auto &inc : inclusions)
                {
                  const double v = (dim == 2 ? M_PI * inc.radius * inc.radius :
                                               4. / 3. * M_PI * std::pow(inc.radius, 3)) / V;
                  f[0] -= v;
                  f[inc.phase] += v;
                }
              break;
            }
          case CellType::fibres:
            f[0] = 1;
            for (const auto &fb : fibres)
              {
                const double v = M_PI * fb.radius * fb.radius / (size[(fb.axis + 1) % 3] * size[(fb.axis + 2) % 3]);
                f[0] -= v;
                f[fb.phase] += v;
              }
            break;
          case CellType::voxels:
            for (const auto v : voxels)
              f[v] += 1. / voxels.size();
            break;
          case CellType::gmsh: return {};
        }
      return f;
    }

    std::string UnitCellDescription::key() const
    {
      std::ostringstream k;
      k << std::setprecision(17) << "dim=" << dim << ";type=" << to_string(type) << ";size=";
      for (unsigned int d = 0; d < dim; ++d)
        k << size[d] << ",";
      k << ";n=" << elements_per_side << ";ref=" << global_refinements << ";p=" << degree
        << ";q=" << quadrature_subdivisions << ";phases=";
      for (const auto &p : phases)
        {
          for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
              k << p.C(i, j) << ",";
          k << "|";
        }
      switch (type)
        {
          case CellType::laminate:
            k << ";normal=" << normal_axis << ";layers=";
            for (unsigned int i = 0; i < layer_fractions.size(); ++i)
              k << layer_fractions[i] << ":" << layer_phases[i] << ",";
            break;
          case CellType::inclusion:
          case CellType::fibre:
            k << ";f=" << volume_fraction << ";phase=" << inclusion_phase << ";axis=" << fibre_axis;
            break;
          case CellType::inclusions:
            for (const auto &inc : inclusions)
              k << ";inc=" << inc.centre[0] << "," << inc.centre[1] << "," << inc.centre[2] << ","
                << inc.radius << "," << inc.phase;
            break;
          case CellType::fibres:
            for (const auto &fb : fibres)
              k << ";fib=" << fb.axis << "," << fb.c[0] << "," << fb.c[1] << "," << fb.radius << "," << fb.phase;
            break;
          case CellType::voxels:
            k << ";vox=" << voxel_counts[0] << "," << voxel_counts[1] << "," << voxel_counts[2] << ":";
            for (const auto v : voxels)
              k << v << ",";
            break;
          case CellType::gmsh:
            k << ";mesh=" << mesh_file << ";groups=";
            for (const auto &kv : physical_to_phase)
              k << kv.first << ":" << kv.second << ",";
            break;
          default: break;
        }
      return k.str();
    }
  } // namespace rve
} // namespace fracas
