#!/bin/bash
# Four-point bending, session 17: the extra fine nonlocal beam (0.3125 mm, R/h = 8.3) at IMPL-EX
# error tolerance 0.01, half of session 16's. Session 16's run at 0.02 forced 1030 steps at the
# minimum step and closed its energy balance only to 1 %; its dissipation to 0.5 mm was 7.8 %
# below fine's. This run says whether that was the load-step error. The table joins it to session
# 15's nonlocal runs at tolerance 0.01 (sx01_*: coarse, medium, 0.8333, fine, 0.5 mm) and, for
# comparison, session 16's extra fine run at 0.02.
#   bash scripts/four_point_bending_session17.sh [build/fracas]   (OUT=output/fpb17; reads
#     OUT15=output/fpb15 from scripts/four_point_bending_session15.sh and OUT16=output/fpb16 from
#     scripts/four_point_bending_session16.sh); TABLES_ONLY=1 rebuilds the table.
#   PROBE=1 instead runs the minimum-step probe: the extra fine beam at tolerance 0.02 with Minimum step 1e-8
#     (10x smaller) to an opening of 0.13 mm (beam_to_opening), and writes
#     results/four_point_bending_min_step_probe.csv (scripts/four_point_bending_min_step_probe.py).
# Time on one core (the other one busy most of the time), build of ad7dfd9: 110 min (13 839 steps).
# Writes results/four_point_bending_nonlocal_tolerance_0p01.{csv,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb17}
OUT15=${OUT15:-output/fpb15}
OUT16=${OUT16:-output/fpb16}
source scripts/four_point_bending_lib.sh
if [ -n "$PROBE" ]; then
  beam_to_opening 0.13
  mkdir -p $OUT/probe_min1e-8
  [ -n "$TABLES_ONLY" ] || nice -n 5 $FRACAS prm/four_point_bending.prm --output-dir $OUT/probe_min1e-8 \
    --set "Scene/Four point bending/Mesh=extra fine" "${BEAM[@]}" \
    --set "${Q}Minimum step=$(/usr/bin/python3 -c "print('%.12g' % (1e-8 / 0.13))")" > $OUT/probe_min1e-8.log
  /usr/bin/python3 scripts/four_point_bending_min_step_probe.py $OUT15 $OUT16 $OUT results/four_point_bending_min_step_probe.csv
  exit 0
fi
if [ -z "$TABLES_ONLY" ]; then
  study sx01_xfine extra_fine staggered_nonlocal 0.0003125 $SP "${OC[@]}" --set "${Q}IMPL-EX error tolerance=0.01" --set "$I"
fi
runs=()
for r in coarse:coarse medium:medium h0p8333:custom:h0.8333 fine:fine h0p5:custom:h0.5; do
  IFS=: read -r name mesh label <<< "$r"
  runs+=(--run "${label:-$mesh},staggered_nonlocal_opening_error_0.01_imperfection,0.3125,1:$OUT15/sx01_$name/staggered_nonlocal-$mesh")
done
runs+=(--run "extra_fine,staggered_nonlocal_opening_error_0.01_imperfection,0.3125,1:$OUT/sx01_xfine/staggered_nonlocal-extra_fine")
runs+=(--run "extra_fine,staggered_nonlocal_opening_error_0.02_imperfection,0.3125,1:$OUT16/si02_xfine/staggered_nonlocal-extra_fine")
require_runs "${runs[@]}"
T="bash scripts/four_point_bending_session17.sh, build of $(git rev-parse --short HEAD); nonlocal, spreader 0.505, opening + error control, bump 1 % of the depth"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py --localization --opening-mm 0.1,0.12,0.15,0.2,0.3 \
  --csv results/four_point_bending_nonlocal_tolerance_0p01.csv --png results/four_point_bending_nonlocal_tolerance_0p01.png \
  --overlay --title "$T" --label "staggered_nonlocal_opening_error_0.01_imperfection=nonlocal, tolerance 0.01" \
  --label "staggered_nonlocal_opening_error_0.02_imperfection=nonlocal, tolerance 0.02" \
  --group medium,h0.8333,fine,h0.5,extra_fine --group fine,h0.5,extra_fine "${runs[@]}"
