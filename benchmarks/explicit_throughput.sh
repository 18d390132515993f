#!/usr/bin/env bash
# Quadrature-point updates per second of the explicit integrator with linear elasticity:
# 2D Q1 (200 x 200 = 40,000 cells, 4 points each), 3D hexahedra (34^3 = 39,304 cells) with full
# (8 points) and one-point (+ hourglass) integration, on 1 and 2 MPI ranks. The rate is what
# summary.json reports: quadrature-point updates / wall time of the internal-force phase.
# Usage: benchmarks/explicit_throughput.sh [build dir]   (writes results/explicit_throughput.*)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=$(mktemp -d)
CSV=results/explicit_throughput.csv
MPIRUN="mpirun --allow-run-as-root --oversubscribe"
S="Time integrator/Explicit central difference"
echo "case,dim,cells,quadrature,ranks,qp_updates_per_s" > $CSV.tmp
run_case() { # name dim cells quadrature ranks steps
  local name=$1 dim=$2 cells=$3 quad=$4 ranks=$5
  local lengths="1, 1, 1" sets=() fixed="left: x y"
  if [ "$dim" = 3 ]; then fixed="left: x y z"; fi
  sets+=(--set "Dimension=$dim" --set "Scene/Box/Cells=$cells" --set "Scene/Box/Lengths=$lengths"
         --set "Finite elements/Quadrature=$quad" --set "Output/VTU frames=0"
         --set "Output/History interval=1000" --set "Output/Progress interval=1000"
         --set "Boundary conditions/Fixed=$fixed"
         --set "Boundary conditions/Prescribed velocity=right: x = 1"
         --set "$S/End time=$6")
  local cmd=($BUILD/fracas benchmarks/throughput_box.prm --output-dir $OUT/$name-$ranks "${sets[@]}")
  if [ "$ranks" -gt 1 ]; then cmd=($MPIRUN -np $ranks "${cmd[@]}"); fi
  "${cmd[@]}" > $OUT/$name-$ranks.log
  local rate=$(/usr/bin/python3 -c "import json;print('%.4g'%json.load(open('$OUT/$name-$ranks/summary.json'))['qp_updates_per_s'])")
  local n=$(/usr/bin/python3 -c "import json;print(json.load(open('$OUT/$name-$ranks/summary.json'))['cells'])")
  echo "$name,$dim,$n,$quad,$ranks,$rate" >> $CSV.tmp
  echo "$name ranks=$ranks cells=$n quadrature=$quad: $rate qp updates/s"
}
for ranks in 1 2; do
  run_case q1_2d 2 "200, 200" full $ranks 2.5e-5
  run_case hex_3d_full 3 "34, 34, 34" full $ranks 4e-5
  run_case hex_3d_one_point 3 "34, 34, 34" "one point" $ranks 4e-5
done
mv $CSV.tmp $CSV
rm -rf $OUT
