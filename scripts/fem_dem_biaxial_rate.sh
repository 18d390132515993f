#!/bin/bash
# FEM x DEM example (d): what makes the biaxial field top-heavy, the coarse inertia or the cells' relaxation?
# The coarse local run of prm/fem_dem_biaxial.prm to 4 % axial strain in five cases, two at a time:
#   slow1, slow3, slow9       the prm's rate (3.5 % in 0.3 s) and 1/3, 1/9 of it (the loading time x3, x9; the same
#                             mass scaling, time step and DEM settings, so 9x the DEM relaxation per unit strain too)
#   slow9_apply2_min2         1/9 of the rate with the cells' Apply steps and Minimum relaxation steps 10 -> 2
#                             (less relaxation per coarse step: about a third of slow9's DEM steps per unit strain)
#   slow1_min180              the prm's rate with Minimum relaxation steps 10 -> 180 (about as many DEM steps per
#                             unit strain as slow9, with the coarse inertia of slow1)
# then the profile of the row-mean compressive strain over the height (scripts/fem_dem_biaxial_rate.py).
#   bash scripts/fem_dem_biaxial_rate.sh     # CASES="slow1 slow3 ..." FINAL=0.04 JOBS=2 OUT=out-fem-dem/biaxial_rate
#   ANALYSE_ONLY=1 bash scripts/fem_dem_biaxial_rate.sh
set -euo pipefail
source scripts/fem_dem_biaxial_lib.sh
FINAL=${FINAL:-0.04}
CASES=${CASES:-slow1 slow3 slow9 slow9_apply2_min2 slow1_min180}
JOBS=${JOBS:-2}
OUT=${OUT:-out-fem-dem/biaxial_rate}
D="Material model/Rve-driven/RVE 1/DEM"
RES=${RES:-results}
mkdir -p "$OUT" "$RES"
if [ -z "${ANALYSE_ONLY:-}" ]; then
  for c in $CASES; do
    k=${c#slow}; k=${k%%_*}
    extra=()
    case $c in
      *_apply2_min2) extra=(--set "$D/Apply steps=2" --set "$D/Minimum relaxation steps=2") ;;
      *_min180) extra=(--set "$D/Minimum relaxation steps=180") ;;
    esac
    biaxial_spawn "$c" "$OUT/coarse_local_$c" coarse local "$FINAL" "$k" "${extra[@]}"
  done
  wait
fi
/usr/bin/python3 scripts/fem_dem_biaxial_rate.py "$OUT" "$RES" $CASES
