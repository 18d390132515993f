#pragma once
// Helpers for the RVE tests: a unit cell from .prm text.
#include <deal.II/base/parameter_handler.h>

#include <fracas/rve/unit_cell.h>

#include <string>

inline fracas::rve::UnitCellDescription cell_from(const unsigned int dim, const std::string &text)
{
  dealii::ParameterHandler prm;
  prm.enter_subsection("Cell");
  fracas::rve::UnitCellDescription::declare_parameters(prm);
  prm.leave_subsection();
  prm.parse_input_from_string("subsection Cell\n" + text + "\nend\n");
  prm.enter_subsection("Cell");
  fracas::rve::UnitCellDescription d;
  d.parse_parameters(prm, dim, "Cell");
  prm.leave_subsection();
  return d;
}

/** 4x4 (11,22,33,12) or 6x6 effective matrix as 6x6 (2D: placeholders 1 on 23, 13). */
inline fracas::rve::Voigt6 as6(const Eigen::MatrixXd &C)
{
  if (C.rows() == 6)
    return C;
  fracas::rve::Voigt6 C6 = fracas::rve::Voigt6::Identity();
  const int           m[4] = {0, 1, 2, 5};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      C6(m[a], m[b]) = C(a, b);
  return C6;
}

inline Eigen::MatrixXd as4(const fracas::rve::Voigt6 &C)
{
  Eigen::MatrixXd C4(4, 4);
  const int       m[4] = {0, 1, 2, 5};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      C4(a, b) = C(m[a], m[b]);
  return C4;
}

inline double rel_diff(const Eigen::MatrixXd &A, const Eigen::MatrixXd &B)
{
  return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
}
