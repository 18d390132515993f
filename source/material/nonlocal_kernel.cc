// Bell kernel and normalized weights of the staggered nonlocal operator, seed eqs. 4.41-4.45.
#include <fracas/material/nonlocal_kernel.h>

#include <stdexcept>

namespace fracas
{
  namespace damage
  {
    double bell_weight(const double r, const double R)
    {
      if (!(R > 0.))
        throw std::invalid_argument("the nonlocal radius must be positive");
      if (r >= R)
        return 0.;
      const double q = 1. - r * r / (R * R);
      return q * q;
    }

    std::vector<double> normalized_weights(const std::vector<double> &distances, const double R)
    {
      std::vector<double> w(distances.size());
      double              sum = 0.;
      for (size_t j = 0; j < distances.size(); ++j)
        sum += (w[j] = bell_weight(distances[j], R));
      if (!(sum > 0.))
        throw std::invalid_argument("no point of the neighbourhood lies within the nonlocal radius");
      for (double &x : w)
        x /= sum;
      return w;
    }

    NonlocalShare nonlocal_share(const std::vector<double> &distances, const std::vector<double> &values,
                                 const unsigned int self, const double R)
    {
      if (values.size() != distances.size() || self >= distances.size())
        throw std::invalid_argument("nonlocal_share: inconsistent sizes");
      const std::vector<double> w = normalized_weights(distances, R);
      NonlocalShare             s;
      s.self_weight = w[self];
      s.share       = 0.;
      for (size_t j = 0; j < w.size(); ++j)
        if (j != self)
          s.share += w[j] * values[j];
      return s;
    }
  } // namespace damage
} // namespace fracas
