// Dafalias-Manzari constants: names, vector form, admissibility, Table 3.3 presets.
#include <fracas/dafalias_manzari/parameters.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fracas
{
  namespace dafalias_manzari
  {
    const std::array<const char *, Parameters::n_constants> &Parameters::names()
    {
      static const std::array<const char *, n_constants> n = {
        {"G0", "nu", "M", "c", "lambda_c", "e0_c", "xi", "m", "h0", "c_h", "n_b", "A0", "n_d", "z_max", "c_z"}};
      return n;
    }

    double &Parameters::operator[](const unsigned int i)
    {
      double *p[n_constants] = {&G0, &nu, &M, &c, &lambda_c, &e0_c, &xi, &m, &h0, &c_h, &n_b, &A0, &n_d, &z_max, &c_z};
      if (i >= n_constants)
        throw std::out_of_range("Dafalias-Manzari constant index");
      return *p[i];
    }

    double Parameters::operator[](const unsigned int i) const { return const_cast<Parameters &>(*this)[i]; }

    std::array<double, Parameters::n_constants> Parameters::to_vector() const
    {
      std::array<double, n_constants> v;
      for (unsigned int i = 0; i < n_constants; ++i)
        v[i] = (*this)[i];
      return v;
    }

    Parameters Parameters::from_vector(const std::array<double, n_constants> &v, const double p_at)
    {
      Parameters p;
      for (unsigned int i = 0; i < n_constants; ++i)
        p[i] = v[i];
      p.p_at = p_at;
      return p;
    }

    unsigned int Parameters::index(const std::string &name)
    {
      for (unsigned int i = 0; i < n_constants; ++i)
        if (name == names()[i])
          return i;
      throw std::invalid_argument("unknown Dafalias-Manzari constant '" + name + "'");
    }

    std::string Parameters::check() const
    {
      std::ostringstream o;
      auto all_finite = true;
      for (unsigned int i = 0; i < n_constants; ++i)
        if (!std::isfinite((*this)[i]))
          {
            o << names()[i] << " is not finite";
            all_finite = false;
            break;
          }
      if (!all_finite)
        return o.str();
      if (!(G0 > 0))
        return "G0 must be > 0";
      if (!(nu > -1 && nu < 0.5))
        return "nu must lie in (-1, 0.5)";
      if (!(M > 0))
        return "M must be > 0";
      if (!(c > 0 && c <= 2))
        return "c must lie in (0, 2] (g of eq. 3.13 stays positive)";
      if (!(lambda_c >= 0))
        return "lambda_c must be >= 0";
      if (!(e0_c > 0))
        return "e0_c must be > 0";
      if (!(xi > 0))
        return "xi must be > 0";
      if (!(m > 0 && m < c * M))
        return "m must lie in (0, c*M): the yield cone must fit inside the critical cone";
      if (!(h0 > 0))
        return "h0 must be > 0";
      if (!(c_h >= 0))
        return "c_h must be >= 0";
      if (!(n_b >= 0))
        return "n_b must be >= 0";
      if (!(A0 >= 0))
        return "A0 must be >= 0";
      if (!(n_d >= 0))
        return "n_d must be >= 0";
      if (!(z_max >= 0))
        return "z_max must be >= 0";
      if (!(c_z >= 0))
        return "c_z must be >= 0";
      if (!(p_at > 0))
        return "p_at must be > 0";
      return "";
    }

    std::vector<std::string> table_3_3_columns()
    {
      return {"andrade", "shahir", "case 12a", "case 1b", "case 2b", "case 12b", "case 2a*#"};
    }

    Parameters table_3_3(const std::string &column, const bool literal)
    {
      // Rows of Table 3.3 in the seed's order G0, nu, M, c, lambda_c, e0_c, xi, m, h0, c_h, n_b,
      // A0, n_d, z_max, c_z.
      std::array<double, Parameters::n_constants> v;
      if (column == "andrade")
        v = {{125, 0.05, 1.45, 0.78, 0.09, 0.737, 1.0, 0.01, 4.5, 1.05, 1.1, 0.804, 5.5, 10, 500}};
      else if (column == "shahir")
        v = {{150, 0.05, 1.14, 0.78, 0.027, 0.83, 0.45, 0.02, 9.7, 1.02, 2.56, 0.81, 1.05, 5, 800}};
      else if (column == "case 12a")
        v = {{150, 0.05, 1.14, 0.78, 0.098, 0.833, 0.12, 0.02, 9.7, 1.02, 2.56, 0.81, 1.05, 5, 800}};
      else if (column == "case 1b")
        v = {{150, 0.05, 1.34, 0.78, 1.13, 0.833, 0.12, 0.02, 9.416, 1.2, 2.038, 0.81, 5.78, 5, 800}};
      else if (column == "case 2b")
        v = {{150, 0.05, 1.34, 0.78, 1.13, 0.833, 0.12, 0.02, 9.416, 1.28, 2.038, 0.796, 1.014, 5, 800}};
      else if (column == "case 12b")
        v = {{150, 0.05, 1.34, 0.78, 1.13, 0.912, 0.12, 0.02, 9.402, 1.21, 1.307, 0.85, 1.78, 5, 800}};
      else if (column == "case 2a*#")
        v = {{150, 0.05, 1.08, 0.78, 0.8, 0.73, 1.0, 0.02, 9.25, 1.03, 1.49, 0.81, 4.98, 10, 500}};
      else
        throw std::invalid_argument("unknown Table 3.3 column '" + column + "'");
      if (!literal)
        {
          // The decimal reading of λ_c (see the header).
          if (column == "case 1b" || column == "case 2b" || column == "case 12b")
            v[4] = 0.113;
          if (column == "case 2a*#")
            v[4] = 0.08;
        }
      return Parameters::from_vector(v);
    }
  } // namespace dafalias_manzari
} // namespace fracas
