// Point-level cost of the orthotropic damage update (not a test): quadrature-point updates per
// second of OrthotropicDamage<2>::evaluate for each regularization, in an elastic and in a
// softening state, against a plain elastic update sigma = C : eps on the same inputs. Measured
// side by side, interleaved, best of several repetitions.
// Usage: damage_point_cost OUTPUT.csv
#include <deal.II/base/parameter_handler.h>

#include <fracas/material/orthotropic_damage.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using namespace fracas;

namespace
{
  std::unique_ptr<OrthotropicDamage<2>> make(const std::string &settings)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material model");
    prm.enter_subsection("Orthotropic damage");
    OrthotropicDamage<2>::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Material model\nsubsection Orthotropic damage\n" + settings + "end\nend\n");
    prm.enter_subsection("Material model");
    prm.enter_subsection("Orthotropic damage");
    auto m = std::make_unique<OrthotropicDamage<2>>();
    m->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    MaterialContext ctx;
    ctx.dim   = 2;
    ctx.plane = PlaneCondition::plane_strain;
    m->initialize(ctx);
    return m;
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc != 2)
    {
      std::cerr << "usage: damage_point_cost OUTPUT.csv\n";
      return 2;
    }
  const unsigned int n_cells = 4000, n_q = 4; // one "cell" = 4 quadrature points per evaluate()
  const std::string  base    = "set Material axis angle = 30\nset Reference element size = 0.01\n";
  struct Case
  {
    std::string name, settings;
    std::unique_ptr<OrthotropicDamage<2>> m;
  };
  std::vector<Case> cases;
  for (const std::string r : {"none", "rescaling", "staggered nonlocal"})
    cases.push_back({r, base + "set Regularization = " + r + "\n", nullptr});
  for (auto &c : cases)
    c.m = make(c.settings);
  const auto C = cases[0].m->elastic_stiffness();

  std::map<std::string, double> best;
  std::ofstream                 csv(argv[1]);
  csv << "state,method,qp_updates_per_s,ratio_to_linear_elastic\n";
  for (const double amp : {5e-5, 4e-4}) // elastic, softening
    {
      const std::string state = amp < 1e-4 ? "elastic" : "softening";
      best.clear();
      std::vector<dealii::SymmetricTensor<2, 2>> strain(n_cells * n_q);
      for (unsigned int k = 0; k < strain.size(); ++k)
        {
          strain[k][0][0] = amp * (1. + 0.1 * std::sin(k));
          strain[k][1][1] = -0.2 * amp * std::cos(3. * k);
          strain[k][0][1] = 0.3 * amp * std::sin(7. * k);
        }
      const unsigned int ns = cases[0].m->n_state_variables();
      std::vector<std::vector<double>> committed(cases.size(), std::vector<double>(ns * strain.size()));
      std::vector<std::vector<double>> state_v(cases.size(), std::vector<double>(ns * strain.size()));
      for (unsigned int c = 0; c < cases.size(); ++c)
        for (unsigned int k = 0; k < strain.size(); ++k)
          {
            double *st = committed[c].data() + k * ns;
            cases[c].m->initialize_state(dealii::ArrayView<double>(st, ns));
            if (cases[c].name == "staggered nonlocal")
              {
                // as a mesh-level operator would leave it: alpha*_II and the neighbours' share
                st[damage::OrthotropicDamageModel::nonlocal_self_weight] = 0.3;
                for (unsigned int i = 0; i < 3; ++i)
                  st[damage::OrthotropicDamageModel::nonlocal_neighbour_share + i] = 0.7 * 0.5 * amp;
              }
          }
      MaterialInputs<2>  in(n_q);
      MaterialOutputs<2> out(n_q);
      in.element_size = 0.005;
      double sink     = 0.;
      for (int rep = 0; rep < 15; ++rep)
        {
          // plain elastic reference on the same inputs
          {
            const auto t0 = std::chrono::steady_clock::now();
            for (unsigned int cell = 0; cell < n_cells; ++cell)
              for (unsigned int q = 0; q < n_q; ++q)
                {
                  out.stress[q] = C * strain[cell * n_q + q];
                  sink += out.stress[q][0][0];
                }
            const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            best["linear elastic (C:eps)"] = rep == 0 ? dt : std::min(best["linear elastic (C:eps)"], dt);
          }
          for (unsigned int c = 0; c < cases.size(); ++c)
            {
              const auto t0 = std::chrono::steady_clock::now();
              for (unsigned int cell = 0; cell < n_cells; ++cell)
                {
                  for (unsigned int q = 0; q < n_q; ++q)
                    {
                      const unsigned int k = cell * n_q + q;
                      in.strain[q]         = strain[k];
                      in.committed[q] = dealii::ArrayView<const double>(committed[c].data() + k * ns, ns);
                      in.state[q]     = dealii::ArrayView<double>(state_v[c].data() + k * ns, ns);
                    }
                  cases[c].m->evaluate(in, out);
                  sink += out.stress[0][0][0];
                }
              const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
              best[cases[c].name] = rep == 0 ? dt : std::min(best[cases[c].name], dt);
            }
        }
      const double t_el = best["linear elastic (C:eps)"];
      for (const auto &b : best)
        {
          char line[300];
          std::snprintf(line, sizeof line, "%s,%s,%.4g,%.3f", state.c_str(), b.first.c_str(),
                        strain.size() / b.second, b.second / t_el);
          csv << line << '\n';
          std::cout << line << '\n';
        }
      if (sink == 12345.)
        std::cout << sink;
    }
  return 0;
}
