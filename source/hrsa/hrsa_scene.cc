// The fracas scene "hrsa": reads Scene/Hrsa from the .prm, builds a unit cell (seed Ch. 5) and
// writes its inclusion list, voxel phase map, surface and (for spheres) DEM starting packing.
// The only file of the subsystem that knows deal.II.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/core/input_error.h>
#include <fracas/core/scene.h>
#include <fracas/hrsa/generator.h>
#include <fracas/hrsa/hdf5_output.h>
#include <fracas/hrsa/output.h>

#include <cmath>
#include <filesystem>

namespace fracas::hrsa
{
  class HrsaScene : public Scene
  {
  public:
    static void declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Bool;
      using dealii::Patterns::Double;
      using dealii::Patterns::Integer;
      using dealii::Patterns::List;
      using dealii::Patterns::Selection;
      prm.declare_entry("Random seed", "1", Integer(0), "Seed of the random generator: equal seeds give equal cells.");
      prm.declare_entry("Cell size", "10", Double(0), "Edge L of the cubic unit cell (length unit of the shapes).");
      prm.declare_entry("Periodic", "true", Bool(), "Inclusions crossing a face wrap around (cells tile space).");
      prm.declare_entry("Minimum gap", "0", Double(0), "Smallest allowed distance between inclusions.");
      prm.declare_entry("Strategy", "rsa", Selection("rsa|forced|semi-random|fiberform|sieve"),
                        "rsa (§5.2.4), forced (§5.2.2: decreasing size/aspect ratio after jamming), semi-random "
                        "(FCC seed, eq. 5.1), fiberform (§5.2.4.2), sieve (grain-size curve, §5.2.4.5).");
      prm.declare_entry("Shape", "sphere", Selection("sphere|ellipsoid|cylinder|spherocylinder"),
                        "Inclusion shape. Fibres: a = half length, b = radius.");
      prm.declare_entry("Semi-axes min", "1,1,1", List(Double(0), 3, 3), "Smallest semi-axes a,b,c.");
      prm.declare_entry("Semi-axes max", "1,1,1", List(Double(0), 3, 3), "Largest semi-axes (equal to min: fixed size).");
      prm.declare_entry("Orientation", "random", Selection("random|fixed|ranged"), "Orientation of the major axis.");
      prm.declare_entry("Phi", "0", Double(), "In-plane angle (degrees); lower bound when ranged.");
      prm.declare_entry("Phi max", "0", Double(), "Upper bound of phi when ranged (degrees).");
      prm.declare_entry("Theta", "90", Double(), "Out-of-plane angle from z (degrees); lower bound when ranged.");
      prm.declare_entry("Theta max", "90", Double(), "Upper bound of theta when ranged (degrees).");
      prm.declare_entry("Envelope", "circumscribed", Selection("circumscribed|inscribed"),
                        "Polyhedral envelope for levels 2-3: circumscribed (contains the shape: no false 'no overlap') "
                        "or inscribed (nodes on the surface, as in Fig. 5.7).");
      prm.declare_entry("Prism sides", "12", Integer(3, 64), "Sides of a fibre's polygonal prism.");
      prm.declare_entry("Target volume fraction", "0.3", Double(0, 0.9), "Stop when the inclusion fraction reaches it.");
      prm.declare_entry("Trials per inclusion", "1000", Integer(1), "Positions tried before an inclusion is discarded.");
      prm.declare_entry("Max failed inclusions", "20", Integer(1), "Consecutive discards that declare jamming.");
      prm.declare_entry("Forced stages", "6", Integer(1, 100), "Stages of forced packing (first = the given shape).");
      prm.declare_entry("Forced factor", "0.85", Double(0.05, 1), "Size (or fibre aspect-ratio) factor per stage.");
      prm.declare_entry("FCC cells per side", "4", Integer(1, 100), "Semi-random: cubic FCC cells along each edge.");
      prm.declare_entry("Binder length", "1", Double(0), "FiberForm: fibres closer than this get a binder.");
      prm.declare_entry("Binder radius", "0.3", Double(0), "FiberForm: binder cylinder radius.");
      prm.declare_entry("Sieve D50", "0.165", Double(0), "Sieve curve: median grain diameter (mass).");
      prm.declare_entry("Sieve Cu", "2.0", Double(1.0001), "Sieve curve: D60/D10.");
      prm.declare_entry("Voxel resolution", "64", Integer(0, 1024), "Voxels per edge of the phase map (0: none).");
      prm.declare_entry("Volume fraction correction", "false", Bool(),
                        "Eq. (5.6): measure the voxel error on a first cell and regenerate with V_gen = V_act (1 + V_err).");
      prm.declare_entry("Write surface", "true", Bool(), "Write cell.ply (triangulated inclusions).");
      prm.declare_entry("Write HDF5", "true", Bool(), "Also write the inclusion list as inclusions.h5 (one dataset per field).");
      prm.declare_entry("Length unit", "1", dealii::Patterns::Anything(),
                        "Unit of all lengths (Cell size, semi-axes, sieve sizes), recorded as the HDF5 'units' attributes.");
    }

