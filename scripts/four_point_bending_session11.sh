#!/bin/bash
# Four-point bending, session 11: is the nonlocal beam's loss of dissipation with refinement the
# load step's? The seed's operator (m = 1) with the share converged in every step ('Nonlocal
# iterations', tolerance 1e-6; session 10 showed it equals the staggered one), spreader b = 0.505,
# IMPL-EX, at three steps on the fine mesh (0.3125 / 0.156 / 0.078 um), two on the extra fine
# (0.3125 / 0.156 um) and two on the medium (0.3125 / 0.078 um); and under indirect control on the
# bottom-fibre opening (follows the snap-back at the peak) on medium and fine.
# Second block: opening control with the IMPL-EX error control (IMPL-EX error tolerance 0.05,
# 0.02, 0.01; Minimum step 1e-7), which cuts the steps where the extrapolated damage runs away
# from the implicit one, so the snap-back is followed instead of being crossed in a few
# overshooting steps: nonlocal (share converged) on coarse / medium / fine / extra fine, the
# seed's staggered share (Nonlocal iterations = 0) and rescaling on coarse / medium / fine (the
# extra fine runs were not finished in session 11).
# Third block: medium and fine with 50 VTU frames, displacement control and opening + error
# control 0.02, for the bottom crack cell's history.
# First block about 1 h 5 min on one core (extra fine: 18 min at 0.3125 um, 29 min at 0.156 um),
# second block about 30 min plus the extra fine run (over an hour), third block 9 min; the runs are
# independent: ONLY="x156" runs the named ones only (oc_medium, oc_fine for the opening-controlled
# runs), e.g. two shells on 2 cores take about 70 min. TABLES_ONLY=1 rebuilds the tables.
#   bash scripts/four_point_bending_session11.sh [build/fracas]      (OUT=output/fpb11 by default)
# Writes results/four_point_bending_step_convergence.csv (one row per run, and the step-extrapolated
# dissipation per mesh) and results/four_point_bending_step_convergence.png; the second block
# results/four_point_bending_error_control.csv and .png; the third
# results/four_point_bending_crack_history.{csv,png}, results/four_point_bending_dissipation_by_height.csv
# and results/four_point_bending_crack_depth.{csv,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb11}
source scripts/four_point_bending_lib.sh
SP="--plates spreader --spreader-pivot 0.505"
Q="Time integrator/Quasi-static newton/"
NI=(--set "${Q}Nonlocal iterations=100" --set "${Q}Nonlocal tolerance=1e-6")
OC=(--set "${Q}Control=opening" --set "${Q}Opening probes=opening_left, opening_right" --set "${Q}Opening end=1e-3")
# name:mesh:step_mm
RUNS="m312:medium:0.0003125 m078:medium:0.000078125 f312:fine:0.0003125 f156:fine:0.00015625
f078:fine:0.000078125 x312:extra_fine:0.0003125 x156:extra_fine:0.00015625"
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
if [ -z "$TABLES_ONLY" ]; then
  for r in $RUNS; do
    IFS=: read -r name mesh step <<< "$r"
    if wanted $name; then study $name $mesh staggered_nonlocal $step $SP "${NI[@]}"; fi
  done
  # rescaling under displacement control, for its dissipation increments
  for mesh in medium fine; do
    if wanted resc_$mesh; then study resc_$mesh $mesh rescaling 0.0003125 $SP; fi
  done
  for mesh in medium fine; do
    if wanted oc_$mesh; then study oc_$mesh $mesh staggered_nonlocal 0.0003125 $SP "${NI[@]}" "${OC[@]}"; fi
  done
  E="${Q}Minimum step=1e-7"
  for r in nonlocal:05:coarse nonlocal:05:medium nonlocal:05:fine nonlocal:05:extra_fine nonlocal:02:coarse \
           nonlocal:02:medium nonlocal:02:fine nonlocal:02:extra_fine nonlocal:01:medium nonlocal:01:fine \
           rescaling:05:coarse rescaling:05:medium rescaling:05:fine rescaling:02:coarse rescaling:02:medium \
           rescaling:02:fine \
           staggered:02:coarse staggered:02:medium staggered:02:fine staggered:05:coarse staggered:05:medium \
           staggered:05:fine staggered:01:coarse staggered:01:medium staggered:01:fine nonlocal:01:coarse; do
    IFS=: read -r kind tol mesh <<< "$r"
    if [ $kind = nonlocal ]; then name=ocerr${tol}_$mesh; method=staggered_nonlocal; extra=("${NI[@]}")
    elif [ $kind = staggered ]; then name=socerr${tol}_$mesh; method=staggered_nonlocal; extra=()
    else name=rocerr${tol}_$mesh; method=rescaling; extra=(); fi
    if wanted $name; then
      study $name $mesh $method 0.0003125 $SP "${extra[@]}" "${OC[@]}" --set "$E" --set "${Q}IMPL-EX error tolerance=0.$tol"
    fi
  done
  # Third block: medium and fine with 50 VTU frames, displacement control and opening + error
  # control 0.02, for the crack cell's history (scripts/four_point_bending_crack_history.py)
  F50="Output/VTU frames=50"
  for mesh in medium fine; do
    if wanted prof_$mesh; then study prof_$mesh $mesh staggered_nonlocal 0.0003125 $SP "${NI[@]}" --set "$F50"; fi
    if wanted profe_$mesh; then
      study profe_$mesh $mesh staggered_nonlocal 0.0003125 $SP "${NI[@]}" "${OC[@]}" --set "$E" \
        --set "${Q}IMPL-EX error tolerance=0.02" --set "$F50"
    fi
  done
  if [ -n "$ONLY" ]; then exit 0; fi
