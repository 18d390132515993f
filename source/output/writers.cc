// The output writers "vtu" and "cell csv".
#include <deal.II/base/utilities.h>

#include <fracas/fe/solid_problem.h>
#include <fracas/output/writer.h>

#include <cstdio>
#include <fstream>

namespace fracas
{
  using namespace dealii;

  template <int dim>
  class VtuWriter : public OutputWriter<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &) {}
    void write(SolidProblem<dim> &P, const std::string &dir, const unsigned int frame,
               const double t, const TrilinosWrappers::MPI::Vector &u,
               const TrilinosWrappers::MPI::Vector &v) override
    {
      P.write_vtu(dir, frame, t, u, v);
    }
  };

  template <int dim>
  class CellCsvWriter : public OutputWriter<dim>
  {
  public:
    static void declare_parameters(ParameterHandler &) {}
    void write(SolidProblem<dim> &P, const std::string &dir, const unsigned int frame,
               const double t, const TrilinosWrappers::MPI::Vector &,
               const TrilinosWrappers::MPI::Vector &) override
    {
      char name[64];
      std::snprintf(name, sizeof(name), "/cells-%04u-r%u.csv", frame,
                    Utilities::MPI::this_mpi_process(P.comm));
      std::ofstream f(dir + name);
      const char   *xyz[] = {"x", "y", "z"};
      f << "# time = " << t << "\n";
      for (unsigned int d = 0; d < dim; ++d)
        f << xyz[d] << ",";
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          f << "stress_" << xyz[i] << xyz[j] << ",";
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          f << "strain_" << xyz[i] << xyz[j] << ",";
      const auto names = P.material->state_variable_names();
      for (const auto &n : names)
        f << n << ",";
      f << "h_e\n";
      // Points of one cell follow each other; average them.
      std::vector<double> acc;
      unsigned int        count = 0;
      Point<dim>          last;
      double              h_last = 0;
      const auto flush = [&]() {
        if (count == 0)
          return;
        for (unsigned int d = 0; d < dim; ++d)
          f << last[d] << ",";
        for (const double a : acc)
          f << a / count << ",";
        f << h_last << "\n";
        count = 0;
      };
      const unsigned int n_q = P.n_quadrature_points();
      P.for_each_point([&](const Point<dim> &c, const double h, const QuadraturePointState<dim> &p) {
        if (count == n_q)
          flush();
        if (count == 0)
          acc.assign(dim * (dim + 1) + p.state.size(), 0.);
        last          = c;
        h_last        = h;
        unsigned int k = 0;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            acc[k++] += p.stress[i][j];
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            acc[k++] += p.strain[i][j];
        for (const double s : p.state)
          acc[k++] += s;
        ++count;
      });
      flush();
    }
  };
} // namespace fracas

FRACAS_REGISTER_OUTPUT_WRITER(fracas::VtuWriter, "vtu",
                              "ParaView series: solution.pvd + solution-NNNN.pvtu/.vtu.")
FRACAS_REGISTER_OUTPUT_WRITER(fracas::CellCsvWriter, "cell csv",
                              "cells-NNNN-rR.csv per frame and rank: cell centre, averaged "
                              "stress, strain, internal variables, h_e.")
