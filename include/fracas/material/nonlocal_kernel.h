#pragma once
// Point-level pieces of the staggered nonlocal operator (seed §4.3.1, eqs. 4.41-4.45) that a
// mesh-level operator (neighbour search, ghost values over MPI: not here) combines with the hook
// of OrthotropicDamageModel. Plain C++.
//
// For a point I with neighbours J (|x_I - xi_J| <= R, I itself included, eq. 4.43):
//   alpha*_IJ = alpha(r_IJ) / sum_K alpha(r_IK)                  (eq. 4.42, normalized over the
//                                                                  points that exist: boundaries)
//   <k_s(I)> = alpha*_II k_s(I; current) + sum_{J != I} alpha*_IJ  _n k_s(J)   (eq. 4.45, note 5)
// The operator writes alpha*_II into committed[nonlocal_self_weight] and the sum over J != I
// into committed[nonlocal_neighbour_share + #] of point I before the step.
#include <vector>

namespace fracas
{
  namespace damage
  {
    /** Bell-shaped weight, eq. 4.41: (1 - r^2/R^2)^2 for r < R, else 0. */
    double bell_weight(double r, double R);

    /** Normalized weights alpha* (eq. 4.42) for the distances from point I to the points of its
        neighbourhood (I itself at distance 0 included). They sum to 1; points at r >= R get 0. */
    std::vector<double> normalized_weights(const std::vector<double> &distances, double R);

    struct NonlocalShare
    {
      double self_weight = 1.; ///< alpha*_II
      double share       = 0.; ///< sum_{J != I} alpha*_IJ value_J
    };

    /** alpha*_II and the neighbours' share of a field (eq. 4.45) for point I at index self of
        distances/values (values: the neighbours' committed field, e.g. softening strain #). */
    NonlocalShare nonlocal_share(const std::vector<double> &distances,
                                 const std::vector<double> &values, unsigned int self, double R);
  } // namespace damage
} // namespace fracas
