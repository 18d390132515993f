#pragma once
// Shared small cell for the FEM x DEM tests: 100 grains generated at 416 kPa (a few seconds). The
// diameters are narrowed to 0.8-1.0 mm so that 100 grains fill a periodic cell at least three
// cut-offs wide (the seed's 0.43-1.18 mm range needs about 200 grains for that).
#include <fracas/femdem/dem_rve.h>

inline fracas::femdem::DemCellSettings small_cell(const unsigned int removed = 0)
{
  fracas::femdem::DemCellSettings s;
  s.n_grains                        = 100;
  s.d_min                           = 0.8e-3;
  s.d_max                           = 1.0e-3;
  s.uniform_volume                  = false;
  s.seed                            = 3;
  s.pressure                        = 416e3;
  s.grains_removed                  = removed;
  s.relax.unbalanced_force_tolerance = 0.02;
  s.relax.max_steps                 = 20000;
  s.apply_steps                     = 20;
  s.max_increment                   = 5e-4;
  s.where                           = "test";
  return s;
}
