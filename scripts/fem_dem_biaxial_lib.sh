# Sourced by scripts/fem_dem_biaxial_long.sh, _rate.sh and _small_meshes.sh (from the repository root).
# biaxial_run DIR MESH REG FINAL SLOW [--set ...]: one run of prm/fem_dem_biaxial.prm in DIR on mesh MESH
# (coarse | medium | fine | NXxNY), REG local | nonlocal, to the axial strain FINAL at 1/SLOW of the prm's rate (3.5 % in
# 0.3 s; the same mass scaling and time step, the output intervals x SLOW), niced, on one thread; writes
# DIR/log and DIR/time (wall seconds). Extra arguments go to the driver. A failed run appends "rc N" to its log.
biaxial_run() {
  local d=$1 mesh=$2 reg=$3 final=$4 slow=$5
  shift 5
  local S="Scene/Fem dem biaxial" model=rve-driven
  [ "$reg" = nonlocal ] && model="nonlocal strain increment"
  local lt
  lt=$(/usr/bin/python3 -c "print('%.6g' % ($slow * 0.3 * $final / 0.035))")
  mkdir -p "$d"
  local t0
  t0=$(date +%s.%N)
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive nice -n 10 "${BUILD:-build}/source/femdem/fracas-femdem" prm/fem_dem_biaxial.prm \
    --output-dir "$d" --set "$S/Mesh=$mesh" --set "$S/Regularization=$reg" --set "Material model/Model name=$model" \
    --set "$S/Final axial strain=$final" --set "$S/Loading time=$lt" \
    --set "$S/Output interval=$((5 * slow))" --set "$S/Element output interval=$((25 * slow))" "$@" > "$d/log" 2>&1 \
    || echo "rc $?" >> "$d/log"
  /usr/bin/python3 -c "print(round($(date +%s.%N) - $t0, 1))" > "$d/time"
}
# biaxial_spawn LABEL DIR MESH REG FINAL SLOW [--set ...]: biaxial_run in the background unless DIR already holds a
# finished run, then wait while JOBS (default 2) runs are going; the caller waits for the last ones.
biaxial_spawn() {
  local label=$1
  shift
  if [ -f "$1/summary.json" ]; then echo "$label: done before, kept"; return; fi
  ( biaxial_run "$@"; echo "$label done" ) &
  while [ "$(jobs -rp | wc -l)" -ge "${JOBS:-2}" ]; do sleep 5; done
}
