#!/bin/bash
# Session 27's four sets of example (d)'s scene with Dafalias-Manzari points (scripts/fem_dem_biaxial_dm.py; each set runs
# what is missing in its OUT, then writes results/fem_dem_biaxial_dm<TAG>.{md,csv,png}, _curves.csv, _contours.png):
#   A  local and nonlocal, the prm's kernel (Gaussian l = 3.375 mm cut at 3 l), eq. 2.58 as the seed writes it (m = 1),
#      six meshes coarse to 32 x 84                                             -> results/fem_dem_biaxial_dm.*
#   B  nonlocal, the same kernel, Nonlocal fraction m = 0.9, fine to 32 x 84    -> _m0p9
#   W  nonlocal, a Gaussian twice as wide (l = 6.75 mm cut at 3 l), m = 1, fine to 24 x 63 -> _l6p75
#   C  nonlocal, the wide Gaussian, m = 0.9, fine to 32 x 84                    -> _l6p75_m0p9
#   T  nonlocal on 24 x 63, the prm's Gaussian cut at 2 l (prm/fem_dem_biaxial.prm's R = 6.75 mm), m = 1, at the
#      set's time step and at half of it                                        -> _cut2l, _cut2l_half_dt
# About 45 min of runs on two cores from scratch (the 32 x 84 runs take 6-12 min each); ANALYSE_ONLY=1 only re-tabulates.
set -euo pipefail
A=${ANALYSE_ONLY:+--analyse}
PY="/usr/bin/python3 scripts/fem_dem_biaxial_dm.py ${A}"
FINE="fine 16x42 24x63 32x84"
$PY
FRACTION=0.9 REGS=nonlocal MESHES="$FINE" OUT=out-fem-dem/biaxial_dm_m0p9 TAG=_m0p9 $PY
NONLOCAL="20.25e-3 6.75e-3" REGS=nonlocal MESHES="fine 16x42 24x63" OUT=out-fem-dem/biaxial_dm_l6p75 TAG=_l6p75 $PY
NONLOCAL="20.25e-3 6.75e-3" FRACTION=0.9 REGS=nonlocal MESHES="$FINE" OUT=out-fem-dem/biaxial_dm_l6p75_m0p9 \
  TAG=_l6p75_m0p9 $PY
NONLOCAL="6.75e-3 3.375e-3" REGS=nonlocal MESHES=24x63 OUT=out-fem-dem/biaxial_dm_cut2l TAG=_cut2l $PY
NONLOCAL="6.75e-3 3.375e-3" DT_FACTOR=0.5 REGS=nonlocal MESHES=24x63 OUT=out-fem-dem/biaxial_dm_cut2l_half_dt \
  TAG=_cut2l_half_dt $PY
