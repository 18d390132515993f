#!/bin/bash
# Adaptive fidelity on FEM x DEM example (c), the simple-shear shear band (issue 11 item 4): runs
# prm/fem_dem_simple_shear.prm (every point a 300-grain DEM cell: the reference, `all_dem`), the same with the
# coarse time step 1 % smaller (`all_dem_repeat`: another realization of the chaotic cells, the scatter of one
# run), and prm/fem_dem_simple_shear_adaptive.prm (points start on `dem elastic` and switch once to their DEM
# cell when sqrt(2/3 e':e') passes the threshold) for each entry of MODES, then
# scripts/fem_dem_adaptive_shear.py writes results/adaptive_fidelity_simple_shear.{md,csv,png} and the case's
# rows of results/adaptive_fidelity.csv.
# MODES: name:threshold:probe ... (probe: the elastic phase's probe strain; the secant variant probes at the
# threshold). SET: ';'-separated --set arguments for every run (another specimen, e.g. the tall one of
# results/adaptive_fidelity.md); TAG suffixes the result names (adaptive_fidelity_simple_shear$TAG.*). JOBS runs
# that many at once, each on one thread; SKIP_EXISTING=1 keeps runs that have a summary.json; NO_RUN=1 only analyses. Run from the repository root after building
# (cmake --build build --target fracas-femdem).
set -euo pipefail
B=${BUILD:-build}
export FD=$B/source/femdem/fracas-femdem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
OUT=${OUT:-out-fem-dem/adaptive_shear}
RES=${RES:-results}
JOBS=${JOBS:-2}
export SKIP_EXISTING=${SKIP_EXISTING:-0}
MODES=${MODES:-"adaptive_5e-4:5e-4:2e-5 adaptive_5e-3:5e-3:2e-5 adaptive_secant_5e-4:5e-4:5e-4 adaptive_secant_1e-3:1e-3:1e-3 adaptive_secant_2e-3:2e-3:2e-3 adaptive_secant_5e-3:5e-3:5e-3"}
mkdir -p "$OUT" "$RES" out-fem-dem/simple_shear/packing
if [ ! -f out-fem-dem/simple_shear/packing.state ]; then
  $FD prm/fem_dem_simple_shear_packing.prm --output-dir out-fem-dem/simple_shear/packing > out-fem-dem/simple_shear/packing/log
fi
S="Scene/Fem dem simple shear"
E="Material model/Rve-driven/RVE 1/Dem elastic"
# one line per run: name|prm|--set arguments (';'-separated)
ALL=${SET:+$SET;}
{
  echo "all_dem|prm/fem_dem_simple_shear.prm|${SET:-}"
  echo "all_dem_repeat|prm/fem_dem_simple_shear.prm|$ALL$S/Time step=0.99e-3"
  for m in $MODES; do
    IFS=: read -r name thr probe <<< "$m"
    echo "$name|prm/fem_dem_simple_shear_adaptive.prm|$ALL$S/Adaptive threshold=$thr;$E/Probe strain=$probe"
  done
} > "$OUT/runs"
run_one() {
  IFS='|' read -r name prm sets <<< "$1"
  local d="$2/$name"
  if [ "$SKIP_EXISTING" = 1 ] && [ -f "$d/summary.json" ]; then return 0; fi
  mkdir -p "$d"
  local args=()
  IFS=';' read -ra kv <<< "$sets"
  for x in "${kv[@]}"; do [ -n "$x" ] && args+=(--set "$x"); done
  /usr/bin/time -f "%e" -o "$d/time" nice -n 10 $FD "$prm" --output-dir "$d" "${args[@]}" > "$d/log" 2>&1
}
export -f run_one
if [ -z "${NO_RUN:-}" ]; then
  tr '\n' '\0' < "$OUT/runs" | xargs -0 -P "$JOBS" -I{} bash -c 'run_one "$1" "$2"' _ {} "$OUT"
fi
/usr/bin/python3 scripts/fem_dem_adaptive_shear.py "$OUT" "$RES" "$(git rev-parse --short HEAD)" "${TAG:-}"
