#!/bin/bash
# Four-point bending, session 25: one set of three meshes for every method. Sessions 23-24 compared the methods on
# different sets: rescaling on coarse / medium / fine, the two nonlocal operators on the meshes that resolve R
# (R/h >= 3). This adds the runs that put all four methods on the same R-resolving set, 0.8333 / fine / extra fine
# (R/h = 3.1 / 4.2 / 8.3, 2.7x in h), and on 0.8333 / fine / 0.5:
#   rs_extra_fine (rescaling), no_h0p8333, no_h0p5, no_extra_fine (no regularization);
#   rt_{coarse,medium,h0p8333,fine,h0p5,extra_fine}: rescaling with IMPL-EX error tolerance 0.005 instead of 0.02 (rescaling's peak
#   on 0.5 mm falls from 338.2 to 331.1 N with it: at 0.02 the finer meshes' peaks are not step-converged).
# Session 23's settings to 1.5 mm (spreader b = 0.505, the 1 % bump, opening + IMPL-EX error control 0.02, 0.3125 um
# base steps); extra fine with CHOLMOD + reuse, as the nonlocal extra fine runs.
#   PEAK=1 bash scripts/four_point_bending_session25.sh: instead, rescaling to 0.3 mm (past the peak) at IMPL-EX error
#     tolerance 0.00125 on 0.8333 / fine / 0.5 / extra fine ($OUT/rspeak0p00125_*; ONLY works here too), then their
#     peaks (the step convergence of rescaling's peak).
#   NS_TOL=1 bash scripts/four_point_bending_session25.sh: instead, the nonlocal strain operator to 0.5 mm at tolerance
#     0.005 on 0.8333 / fine ($OUT/nstol0p005_*), then their peaks and dissipation (its step convergence).
#   bash scripts/four_point_bending_session25.sh [fracas command]   (OUT=output/fpb25; ONLY="no_h0p5 ..." runs some;
#     TABLES_ONLY=1 rebuilds the tables, which also read session 23's runs (S23=output/fpb23) and session 24's
#     (S24=output/fpb24)). Writes results/four_point_bending_common_set.{csv,md,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb25}
S23=${S23:-output/fpb23}
S24=${S24:-output/fpb24}
source scripts/four_point_bending_lib.sh
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
# tol_check END_MM TOL METHOD RUN...: the runs to END_MM (mm) at IMPL-EX error tolerance TOL (those ONLY names), then
# the peak and the dissipation to the end of each that has finished
tol_check() {
  local end=$1 tol=$2 meth=$3 run f
  shift 3
  tail_to_mm $end
  for run in "$@"; do
    wanted $run && tail_run $run $meth --set "${Q}IMPL-EX error tolerance=$tol"
  done
  for run in "$@"; do
    f=$OUT/$run/results/four_point_bending.csv
    [ -f "$f" ] && /usr/bin/python3 -c "import csv; r = next(csv.DictReader(open('$f'))); print('$(label_of $run) $meth: peak', round(float(r['peak_load_N']), 2), 'N at', round(float(r['disp_at_peak_mm']), 4), 'mm, dissipated', round(float(r['dissipated_J']), 5), 'J')"
  done
  return 0
}
if [ -n "$NS_TOL" ]; then
  tol_check 0.5 0.005 staggered_nonlocal_strain nstol0p005_h0p8333 nstol0p005_fine
  exit 0
fi
if [ -n "$PEAK" ]; then
  tol_check 0.3 0.00125 rescaling rspeak0p00125_h0p8333 rspeak0p00125_fine rspeak0p00125_h0p5 rspeak0p00125_extra_fine
  exit 0
fi
END_MM=1.5
tail_to_mm $END_MM
declare -A METHOD=([nl]=staggered_nonlocal [ns]=staggered_nonlocal_strain [rs]=rescaling [rt]=rescaling [no]=none)
TIGHT=(--set "${Q}IMPL-EX error tolerance=0.005")
ALL="no_h0p8333 no_h0p5 rs_extra_fine no_extra_fine rt_coarse rt_medium rt_h0p8333 rt_fine rt_h0p5 rt_extra_fine"
if [ -z "$TABLES_ONLY" ]; then
  for run in $ALL; do
    wanted $run || continue
    extra=()
    [ "${run%%_*}" = rt ] && extra=("${TIGHT[@]}")
    tail_run $run ${METHOD[${run%%_*}]} "${extra[@]}"
  done
fi
[ -n "$ONLY" ] && exit 0
runs=()
add() { local dir=$1 run meth tab; shift; for run in "$@"; do
  meth=${METHOD[${run%%_*}]} tab=${METHOD[${run%%_*}]}
  [ "${run%%_*}" = rt ] && tab=rescaling_tol0.005
  runs+=(--run "$(label_of $run),$tab:$dir/$run/$meth-$(mesh_of $run)"); done; }
add "$OUT" $ALL
add "$S23" rs_coarse rs_medium rs_h0p8333 rs_fine rs_h0p5 no_coarse no_medium no_fine \
  nl_coarse nl_medium nl_h0p8333 nl_fine nl_h0p5 nl_extra_fine
add "$S24" ns_coarse ns_medium ns_h0p8333 ns_fine ns_h0p5 ns_extra_fine
require_runs "${runs[@]}"
groups=()
for meth in rescaling rescaling_tol0.005 staggered_nonlocal_strain staggered_nonlocal none; do
  groups+=(--group "$meth=h0.8333,fine,extra_fine" --group "$meth=h0.8333,fine,h0.5" --group "$meth=coarse,medium,fine")
done
T="bash scripts/four_point_bending_session25.sh, build of $(git rev-parse --short HEAD); spreader 0.505, opening + error control 0.02, bump 1 % of the depth, to 1.5 mm; R = h_ref = 2.6 mm"
/usr/bin/python3 scripts/four_point_bending_session23.py --end-displacement "$(/usr/bin/python3 -c "print($END_MM * 1e-3)")" \
  --csv results/four_point_bending_common_set.csv --md results/four_point_bending_common_set.md \
  --png results/four_point_bending_common_set.png --title "$T" "${runs[@]}" "${groups[@]}"