fi
runs=()
for r in $RUNS; do
  IFS=: read -r name mesh step <<< "$r"
  um=$(/usr/bin/python3 -c "print('%g' % ($step * 1e3))")
  runs+=(--run "$mesh,staggered_nonlocal_iterated,$um,1:$OUT/$name/staggered_nonlocal-$mesh")
done
for mesh in medium fine; do
  runs+=(--run "$mesh,staggered_nonlocal_iterated_opening_control,0.3125,1:$OUT/oc_$mesh/staggered_nonlocal-$mesh")
done
for mesh in medium fine; do
  runs+=(--run "$mesh,rescaling,0.3125,1:$OUT/resc_$mesh/rescaling-$mesh")
done
T="bash scripts/four_point_bending_session11.sh, build of 5c28f38; spreader 0.505, IMPL-EX, nonlocal m = 1 with the share converged unless marked"
/usr/bin/python3 scripts/four_point_bending_step_convergence.py \
  --csv results/four_point_bending_step_convergence.csv \
  --png results/four_point_bending_step_convergence.png --title "$T" \
  --label "staggered_nonlocal_iterated=nonlocal, displacement control" \
  --label "staggered_nonlocal_iterated_opening_control=nonlocal, opening control" \
  --label "rescaling=rescaling, displacement control" "${runs[@]}"
runs=()
for r in nonlocal:05 nonlocal:02 nonlocal:01 staggered:05 staggered:02 staggered:01 rescaling:05 rescaling:02; do
  IFS=: read -r kind tol <<< "$r"
  for mesh in coarse medium fine extra_fine; do
    if [ $kind = nonlocal ]; then d=$OUT/ocerr${tol}_$mesh/staggered_nonlocal-$mesh; m=staggered_nonlocal_iterated
    elif [ $kind = staggered ]; then d=$OUT/socerr${tol}_$mesh/staggered_nonlocal-$mesh; m=staggered_nonlocal
    else d=$OUT/rocerr${tol}_$mesh/rescaling-$mesh; m=rescaling; fi
    if [ -f $d/summary.json ]; then runs+=(--run "$mesh,${m}_opening_error_0.$tol,0.3125,1:$d"); fi
  done
done
L=()
for t in 05 02 01; do
  L+=(--label "staggered_nonlocal_iterated_opening_error_0.$t=nonlocal, opening + error tol 0.$t")
  L+=(--label "rescaling_opening_error_0.$t=rescaling, opening + error tol 0.$t")
  L+=(--label "staggered_nonlocal_opening_error_0.$t=nonlocal staggered (seed), opening + error tol 0.$t")
done
/usr/bin/python3 scripts/four_point_bending_step_convergence.py \
  --csv results/four_point_bending_error_control.csv \
  --png results/four_point_bending_error_control.png --title "$T" "${L[@]}" "${runs[@]}"
P=()
for r in prof_medium:"medium, displacement control" prof_fine:"fine, displacement control" \
         profe_medium:"medium, opening + error control 0.02" profe_fine:"fine, opening + error control 0.02"; do
  IFS=: read -r name label <<< "$r"
  mesh=${name#*_}
  P+=(--run "$label:$OUT/$name/staggered_nonlocal-$mesh")
done
/usr/bin/python3 scripts/four_point_bending_crack_history.py --csv results/four_point_bending_crack_history.csv \
  --png results/four_point_bending_crack_history.png --title "$T" "${P[@]}" > /dev/null
/usr/bin/python3 scripts/four_point_bending_crack_depth.py --csv results/four_point_bending_dissipation_by_height.csv \
  --depth-csv results/four_point_bending_crack_depth.csv --png results/four_point_bending_crack_depth.png --title "$T" "${P[@]}" > /dev/null