    void parse_parameters(dealii::ParameterHandler &prm) override
    {
      const std::string P = "Scene/Hrsa/";
      p.seed              = static_cast<unsigned long>(prm.get_integer("Random seed"));
      p.L                 = prm.get_double("Cell size");
      require(p.L > 0, P + "Cell size", "must be positive");
      p.periodic          = prm.get_bool("Periodic");
      p.gap               = prm.get_double("Minimum gap");
      p.strategy          = strategy_from_name(prm.get("Strategy"));
      p.spec.shape        = shape_from_name(prm.get("Shape"));
      const auto mn       = dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(prm.get("Semi-axes min")));
      const auto mx       = dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(prm.get("Semi-axes max")));
      for (int i = 0; i < 3; ++i)
        {
          p.spec.semi_axes_min[i] = mn[i];
          p.spec.semi_axes_max[i] = mx[i];
          require(mn[i] > 0, P + "Semi-axes min", "semi-axes must be positive");
          require(mx[i] >= mn[i], P + "Semi-axes max", "must be >= Semi-axes min component by component");
        }
      const std::string o = prm.get("Orientation");
      p.spec.orientation  = o == "fixed" ? InclusionSpec::Orientation::fixed
                                         : (o == "ranged" ? InclusionSpec::Orientation::ranged : InclusionSpec::Orientation::random);
      const double deg    = M_PI / 180.;
      p.spec.phi          = prm.get_double("Phi") * deg;
      p.spec.phi_max      = prm.get_double("Phi max") * deg;
      p.spec.theta        = prm.get_double("Theta") * deg;
      p.spec.theta_max    = prm.get_double("Theta max") * deg;
      p.spec.envelope.circumscribed = prm.get("Envelope") == "circumscribed";
      p.spec.envelope.prism_sides   = prm.get_integer("Prism sides");
      p.rsa.target_fraction         = prm.get_double("Target volume fraction");
      p.rsa.trials_per_inclusion    = prm.get_integer("Trials per inclusion");
      p.rsa.max_failed_inclusions   = prm.get_integer("Max failed inclusions");
      p.forced_stages               = prm.get_integer("Forced stages");
      p.forced_factor               = prm.get_double("Forced factor");
      p.fcc_cells                   = prm.get_integer("FCC cells per side");
      p.fiberform.binder_length     = prm.get_double("Binder length");
      p.fiberform.binder_radius     = prm.get_double("Binder radius");
      p.sieve_D50                   = prm.get_double("Sieve D50");
      p.sieve_Cu                    = prm.get_double("Sieve Cu");
      voxels                        = prm.get_integer("Voxel resolution");
      correction                    = prm.get_bool("Volume fraction correction");
      surface                       = prm.get_bool("Write surface");
      hdf5                          = prm.get_bool("Write HDF5");
      length_unit                   = prm.get("Length unit");
      require(!length_unit.empty(), P + "Length unit", "must not be empty (use 1 for a dimensionless cell)");
      // Combinations.
      if (p.strategy != Strategy::sieve)
        {
          const double R = p.spec.max_bounding_radius();
          require(p.L > 2 * R + p.gap, P + "Cell size", "must exceed the largest inclusion's bounding diameter");
        }
      else
        require(p.L > 2. * lognormal_sieve_curve(p.sieve_D50, p.sieve_Cu).size.back() + p.gap, P + "Cell size",
                "must exceed twice the sieve curve's largest grain (99 % passing)");
      if (p.strategy == Strategy::semi_random)
        require(p.spec.shape == Shape::sphere, P + "Shape", "semi-random packing needs spheres");
      if (p.strategy == Strategy::fiberform)
        require(p.spec.shape == Shape::cylinder || p.spec.shape == Shape::spherocylinder, P + "Shape",
                "FiberForm needs cylinder or spherocylinder fibres");
      if (correction)
        require(voxels > 0, P + "Volume fraction correction", "needs a Voxel resolution > 0");
    }

    void run(RunContext &ctx) override
    {
      GeneratorResult r = generate(p);
      double          err = 0;
      if (correction)
        {
          // Eq. (5.6): V_gen = V_act (1 + V_err), V_err measured on the first cell.
          err                    = voxel_volume_error(r.cell, voxels);
          GeneratorParameters p2 = p;
          p2.rsa.target_fraction = eq56_generated_fraction(p.rsa.target_fraction, err);
          r                      = generate(p2);
        }
      const std::string dir = ctx.output_directory.empty() ? std::string(".") : ctx.output_directory;
      std::filesystem::create_directories(dir);
      write_inclusions_csv(r.cell, dir + "/inclusions.csv");
      if (hdf5)
        write_inclusions_hdf5(r.cell, dir + "/inclusions.h5", length_unit);
      bool spheres = true;
      for (const auto &I : r.cell.inclusions)
        spheres = spheres && I.shape == Shape::sphere;
      if (spheres)
        write_dem_packing_csv(r.cell, dir + "/dem_packing.csv");
      double fvox = -1;
      if (voxels > 0)
        {
          const auto v = voxelize(r.cell, voxels);
          fvox         = voxel_fraction(v, 1);
          write_voxels_vtk(v, voxels, p.L, dir + "/phase_map.vtk");
        }
      if (surface)
        write_surface_ply(r.cell, dir + "/cell.ply");
      if (ctx.summary)
        {
          Json &m = ctx.summary->object("metrics");
          m.set("strategy", strategy_name(p.strategy));
          m.set("shape", shape_name(p.spec.shape));
          m.set("target_fraction", p.rsa.target_fraction);
          m.set("achieved_fraction", r.rsa.fraction);
          if (voxels > 0)
            m.set("voxel_fraction", fvox);
          m.set("eq56_voxel_error", err);
          m.set("inclusions", static_cast<unsigned long>(r.cell.inclusions.size()));
          m.set("placed", r.rsa.placed);
          m.set("discarded", r.rsa.discarded);
          m.set("trials", r.rsa.trials);
          m.set("jammed", r.rsa.jammed);
          m.set("predefined_fraction_eq51", r.predefined_fraction);
          m.set("binders", r.fiberform.binders);
          Json &c = m.object("overlap_counters");
          c.set("pairs", static_cast<unsigned long>(r.counters.pairs));
          c.set("level1_separated", static_cast<unsigned long>(r.counters.level1_separated));
          c.set("level1_overlap", static_cast<unsigned long>(r.counters.level1_overlap));
          c.set("level2_separated", static_cast<unsigned long>(r.counters.level2_separated));
          c.set("level2_overlap", static_cast<unsigned long>(r.counters.level2_overlap));
          c.set("level3_separated", static_cast<unsigned long>(r.counters.level3_separated));
          c.set("level3_overlap", static_cast<unsigned long>(r.counters.level3_overlap));
          ctx.summary->object("timers").set("generation_s", r.wall_seconds);
        }
    }

    const GeneratorParameters &parameters() const { return p; }

  private:
    GeneratorParameters p;
    int                 voxels = 64;
    bool                correction = false, surface = true, hdf5 = true;
    std::string         length_unit = "1";
  };
} // namespace fracas::hrsa

FRACAS_REGISTER_SCENE(fracas::hrsa::HrsaScene, "hrsa",
                      "Automated unit-cell generation with the three-level overlap hierarchy (seed Ch. 5).")
