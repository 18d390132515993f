#!/usr/bin/env bash
# Two builds of fracas side by side on the four-point beam (the settings of
# benchmarks/quasi_static_linear_solvers.sh: staggered nonlocal, spreader, opening + IMPL-EX error
# control 0.02, bump; default linear solver), alternating A B A B so that the machine's load is
# shared: wall time, the 'linear solve' timer and whether the load histories are bit-identical.
# Usage: benchmarks/quasi_static_two_builds.sh FRACAS_A FRACAS_B ["mesh:OPEN ..."]
#   default meshes: "fine:0.05 extra_fine:0.03" (opening reached, mm).
# Made for the factorization reuse of 7167951: A = a build of 7ad691a, B = one after it
# (results/quasi_static_linear_solvers.md).
set -euo pipefail
cd "$(dirname "$0")/.."
A=$1 B=$2
MESHES=${3:-fine:0.05 extra_fine:0.03}
OUT=$(mktemp -d)
source scripts/four_point_bending_lib.sh
echo "mesh,open_mm,build,repeat,steps,wall_s,linear_solve_s,history_identical_to_A1"
for spec in $MESHES; do
  mesh=${spec%%:*} OPEN=${spec#*:}
  beam_to_opening $OPEN
  for rep in 1 2; do
    for build in A B; do
      exe=$A; [ $build = B ] && exe=$B
      d=$OUT/$mesh-$build$rep
      $exe prm/four_point_bending.prm --output-dir $d --set "Scene/Four point bending/Mesh=${mesh/_/ }" \
        "${BEAM[@]}" > $d.log 2>&1
      same=$(cmp -s $d/history.csv $OUT/$mesh-A1/history.csv && echo yes || echo no)
      /usr/bin/python3 -c "
import json; s = json.load(open('$d/summary.json'))
print('$mesh,$OPEN,$build,$rep,%d,%.2f,%.2f,$same' % (s['steps'], s['wall_s'], s['timers']['linear solve']))"
    done
  done
done
rm -rf $OUT
