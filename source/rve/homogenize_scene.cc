#include <fracas/core/input_error.h>
#include <fracas/rve/homogenize_scene.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fracas
{
  namespace rve
  {
    void HomogenizeScene::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(2, 3),
                        "2: a cross-section in generalized plane strain (3 in-plane load cases plus "
                        "eps_33); 3: a box cell (6 load cases).");
      prm.declare_entry("Write influence functions", "false", dealii::Patterns::Bool(),
                        "Write the phase stress influence functions M^beta (seed eq. 4.4).");
      UnitCellDescription::declare_parameters(prm);
    }

    void HomogenizeScene::parse_parameters(dealii::ParameterHandler &prm)
    {
      cell.parse_parameters(prm, prm.get_integer("Dimension"), "Scene/Homogenize");
      write_influence = prm.get_bool("Write influence functions");
    }

    void HomogenizeScene::run(RunContext &ctx)
    {
      res                  = compute_homogenization(cell);
      const unsigned int d = cell.dim;
      const unsigned int n = res.C_full.rows();

      std::vector<Eigen::MatrixXd> Cp;
      bool                         all_iso = true;
      std::vector<IsotropicModuli> iso;
      for (const auto &p : cell.phases)
        {
          Cp.push_back(phase_stiffness_full(p, d));
          all_iso = all_iso && p.isotropic;
          if (p.isotropic)
            iso.push_back(isotropic_moduli(p.E, p.nu));
        }
      const Eigen::MatrixXd CV = voigt_bound(Cp, res.volume_fractions);
      const Eigen::MatrixXd CR = reuss_bound(Cp, res.volume_fractions);
      const double          scale = res.C_full.cwiseAbs().maxCoeff();
      const double below_voigt = min_eigenvalue(CV - res.C_full) / scale;
      const double above_reuss = min_eigenvalue(res.C_full - CR) / scale;
      const bool   spd         = res.min_eigenvalue() > 0 && res.asymmetry() < 1e-8;

      std::ostringstream s;
      s << std::setprecision(6);
      s << "fracas homogenize: " << to_string(cell.type) << " unit cell, " << d << "D, " << res.n_cells << " cells, "
        << res.n_dofs << " dofs, " << res.n_load_cases << " load cases\n";
      s << "phases (volume fraction):\n";
      for (unsigned int b = 0; b < cell.phases.size(); ++b)
        s << "  " << b << " " << cell.phases[b].name << ": " << res.volume_fractions[b] << "\n";
      s << (d == 3 ? "effective stiffness (Voigt 11,22,33,23,13,12; engineering shear):\n" :
                     "effective stiffness (generalized plane strain, Voigt 11,22,33,12; engineering shear):\n")
        << format_matrix(res.C_full);
      if (d == 2)
        s << "plane stress (sigma_33 = 0), Voigt 11,22,12:\n" << format_matrix(res.C_plane_stress);
      const auto &e = res.constants;
      s << "engineering constants: E1 " << e.E[0] << "  E2 " << e.E[1] << "  E3 " << e.E[2] << "\n"
        << "  nu12 " << e.nu[0][1] << "  nu13 " << e.nu[0][2] << "  nu23 " << e.nu[1][2] << "  nu21 " << e.nu[1][0] << "\n"
        << "  G12 " << e.G12;
      if (d == 3)
        s << "  G13 " << e.G13 << "  G23 " << e.G23;
      else
        s << "  (G13, G23: antiplane shear, not computed in 2D)";
      s << "\n";
      s << "symmetric positive definite: " << (spd ? "yes" : "NO") << " (smallest eigenvalue " << res.min_eigenvalue()
        << ", relative asymmetry " << res.asymmetry() << ")\n";
      s << "Voigt bound - C_eff: smallest eigenvalue / max|C| = " << below_voigt
        << "; C_eff - Reuss bound: " << above_reuss << " (both >= 0 within round-off)\n";
      double Keff = 0;
      Bounds hs{0, 0};
      if (all_iso)
        {
          if (d == 3)
            {
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                  Keff += res.C_full(a, b) / 9;
              hs = hs_bulk_3d(iso, res.volume_fractions);
              s << "bulk modulus (1/9 sum C_iijj) " << Keff << " in Hashin-Shtrikman [" << hs.lower << ", " << hs.upper << "]\n";
            }
          else
            {
              Keff = 0.25 * (res.C_full(0, 0) + res.C_full(1, 1) + 2 * res.C_full(0, 1));
              hs   = hs_transverse_bulk(iso, res.volume_fractions);
              s << "transverse bulk modulus (C11+C22+2C12)/4 " << Keff << " in Hashin-Shtrikman [" << hs.lower << ", "
                << hs.upper << "]\n";
            }
        }
      s << "density " << res.density << "\n";
      s << "cost: wall " << res.wall_seconds << " s (setup " << res.setup_seconds << ", assembly " << res.assemble_seconds
        << ", solve " << res.solve_seconds << (res.cg_iterations ? ", CG iterations " + std::to_string(res.cg_iterations) : "")
        << ")\n";
      text = s.str();
      std::cout << text;

      const std::string dir = ctx.output_directory.empty() ? std::string(".") : ctx.output_directory;
      write_file_atomically(dir + "/homogenization.txt", text);
      std::ostringstream csv;
      csv << std::setprecision(17);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          csv << res.C_full(i, j) << (j + 1 < n ? "," : "\n");
      write_file_atomically(dir + "/effective_stiffness.csv", csv.str());
      if (write_influence)
        {
          std::ostringstream m;
          m << std::setprecision(17) << "phase,row,values\n";
          for (unsigned int b = 0; b < cell.phases.size(); ++b)
            for (unsigned int i = 0; i < n; ++i)
              {
                m << b << "," << i;
                for (unsigned int j = 0; j < n; ++j)
                  m << "," << res.stress_influence[b](i, j);
                m << "\n";
              }
          write_file_atomically(dir + "/influence_functions.csv", m.str());
        }

      if (ctx.summary)
        {
          Json &mt = ctx.summary->object("metrics");
          std::vector<double> flat;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              flat.push_back(res.C_full(i, j));
          mt.set("effective_stiffness_voigt", flat);
          mt.set("E1", e.E[0]).set("E2", e.E[1]).set("E3", e.E[2]);
          mt.set("nu12", e.nu[0][1]).set("nu13", e.nu[0][2]).set("nu23", e.nu[1][2]).set("G12", e.G12);
          if (d == 3)
            mt.set("G13", e.G13).set("G23", e.G23);
          mt.set("symmetric_positive_definite", spd).set("min_eigenvalue", res.min_eigenvalue());
          mt.set("volume_fractions", res.volume_fractions);
          mt.set("voigt_margin", below_voigt).set("reuss_margin", above_reuss);
          if (all_iso)
            mt.set("bulk_modulus", Keff).set("hs_bulk_lower", hs.lower).set("hs_bulk_upper", hs.upper);
          mt.set("dofs", res.n_dofs).set("cells", res.n_cells);
          Json &tm = ctx.summary->object("timers");
          tm.set("homogenize_wall_s", res.wall_seconds).set("assemble_s", res.assemble_seconds).set("solve_s", res.solve_seconds);
        }
    }
  } // namespace rve
} // namespace fracas

FRACAS_REGISTER_SCENE(fracas::rve::HomogenizeScene, "homogenize",
                      "Direct homogenization of a periodic unit cell (seed §4.2): effective tensor, "
                      "engineering constants, bounds, volume fractions, cost.")
