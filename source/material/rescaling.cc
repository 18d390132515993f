// Constitutive-law rescaling operator, seed eqs. 4.46-4.53 (see rescaling.h).
#include <fracas/material/rescaling.h>

#include <limits>
#include <stdexcept>

namespace fracas
{
  namespace damage
  {
    RescalingOperator::RescalingOperator(const double reference_element_size)
      : h_ref(reference_element_size)
    {
      if (!(h_ref > 0.))
        throw std::invalid_argument("the reference element size must be positive");
    }

    double RescalingOperator::largest_admissible_element_size(const DamageLaw &law,
                                                              const double     k0,
                                                              const double     k1) const
    {
      const double m = law.max_softening_slope_ratio(k0, k1); // |E_t|max / E
      return m > 0. ? h_ref * (1. + 1. / m) : std::numeric_limits<double>::infinity();
    }
  } // namespace damage
} // namespace fracas
