#pragma once
// Voigt-notation elasticity in plain Eigen (no deal.II): phase stiffnesses, engineering
// constants, rotations, and the closed forms the homogenized unit cell is checked against
// (Voigt/Reuss and Hashin-Shtrikman bounds, dilute and Mori-Tanaka estimates, exact laminate).
//
// Voigt order in 3D: 11, 22, 33, 23, 13, 12 with engineering shear strains (gamma = 2 eps), so
// that eps^T C eps is twice the strain energy and C^{-1} is the compliance.
#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

namespace fracas
{
  namespace rve
  {
    using Voigt6 = Eigen::Matrix<double, 6, 6>;

    /** Voigt index of the symmetric pair (i, j), 0-based, 3D. */
    unsigned int voigt_index(unsigned int i, unsigned int j);

    Voigt6 isotropic_stiffness(double E, double nu);
    /** Orthotropic stiffness from engineering constants in the material frame (nu_ij = -eps_j / eps_i
        under stress in i, so nu_ji = nu_ij E_j / E_i). Throws std::invalid_argument unless SPD. */
    Voigt6 orthotropic_stiffness(double E1, double E2, double E3, double nu12, double nu13,
                                 double nu23, double G12, double G13, double G23);

    /** C'_{ijkl} = Q_ip Q_jq Q_kr Q_ls C_pqrs: components of C in the rotated frame e'_i = Q_ij e_j
        read back in the base frame. For a rotation R of the material: rotate(C, R). */
    Voigt6 rotate(const Voigt6 &C, const Eigen::Matrix3d &R);
    /** Rotation by angle (radians) about the axis (0, 1 or 2). */
    Eigen::Matrix3d rotation_about_axis(unsigned int axis, double angle);

    /** Engineering constants from a 6x6 stiffness: E_i = 1/S_ii, nu_ij = -S_ji/S_ii,
        G23 = 1/S_44, G13 = 1/S_55, G12 = 1/S_66. */
    struct EngineeringConstants
    {
      std::array<double, 3>                E{};
      std::array<std::array<double, 3>, 3> nu{}; // nu[i][j], i != j
      double                               G23 = 0, G13 = 0, G12 = 0;
    };
    EngineeringConstants engineering_constants(const Voigt6 &C);

    /** Smallest eigenvalue of the symmetric part and the relative asymmetry max|C-C^T|/max|C|. */
    double min_eigenvalue(const Eigen::MatrixXd &C);
    double relative_asymmetry(const Eigen::MatrixXd &C);

    /** Voigt (arithmetic) and Reuss (harmonic) bounds: sum f C, (sum f C^{-1})^{-1}. */
    Eigen::MatrixXd voigt_bound(const std::vector<Eigen::MatrixXd> &C, const std::vector<double> &f);
    Eigen::MatrixXd reuss_bound(const std::vector<Eigen::MatrixXd> &C, const std::vector<double> &f);

    /** An isotropic phase by bulk and shear modulus. */
    struct IsotropicModuli
    {
      double K, G;
    };
    IsotropicModuli isotropic_moduli(double E, double nu);

    /** Hashin-Shtrikman bounds (Walpole's multi-phase form) in 3D on bulk and shear modulus:
        K = [sum f_i/(K_i + 4/3 G*)]^{-1} - 4/3 G*, G* = max/min G_i,
        G = [sum f_i/(G_i + z)]^{-1} - z, z = G*(9K*+8G*)/(6(K*+2G*)), K*,G* = max/min. */
    struct Bounds
    {
      double lower, upper;
    };
    Bounds hs_bulk_3d(const std::vector<IsotropicModuli> &p, const std::vector<double> &f);
    Bounds hs_shear_3d(const std::vector<IsotropicModuli> &p, const std::vector<double> &f);
    /** Transverse (plane-strain) bounds for a fibre cross-section: k_i = K_i + G_i/3,
        k = [sum f_i/(k_i + G*)]^{-1} - G*; G = [sum f_i/(G_i + z)]^{-1} - z, z = kr Gr / (kr + 2 Gr), kr, Gr = max/min. */
    Bounds hs_transverse_bulk(const std::vector<IsotropicModuli> &p, const std::vector<double> &f);
    Bounds hs_transverse_shear(const std::vector<IsotropicModuli> &p, const std::vector<double> &f);

    /** Two-phase Mori-Tanaka estimate, matrix m, inclusion i at fraction f (identical to the HS
        expression with the matrix as reference medium). 3D: spheres; transverse: aligned
        cylinders in the cross-section (plane-strain bulk k = K + G/3, transverse shear G). */
    IsotropicModuli mori_tanaka_sphere(IsotropicModuli m, IsotropicModuli i, double f);
    /** Returns {k_T, G_T}. */
    IsotropicModuli mori_tanaka_fibre_transverse(IsotropicModuli m, IsotropicModuli i, double f);
    /** Dilute (first order in f) bulk modulus of spheres: K_m + f (K_i-K_m)(K_m+4/3G_m)/(K_i+4/3G_m). */
    double dilute_sphere_bulk(IsotropicModuli m, IsotropicModuli i, double f);

    /** Exact effective stiffness of a laminate with layers normal to axis n: strains in the plane
        of the layers and the traction components sigma_nn, sigma_n* continuous across layers. */
    Voigt6 laminate_exact(const std::vector<Voigt6> &C, const std::vector<double> &f, unsigned int n);

    /** Matrix printed row by row with the given precision. */
    std::string format_matrix(const Eigen::MatrixXd &C, int precision = 6);
  } // namespace rve
} // namespace fracas
