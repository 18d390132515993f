#!/bin/bash
# Wall time and peak memory of adaptive fidelity on example (c), the simple-shear band, one run after the other on
# one thread (results/adaptive_fidelity.md, session 21): re-runs the runs that scripts/fem_dem_adaptive_shear.sh
# listed in OUT_STUDY/runs (name|prm|--set arguments) for the modes given (default: all DEM, and the tangent and
# secant modes at 5e-3) into OUT, and prints per mode the DEM steps, the wall time of fracas-femdem, its peak
# resident memory and the wall ratio all DEM / mode. Run from the repository root on an otherwise quiet machine:
#   bash benchmarks/fem_dem_adaptive_shear_wall.sh [mode ...]
set -euo pipefail
STUDY=${OUT_STUDY:-out-fem-dem/adaptive_shear}
MODES=${*:-all_dem adaptive_5e-3 adaptive_secant_5e-3}
FD=${BUILD:-build}/source/femdem/fracas-femdem
OUT=${OUT:-out-fem-dem/adaptive_shear_wall}
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
[ -f "$STUDY/runs" ] || { echo "no $STUDY/runs: run scripts/fem_dem_adaptive_shear.sh first" >&2; exit 2; }
ref=""
printf "%-24s %10s %9s %8s %7s\n" mode dem_steps wall_s rss_MB ratio
for m in $MODES; do
  line=$(grep "^$m|" "$STUDY/runs") || { echo "mode $m is not in $STUDY/runs" >&2; exit 2; }
  IFS='|' read -r _ prm sets <<< "$line"
  args=()
  IFS=';' read -ra kv <<< "$sets"
  for x in "${kv[@]}"; do [ -n "$x" ] && args+=(--set "$x"); done
  mkdir -p "$OUT/$m"
  /usr/bin/time -f "%e %M" -o "$OUT/$m.time" $FD "$prm" --output-dir "$OUT/$m" "${args[@]}" > "$OUT/$m.log" 2>&1
  read -r wall rss < "$OUT/$m.time"
  steps=$(grep -o '"dem_steps": [0-9]*' "$OUT/$m/summary.json" | head -1 | awk '{print $2}')
  [ -z "$ref" ] && ref=$wall
  printf "%-24s %10s %9.1f %8.0f %7.2f\n" "$m" "$steps" "$wall" $((rss / 1024)) "$(awk -v a="$ref" -v b="$wall" 'BEGIN { print a / b }')"
done
