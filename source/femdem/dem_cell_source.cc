// The starting DEM cell of a FEM×DEM run: packing (file or generated), imperfection, probes.
#include <fracas/core/input_error.h>
#include <fracas/femdem/dem_cell_source.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

namespace fracas::femdem
{
  void DemCellSettings::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.declare_entry("Packing file", "", dealii::Patterns::Anything(),
                      "A unit-cell state saved by the dem laboratory scene (Save state); empty: generate a "
                      "packing from the entries below (random cloud, frictionless servo compaction to the "
                      "target pressure, then the friction).");
    prm.declare_entry("Number of grains", "216", Integer(2, 1000000), "Grains of a generated packing.");
    prm.declare_entry("Minimum diameter", "0.43e-3", Double(0), "m (seed §2.3.1).");
    prm.declare_entry("Maximum diameter", "1.18e-3", Double(0), "m (seed §2.3.1).");
    prm.declare_entry("Size distribution", "uniform volume", dealii::Patterns::Selection("uniform diameter|uniform volume"),
                      "As in the dem laboratory scene.");
    prm.declare_entry("Random seed", "1", Integer(0), "Seed of the generated cloud.");
    prm.declare_entry("Target pressure", "416e3", Double(0), "Pa: compaction pressure of a generated packing "
                      "and of the re-equilibration after grains are removed.");
    prm.declare_entry("Grains removed", "0", Integer(0),
                      "Imperfection (seed §2.3.4): remove this many grains closest to the cell centre and "
                      "re-equilibrate at the target pressure.");
    prm.declare_entry("Grain shear modulus", "29.0e9", Double(0), "Pa (Table 2.1).");
    prm.declare_entry("Poisson ratio", "0.15", Double(-0.99, 0.5), "(Table 2.1).");
    prm.declare_entry("Friction", "0.5", Double(0), "(Table 2.1).");
    prm.declare_entry("Contact damping", "0.12", Double(0, 1), "Fraction of critical, normal and tangential (Table 2.1).");
    prm.declare_entry("Body damping", "0.0", Double(0, 1), "Local damping (Table 2.1: 0).");
    prm.declare_entry("Grain density", "2650", Double(0), "kg/m^3.");
    prm.declare_entry("Density scaling", "1.0", Double(0), "Mass scaling of the dynamic relaxation.");
    prm.declare_entry("Time step safety", "0.2", Double(0, 1), "Fine dt = safety x critical step (eqs. 2.63-2.64) "
                      "estimated at the target pressure (generated packings).");
    prm.declare_entry("Unbalanced force tolerance", "0.01", Double(0), "I_uf threshold (eq. 2.57) of each relaxation.");
    prm.declare_entry("Maximum relaxation steps", "20000", Integer(1), "Per relaxation; reaching it is counted.");
    prm.declare_entry("Minimum relaxation steps", "20", Integer(0), "After the strain is applied.");
    prm.declare_entry("Apply steps", "20", Integer(1), "Pseudo-time steps over which a strain increment is applied.");
    prm.declare_entry("Maximum strain increment", "5e-4", Double(0),
                      "A point's strain increment with a larger norm is split into pieces of at most this.");
    prm.declare_entry("Probe strain", "2e-5", Double(0), "Strain of the small-strain stiffness probes.");
  }

  void DemCellSettings::parse_parameters(dealii::ParameterHandler &prm, const std::string &path)
  {
    where          = path;
    packing_file   = prm.get("Packing file");
    n_grains       = prm.get_integer("Number of grains");
    d_min          = prm.get_double("Minimum diameter");
    d_max          = prm.get_double("Maximum diameter");
    require(d_min > 0 && d_max >= d_min, path + "/Maximum diameter", "need 0 < Minimum diameter <= Maximum diameter");
    uniform_volume = prm.get("Size distribution") == "uniform volume";
    seed           = prm.get_integer("Random seed");
    pressure       = prm.get_double("Target pressure");
    require(pressure > 0, path + "/Target pressure", "must be positive");
    grains_removed = prm.get_integer("Grains removed");
    contact.shear_modulus   = prm.get_double("Grain shear modulus");
    require(contact.shear_modulus > 0, path + "/Grain shear modulus", "must be positive");
    contact.poisson_ratio   = prm.get_double("Poisson ratio");
    contact.friction        = prm.get_double("Friction");
    contact.normal_damping  = contact.tangent_damping = prm.get_double("Contact damping");
    body_damping            = prm.get_double("Body damping");
    density                 = prm.get_double("Grain density");
    density_scaling         = prm.get_double("Density scaling");
    require(density * density_scaling > 0, path + "/Density scaling", "density x scaling must be positive");
    safety = prm.get_double("Time step safety");
    require(safety > 0, path + "/Time step safety", "must be positive");
    relax.unbalanced_force_tolerance = prm.get_double("Unbalanced force tolerance");
    require(relax.unbalanced_force_tolerance > 0, path + "/Unbalanced force tolerance", "must be positive");
    relax.max_steps = prm.get_integer("Maximum relaxation steps");
    relax.min_steps = prm.get_integer("Minimum relaxation steps");
    apply_steps     = prm.get_integer("Apply steps");
    max_increment   = prm.get_double("Maximum strain increment");
    require(max_increment > 0, path + "/Maximum strain increment", "must be positive");
    probe_strain = prm.get_double("Probe strain");
    require(probe_strain > 0, path + "/Probe strain", "must be positive");
  }

  std::string DemCellSettings::key() const
  {
    std::ostringstream k;
    k.precision(17);
    k << packing_file << '|' << n_grains << '|' << d_min << '|' << d_max << '|' << solid_fraction << '|'
      << uniform_volume << '|' << seed << '|' << pressure << '|' << grains_removed << '|' << contact.shear_modulus
      << '|' << contact.poisson_ratio << '|' << contact.friction << '|' << contact.normal_damping << '|'
      << body_damping << '|' << density << '|' << density_scaling << '|' << safety << '|'
      << relax.unbalanced_force_tolerance << '|' << relax.max_steps << '|' << relax.min_steps << '|'
      << apply_steps << '|' << max_increment << '|' << probe_strain;
    return k.str();
  }

  dem::UnitCell generate_packing(const DemCellSettings &s, unsigned long &steps)
  {
    const dem::Cloud cloud = dem::random_cloud(s.n_grains, s.d_min, s.d_max, s.solid_fraction, s.seed,
                                               s.uniform_volume ? dem::SizeDistribution::uniform_volume :
                                                                  dem::SizeDistribution::uniform_diameter);
    const double     rho   = s.density * s.density_scaling;
    dem::UnitCell    cell;
    cell.initialize(cloud.H, cloud.x, cloud.radii, rho);
    dem::ContactParameters cp = s.contact;
    cp.friction               = 0.; // frictionless packing (dem laboratory: Compaction friction 0)
    cell.set_contact_parameters(cp);
    cell.set_body_damping({0.2, 0.2});
    cell.set_time_step(dem::estimate_time_step(s.contact, 0.5 * s.d_min, 0.5 * s.d_max, rho, s.pressure, s.safety));
    dem::MixedControl mc;
    mc.stress_controlled = {{true, true, true}};
    mc.target_stress     = Eigen::Vector3d::Constant(-s.pressure);
    // the packing does not depend on the run's I_uf threshold: always packed to I_uf < 0.01
    dem::RelaxationSettings rs       = s.relax;
    rs.unbalanced_force_tolerance    = 0.01;
    rs.max_steps                     = 2000000;
    rs.max_strain_rate               = 1e-5 / cell.time_step();
    steps += dem::quasi_static_increment(cell, mc, 1, rs).steps;
    cell.set_contact_parameters(s.contact);
    cell.set_body_damping({s.body_damping, s.body_damping});
    const auto r2 = dem::quasi_static_increment(cell, mc, 1, rs);
    steps += r2.steps;
    if (!r2.converged)
      throw NumericalFailure("femdem: the packing of " + std::to_string(s.n_grains) +
                             " grains did not reach the target pressure (" + s.where + ")", 0, 0.);
    return cell;
  }

  void remove_grains(dem::UnitCell &cell, const DemCellSettings &s, unsigned long &steps)
  {
    const unsigned int n = cell.n_grains();
    require(s.grains_removed < n / 2, s.where + "/Grains removed", "must be less than half the grains");
    const Eigen::Matrix3d H      = cell.periodic_cell().H;
    const Eigen::Vector3d centre = H * Eigen::Vector3d::Constant(0.5);
    std::vector<double>   dist(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        // distance to the centre through the nearest periodic image
        Eigen::Vector3d ds = H.inverse() * (cell.position(i) - centre);
        for (int k = 0; k < 3; ++k)
          ds[k] -= std::round(ds[k]);
        dist[i] = (H * ds).norm();
      }
    std::vector<unsigned int> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return dist[a] < dist[b]; });
    std::vector<bool> removed(n, false);
    for (unsigned int k = 0; k < s.grains_removed; ++k)
      removed[order[k]] = true;
    std::vector<double> x, r;
    for (unsigned int i = 0; i < n; ++i)
      if (!removed[i])
        {
          const Eigen::Vector3d p = cell.position(i);
          x.insert(x.end(), {p[0], p[1], p[2]});
          r.push_back(cell.radius(i));
        }
    const double dt = cell.time_step();
    dem::UnitCell c2;
    c2.initialize(H, x, r, s.density * s.density_scaling);
    c2.set_contact_parameters(s.contact);
    c2.set_body_damping({s.body_damping, s.body_damping});
    c2.set_time_step(dt);
    dem::MixedControl mc;
    mc.stress_controlled       = {{true, true, true}};
    mc.target_stress           = Eigen::Vector3d::Constant(-s.pressure);
    dem::RelaxationSettings rs    = s.relax;
    rs.unbalanced_force_tolerance = 0.01;
    rs.max_steps                  = 2000000;
    rs.max_strain_rate            = 2e-5 / dt;
    const auto rep             = dem::quasi_static_increment(c2, mc, 1, rs);
    steps += rep.steps;
    if (!rep.converged)
      throw NumericalFailure("femdem: the cell with " + std::to_string(s.grains_removed) +
                             " grains removed did not re-equilibrate (" + s.where + ")", 0, 0.);
    cell = c2;
  }

  unsigned long drive(dem::UnitCell &cell, const Eigen::Matrix3d &de, const DemCellSettings &s, bool &converged,
                      double &I_uf)
  {
    const double       nrm    = de.norm();
    const unsigned int pieces = nrm > s.max_increment ? static_cast<unsigned int>(std::ceil(nrm / s.max_increment)) : 1;
    unsigned long      steps  = 0;
    converged                 = true;
    dem::MixedControl mc;
    mc.strain_increment = de / double(pieces);
    for (unsigned int k = 0; k < pieces; ++k)
      {
        const auto rep = dem::quasi_static_increment(cell, mc, s.apply_steps, s.relax);
        steps += rep.steps;
        converged = converged && rep.converged;
        I_uf      = rep.unbalanced_force_index;
      }
    return steps;
  }

  namespace
  {
    // Voigt order xx yy zz yz xz xy
    constexpr int vi[6] = {0, 1, 2, 1, 0, 0}, vj[6] = {0, 1, 2, 2, 2, 1};

    std::shared_ptr<const DemCellData> build(const DemCellSettings &s)
    {
      auto d = std::make_shared<DemCellData>();
      if (!s.packing_file.empty())
        {
          try
            {
              d->cell.load(s.packing_file);
            }
          catch (const std::exception &e)
            {
              throw InputError(s.where + "/Packing file", e.what());
            }
          d->cell.set_contact_parameters(s.contact);
          d->cell.set_body_damping({s.body_damping, s.body_damping});
        }
      else
        d->cell = generate_packing(s, d->preparation_steps);
      if (s.grains_removed > 0)
        remove_grains(d->cell, s, d->preparation_steps);
      d->cell.set_threads(1);
      d->stress0 = d->cell.stress();
      // Probes from the same state: a null increment measures the drift (equilibrium only to
      // I_uf), then compression along each axis and engineering shear gamma in each plane.
      auto probe = [&](const Eigen::Matrix3d &de) {
        dem::UnitCell c = d->cell;
        bool          ok;
        double        iuf;
        d->preparation_steps += drive(c, de, s, ok, iuf);
        return Eigen::Matrix3d(c.stress());
      };
      const Eigen::Matrix3d s_null = probe(Eigen::Matrix3d::Zero());
      for (int k = 0; k < 6; ++k)
        {
          Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
          double          e  = k < 3 ? -s.probe_strain : s.probe_strain;
          if (k < 3)
            de(k, k) = e;
          else
            de(vi[k], vj[k]) = de(vj[k], vi[k]) = 0.5 * e; // engineering shear e
          const Eigen::Matrix3d ds = probe(de) - s_null;
          for (int m = 0; m < 6; ++m)
            d->C(m, k) = 0.5 * (ds(vi[m], vj[m]) + ds(vj[m], vi[m])) / e;
        }
      d->C = Eigen::Matrix<double, 6, 6>(0.5 * (d->C + d->C.transpose()));
      const double xi       = std::max(s.contact.normal_damping, s.contact.tangent_damping);
      d->critical_time_step = d->cell.critical_time_step_from_contacts(xi);
      d->omega_max          = 2. * (std::sqrt(1. + xi * xi) - xi) / d->critical_time_step;
      const auto st         = d->cell.statistics();
      d->porosity           = st.porosity;
      d->coordination       = st.coordination;
      return d;
    }
  } // namespace

  std::shared_ptr<const DemCellData> dem_cell(const DemCellSettings &s)
  {
    static std::mutex                                                mutex;
    static std::map<std::string, std::shared_ptr<const DemCellData>> cache;
    const std::string                                                k = s.key();
    std::lock_guard<std::mutex>                                      lock(mutex);
    auto                                                             it = cache.find(k);
    if (it != cache.end())
      return it->second;
    auto d   = build(s);
    cache[k] = d;
    return d;
  }
} // namespace fracas::femdem
