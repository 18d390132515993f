#!/bin/bash
# Four-point bending, session 16: the extra fine mesh (0.3125 mm: R/h = 8.3, h_ref/h = 8.3) with
# session 15's settings (bump, spreader b = 0.505, opening + IMPL-EX error control at tolerance
# 0.02, 0.3125 um base steps), for staggered nonlocal, rescaling and no regularization, so that
# each method is seen on three meshes spanning 4x in h that lie inside its window:
# rescaling coarse / medium / fine (h_ref/h = 1-4), nonlocal medium / fine / extra fine
# (R/h = 2-8). The table joins these runs to session 15's five meshes.
#   bash scripts/four_point_bending_session16.sh [build/fracas]   (OUT=output/fpb16; session 15's
#     runs are read from OUT15=output/fpb15: bash scripts/four_point_bending_session15.sh makes them)
#   ONLY="name ..." runs the named ones only (si02_xfine i02_xfine ni02_xfine); TABLES_ONLY=1
#   rebuilds the table.
# Time on one core, build of 7167951 (one factorization per step): nonlocal about 1.5 h,
# rescaling and none about 30 min each.
# Writes results/four_point_bending_six_meshes.{csv,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb16}
OUT15=${OUT15:-output/fpb15}
source scripts/four_point_bending_lib.sh
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
for m in si02:staggered_nonlocal i02:rescaling ni02:none; do
  IFS=: read -r p method <<< "$m"
  if [ -z "$TABLES_ONLY" ] && wanted ${p}_xfine; then
    study ${p}_xfine extra_fine $method 0.0003125 $SP "${OC[@]}" --set "${Q}IMPL-EX error tolerance=0.02" --set "$I"
  fi
done
[ -n "$ONLY" ] && exit 0
runs=()
for m in si02:staggered_nonlocal i02:rescaling ni02:none; do
  IFS=: read -r p method <<< "$m"
  for r in coarse:coarse medium:medium h0p8333:custom:h0.8333 fine:fine h0p5:custom:h0.5; do
    IFS=: read -r name mesh label <<< "$r"
    runs+=(--run "${label:-$mesh},${method}_opening_error_0.02_imperfection,0.3125,1:$OUT15/${p}_$name/$method-$mesh")
  done
  runs+=(--run "extra_fine,${method}_opening_error_0.02_imperfection,0.3125,1:$OUT/${p}_xfine/$method-extra_fine")
done
require_runs "${runs[@]}"
T="bash scripts/four_point_bending_session16.sh, build of $(git rev-parse --short HEAD); spreader 0.505, opening + error control 0.02, bump 1 % of the depth"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py --localization --opening-mm 0.1,0.12,0.15,0.2,0.3 \
  --csv results/four_point_bending_six_meshes.csv --png results/four_point_bending_six_meshes.png \
  --overlay --title "$T" --label "staggered_nonlocal_opening_error_0.02_imperfection=nonlocal (seed share)" \
  --label "rescaling_opening_error_0.02_imperfection=rescaling" --label "none_opening_error_0.02_imperfection=none" \
  --group medium,h0.8333,fine,h0.5,extra_fine --group fine,h0.5,extra_fine "${runs[@]}"
