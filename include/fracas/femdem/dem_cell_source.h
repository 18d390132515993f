#pragma once
// Where the DEM unit cells of a FEM×DEM run come from (seed §2.3.1, §2.3.4): a packing file
// written by the `dem laboratory` scene, or a packing generated here the same way (random cloud,
// frictionless isotropic servo compaction to the target pressure, then the test friction), and
// optionally the imperfect variant with N grains removed from the middle of the cell (§2.3.4),
// re-equilibrated at the same pressure. Also the small-strain stiffness measured from the cell
// by strain probes (what the `dem elastic` RVE and the time-step estimates use).
//
// The cell, its probed stiffness and its initial stress are computed once per distinct set of
// parameters and shared by every RVE that asks (a run has one packing, not one per point).
#include <deal.II/base/parameter_handler.h>

#include <fracas/dem/laboratory.h>

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace fracas::femdem
{
  /** Everything that defines the starting cell and how a point's cell is driven. */
  struct DemCellSettings
  {
    std::string       packing_file; // empty: generate from the entries below
    unsigned int      n_grains = 216;
    double            d_min = 0.43e-3, d_max = 1.18e-3, solid_fraction = 0.3;
    bool              uniform_volume = true;
    unsigned long     seed           = 1;
    double            pressure       = 416e3;
    unsigned int      grains_removed = 0; // imperfection of §2.3.4
    dem::ContactParameters contact;       // Table 2.1
    double            density = 2650., density_scaling = 1., safety = 0.2;
    double            body_damping = 0.;
    dem::RelaxationSettings relax;          // I_uf threshold, steps
    unsigned long     apply_steps    = 20;  // a point's strain increment is applied over these steps
    double            max_increment  = 5e-4; // larger increments are split (norm of the increment)
    double            probe_strain   = 2e-5;
    std::string       where; // parameter path for messages

    static void declare_parameters(dealii::ParameterHandler &prm);
    void        parse_parameters(dealii::ParameterHandler &prm, const std::string &path);
    /** Identifies the cell (packing + imperfection + contact model), for the cache. */
    std::string key() const;
  };

  /** The starting cell of every point, with what was measured on it. */
  struct DemCellData
  {
    dem::UnitCell   cell;
    Eigen::Matrix3d stress0 = Eigen::Matrix3d::Zero(); // initial Cauchy stress (tension +)
    /** Small-strain stiffness in Voigt order xx yy zz yz xz xy with engineering shear strains,
        from 6 strain probes (null-increment drift subtracted); symmetrized. */
    Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
    double        critical_time_step = 0.; // eqs. 2.63-2.64 from the contacts
    double        omega_max          = 0.; // highest natural frequency 2(sqrt(1+xi^2)-xi)/dt_cr
    double        porosity = 0., coordination = 0.;
    unsigned long preparation_steps = 0;
  };

  /** Cached per key: builds (or loads) the packing, removes grains, probes the stiffness. */
  std::shared_ptr<const DemCellData> dem_cell(const DemCellSettings &s);

  /** Generate a packing (random cloud, frictionless servo compaction, then friction) — the
      sequence of the `dem laboratory` compaction test. */
  dem::UnitCell generate_packing(const DemCellSettings &s, unsigned long &steps);

  /** Remove the n grains closest to the cell centre and re-equilibrate at the pressure. */
  void remove_grains(dem::UnitCell &cell, const DemCellSettings &s, unsigned long &steps);

  /** Drive a cell by a (symmetric) strain increment: split into pieces of at most
      s.max_increment, each applied over s.apply_steps steps and relaxed to the I_uf threshold.
      Returns the steps taken; `converged` is false if a piece hit the step limit. */
  unsigned long drive(dem::UnitCell &cell, const Eigen::Matrix3d &strain_increment, const DemCellSettings &s,
                      bool &converged, double &I_uf);
} // namespace fracas::femdem
