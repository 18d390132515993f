#pragma once
// Sphere packs following a sieve curve (seed §5.2.4.5, Fig. 5.12): percent passing by mass
// (= by volume for one grain density) against grain size.
#include <fracas/hrsa/packing.h>

#include <vector>

namespace fracas::hrsa
{
  struct SieveCurve
  {
    std::vector<double> size;    // increasing grain diameters
    std::vector<double> passing; // fraction (0..1) of the mass finer than size, increasing

    /** Fraction passing at diameter D (linear in log D between points). */
    double passing_at(double D) const;
    /** Diameter at which fraction p passes (inverse). */
    double size_at(double p) const;
    double D50() const { return size_at(0.5); }
    double Cu() const { return size_at(0.6) / size_at(0.1); }
  };

  /** A Nevada-sand-like curve: log-normal by mass with median D50 and D60/D10 = Cu, cut at
   *  1 % and 99 % passing. Synthetic (the seed's laboratory points are not in the text). */
  SieveCurve lognormal_sieve_curve(double D50, double Cu, int points = 21);

  /** Diameters whose volume-weighted distribution follows the curve, drawn until their total
   *  volume reaches total_volume; sorted largest first (the seed: larger first packs denser). */
  std::vector<double> draw_grain_diameters(const SieveCurve &curve, double total_volume, Rng &rng);

  /** Percent passing of a set of spheres, evaluated at the curve's sizes. */
  std::vector<double> measured_passing(const SieveCurve &curve, const std::vector<double> &diameters);

  struct SievePackReport
  {
    RsaReport           rsa;
    std::vector<double> placed_diameters;
  };

  /** RSA of the drawn diameters in order (each tried trials_per_inclusion times, discarded if it
   *  finds no place). Stops at max_failed_inclusions consecutive discards. */
  SievePackReport sieve_pack(Packer &packer, const std::vector<double> &diameters, const RsaOptions &options,
                             Rng &rng);
} // namespace fracas::hrsa
