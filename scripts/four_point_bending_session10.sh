#!/bin/bash
# Four-point bending, session 10: the staggered nonlocal operator with 'Nonlocal iterations' (the
# share recomputed within each load step until it converges, Time integrator/Quasi-static newton)
# against session 9's staggered runs (results/four_point_bending_spreader.csv), spreader b = 0.505,
# IMPL-EX, m = 1 (the seed's operator) and m = 2. About 1 h 15 min on one core (each extra fine run
# about 25 min); TABLES_ONLY=1 rebuilds the tables from $OUT.
#   bash scripts/four_point_bending_session10.sh [build/fracas]      (OUT=output/fpb10 by default)
# Writes results/four_point_bending_nonlocal_iterations.csv (every run, with the passes per step),
# results/four_point_bending_nonlocal_iterations.png (load-displacement, iterated solid, session
# 9's staggered dashed) and results/four_point_bending_nonlocal_iterations_band.csv (the crack's
# inelastic opening and the cells that carry it).
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb10}
source scripts/four_point_bending_lib.sh
SP="--plates spreader --spreader-pivot 0.505"
NI="Time integrator/Quasi-static newton/Nonlocal iterations=100"
NT="Time integrator/Quasi-static newton/Nonlocal tolerance=1e-6"
M2="${M}Over-nonlocal factor=2"
if [ -z "$TABLES_ONLY" ]; then
  study it6_c coarse staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT"
  study it6_m2c coarse staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT" --set "$M2"
  study it6_m1 medium staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT"
  study it6_m2 medium staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT" --set "$M2"
  study it6_m1f fine staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT"
  study it6_m2f fine staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT" --set "$M2"
  study it6_m1xf extra_fine staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT"
  study it6_m2xf extra_fine staggered_nonlocal 0.0003125 $SP --set "$NI" --set "$NT" --set "$M2"
  # the step: 0.078 um on the medium mesh
  study it6_m2_78 medium staggered_nonlocal 0.000078125 $SP --set "$NI" --set "$NT" --set "$M2"
  study it6_m1_78 medium staggered_nonlocal 0.000078125 $SP --set "$NI" --set "$NT"
  # rescaling on the extra fine mesh at half the step (0.156 um): is its 0.3125 um divergence the step's?
  study r156_xf extra_fine rescaling 0.00015625 $SP
fi
runs=()
for m in coarse:it6_c:it6_m2c medium:it6_m1:it6_m2 fine:it6_m1f:it6_m2f extra_fine:it6_m1xf:it6_m2xf; do
  IFS=: read -r mesh d1 d2 <<< "$m"
  runs+=(--run "$mesh,staggered_nonlocal_iterated,0.3125,1:$OUT/$d1/staggered_nonlocal-$mesh")
  runs+=(--run "$mesh,staggered_nonlocal_iterated,0.3125,2:$OUT/$d2/staggered_nonlocal-$mesh")
done
runs+=(--run "medium,staggered_nonlocal_iterated,0.078125,1:$OUT/it6_m1_78/staggered_nonlocal-medium")
runs+=(--run "medium,staggered_nonlocal_iterated,0.078125,2:$OUT/it6_m2_78/staggered_nonlocal-medium")
runs+=(--run "extra_fine,rescaling,0.15625,1:$OUT/r156_xf/rescaling-extra_fine")
CSV=results/four_point_bending_nonlocal_iterations.csv
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv $CSV "${runs[@]}"
/usr/bin/python3 scripts/four_point_bending_nonlocal_iterations.py --csv $CSV \
  --staggered results/four_point_bending_spreader.csv --png results/four_point_bending_nonlocal_iterations.png \
  --band results/four_point_bending_nonlocal_iterations_band.csv "${runs[@]}"
