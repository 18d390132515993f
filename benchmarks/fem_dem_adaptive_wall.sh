#!/bin/bash
# Wall time and peak memory of adaptive fidelity on the wide footing, one run after the other on one
# thread (results/adaptive_fidelity.md, "Wall time on a quiet machine"): re-runs the run.prm files
# that scripts/fem_dem_adaptive.sh wrote for the modes given (default: all DEM and the secant probe
# at 2e-4 and 1e-4) into OUT and prints, per mode, the DEM steps, the final footing pressure, the
# wall time of fracas-fem-dem and its peak resident memory, and the wall ratio all DEM / mode.
#   bash benchmarks/fem_dem_adaptive_wall.sh [CASE_DIR] [mode ...]   (CASE_DIR default out-fem-dem/adaptive/wide)
set -euo pipefail
cd "$(dirname "$0")/.."
CASE=${1:-out-fem-dem/adaptive/wide}; shift || true
MODES=${*:-all_dem adaptive_secant_2e-4 adaptive_secant_1e-4}
FD=${BUILD:-build}/source/femdem/fracas-fem-dem
OUT=${OUT:-out-fem-dem/adaptive_wall}
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
ref=""
printf "%-24s %10s %14s %9s %8s %7s\n" mode dem_steps pressure_Pa wall_s rss_MB ratio
for m in $MODES; do
  mkdir -p $OUT/$m
  /usr/bin/time -f "%e %M" -o $OUT/$m.time $FD $CASE/$m/run.prm $OUT/$m > $OUT/$m.log
  read -r wall rss < $OUT/$m.time
  IFS=, read -r _ _ p _ _ _ _ _ _ _ _ _ _ _ _ _ _ steps _ < <(tail -1 $OUT/$m/history.csv)
  [ -z "$ref" ] && ref=$wall
  printf "%-24s %10s %14.6e %9.1f %8.0f %7.2f\n" $m $steps $p $wall $((rss / 1024)) $(awk -v a=$ref -v b=$wall 'BEGIN { print a / b }')
done
