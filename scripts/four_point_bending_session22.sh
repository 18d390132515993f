#!/bin/bash
# Four-point bending, session 22: the extra fine nonlocal beam (0.3125 mm, R/h = 8.3) to the end (0.5 mm) with
# Minimum step 1e-8, ten times smaller than sessions 16-17 (session 17 ran this only to an opening of 0.13 mm, the
# PROBE of scripts/four_point_bending_session17.sh). Session 16's run (Minimum step 1e-7) forced 1030 steps at the
# minimum step and dissipated 7.8 % less than fine; this run says how much of that is the minimum step.
# Tolerance 0.02 as in session 16. The extra fine run factorizes with CHOLMOD (Direct solver package = cholmod) and
# reuses the factors of an earlier tangent as a GMRES preconditioner (Reuse factorization, Linear tolerance 1e-12):
# the KLU factorization of the 35k-dof tangent was about half of every step (benchmarks/quasi_static_reuse_factorization.sh).
# Medium and fine are session 15's si02 runs redone with this build (KLU, a factorization per tangent, as there).
#   bash scripts/four_point_bending_session22.sh [fracas command]   (OUT=output/fpb22; ONLY="x8_xfine si02_medium
#     si02_fine" runs some; TABLES_ONLY=1 rebuilds the table). The extra fine run of the table ran on two ranks:
#     ONLY=x8_xfine bash scripts/four_point_bending_session22.sh scripts/fracas-np2
# Writes results/four_point_bending_min_step_1e-8.{csv,png} and _paths.csv (against session 17's probe).
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb22}
source scripts/four_point_bending_lib.sh
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
T02=(--set "${Q}IMPL-EX error tolerance=0.02" --set "$I")
if [ -z "$TABLES_ONLY" ]; then
  wanted x8_xfine && study x8_xfine extra_fine staggered_nonlocal 0.0003125 $SP "${OC[@]}" "${T02[@]}" \
    --set "${Q}Minimum step=1e-8" --set "${Q}Direct solver package=cholmod" \
    --set "${Q}Reuse factorization=true" --set "${Q}Linear tolerance=1e-12"
  for m in medium fine; do
    wanted si02_$m && study si02_$m $m staggered_nonlocal 0.0003125 $SP "${OC[@]}" "${T02[@]}"
  done
fi
[ -n "$ONLY" ] && exit 0
runs=(--run "medium,staggered_nonlocal_opening_error_0.02_imperfection,0.3125,1:$OUT/si02_medium/staggered_nonlocal-medium"
      --run "fine,staggered_nonlocal_opening_error_0.02_imperfection,0.3125,1:$OUT/si02_fine/staggered_nonlocal-fine"
      --run "extra_fine,staggered_nonlocal_opening_error_0.02_imperfection_min_step_1e-8,0.3125,1:$OUT/x8_xfine/staggered_nonlocal-extra_fine")
require_runs "${runs[@]}"
T="bash scripts/four_point_bending_session22.sh, build of $(git rev-parse --short HEAD); nonlocal, spreader 0.505, opening + error control 0.02, bump 1 % of the depth"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py --localization --opening-mm 0.1,0.12,0.15,0.2,0.3 \
  --csv results/four_point_bending_min_step_1e-8.csv --png results/four_point_bending_min_step_1e-8.png \
  --overlay --title "$T" --label "staggered_nonlocal_opening_error_0.02_imperfection=nonlocal, Minimum step 1e-7" \
  --label "staggered_nonlocal_opening_error_0.02_imperfection_min_step_1e-8=nonlocal, Minimum step 1e-8" \
  --group medium,fine,extra_fine "${runs[@]}"
/usr/bin/python3 scripts/four_point_bending_session22_paths.py $OUT results/four_point_bending_min_step_1e-8_paths.csv
