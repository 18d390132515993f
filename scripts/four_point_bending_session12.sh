#!/bin/bash
# Four-point bending, session 12: the geometric imperfection (Scene/Four point bending/Imperfection
# depth fraction = 0.01: the depth 1 % smaller at midspan in a cosine bump of half width 5 mm, the
# same function of x on every mesh) decides where the crack localizes. Without it, the rescaled fine
# beam under opening + error control spreads its damage over the whole constant-moment zone
# (damage 0.6 in every bottom cell) before one crack localizes at the right loading point, and its
# peak is 373.6 N against 343.2 / 345.7 N on coarse / medium (session 11); under displacement control
# at 0.078 um the same beam localizes earlier (damage 0.4 elsewhere, 341.5 N). The runs here:
# rescaling, the seed's staggered nonlocal share (Nonlocal iterations = 0) and no regularization on
# coarse / medium / fine under opening + IMPL-EX error control (Minimum step 1e-7) at the tolerances
# below; spreader b = 0.505, IMPL-EX, 0.3125 um base steps, one rank; and, for comparison, the
# session-11 rescaled runs without the bump (unif_*).
#   bash scripts/four_point_bending_session12.sh [build/fracas]     (OUT=output/fpb12 by default)
#   ONLY="name ..." runs the named ones only; TABLES_ONLY=1 rebuilds the tables.
# About 1 h on one core (the nonlocal fine run 10 min, disp_fine 12 min, the rescaled fine runs 2-3 min
# each) plus the extra fine runs (more than an hour each; neither finished in session 12).
# Writes results/four_point_bending_imperfection.{csv,png} and the rescaled fine beam's bottom row of
# cells, results/four_point_bending_imperfection_bottom_row.csv.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb12}
source scripts/four_point_bending_lib.sh
# SP (spreader), Q, OC (opening + error control) and I (the bump): scripts/four_point_bending_lib.sh
# name:method:tolerance:mesh:imperfection(1/0)
RUNS=""
for mesh in coarse medium fine; do
  for tol in 05 02 01; do RUNS="$RUNS i${tol}_$mesh:rescaling:$tol:$mesh:1"; done
  RUNS="$RUNS si02_$mesh:staggered_nonlocal:02:$mesh:1 ni02_$mesh:none:02:$mesh:1 unif05_$mesh:rescaling:05:$mesh:0"
done
# extra fine (R/h = 8.3): rescaling and the seed's staggered share at tolerance 0.02
RUNS="$RUNS i02_extra_fine:rescaling:02:extra_fine:1 si02_extra_fine:staggered_nonlocal:02:extra_fine:1"
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
if [ -z "$TABLES_ONLY" ]; then
  for r in $RUNS; do
    IFS=: read -r name method tol mesh imp <<< "$r"
    extra=(); [ $imp = 1 ] && extra=(--set "$I")
    if wanted $name; then
      study $name $mesh $method 0.0003125 $SP "${OC[@]}" --set "${Q}IMPL-EX error tolerance=0.$tol" "${extra[@]}"
    fi
  done
  # the bump under displacement control at 0.078 um steps (session 9's rescaling setting), medium
  if wanted id_medium; then study id_medium medium rescaling 0.000078125 $SP --set "$I"; fi
  # session 9's s505_78f redone (fine, no bump, displacement control at 0.078 um), for its bottom row
  if wanted disp_fine; then study disp_fine fine rescaling 0.000078125 $SP; fi
  if [ -n "$ONLY" ]; then exit 0; fi
fi
runs=()
for r in $RUNS; do
  IFS=: read -r name method tol mesh imp <<< "$r"
  d=$OUT/$name/$method-$mesh
  tag=${method}_opening_error_0.$tol; [ $imp = 1 ] && tag=${tag}_imperfection
  # a run stopped before its end (no summary.json; the md says which) is tabled up to where it got
  if [ -f $d/summary.json ]; then runs+=(--run "$mesh,$tag,0.3125,1:$d")
  elif [ -f $d/history.csv ]; then runs+=(--run "$mesh,${tag}_stopped,0.3125,1:$d"); fi
done
[ -f $OUT/id_medium/rescaling-medium/summary.json ] && \
  runs+=(--run "medium,rescaling_displacement_control_imperfection,0.078125,1:$OUT/id_medium/rescaling-medium")
L=(--label "rescaling_displacement_control_imperfection=rescaling, bump, displacement control")
for t in 05 02 01; do
  L+=(--label "rescaling_opening_error_0.${t}_imperfection=rescaling, bump, tol 0.$t")
  L+=(--label "staggered_nonlocal_opening_error_0.${t}_imperfection=nonlocal (seed share), bump, tol 0.$t")
  L+=(--label "staggered_nonlocal_opening_error_0.${t}_imperfection_stopped=nonlocal (seed share), bump, tol 0.$t, stopped")
  L+=(--label "rescaling_opening_error_0.${t}_imperfection_stopped=rescaling, bump, tol 0.$t, stopped")
  L+=(--label "none_opening_error_0.${t}_imperfection=none, bump, tol 0.$t")
  L+=(--label "rescaling_opening_error_0.$t=rescaling, no bump, tol 0.$t")
done
T="bash scripts/four_point_bending_session12.sh, build of $(git rev-parse --short HEAD); spreader 0.505, IMPL-EX, opening + error control, bump 1 % of the depth"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py --localization --opening-mm 0.1,0.12,0.15,0.2,0.3 \
  --csv results/four_point_bending_imperfection.csv \
  --png results/four_point_bending_imperfection.png --title "$T" "${L[@]}" "${runs[@]}"
/usr/bin/python3 scripts/four_point_bending_bottom_row.py --csv results/four_point_bending_imperfection_bottom_row.csv \
  --run "fine no bump opening+error 0.05:$OUT/unif05_fine/rescaling-fine" \
  --run "fine no bump displacement 0.078um:$OUT/disp_fine/rescaling-fine" \
  --run "fine bump opening+error 0.02:$OUT/i02_fine/rescaling-fine"
