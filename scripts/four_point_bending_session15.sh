#!/bin/bash
# Four-point bending, session 15: the seed's staggered nonlocal share on meshes that resolve its
# radius, and rescaling and no regularization on the same meshes. Session 12's runs (bump, opening + IMPL-EX error control at tolerance 0.02,
# spreader b = 0.505, 0.3125 um base steps) on coarse / medium / fine (R/h = 1.04 / 2.1 / 4.2)
# redone, plus two custom meshes between and below them: h = 0.8333 mm (R/h = 3.1) and h = 0.5 mm
# (R/h = 5.2). The extra fine mesh (0.3125 mm, R/h = 8.3) did not finish in over an hour in
# session 12; 0.5 mm is the finest that does here.
#   bash scripts/four_point_bending_session15.sh [build/fracas]     (OUT=output/fpb15 by default)
#   ONLY="name ..." runs the named ones only; TABLES_ONLY=1 rebuilds the table.
# About 1 h on one core (nonlocal 0.5 mm: about 35 min; nonlocal fine 6 min; the rest 1-10 min each).
# Names: s* staggered nonlocal, i* rescaling, n* no regularization (session 12's naming).
# Also the nonlocal runs at IMPL-EX error tolerance 0.01 (sx01_*), to see whether the spreads at
# 0.02 are those of the load steps (about 45 min more, 0.5 mm the most).
# Writes results/four_point_bending_nonlocal_meshes.{csv,png} (tolerance 0.02, all methods) and
# results/four_point_bending_nonlocal_meshes_tolerance.{csv,png} (nonlocal, 0.02 and 0.01).
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb15}
source scripts/four_point_bending_lib.sh
# SP (spreader), Q, OC (opening + error control) and I (the bump): scripts/four_point_bending_lib.sh
H="Scene/Four point bending/Element size"
# name:method:tolerance:mesh:table name:element size (custom only)
RUNS=""
for m in si02:staggered_nonlocal:02 i02:rescaling:02 ni02:none:02 sx01:staggered_nonlocal:01; do
  IFS=: read -r p method tol <<< "$m"
  RUNS="$RUNS ${p}_coarse:$method:$tol:coarse:coarse: ${p}_medium:$method:$tol:medium:medium:
        ${p}_h0p8333:$method:$tol:custom:h0.8333:8.333333333e-4 ${p}_fine:$method:$tol:fine:fine:
        ${p}_h0p5:$method:$tol:custom:h0.5:5e-4"
done
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
runs=() tol_runs=()
for r in $RUNS; do
  IFS=: read -r name method tol mesh label h <<< "$r"
  extra=(); [ -n "$h" ] && extra=(--set "$H=$h")
  if [ -z "$TABLES_ONLY" ] && wanted $name; then
    study $name $mesh $method 0.0003125 $SP "${OC[@]}" --set "${Q}IMPL-EX error tolerance=0.$tol" --set "$I" "${extra[@]}"
  fi
  d=$OUT/$name/$method-$mesh
  spec="$label,${method}_opening_error_0.${tol}_imperfection,0.3125,1:$d"
  if [ -f $d/summary.json ]; then
    [ $tol = 02 ] && runs+=(--run "$spec")
    [ $method = staggered_nonlocal ] && tol_runs+=(--run "$spec")
  fi
done
[ -n "$ONLY" ] && exit 0
T="bash scripts/four_point_bending_session15.sh, build of $(git rev-parse --short HEAD); spreader 0.505, opening + error control 0.02, bump 1 % of the depth"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py --localization --opening-mm 0.1,0.12,0.15,0.2,0.3 \
  --csv results/four_point_bending_nonlocal_meshes.csv --png results/four_point_bending_nonlocal_meshes.png \
  --overlay --title "$T" --label "staggered_nonlocal_opening_error_0.02_imperfection=nonlocal (seed share)" \
  --label "rescaling_opening_error_0.02_imperfection=rescaling" --label "none_opening_error_0.02_imperfection=none" \
  --group medium,h0.8333,fine --group h0.8333,fine,h0.5 --group medium,h0.8333,fine,h0.5 "${runs[@]}"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py --localization --opening-mm 0.1,0.12,0.15,0.2,0.3 \
  --csv results/four_point_bending_nonlocal_meshes_tolerance.csv \
  --png results/four_point_bending_nonlocal_meshes_tolerance.png --overlay \
  --title "${T/opening + error control 0.02/opening + error control 0.02 (solid) and 0.01 (dashed)}" \
  --label "staggered_nonlocal_opening_error_0.02_imperfection=nonlocal, tol 0.02" \
  --label "staggered_nonlocal_opening_error_0.01_imperfection=nonlocal, tol 0.01" \
  --group medium,h0.8333,fine --group medium,h0.8333,fine,h0.5 "${tol_runs[@]}"
