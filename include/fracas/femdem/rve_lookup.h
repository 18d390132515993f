#pragma once
// Finding the rve-driven material (the DEM RVEs, their counters and per-point cells) behind a
// material that may be decorated: `nonlocal strain increment` (seed eq. 2.58) or `corotational`
// (eqs. 2.60-2.62). Both keep their base model's state variables first, so the base's per-point
// indices (slot, record id) stay valid on the decorated point's state.
#include <fracas/material/interface.h>
#include <fracas/rve/rve_driven.h>

namespace fracas::femdem
{
  /** The rve-driven material m is, or wraps; nullptr if there is none inside. */
  const rve::RveDriven<3> *rve_driven(const Material<3> &m);
} // namespace fracas::femdem
