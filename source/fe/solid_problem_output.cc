// What a SolidProblem run reports, moved out of solid_problem.cc: the probes (the nearest node
// to each of the scene's probe points, its displacement and velocity), the reactions of the
// constrained boundaries, and the VTU/PVTU output with the cell averages of stress, strain and
// the material's state variables (ParaView: solution.pvd).
#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>

#include <fracas/fe/solid_problem.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace fracas
{
  using namespace dealii;
  namespace
  {
    std::vector<double> sum_over_ranks(std::vector<double> v, MPI_Comm comm)
    {
      MPI_Allreduce(MPI_IN_PLACE, v.data(), v.size(), MPI_DOUBLE, MPI_SUM, comm);
      return v;
    }
  } // namespace

  template <int dim>
  void SolidProblem<dim>::setup_probes(const MeshScene<dim> &scene)
  {
    probe_data.clear();
    const int rank = Utilities::MPI::this_mpi_process(comm);
    for (const auto &p : scene.probes())
      {
        double                                     best = std::numeric_limits<double>::max();
        std::array<types::global_dof_index, dim> dofs{};
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (unsigned int v = 0; v < n_v; ++v)
              {
                const double d = cell->vertex(v).distance(p.location);
                if (d < best && owned_dofs.is_element(cell->vertex_dof_index(v, 0)))
                  {
                    best = d;
                    for (unsigned int c = 0; c < dim; ++c)
                      dofs[c] = cell->vertex_dof_index(v, c);
                  }
              }
        // The nearest node, ties broken by the lowest rank: the same node on any partition
        // unless two nodes are exactly equidistant.
        const double global_best = Utilities::MPI::min(best, comm);
        const int    owner = Utilities::MPI::min(best == global_best ? rank : 1 << 30, comm);
        ProbeData    pd;
        pd.name  = p.name;
        pd.owner = owner;
        pd.dofs  = dofs;
        probe_data.push_back(pd);
      }
  }

  template <int dim>
  std::vector<std::string> SolidProblem<dim>::probe_columns() const
  {
    std::vector<std::string> c;
    const char              *xyz[] = {"x", "y", "z"};
    for (const auto &p : probe_data)
      {
        for (unsigned int d = 0; d < dim; ++d)
          c.push_back(p.name + "_u" + xyz[d]);
        for (unsigned int d = 0; d < dim; ++d)
          c.push_back(p.name + "_v" + xyz[d]);
      }
    return c;
  }

  template <int dim>
  std::vector<double> SolidProblem<dim>::probe_values(const VectorType &u, const VectorType &v) const
  {
    const int           rank = Utilities::MPI::this_mpi_process(comm);
    std::vector<double> values;
    for (const auto &p : probe_data)
      {
        for (const VectorType *vec : {&u, &v})
          for (unsigned int d = 0; d < dim; ++d)
            values.push_back(rank == p.owner ? (*vec)(p.dofs[d]) : 0.);
      }
    return sum_over_ranks(values, comm);
  }

  template <int dim>
  std::vector<std::string> SolidProblem<dim>::reaction_columns() const
  {
    std::vector<std::string> c;
    const char              *xyz[] = {"x", "y", "z"};
    for (const auto &r : reaction_data)
      {
        std::string name = r.name;
        for (auto &ch : name)
          if (ch == ' ')
            ch = '_';
        for (unsigned int d = 0; d < dim; ++d)
          c.push_back("reaction_" + name + "_" + xyz[d]);
      }
    return c;
  }

  template <int dim>
  std::vector<double> SolidProblem<dim>::reaction_values(const VectorType &r) const
  {
    std::vector<double> values(reaction_data.size() * dim, 0.);
    const double       *p = r.begin();
    for (unsigned int k = 0; k < reaction_data.size(); ++k)
      for (unsigned int i = 0; i < reaction_data[k].local.size(); ++i)
        values[k * dim + reaction_data[k].component[i]] += p[reaction_data[k].local[i]];
    return sum_over_ranks(values, comm);
  }


  template <int dim>
  void SolidProblem<dim>::write_vtu(const std::string &directory, const unsigned int frame,
                                    const double time, const VectorType &u, const VectorType &v)
  {
    TimerOutput::Scope t(timer, "output");
    DataOut<dim>       data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vec(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(u, std::vector<std::string>(dim, "displacement"),
                             DataOut<dim>::type_dof_data, vec);
    data_out.add_data_vector(v, std::vector<std::string>(dim, "velocity"),
                             DataOut<dim>::type_dof_data, vec);

    // Cell averages of stress, strain and internal variables.
    const char *names2[] = {"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
    const unsigned int n_active = triangulation.n_active_cells();
    std::vector<std::pair<unsigned int, unsigned int>> comps;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        comps.emplace_back(i, j);
    const unsigned int n_state = material->n_state_variables();
    std::vector<Vector<float>> stress(comps.size(), Vector<float>(n_active)),
      strain(comps.size(), Vector<float>(n_active)), state(n_state, Vector<float>(n_active));
    Vector<float> rank(n_active), mises(n_active), eroded(n_active);
    const float   my_rank = Utilities::MPI::this_mpi_process(comm);
    for (unsigned int ci = 0; ci < cells.size(); ++ci)
      {
        const unsigned int idx = cell_iterators[ci]->active_cell_index();
        rank(idx)              = my_rank;
        eroded(idx)            = cells[ci].eroded ? 1.f : 0.f;
        SymmetricTensor<2, dim> s_avg;
        for (const auto *p : cells[ci].points)
          {
            s_avg += p->stress / double(n_q);
            for (unsigned int k = 0; k < comps.size(); ++k)
              {
                stress[k](idx) += p->stress[comps[k].first][comps[k].second] / n_q;
                strain[k](idx) += p->strain[comps[k].first][comps[k].second] / n_q;
              }
            for (unsigned int s = 0; s < n_state; ++s)
              state[s](idx) += p->state[s] / n_q;
          }
        const auto dev = deviator(s_avg);
        mises(idx)     = std::sqrt(1.5 * (dev * dev));
      }
    for (unsigned int k = 0; k < comps.size(); ++k)
      {
        const std::string n = names2[comps[k].first * 3 + comps[k].second];
        data_out.add_data_vector(stress[k], "stress_" + n, DataOut<dim>::type_cell_data);
        data_out.add_data_vector(strain[k], "strain_" + n, DataOut<dim>::type_cell_data);
      }
    data_out.add_data_vector(mises, "von_mises", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(rank, "mpi_rank", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(eroded, "eroded", DataOut<dim>::type_cell_data);
    const auto state_names = material->state_variable_names();
    for (unsigned int s = 0; s < n_state; ++s)
      data_out.add_data_vector(state[s], state_names[s], DataOut<dim>::type_cell_data);
    data_out.build_patches();
    const std::string pvtu =
      data_out.write_vtu_with_pvtu_record(directory + "/", "solution", frame, comm, 4, 0);
    pvd_records.emplace_back(time, pvtu);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream pvd(directory + "/solution.pvd");
        DataOutBase::write_pvd_record(pvd, pvd_records);
      }
  }


#define FRACAS_OUTPUT_INSTANTIATE(D)                                                             \
  template void SolidProblem<D>::setup_probes(const MeshScene<D> &);                            \
  template std::vector<std::string> SolidProblem<D>::probe_columns() const;                     \
  template std::vector<double> SolidProblem<D>::probe_values(const VectorType &,                \
                                                            const VectorType &) const;          \
  template std::vector<std::string> SolidProblem<D>::reaction_columns() const;                  \
  template std::vector<double>      SolidProblem<D>::reaction_values(const VectorType &) const; \
  template void SolidProblem<D>::write_vtu(const std::string &, const unsigned int, const double, \
                                           const VectorType &, const VectorType &);
  FRACAS_OUTPUT_INSTANTIATE(2)
  FRACAS_OUTPUT_INSTANTIATE(3)
#undef FRACAS_OUTPUT_INSTANTIATE
} // namespace fracas
