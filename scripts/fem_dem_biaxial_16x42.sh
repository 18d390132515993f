#!/bin/bash
# Example (d) with its DEM cells (prm/fem_dem_biaxial.prm) on the 16 x 42 mesh (h = 2.5 mm), where the same scene with
# Dafalias-Manzari points forms a mesh-dependent band (results/fem_dem_biaxial_dm.md): local and nonlocal, damped
# (Mass damping = 100, affine), at the prm's rate to 10 %. The nonlocal kernel is the prm's Gaussian (l = 3.375 mm)
# cut at 3 l (Nonlocal radius = 10.125 mm): cut at 2 l, its weights have a negative eigenvalue on this mesh (-0.0074).
# About 40 min per run, two at once on two cores (a third, the wide mixed kernel, after them). Then the analysis of scripts/fem_dem_biaxial_dm.py, with the band of
# the increment from 1 % (the cell peaks on a noisy plateau from about 0.5 %) to the end.
#   bash scripts/fem_dem_biaxial_16x42.sh        ANALYSE_ONLY=1 bash scripts/fem_dem_biaxial_16x42.sh
set -euo pipefail
source scripts/fem_dem_biaxial_lib.sh
S="Scene/Fem dem biaxial"
OUT=${OUT:-out-fem-dem/biaxial_long_16x42_affine100}
mkdir -p "$OUT"
if [ -z "${ANALYSE_ONLY:-}" ]; then
  JOBS=2
  biaxial_spawn "16x42 local" "$OUT/16x42_local" 16x42 local 0.10 1 --set "$S/Mass damping=100" \
    --set "$S/Damping reference=affine"
  biaxial_spawn "16x42 nonlocal" "$OUT/16x42_nonlocal" 16x42 nonlocal 0.10 1 --set "$S/Mass damping=100" \
    --set "$S/Damping reference=affine" --set "Material model/Nonlocal strain increment/Nonlocal radius=10.125e-3"
  # session 27's third run: the wide mixed kernel of results/fem_dem_biaxial_dm_l6p75_m0p9.md (l = 6.75 mm cut at
  # 3 l, Nonlocal fraction 0.9), in its own directory
  N="Material model/Nonlocal strain increment"
  biaxial_spawn "16x42 nonlocal wide mixed" "$OUT-l6p75-m0p9/16x42_nonlocal" 16x42 nonlocal 0.10 1 \
    --set "$S/Mass damping=100" --set "$S/Damping reference=affine" --set "$N/Nonlocal radius=20.25e-3" \
    --set "$N/Gaussian length=6.75e-3" --set "$N/Nonlocal fraction=0.9"
  wait
fi
OUT="$OUT" MESHES=16x42 TAG=_dem_16x42 NONLOCAL="10.125e-3 3.375e-3" FROM=0.01 \
  LABEL="its 200-grain DEM cells (prm/fem_dem_biaxial.prm), 16 x 42, damped" \
  PRODUCER="bash scripts/fem_dem_biaxial_16x42.sh" /usr/bin/python3 scripts/fem_dem_biaxial_dm.py --analyse
if [ -f "$OUT-l6p75-m0p9/16x42_nonlocal/summary.json" ]; then
  OUT="$OUT-l6p75-m0p9" MESHES=16x42 REGS=nonlocal TAG=_dem_16x42_l6p75_m0p9 NONLOCAL="20.25e-3 6.75e-3" FRACTION=0.9 \
    FROM=0.01 LABEL="its 200-grain DEM cells, 16 x 42, damped, the wide mixed kernel" \
    PRODUCER="bash scripts/fem_dem_biaxial_16x42.sh" /usr/bin/python3 scripts/fem_dem_biaxial_dm.py --analyse
fi
