#!/usr/bin/env bash
# Linear solvers of the quasi-static Newton integrator, side by side on the four-point beam
# (prm/four_point_bending.prm with session 15's settings: staggered nonlocal, spreader, opening +
# IMPL-EX error control 0.02, the 1 % bump, 0.3125 um base steps) up to the crack opening OPEN
# (mm; End time and the step fractions scaled so the load steps are the full run's) with
#   direct KLU (the default), direct MUMPS, CG + ML AMG, GMRES + ML AMG.
# Per run: wall time, the 'linear solve' timer, solves, factorizations (direct) or AMG set-ups
# (Krylov), Krylov iterations per solve, and the largest difference of the load history from
# KLU's (relative to the largest load). Opening control solves twice per step with the same
# matrix; the factorization (or AMG hierarchy) is kept for the second solve.
# Usage: benchmarks/quasi_static_linear_solvers.sh [build dir] ["mesh:OPEN ..."]
#   default: build, "fine:0.1 extra_fine:0.03" (past the peak on fine; before it on extra fine,
#   where the full run takes about an hour).  Writes results/quasi_static_linear_solvers.{csv,md}.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
MESHES=${2:-fine:0.1 extra_fine:0.03}
OUT=$(mktemp -d)
CSV=results/quasi_static_linear_solvers.csv
source scripts/four_point_bending_lib.sh
echo "mesh,open_mm,solver,dofs,steps,wall_s,linear_solve_s,solves,factorizations,iterations_per_solve,max_load_diff_rel" > $CSV.tmp
for spec in $MESHES; do
  mesh=${spec%%:*} OPEN=${spec#*:}
  beam_to_opening $OPEN
  for solver in klu mumps cg gmres; do
    case $solver in
      klu|mumps) s=(--set "${Q}Linear solver=direct" --set "${Q}Direct solver package=$solver") ;;
      *) s=(--set "${Q}Linear solver=$solver") ;;
    esac
    d=$OUT/$mesh-$solver
    rc=0
    $BUILD/fracas prm/four_point_bending.prm --output-dir $d --set "Scene/Four point bending/Mesh=${mesh/_/ }" \
      "${BEAM[@]}" "${s[@]}" > $d.log 2>&1 || rc=$?
    if [ $rc != 0 ]; then # a failed solver is a row too: its reason from the log
      why=$(grep -o "AztecOO::Iterate error code [-0-9]*: [a-z ]*\|cannot be converged[^(]*" $d.log | head -1)
      echo "$mesh,$OPEN,$solver,,,,,,,,exit $rc: ${why:-see log}" >> $CSV.tmp
      tail -1 $CSV.tmp
      continue
    fi
    /usr/bin/python3 benchmarks/quasi_static_row.py "$d" "$OUT/$mesh-klu" "$mesh,$OPEN" "$solver" >> $CSV.tmp
    tail -1 $CSV.tmp
  done
done
mv $CSV.tmp $CSV
rm -rf $OUT
