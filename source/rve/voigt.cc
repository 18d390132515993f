#include <fracas/rve/voigt.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fracas
{
  namespace rve
  {
    unsigned int voigt_index(const unsigned int i, const unsigned int j)
    {
      if (i == j)
        return i;
      const unsigned int s = i + j; // (1,2) -> 3 (23), (0,2) -> 4 (13), (0,1) -> 5 (12)
      return s == 3 ? 3 : (s == 2 ? 4 : 5);
    }

    Voigt6 isotropic_stiffness(const double E, const double nu)
    {
      const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
      const double mu     = E / (2 * (1 + nu));
      Voigt6       C      = Voigt6::Zero();
      for (unsigned int i = 0; i < 3; ++i)
        {
          for (unsigned int j = 0; j < 3; ++j)
            C(i, j) = lambda;
          C(i, i) += 2 * mu;
          C(i + 3, i + 3) = mu;
        }
      return C;
    }

    Voigt6 orthotropic_stiffness(const double E1, const double E2, const double E3,
                                 const double nu12, const double nu13, const double nu23,
                                 const double G12, const double G13, const double G23)
    {
      Voigt6 S = Voigt6::Zero();
      S(0, 0) = 1 / E1;
      S(1, 1) = 1 / E2;
      S(2, 2) = 1 / E3;
      S(0, 1) = S(1, 0) = -nu12 / E1;
      S(0, 2) = S(2, 0) = -nu13 / E1;
      S(1, 2) = S(2, 1) = -nu23 / E2;
      S(3, 3) = 1 / G23;
      S(4, 4) = 1 / G13;
      S(5, 5) = 1 / G12;
      if (!(E1 > 0 && E2 > 0 && E3 > 0 && G12 > 0 && G13 > 0 && G23 > 0) ||
          min_eigenvalue(S) <= 0)
        throw std::invalid_argument("orthotropic constants do not give a positive definite "
                                    "compliance (need E_i, G_ij > 0 and |nu_ij| small enough)");
      return S.inverse();
    }

    Eigen::Matrix3d rotation_about_axis(const unsigned int axis, const double angle)
    {
      return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
    }

    Voigt6 rotate(const Voigt6 &C, const Eigen::Matrix3d &R)
    {
      // C'_{ijkl} = R_ip R_jq R_kr R_ls C_pqrs; Voigt stiffness entries are tensor components.
      double T[3][3][3][3];
      for (unsigned int p = 0; p < 3; ++p)
        for (unsigned int q = 0; q < 3; ++q)
          for (unsigned int r = 0; r < 3; ++r)
            for (unsigned int s = 0; s < 3; ++s)
              T[p][q][r][s] = C(voigt_index(p, q), voigt_index(r, s));
      Voigt6 out = Voigt6::Zero();
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          for (unsigned int k = 0; k < 3; ++k)
            for (unsigned int l = k; l < 3; ++l)
              {
                double v = 0;
                for (unsigned int p = 0; p < 3; ++p)
                  for (unsigned int q = 0; q < 3; ++q)
                    for (unsigned int r = 0; r < 3; ++r)
                      for (unsigned int s = 0; s < 3; ++s)
                        v += R(i, p) * R(j, q) * R(k, r) * R(l, s) * T[p][q][r][s];
                out(voigt_index(i, j), voigt_index(k, l)) = v;
              }
      return out;
    }

    EngineeringConstants engineering_constants(const Voigt6 &C)
    {
      const Voigt6         S = C.inverse();
      EngineeringConstants e;
      for (unsigned int i = 0; i < 3; ++i)
        {
          e.E[i] = 1 / S(i, i);
          for (unsigned int j = 0; j < 3; ++j)
            e.nu[i][j] = (i == j) ? 0. : -S(j, i) / S(i, i);
        }
      e.G23 = 1 / S(3, 3);
      e.G13 = 1 / S(4, 4);
      e.G12 = 1 / S(5, 5);
      return e;
    }

    double min_eigenvalue(const Eigen::MatrixXd &C)
    {
      const Eigen::MatrixXd                          Cs = 0.5 * (C + C.transpose());
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Cs);
      return es.eigenvalues().minCoeff();
    }

    double relative_asymmetry(const Eigen::MatrixXd &C)
    {
      return (C - C.transpose()).cwiseAbs().maxCoeff() / C.cwiseAbs().maxCoeff();
    }

    Eigen::MatrixXd voigt_bound(const std::vector<Eigen::MatrixXd> &C, const std::vector<double> &f)
    {
      Eigen::MatrixXd V = Eigen::MatrixXd::Zero(C[0].rows(), C[0].cols());
      for (unsigned int b = 0; b < C.size(); ++b)
        V += f[b] * C[b];
      return V;
    }

    Eigen::MatrixXd reuss_bound(const std::vector<Eigen::MatrixXd> &C, const std::vector<double> &f)
    {
      Eigen::MatrixXd S = Eigen::MatrixXd::Zero(C[0].rows(), C[0].cols());
      for (unsigned int b = 0; b < C.size(); ++b)
        S += f[b] * C[b].inverse();
      return S.inverse();
    }

    IsotropicModuli isotropic_moduli(const double E, const double nu)
    {
      return {E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))};
    }

    namespace
    {
      // [sum f_i/(x_i + z)]^{-1} - z
      double hs_sum(const std::vector<double> &x, const std::vector<double> &f, const double z)
      {
        double s = 0;
        for (unsigned int i = 0; i < x.size(); ++i)
          s += f[i] / (x[i] + z);
        return 1 / s - z;
      }
      double zeta3(const double K, const double G) { return G * (9 * K + 8 * G) / (6 * (K + 2 * G)); }
      double zeta2(const double k, const double G) { return k * G / (k + 2 * G); }
    } // namespace

    Bounds hs_bulk_3d(const std::vector<IsotropicModuli> &p, const std::vector<double> &f)
    {
      std::vector<double> K;
      double              Gmin = 1e300, Gmax = 0;
      for (const auto &m : p)
        {
          K.push_back(m.K);
          Gmin = std::min(Gmin, m.G);
          Gmax = std::max(Gmax, m.G);
        }
      return {hs_sum(K, f, 4. / 3. * Gmin), hs_sum(K, f, 4. / 3. * Gmax)};
    }

    Bounds hs_shear_3d(const std::vector<IsotropicModuli> &p, const std::vector<double> &f)
    {
      std::vector<double> G;
      double              Gmin = 1e300, Gmax = 0, Kmin = 1e300, Kmax = 0;
      for (const auto &m : p)
        {
          G.push_back(m.G);
          Gmin = std::min(Gmin, m.G);
          Gmax = std::max(Gmax, m.G);
          Kmin = std::min(Kmin, m.K);
          Kmax = std::max(Kmax, m.K);
        }
      return {hs_sum(G, f, zeta3(Kmin, Gmin)), hs_sum(G, f, zeta3(Kmax, Gmax))};
    }

    Bounds hs_transverse_bulk(const std::vector<IsotropicModuli> &p, const std::vector<double> &f)
    {
      std::vector<double> k;
      double              Gmin = 1e300, Gmax = 0;
      for (const auto &m : p)
        {
          k.push_back(m.K + m.G / 3);
          Gmin = std::min(Gmin, m.G);
          Gmax = std::max(Gmax, m.G);
        }
      return {hs_sum(k, f, Gmin), hs_sum(k, f, Gmax)};
    }

    Bounds hs_transverse_shear(const std::vector<IsotropicModuli> &p, const std::vector<double> &f)
    {
      std::vector<double> G;
      double              Gmin = 1e300, Gmax = 0, kmin = 1e300, kmax = 0;
      for (const auto &m : p)
        {
          G.push_back(m.G);
          Gmin = std::min(Gmin, m.G);
          Gmax = std::max(Gmax, m.G);
          kmin = std::min(kmin, m.K + m.G / 3);
          kmax = std::max(kmax, m.K + m.G / 3);
        }
      return {hs_sum(G, f, zeta2(kmin, Gmin)), hs_sum(G, f, zeta2(kmax, Gmax))};
    }

    IsotropicModuli mori_tanaka_sphere(const IsotropicModuli m, const IsotropicModuli i, const double f)
    {
      const std::vector<double> fr = {1 - f, f};
      return {hs_sum({m.K, i.K}, fr, 4. / 3. * m.G), hs_sum({m.G, i.G}, fr, zeta3(m.K, m.G))};
    }

    IsotropicModuli mori_tanaka_fibre_transverse(const IsotropicModuli m, const IsotropicModuli i,
                                                 const double f)
    {
      const std::vector<double> fr = {1 - f, f};
      const double              km = m.K + m.G / 3, ki = i.K + i.G / 3;
      return {hs_sum({km, ki}, fr, m.G), hs_sum({m.G, i.G}, fr, zeta2(km, m.G))};
    }

    double dilute_sphere_bulk(const IsotropicModuli m, const IsotropicModuli i, const double f)
    {
      return m.K + f * (i.K - m.K) * (m.K + 4. / 3. * m.G) / (i.K + 4. / 3. * m.G);
    }

    Voigt6 laminate_exact(const std::vector<Voigt6> &C, const std::vector<double> &f,
                          const unsigned int n)
    {
      // I: sigma_nn and the two shears with n (traction, continuous); P: the rest (strain, continuous).
      std::vector<int> I = {int(n)}, P;
      for (unsigned int a = 0; a < 3; ++a)
        if (a != n)
          {
            I.push_back(int(voigt_index(n, a)));
            P.push_back(int(a));
          }
      P.push_back(int(voigt_index((n + 1) % 3, (n + 2) % 3)));
      auto block = [](const Voigt6 &M, const std::vector<int> &r, const std::vector<int> &c) {
        Eigen::Matrix3d B;
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            B(a, b) = M(r[a], c[b]);
        return B;
      };
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = A, D = A, E = A;
      for (unsigned int b = 0; b < C.size(); ++b)
        {
          const Eigen::Matrix3d CIIi = block(C[b], I, I).inverse();
          const Eigen::Matrix3d CIP = block(C[b], I, P), CPI = block(C[b], P, I),
                                CPP = block(C[b], P, P);
          A += f[b] * CIIi;
          B += f[b] * CIIi * CIP;
          D += f[b] * CPI * CIIi;
          E += f[b] * (CPP - CPI * CIIi * CIP);
        }
      const Eigen::Matrix3d Ai = A.inverse();
      const Eigen::Matrix3d eII = Ai, eIP = Ai * B, ePI = D * Ai, ePP = D * Ai * B + E;
      Voigt6                out = Voigt6::Zero();
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          {
            out(I[a], I[b]) = eII(a, b);
            out(I[a], P[b]) = eIP(a, b);
            out(P[a], I[b]) = ePI(a, b);
            out(P[a], P[b]) = ePP(a, b);
          }
      return out;
    }

    std::string format_matrix(const Eigen::MatrixXd &C, const int precision)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << std::scientific;
      for (int i = 0; i < C.rows(); ++i)
        {
          for (int j = 0; j < C.cols(); ++j)
            s << (j ? "  " : "") << std::setw(precision + 8) << C(i, j);
          s << "\n";
        }
      return s.str();
    }
  } // namespace rve
} // namespace fracas
