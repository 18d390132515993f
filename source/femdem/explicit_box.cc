// Shared pieces of the explicit FEM x DEM scenes (see include/fracas/femdem/explicit_box.h).
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <fracas/core/input_error.h>
#include <fracas/femdem/explicit_box.h>
#include <fracas/material/corotational.h>
#include <fracas/material/nonlocal_strain_increment.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fracas::femdem
{
  BlockMesh::BlockMesh(const double W, const double H, const double T, const unsigned nx, const unsigned ny)
    : W(W), H(H), T(T), nx(nx), ny(ny)
  {}

  void BlockMesh::create_mesh(dealii::parallel::distributed::Triangulation<3> &tria) const
  {
    dealii::GridGenerator::subdivided_hyper_rectangle(tria, {nx, ny, 1u}, dealii::Point<3>(0, 0, 0),
                                                      dealii::Point<3>(W, H, T), true);
  }

  std::map<std::string, dealii::types::boundary_id> BlockMesh::boundary_names() const
  {
    return {{"x_min", 0}, {"x_max", 1}, {"y_min", 2}, {"y_max", 3}, {"z_min", 4}, {"z_max", 5}};
  }

  DofCoordinates dof_coordinates(const SolidProblem<3> &P, const MPI_Comm comm)
  {
    DofCoordinates d{VectorType(P.owned_dofs, comm), VectorType(P.owned_dofs, comm),
                     VectorType(P.owned_dofs, comm), VectorType(P.owned_dofs, comm)};
    P.interpolate_nodal([](const dealii::Point<3> &x) { return dealii::Tensor<1, 3>({x[0], x[0], x[0]}); }, d.x);
    P.interpolate_nodal([](const dealii::Point<3> &x) { return dealii::Tensor<1, 3>({x[1], x[1], x[1]}); }, d.y);
    P.interpolate_nodal([](const dealii::Point<3> &x) { return dealii::Tensor<1, 3>({x[2], x[2], x[2]}); }, d.z);
    P.interpolate_nodal([](const dealii::Point<3> &) { return dealii::Tensor<1, 3>({0., 1., 2.}); }, d.component);
    return d;
  }

  double ramped_displacement(const double t, const double v0, const double t_r)
  {
    if (t_r <= 0.)
      return v0 * t;
    if (t < t_r)
      return v0 * (0.5 * t - t_r / (2. * M_PI) * std::sin(M_PI * t / t_r));
    return v0 * (t - 0.5 * t_r);
  }

  NodeGroups::NodeGroups(const unsigned n_groups, const unsigned members_per_group, const std::vector<unsigned> &group,
                         const std::vector<unsigned> &member, MPI_Comm comm)
    : ng(n_groups), nm(members_per_group), grp(group), slot(group.size()), comm(comm), all(n_groups * members_per_group, 0.)
  {
    for (std::size_t i = 0; i < group.size(); ++i)
      {
        if (group[i] >= ng || member[i] >= nm)
          throw std::logic_error("NodeGroups: group or member out of range");
        slot[i] = nm * group[i] + member[i];
      }
  }

  void NodeGroups::sum(const double *owned, std::vector<double> &out) const
  {
    std::fill(all.begin(), all.end(), 0.);
    for (std::size_t i = 0; i < slot.size(); ++i)
      all[slot[i]] = owned[i];
    MPI_Allreduce(MPI_IN_PLACE, all.data(), all.size(), MPI_DOUBLE, MPI_SUM, comm); // one owner per dof: exact
    out.resize(ng);
    for (unsigned g = 0; g < ng; ++g)
      {
        double s = all[nm * g];
        for (unsigned k = 1; k < nm; ++k)
          s += all[nm * g + k];
        out[g] = s;
      }
  }

  void NodeGroups::scatter(const std::vector<double> &values, double *owned) const
  {
    for (std::size_t i = 0; i < grp.size(); ++i)
      owned[i] = values[grp[i]];
  }

  const rve::RveDriven<3> *rve_driven(const Material<3> &m)
  {
    const Material<3> *x = &m;
    for (unsigned depth = 0; depth < 4 && x; ++depth) // a decorator of a decorator is refused at parse time
      {
        if (auto *rd = dynamic_cast<const rve::RveDriven<3> *>(x))
          return rd;
        if (auto *nl = dynamic_cast<const NonlocalStrainIncrement<3> *>(x))
          x = &nl->base_model();
        else if (auto *co = dynamic_cast<const Corotational<3> *>(x))
          x = &co->base_model();
        else
          return nullptr;
      }
    return nullptr;
  }

  const rve::RveDriven<3> *rve_driven(const SolidProblem<3> &P)
  {
    return P.material ? rve_driven(*P.material) : nullptr;
  }

  void require_rve_slot(const rve::RveDriven<3> &rd, const unsigned int slot, const std::string &param)
  {
    bool has = slot > 0;
    try
      {
        if (has)
          rd.rve(slot - 1);
      }
    catch (const std::out_of_range &)
      {
        has = false;
      }
    require(has, param, "slot " + std::to_string(slot) + " of Material model/Rve-driven has no RVE");
  }

  std::vector<const DemRVE<3> *> dem_rves(const rve::RveDriven<3> *rd)
  {
    std::vector<const DemRVE<3> *> dems;
    if (rd)
      for (unsigned s = 0; s < rd->max_slots; ++s)
        {
          try
            {
              if (auto *x = dynamic_cast<const DemRVE<3> *>(&rd->rve(s)))
                dems.push_back(x);
            }
          catch (const std::out_of_range &)
            {
              break;
            }
        }
    return dems;
  }

  DemCounterTotals dem_counter_totals(const std::vector<const DemRVE<3> *> &dems)
  {
    DemCounterTotals t;
    for (auto *x : dems)
      {
        const auto &c = x->counters();
        t.updates += c.updates, t.steps += c.steps, t.unconverged += c.unconverged;
        t.adoptions += c.adoptions, t.adoption_steps += c.adoption_steps;
      }
    return t;
  }

  unsigned long dem_steps(const std::vector<const DemRVE<3> *> &dems)
  {
    const DemCounterTotals t = dem_counter_totals(dems);
    return t.steps + t.adoption_steps;
  }

  bool committed_cell_statistics(const rve::RveDriven<3> &rd, const QuadraturePointState<3> &q, dem::CellStatistics &out)
  {
    const auto flat = rd.save_point(dealii::ArrayView<const double>(q.committed.data(), q.committed.size()));
    if (flat.size() <= 2)
      return false;
    const auto *r = dynamic_cast<const DemRVE<3> *>(&rd.rve(static_cast<unsigned>(flat[0])));
    if (!r)
      return false;
    DemPointState<3> st;
    st.storage   = r->state_storage();
    st.directory = r->state_directory();
    st.restore(std::vector<double>(flat.begin() + 2, flat.end()));
    out = st.get_cell()->statistics();
    return true;
  }

  void report_dem_metrics(Json &m, const std::vector<const DemRVE<3> *> &dems, const double coarse_critical_dt,
                          const double xi_c_input, MPI_Comm comm, const double mass_damping)
  {
    const unsigned             n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned long        mine    = dem_steps(dems);
    std::vector<unsigned long> per_rank(n_ranks);
    MPI_Allgather(&mine, 1, MPI_UNSIGNED_LONG, per_rank.data(), 1, MPI_UNSIGNED_LONG, comm);
    const double total = std::accumulate(per_rank.begin(), per_rank.end(), 0.);
    const double mean  = total / n_ranks;
    const double mx    = *std::max_element(per_rank.begin(), per_rank.end());
    m.set("dem_steps", static_cast<unsigned long>(total));
    m.set("dem_steps_per_rank", std::vector<double>(per_rank.begin(), per_rank.end()));
    m.set("dem_steps_max_over_mean", mean > 0 ? mx / mean : 1.);
    const DemCounterTotals c = dem_counter_totals(dems);
    m.set("dem_updates", dealii::Utilities::MPI::sum(c.updates, comm));
    m.set("dem_relaxations_not_converged", dealii::Utilities::MPI::sum(c.unconverged, comm));
    m.set("dem_adoptions", dealii::Utilities::MPI::sum(c.adoptions, comm));
    m.set("dem_adoption_steps", dealii::Utilities::MPI::sum(c.adoption_steps, comm)); // part of dem_steps
    const double w_c = 2. / coarse_critical_dt; // undamped omega_max^c of the coarse mesh
    // a mass-proportional damping -c M v damps mode omega by the ratio c / (2 omega)
    const double xi_c = mass_damping > 0. ? mass_damping / (2. * w_c) : xi_c_input;
    m.set("coarse_damping_ratio", xi_c)
      .set("coarse_damping_ratio_from", mass_damping > 0. ? "Mass damping" : "Coarse damping ratio");
    if (!dems.empty())
      {
        // time steps at both scales (seed eqs. 2.63-2.66)
        const auto  &cd   = dems.front()->data();
        const auto  &cs   = dems.front()->settings();
        const double xi_f = std::max(cs.contact.normal_damping, cs.contact.tangent_damping);
        const double dtc  = 2. / w_c * (std::sqrt(1 + xi_c * xi_c) - xi_c);
        const double psi  = (std::sqrt(1 + xi_c * xi_c) - xi_c) / (std::sqrt(1 + xi_f * xi_f) - xi_f);
        m.set("grains", cd.cell.n_grains()).set("porosity", cd.porosity).set("coordination", cd.coordination);
        m.set("packing_variants", dems.front()->n_variants()); // porosity etc. above: variant 0's
        m.set("fine_time_step", cd.cell.time_step()).set("fine_critical_time_step_eq_2_63", cd.critical_time_step);
        m.set("omega_max_fine", cd.omega_max).set("omega_max_coarse", w_c);
        m.set("coarse_critical_time_step_damped_eq_2_65", dtc);
        m.set("alpha_eq_2_66", psi * cd.omega_max / w_c).set("psi_eq_2_66", psi);
        m.set("fine_steps_per_coarse_step_per_point", c.updates > 0 ? double(mine) / double(c.updates) : 0.);
        m.set("dem_density_scaling", cs.density_scaling);
      }
  }
} // namespace fracas::femdem
