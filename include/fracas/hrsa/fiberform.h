#pragma once
// FiberForm unit cell, seed §5.2.4.2: randomly oriented fibres (step 1, RSA of cylinders) and
// cylindrical binders between the nearest points of fibres closer than the binder length (step 2).
#include <fracas/hrsa/packing.h>

namespace fracas::hrsa
{
  struct FiberFormOptions
  {
    double binder_length = 1.0; // surface-to-surface distance below which two fibres are bonded
    double binder_radius = 0.3;
  };

  struct FiberFormReport
  {
    long   binders = 0;
    long   fibres_with_two_or_more_bonds = 0;
    long   fibres = 0;
  };

  /** Step 2: for every pair of fibres (phase 1 cylinders/spherocylinders, nearest periodic image)
   *  whose axis segments are closer than r1 + r2 + binder_length, add a binder cylinder (phase 2)
   *  joining the nearest points of the two axes. Appended to cell.inclusions. */
  FiberFormReport add_binders(UnitCell &cell, const FiberFormOptions &options);
} // namespace fracas::hrsa
