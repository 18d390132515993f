#pragma once
// The `rve-driven` material: hands each quadrature point to an RVE (rve.h) and returns the RVE's
// homogenized stress and tangent. Up to three RVE slots ("RVE 1".."RVE 3", each with its own
// Model name and parameters); every point starts in `Initial RVE` and can be moved to another
// slot during the run, either by request (request_switch) or by the rule "equivalent strain
// above `Switch strain` -> slot `Switch to RVE`" (cheap homogenized-elastic points where the
// material is elastic, DEM points where it is not).
//
// State. RVE states can be large and of varying length (a DEM packing), so they do not live in
// the driver's flat per-point vector. That vector holds [slot, point id, generation, strain,
// stress]; the RVE states live here, a committed and a trial copy per point. The generation
// tells which copy the driver has committed: evaluate() with committed generation g computes the
// trial g+1 from the state of generation g (promoting the previous trial if the driver committed
// it), so a Newton iteration may re-evaluate from the same committed state any number of times.
#include <fracas/material/interface.h>
#include <fracas/rve/rve.h>

#include <deque>
#include <memory>
#include <mutex>
#include <vector>

namespace fracas
{
  namespace rve
  {
    template <int dim>
    class RveDriven : public Material<dim>
    {
    public:
      static constexpr unsigned int max_slots = 3;
      static void                   declare_parameters(dealii::ParameterHandler &prm);
      void                          parse_parameters(dealii::ParameterHandler &prm) override;
      void                          initialize(const MaterialContext &context) override;

      unsigned int             n_state_variables() const override;
      std::vector<std::string> state_variable_names() const override;
      /** Allocates the point's record (the point id is written into the state). */
      void initialize_state(dealii::ArrayView<double> state) const override;
      void evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;
      double                          density() const override;
      dealii::SymmetricTensor<4, dim> elastic_stiffness() const override;

      /** Build in code: RVEs (already parsed, not yet initialized) in slots 0, 1, ... */
      void set_rves(std::vector<std::unique_ptr<RVE<dim>>> rves, unsigned int initial_slot = 0,
                    int switch_to = -1, double switch_strain = 0.);

      /** From the next evaluate on, the point is served by slot (0-based). */
      void request_switch(unsigned int point_id, unsigned int slot) const;
      /** The slot that served the point's last evaluation. */
      unsigned int slot_of(unsigned int point_id) const;
      /** The point's state as the driver has committed it (its flat state `committed` tells which
          copy that is): [slot, generation, RVE state...]. restore_point() inverts it; the driver
          restores its own flat state alongside (same generation). */
      std::vector<double> save_point(dealii::ArrayView<const double> committed) const;
      void                restore_point(unsigned int point_id, const std::vector<double> &data) const;
      unsigned int        n_points() const { return records.size(); }
      const RVE<dim>     &rve(unsigned int slot) const { return *slots.at(slot); }

    private:
      struct Record;
      /** Make rec's committed copy the one of generation g (promoting the trial). */
      void resolve(Record &rec, long g) const;
      struct Record
      {
        unsigned int                        committed_slot = 0, trial_slot = 0;
        long                                committed_generation = 0, trial_generation = -1;
        std::unique_ptr<RVEPointState<dim>> committed, trial;
        int                                 requested_slot = -1;
        // a pending switch: the target's state adopted from the committed state of generation
        // adopted_generation, reused by every re-evaluation (Newton iteration) of that generation
        std::unique_ptr<RVEPointState<dim>> adopted;
        long                                adopted_generation = -1;
        unsigned int                        adopted_slot       = 0;
      };
      std::vector<std::unique_ptr<RVE<dim>>> slots;
      unsigned int                           initial_slot  = 0;
      int                                    switch_to     = -1;
      double                                 switch_strain = 0.;
      mutable std::deque<Record>             records;
      mutable std::mutex                     mutex;
    };
  } // namespace rve
} // namespace fracas
