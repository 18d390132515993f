#include <fracas/core/input_error.h>
#include <fracas/rve/rve_driven.h>

#include <cmath>
#include <stdexcept>

namespace fracas
{
  namespace rve
  {
    namespace
    {
      template <int dim>
      constexpr unsigned int n_sym = dim * (dim + 1) / 2;
      const std::string      path  = "Material model/Rve-driven";
    } // namespace

    template <int dim>
    void RveDriven<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Initial RVE", "1", dealii::Patterns::Integer(1, max_slots),
                        "The slot (1..3) that serves every point at the start.");
      prm.declare_entry("Switch to RVE", "0", dealii::Patterns::Integer(0, max_slots),
                        "0: no automatic switching; else the slot a point moves to once its strain norm "
                        "|eps| = sqrt(eps:eps) exceeds Switch strain (it never moves back).");
      prm.declare_entry("Switch strain", "1e300", dealii::Patterns::Double(0), "Strain norm that triggers the switch.");
      for (unsigned int s = 1; s <= max_slots; ++s)
        {
          prm.enter_subsection("RVE " + std::to_string(s));
          prm.declare_entry("Model name", s == 1 ? "homogenized elastic" : "none",
                            dealii::Patterns::Anything(),
                            "Registered RVE (" + RVERegistry<dim>::instance().selection() + ") or none.");
          RVERegistry<dim>::instance().declare_all(prm);
          prm.leave_subsection();
        }
    }

    template <int dim>
    void RveDriven<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      slots.clear();
      std::vector<std::unique_ptr<RVE<dim>>> rves;
      for (unsigned int s = 1; s <= max_slots; ++s)
        {
          prm.enter_subsection("RVE " + std::to_string(s));
          const std::string name = prm.get("Model name");
          if (name != "none")
            {
              const std::string sub = path + "/RVE " + std::to_string(s);
              require(rves.size() == s - 1, sub + "/Model name", "slots must be filled in order 1, 2, 3");
              auto r = RVERegistry<dim>::instance().create(name, sub + "/Model name");
              r->set_parameter_path(sub + "/" + RVERegistry<dim>::subsection_name(name));
              prm.enter_subsection(RVERegistry<dim>::subsection_name(name));
              r->parse_parameters(prm);
              prm.leave_subsection();
              rves.push_back(std::move(r));
            }
          prm.leave_subsection();
        }
      require(!rves.empty(), path + "/RVE 1/Model name", "no RVE given");
      const unsigned int init = prm.get_integer("Initial RVE"), to = prm.get_integer("Switch to RVE");
      require(init <= rves.size(), path + "/Initial RVE", "slot " + std::to_string(init) + " has no RVE");
      require(to <= rves.size(), path + "/Switch to RVE", "slot " + std::to_string(to) + " has no RVE");
      set_rves(std::move(rves), init - 1, int(to) - 1, prm.get_double("Switch strain"));
    }

    template <int dim>
    void RveDriven<dim>::set_rves(std::vector<std::unique_ptr<RVE<dim>>> rves, const unsigned int init,
                                  const int to, const double strain)
    {
      if (init >= rves.size() || to >= int(rves.size()))
        throw InputError(path + "/Initial RVE", "slot without an RVE");
      slots         = std::move(rves);
      initial_slot  = init;
      switch_to     = to;
      switch_strain = strain;
    }

    template <int dim>
    void RveDriven<dim>::initialize(const MaterialContext &ctx)
    {
      this->context = ctx;
      for (auto &r : slots)
        r->initialize(ctx);
    }

    template <int dim>
    unsigned int RveDriven<dim>::n_state_variables() const
    {
      return 3 + 2 * n_sym<dim>;
    }

    template <int dim>
    std::vector<std::string> RveDriven<dim>::state_variable_names() const
    {
      std::vector<std::string> n = {"rve_slot", "rve_point_id", "rve_generation"};
      for (unsigned int k = 0; k < n_sym<dim>; ++k)
        n.push_back("rve_strain_" + std::to_string(k));
      for (unsigned int k = 0; k < n_sym<dim>; ++k)
        n.push_back("rve_stress_" + std::to_string(k));
      return n;
    }

    template <int dim>
    void RveDriven<dim>::initialize_state(dealii::ArrayView<double> state) const
    {
      for (auto &s : state)
        s = 0.;
      std::lock_guard<std::mutex> lock(mutex);
      records.emplace_back();
      records.back().committed_slot = initial_slot;
      state[0]                      = initial_slot;
      state[1]                      = records.size() - 1;
      state[2]                      = 0;
    }

    template <int dim>
    void RveDriven<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
    {
      for (unsigned int q = 0; q < in.n_points(); ++q)
        {
          const auto        &c  = in.committed[q];
          const unsigned int id = static_cast<unsigned int>(c[1]);
          const long         g  = static_cast<long>(c[2]);
          Record            *rec;
          {
            std::lock_guard<std::mutex> lock(mutex);
            if (id >= records.size())
              throw std::logic_error("rve-driven: point id " + std::to_string(id) + " was never initialized");
            rec = &records[id];
          }
          resolve(*rec, g);
          if (!rec->committed)
            rec->committed = slots[rec->committed_slot]->create_state(in.position[q]);

          unsigned int target = rec->committed_slot;
          if (rec->requested_slot >= 0)
            target = rec->requested_slot;
          else if (switch_to >= 0 && rec->committed->strain.norm() > switch_strain)
            target = switch_to;

          const RVEPointState<dim> *base = rec->committed.get();
          if (target != rec->committed_slot)
            {
              // adopt once per committed state: the iterations of an increment re-evaluate from
              // the same committed state, so they start from the same adopted one
              if (!rec->adopted || rec->adopted_generation != g || rec->adopted_slot != target)
                {
                  rec->adopted = slots[target]->adopt(in.position[q], rec->committed->strain, rec->committed->stress);
                  rec->adopted_generation = g;
                  rec->adopted_slot       = target;
                }
              base = rec->adopted.get();
            }
          auto          trial = base->clone();
          RVEInput<dim> ri;
          ri.strain           = in.strain[q];
          ri.strain_increment = in.strain_increment[q];
          ri.position         = in.position[q];
          ri.time             = in.time;
          ri.time_step        = in.time_step;
          ri.need_tangent     = in.need_tangent;
          RVEOutput<dim> ro;
          slots[target]->update(ri, *base, *trial, ro);

          out.stress[q] = ro.stress;
          if (in.need_tangent)
            out.tangent[q] = ro.tangent;
          out.stored_energy_density[q]     = ro.stored_energy_density;
          out.dissipated_energy_density[q] = ro.dissipated_energy_density;

          auto &s = in.state[q];
          s[0]    = target;
          s[1]    = id;
          s[2]    = g + 1;
          for (unsigned int k = 0; k < n_sym<dim>; ++k)
            {
              s[3 + k]              = trial->strain.access_raw_entry(k);
              s[3 + n_sym<dim> + k] = trial->stress.access_raw_entry(k);
            }
          rec->trial            = std::move(trial);
          rec->trial_slot       = target;
          rec->trial_generation = g + 1;
        }
    }

    template <int dim>
    void RveDriven<dim>::resolve(Record &rec, const long g) const
    {
      // Which copy did the driver commit?
      if (rec.committed_generation == g)
        return;
      if (rec.trial_generation != g || !rec.trial)
        throw std::logic_error("rve-driven: committed generation " + std::to_string(g) +
                               " matches neither the stored committed (" + std::to_string(rec.committed_generation) +
                               ") nor the trial state");
      rec.committed            = std::move(rec.trial);
      rec.committed_slot       = rec.trial_slot;
      rec.committed_generation = g;
      rec.trial_generation     = -1;
      rec.adopted.reset(); // adopted from an older committed state
      rec.adopted_generation = -1;
      if (rec.requested_slot == int(rec.committed_slot))
        rec.requested_slot = -1; // the switch has been committed
    }

    template <int dim>
    double RveDriven<dim>::density() const
    {
      return slots.at(initial_slot)->density();
    }

    template <int dim>
    dealii::SymmetricTensor<4, dim> RveDriven<dim>::elastic_stiffness() const
    {
      return slots.at(initial_slot)->elastic_stiffness();
    }

    template <int dim>
    void RveDriven<dim>::request_switch(const unsigned int id, const unsigned int slot) const
    {
      if (slot >= slots.size())
        throw std::invalid_argument("rve-driven: no RVE in slot " + std::to_string(slot));
      std::lock_guard<std::mutex> lock(mutex);
      records.at(id).requested_slot = slot;
    }

    template <int dim>
    unsigned int RveDriven<dim>::slot_of(const unsigned int id) const
    {
      std::lock_guard<std::mutex> lock(mutex);
      const Record &r = records.at(id);
      return r.trial ? r.trial_slot : r.committed_slot;
    }

    template <int dim>
    std::vector<double> RveDriven<dim>::save_point(const dealii::ArrayView<const double> flat) const
    {
      std::lock_guard<std::mutex> lock(mutex);
      Record                     &r = records.at(static_cast<unsigned int>(flat[1]));
      resolve(r, static_cast<long>(flat[2]));
      std::vector<double>         v = {double(r.committed_slot), double(r.committed_generation)};
      if (r.committed)
        {
          const auto s = r.committed->save();
          v.insert(v.end(), s.begin(), s.end());
        }
      return v;
    }

    template <int dim>
    void RveDriven<dim>::restore_point(const unsigned int id, const std::vector<double> &v) const
    {
      if (v.size() < 2 || v[0] >= slots.size())
        throw std::invalid_argument("rve-driven: not a saved point state");
      std::lock_guard<std::mutex> lock(mutex);
      Record                     &r = records.at(id);
      r.committed_slot              = static_cast<unsigned int>(v[0]);
      r.committed_generation        = static_cast<long>(v[1]);
      r.trial.reset();
      r.trial_generation = -1;
      r.adopted.reset();
      r.adopted_generation = -1;
      r.committed        = slots[r.committed_slot]->create_state(dealii::Point<dim>());
      r.committed->restore(std::vector<double>(v.begin() + 2, v.end()));
    }

    template class RveDriven<2>;
    template class RveDriven<3>;
  } // namespace rve
} // namespace fracas

FRACAS_REGISTER_MATERIAL(fracas::rve::RveDriven, "rve-driven",
                         "Each quadrature point served by an RVE (slots RVE 1..3, e.g. homogenized elastic); "
                         "points can switch RVE during the run. Tangent: the RVE's (exact for homogenized elastic).")
