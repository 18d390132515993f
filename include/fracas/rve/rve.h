#pragma once
// The RVE interface: what serves a quadrature point with a homogenized stress (design card: "an
// RVE interface object serves both homogenized-elastic and DEM-driven stresses"; seed Ch. 2 drives
// each quadrature point by a DEM unit cell, Ch. 4 §4.2 takes L from direct homogenization).
//
// One RVE object per kind of unit cell and run, shared by all the points it serves. What belongs
// to one point lives in an RVEPointState the RVE creates: a homogenized-elastic point keeps only
// its last strain and stress; a DEM point (later) keeps its particle packing and contacts. The
// caller (the `rve-driven` material) owns the states, keeps a committed and a trial copy, and
// can save/restore them as flat vectors. A point can be handed from one RVE to another during a
// run: the new RVE builds its state from the point's current macroscopic strain and stress
// (RVE::adopt), so mixed fidelity needs nothing of the RVEs beyond this interface.
//
// Plugins register with FRACAS_REGISTER_RVE(Class, "name", "description"); the class template
// Class<dim> is registered for dim = 2 and 3. Each declares its parameters in its own
// subsection (PluginRegistry::declare_all).
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>

#include <fracas/core/plugin_registry.h>
#include <fracas/material/interface.h>

#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  namespace rve
  {
    /** Everything one RVE keeps for one quadrature point. */
    template <int dim>
    class RVEPointState
    {
    public:
      virtual ~RVEPointState() = default;
      virtual std::unique_ptr<RVEPointState<dim>> clone() const = 0;
      /** Flat copy (for checkpoints and for moving a point between processes). */
      virtual std::vector<double> save() const = 0;
      /** Inverse of save(); throws std::invalid_argument on a vector of the wrong shape. */
      virtual void restore(const std::vector<double> &data) = 0;

      /** The macroscopic strain and stress at this state (every RVE keeps them: they are what a
          point carries when it is handed to another RVE, and what is plotted). */
      dealii::SymmetricTensor<2, dim> strain;
      dealii::SymmetricTensor<2, dim> stress;
    };

    /** What the RVE is given for one point. */
    template <int dim>
    struct RVEInput
    {
      /** Small strain at the end of the step (in the corotational frame when the corotational
          decorator is on: the RVE does not know). */
      dealii::SymmetricTensor<2, dim> strain;
      /** Strain increment over the step (DEM cells are driven by it, Ch. 2 §2.2.3.2). */
      dealii::SymmetricTensor<2, dim> strain_increment;
      dealii::Point<dim>              position;
      double                          time = 0., time_step = 0.;
      bool                            need_tangent = false;
    };

    template <int dim>
    struct RVEOutput
    {
      dealii::SymmetricTensor<2, dim> stress;
      /** d stress / d strain (for a DEM cell: a secant or probed tangent; say which). */
      dealii::SymmetricTensor<4, dim> tangent;
      double                          stored_energy_density     = 0.;
      double                          dissipated_energy_density = 0.;
    };

    template <int dim>
    class RVE
    {
    public:
      virtual ~RVE() = default;
      /** Called with prm inside the RVE's own subsection. Throw InputError on bad values. */
      virtual void parse_parameters(dealii::ParameterHandler &prm) = 0;
      /** Once, after parse_parameters (plane condition, dimension); expensive set-up goes here. */
      virtual void initialize(const MaterialContext &context) { this->context = context; }

      /** A fresh state for a point at position x (unstrained). */
      virtual std::unique_ptr<RVEPointState<dim>> create_state(const dealii::Point<dim> &x) const = 0;
      /** A state for a point that arrives from another RVE at the given strain and stress
          (default: the RVE's own state at that strain, e.g. a DEM cell prestrained to it). */
      virtual std::unique_ptr<RVEPointState<dim>> adopt(const dealii::Point<dim>              &x,
                                                        const dealii::SymmetricTensor<2, dim> &strain,
                                                        const dealii::SymmetricTensor<2, dim> &stress) const = 0;
      /** The update: read `committed`, write the trial state into `updated` (same RVE), fill out.
          Must not modify the RVE (const): points are updated in any order and may be re-evaluated
          from the same committed state (Newton). */
      virtual void update(const RVEInput<dim> &in, const RVEPointState<dim> &committed,
                          RVEPointState<dim> &updated, RVEOutput<dim> &out) const = 0;

      /** Small-strain stiffness of the cell (time steps, hourglass control, start of Newton). */
      virtual dealii::SymmetricTensor<4, dim> elastic_stiffness() const = 0;
      virtual double                          density() const = 0;
      /** Relative cost of one update (1 = homogenized elastic); for choosing fidelity. */
      virtual double relative_cost() const { return 1.; }

      /** Where this RVE's parameters sit, for error messages (set by the caller before parse). */
      void               set_parameter_path(const std::string &p) { parameter_path = p; }
      const std::string &get_parameter_path() const { return parameter_path; }

    protected:
      MaterialContext context;
      std::string     parameter_path = "RVE";
    };

    template <int dim>
    using RVERegistry = PluginRegistry<RVE<dim>>;
  } // namespace rve
} // namespace fracas

/** Register an RVE for dim = 2 and 3: the class template RVEClass<dim>. */
#define FRACAS_REGISTER_RVE(RVEClass, name, description)                                  \
  FRACAS_REGISTER_PLUGIN(::fracas::rve::RVE<2>, RVEClass<2>, name, description)           \
  FRACAS_REGISTER_PLUGIN(::fracas::rve::RVE<3>, RVEClass<3>, name, description)
