#!/bin/bash
# Does the unit cell of FEM x DEM example (d) soften, and from what size on? Pure-DEM plane-strain
# biaxial compression at 416 kPa of cells of the example's grains (0.8-1.0 mm, uniform in diameter),
# packed frictionless to 416 kPa (as a generated RVE cell is), then friction 0.5, to 12 % axial strain.
# Writes results/dem_cell_size_softening.{csv,png} and a summary table (scripts/dem_cell_size_softening.py).
# Run from the repository root after building:  bash scripts/dem_cell_size_softening.sh
#   SIZES="200 500 1000 2000" (default)  JOBS=2  OUT=out-dem/cell_size  PLOT_ONLY=1
#   INCREMENT=5e-4 (default): the axial strain per quasi-static increment. The reference of the biaxial example (d)
#   at its own per-step increment (scripts/fem_dem_biaxial_long.sh DEM_REF): SIZES=200 SEEDS=3 INCREMENT=8.57e-6
#   FINAL=0.10 OUT=out-dem/cell_size_d_increment RES=out-dem/cell_size_d_increment (about 25 s).
set -euo pipefail
B=${BUILD:-build}
LAB=$B/source/dem/fracas-dem-lab
OUT=${OUT:-out-dem/cell_size}
SIZES=${SIZES:-200 500 1000 2000}
SEEDS=${SEEDS:-3}
JOBS=${JOBS:-2}
FINAL=${FINAL:-0.12}
INCREMENT=${INCREMENT:-5e-4}
export OMP_WAIT_POLICY=passive
RES=${RES:-results}
mkdir -p "$OUT" "$RES"
run_one() {
  local n=$1 seed=$2 d="$OUT/n${1}_s${2}"
  mkdir -p "$d/pack" "$d/biaxial"
  cat > "$d/pack.prm" <<PRM
subsection Scene
  set Model name = dem laboratory
  subsection Dem laboratory
    set Test = compaction
    set Number of grains = $n
    set Minimum diameter = 0.8e-3
    set Maximum diameter = 1.0e-3
    set Size distribution = uniform diameter
    set Initial solid fraction = 0.3
    set Random seed = $seed
    set Friction = 0.5
    set Compaction friction = 0.0
    set Normal contact damping = 0.12
    set Tangential contact damping = 0.12
    set Body damping = 0.0
    set Compaction body damping = 0.2
    set Target pressure = 416e3
    set Unbalanced force tolerance = 0.01
    set Stress tolerance = 0.01
    set Save state = $d/cell.state
  end
end
PRM
  cat > "$d/biaxial.prm" <<PRM
subsection Scene
  set Model name = dem laboratory
  subsection Dem laboratory
    set Test = biaxial
    set Initial state = $d/cell.state
    set Friction = 0.5
    set Normal contact damping = 0.12
    set Tangential contact damping = 0.12
    set Body damping = 0.0
    set Target pressure = 416e3
    set Maximum relaxation steps = 20000
    set Strain increment = $INCREMENT
    set Final strain = $FINAL
    set Apply steps = 20
    set Unbalanced force tolerance = 0.01
    set Stress tolerance = 0.01
  end
end
PRM
  local t0=$(date +%s.%N)
  nice $LAB "$d/pack.prm" "$d/pack" > "$d/pack/log" 2>&1 || { echo "n=$n seed=$seed: packing failed ($d/pack/log)" >&2; return 1; }
  local t1=$(date +%s.%N)
  nice $LAB "$d/biaxial.prm" "$d/biaxial" > "$d/biaxial/log" 2>&1 || { echo "n=$n seed=$seed: biaxial failed ($d/biaxial/log)" >&2; return 1; }
  local t2=$(date +%s.%N)
  echo "{\"grains\": $n, \"seed\": $seed, \"pack_s\": $(/usr/bin/python3 -c "print($t1 - $t0)"), \"biaxial_s\": $(/usr/bin/python3 -c "print($t2 - $t1)")}" > "$d/timing.json"
  echo "done n=$n seed=$seed"
}
if [ -z "${PLOT_ONLY:-}" ]; then
  for n in $SIZES; do for s in $SEEDS; do
    run_one "$n" "$s" &
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do sleep 2; done
  done; done
  wait
fi
/usr/bin/python3 scripts/dem_cell_size_softening.py "$OUT" "$RES"
