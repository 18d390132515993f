#!/bin/bash
# Regenerates the session-7 four-point bending results (results/four_point_bending.md, issue 5):
#   results/four_point_bending_surface_expansion.{csv,png}  (Damage surface expansion = minimal volume)
#   results/four_point_bending_session7.csv                 (extra fine rescaling, m = 2 half-step check)
# Hinged plates. The runs take about 2.5 h on one core (the 0.078 um extra fine rescaling run alone
# ~45 min); with TABLES_ONLY=1 only the tables and the figure are rebuilt from the outputs under
# OUT (default output/fpb7).
#     bash scripts/four_point_bending_session7.sh [build/fracas]
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb7}
source scripts/four_point_bending_lib.sh
if [ -z "$TABLES_ONLY" ]; then
  study mv_nl coarse,medium,fine,extra_fine staggered_nonlocal 0.0003125 --set "$MV"
  study mv_m2 coarse,medium,fine,extra_fine staggered_nonlocal 0.0003125 --set "$MV" --set "${M}Over-nonlocal factor=2"
  study mv_resc coarse,medium,fine,extra_fine rescaling 0.0003125 --set "$MV"
  study xf_resc312 extra_fine rescaling 0.0003125 --set "$SEED"
  study xf_resc78 extra_fine rescaling 0.000078125 --set "$SEED"
  study m2_half medium,fine staggered_nonlocal 0.00015625 --set "${M}Over-nonlocal factor=2" --set "$SEED"
fi
runs=()
for m in coarse medium fine extra_fine; do runs+=(--run "$m,staggered_nonlocal,0.3125,1:$OUT/mv_nl/staggered_nonlocal-$m"); done
fig=("${runs[@]}")
for m in coarse medium fine extra_fine; do runs+=(--run "$m,staggered_nonlocal,0.3125,2:$OUT/mv_m2/staggered_nonlocal-$m"); done
for m in coarse medium fine extra_fine; do runs+=(--run "$m,rescaling,0.3125,1:$OUT/mv_resc/rescaling-$m"); done
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv results/four_point_bending_surface_expansion.csv "${runs[@]}"
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv "$OUT/figure_rows.csv" \
  --png results/four_point_bending_surface_expansion.png --reference results/four_point_bending_curves.csv \
  --reference-method staggered_nonlocal --reference-label "eq. 4.30 (session 5)" \
  --title "nonlocal m = 1, hinged, 0.3125 um: minimal volume (solid, 7d6ba30) vs eq. 4.30 (dashed)" "${fig[@]}"
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv results/four_point_bending_session7.csv \
  --run "medium,staggered_nonlocal,0.15625,2:$OUT/m2_half/staggered_nonlocal-medium" \
  --run "fine,staggered_nonlocal,0.15625,2:$OUT/m2_half/staggered_nonlocal-fine" \
  --run "extra_fine,rescaling,0.3125,1:$OUT/xf_resc312/rescaling-extra_fine" \
  --run "extra_fine,rescaling,0.078125,1:$OUT/xf_resc78/rescaling-extra_fine"
