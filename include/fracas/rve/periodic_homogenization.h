#pragma once
// Direct homogenization of a periodic unit cell (seed Ch. 4 §4.2, eqs. 4.1-4.4 and 4.9).
//
// For each unit macroscopic strain E^J (6 in 3D; in 2D the 3 in-plane ones plus eps_33, the
// cross-section of a prismatic cell in generalized plane strain) the periodic fluctuation w solves
//   int_Theta eps(v) : C(y) : (E^J + eps(w)) dTheta = 0   for all periodic v,
// with periodicity constraints on opposite faces (DoFTools::make_periodicity_constraints) and one
// node pinned. The effective stiffness is the cell average of the stress, eq. (4.9):
//   C_eff E^J = <C (E^J + eps(w))>.
// Phase averages give the strain concentration A^beta and the phase stress influence functions
// M^beta of eq. (4.4): <sigma>_beta = M^beta <sigma>, with sum_beta f_beta M^beta = I.
//
// One computation per distinct unit cell: homogenize() caches results by UnitCellDescription::key().
#include <deal.II/base/symmetric_tensor.h>

#include <fracas/material/interface.h>
#include <fracas/rve/unit_cell.h>
#include <fracas/rve/voigt.h>

#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  namespace rve
  {
    struct HomogenizationResult
    {
      unsigned int dim = 3;
      /** The effective tensor in Voigt notation, engineering shear strains.
          3D: 6x6 in the order 11, 22, 33, 23, 13, 12.
          2D: 3x3 in the order 11, 22, 12 (plane strain, eps_33 = 0). */
      Eigen::MatrixXd C;
      /** 2D: 4x4 in the order 11, 22, 33, 12 (generalized plane strain); 3D: equal to C. */
      Eigen::MatrixXd C_full;
      /** 2D: 3x3 condensed to sigma_33 = 0 (plane stress); 3D: empty. */
      Eigen::MatrixXd C_plane_stress;
      /** Engineering constants from the inverse of C_full (2D: G23, G13 are NaN: not computed). */
      EngineeringConstants constants;
      std::vector<double>  volume_fractions;
      /** Per phase, in the components of C_full: <eps>_beta = A^beta E, <sigma>_beta = M^beta <sigma>. */
      std::vector<Eigen::MatrixXd> strain_concentration;
      std::vector<Eigen::MatrixXd> stress_influence;
      /** Volume-averaged density of the phases. */
      double       density = 0.;
      unsigned int n_cells = 0, n_dofs = 0, n_load_cases = 0, cg_iterations = 0;
      double       setup_seconds = 0., assemble_seconds = 0., solve_seconds = 0., wall_seconds = 0.;

      double min_eigenvalue() const { return fracas::rve::min_eigenvalue(C_full); }
      double asymmetry() const { return relative_asymmetry(C_full); }
    };

    /** Solve the unit-cell problems (no cache). Throws InputError on a bad cell (non-periodic mesh,
        unreadable file, phase ids) and NumericalFailure on a singular system. */
    HomogenizationResult compute_homogenization(const UnitCellDescription &cell);

    /** Cached: computed once per distinct UnitCellDescription::key(), shared afterwards. */
    std::shared_ptr<const HomogenizationResult> homogenize(const UnitCellDescription &cell);
    /** How many times homogenize() has actually solved a cell (cache misses). */
    unsigned long homogenization_computations();
    void          clear_homogenization_cache();

    /** Voigt position of the tensor pair (i, j) in C_full: 3D as voigt_index; 2D 11,22,33,12. */
    unsigned int full_index(unsigned int dim, unsigned int i, unsigned int j);

    /** The effective SymmetricTensor<4,dim>: 3D: C; 2D: plane strain (C) or plane stress
        (C_plane_stress) as the plane condition asks. */
    template <int dim>
    dealii::SymmetricTensor<4, dim> effective_stiffness(const HomogenizationResult &r,
                                                        PlaneCondition plane = PlaneCondition::plane_strain);

    /**
     * For a material that takes its elastic tensor from a unit cell (seed §4.2: orthotropic
     * damage with L from direct homogenization). Call with prm inside a subsection where
     * UnitCellDescription::declare_parameters() was called; path names that subsection in errors.
     * Cached like homogenize().
     */
    template <int dim>
    dealii::SymmetricTensor<4, dim> homogenized_stiffness(dealii::ParameterHandler &prm,
                                                          const std::string       &path,
                                                          PlaneCondition plane = PlaneCondition::plane_strain);

    /** Voigt (6x6 or 4x4 components of C_full) matrix of phase beta's stiffness. */
    Eigen::MatrixXd phase_stiffness_full(const Phase &p, unsigned int dim);
  } // namespace rve
} // namespace fracas
