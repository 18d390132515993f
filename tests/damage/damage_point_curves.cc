// Writes the point-level rescaling study (not a test): uniaxial-strain stress-strain curves of
// the orthotropic damage material with 'rescaling' for several h_e / h_ref, and the energy per
// unit crack area h_e int sigma d eps over G_f = h_ref int f dx, with and without rescaling.
// Usage: damage_point_curves OUTPUT_DIRECTORY   (scripts/damage_point_rescaling.py runs it)
#include <deal.II/base/parameter_handler.h>

#include <fracas/material/orthotropic_damage.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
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
      std::cerr << "usage: damage_point_curves OUTPUT_DIRECTORY\n";
      return 2;
    }
  const std::string dir = argv[1];
  const double      e0 = 6.5e6 / 8.5e9;
  char              tri[800];
  std::snprintf(tri, sizeof tri,
                "set Young's moduli = 8.5e9, 8.49e9, 8.49e9\nset Poisson's ratios = 0.199, 0.199, 0.199\n"
                "set Shear moduli = 3.54e9, 3.54e9, 3.54e9\nset Damage law = piecewise linear\n"
                "set Onset effective strains = %.17g, %.17g, %.17g\nset Failure effective strains = 0.144, 0.144, 0.144\n"
                "set Piecewise linear law = %.17g:6.5e6, 0.0109:2.15e6, 0.144:0\nset Reference element size = 2.6e-3\n",
                e0, e0, e0, e0);
  struct Law
  {
    std::string name, settings;
    double      h_ref, top;
  };
  const std::vector<Law> laws = {
    {"bilinear", "set Young's moduli = 30e9, 30e9, 30e9\nset Poisson's ratios = 0.2, 0.2, 0.2\n"
                 "set Shear moduli = 12.5e9, 12.5e9, 12.5e9\nset Onset effective strains = 1e-4, 1e-4, 1e-4\n"
                 "set Failure effective strains = 1e-3, 1e-3, 1e-3\nset Reference element size = 0.01\n",
     0.01, 1e-3},
    {"three-segment (Table 4.2)", tri, 2.6e-3, 0.144}};
  std::ofstream curves(dir + "/damage_point_rescaling_curves.csv");
  std::ofstream energy(dir + "/damage_point_rescaling.csv");
  curves << "law,method,h_over_href,strain,stress\n";
  energy << "law,method,h_over_href,h_e,dissipated_per_area_over_Gf\n";
  for (const auto &law : laws)
    for (const std::string method : {"rescaling", "none"})
      {
        auto         m  = make(law.settings + "set Regularization = " + method + "\n");
        const double M  = m->elastic_stiffness()[0][0][0][0];
        const auto  &p  = m->get_parameters();
        const double Gf = law.h_ref * M * p.onset[0] * p.onset[0] * p.law->normalized_energy(p.onset[0], p.failure[0]);
        const double h_max = m->largest_admissible_element_size();
        for (const double r : {0.25, 0.5, 1., 2., 4., 8.})
          {
            const double h_e = r * law.h_ref;
            if (!(h_e < h_max))
              continue;
            std::vector<double> committed(m->n_state_variables()), state(committed.size());
            m->initialize_state(dealii::make_array_view(committed));
            MaterialInputs<2>  in(1);
            MaterialOutputs<2> out(1);
            in.element_size = h_e;
            // the element's own failure strain is failure / r with rescaling; ramp well past it
            const double top = 1.25 * (method == "rescaling" ? law.top / r : law.top);
            const int    n   = 20000;
            int          last_bin = -2;
            for (int k = 0; k <= n; ++k)
              {
                in.strain[0][0][0] = top * k / n;
                in.committed[0]    = dealii::ArrayView<const double>(committed.data(), committed.size());
                in.state[0]        = dealii::make_array_view(state);
                m->evaluate(in, out);
                committed = state;
                // log-spaced samples for the plot (the energy uses every step)
                const int bin = k == 0 ? -1 : static_cast<int>(std::floor(200. * std::log(double(k))));
                if (bin != last_bin)
                  curves << '"' << law.name << "\"," << method << ',' << r << ',' << in.strain[0][0][0] << ','
                         << out.stress[0][0][0] << '\n';
                last_bin = bin;
              }
            char line[200];
            std::snprintf(line, sizeof line, "%.4g,%.6g,%.10f", r, h_e, h_e * out.dissipated_energy_density[0] / Gf);
            energy << '"' << law.name << "\"," << method << ',' << line << '\n';
          }
      }
  std::cout << "wrote " << dir << "/damage_point_rescaling.csv and _curves.csv\n";
  return 0;
}
