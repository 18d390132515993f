#pragma once
// The constitutive-law rescaling operator (seed §4.3.2, eqs. 4.46-4.53).
//
// ]k_s[ = (h_e / h_ref) k_s. The seed prints h_r / h_e (eq. 4.52); seed_notes item 3 settles the
// direction by eq. 4.47: the energy per unit crack area h_e int sigma dk_s must equal
// G_f = h_ref int g dk_s for every element size, so a coarser element must soften faster in its
// own strain, i.e. the law is evaluated at the softening strain *magnified* by h_e / h_ref.
// h_e is MaterialInputs::element_size (sqrt(area) in 2D, cbrt(volume) in 3D).
//
// Snap-back. In the element's own strain the rescaled softening branch has slope
// dsigma/drho = a E_t / (1 - (a - 1) |E_t| / E) with a = h_e / h_ref and E_t the slope of the
// reference law; it turns vertical and then snaps back at a = 1 + E / |E_t|max, i.e. for
// h_e >= h_ref (1 + E / |E_t|max). For the bilinear law this is h_ref k1 / k0 = 2 E G_f / S0^2,
// the classical crack-band limit. Such elements are refused.
#include <fracas/material/damage_law.h>

namespace fracas
{
  namespace damage
  {
    class RescalingOperator
    {
    public:
      /** h_ref (m), the element size the law was calibrated on. */
      explicit RescalingOperator(double reference_element_size = 1.);

      double reference_element_size() const { return h_ref; }

      /** a = h_e / h_ref, eq. 4.53 with seed_notes item 3. */
      double factor(double element_size) const { return element_size / h_ref; }

      /** The largest h_e (exclusive) for which the law along a direction with onset k0 and failure
          k1 does not snap back: h_ref (1 + 1 / max(|E_t| / E)). */
      double largest_admissible_element_size(const DamageLaw &law, double k0, double k1) const;

    private:
      double h_ref;
    };
  } // namespace damage
} // namespace fracas
