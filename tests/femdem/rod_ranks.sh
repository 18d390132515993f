#!/bin/sh
# The granular rod with DEM cells on 1 and on 2 MPI ranks (issue #11 item 3): the same answer (to
# rounding, see below), and summary.json reports the DEM steps of each rank and their max/mean.
# Usage: rod_ranks.sh FRACAS_FEMDEM PRM WORK_DIR MPIEXEC [MPIEXEC OPTIONS...]
set -e
FD=$1; PRM=$2; W=$3; shift 3; MPI="$*"
rm -rf "$W"; mkdir -p "$W"
S="Scene/Fem dem rod"; D="Material model/Rve-driven/RVE 1/DEM"
set -- --set "$S/Length=0.04" --set "$S/Elements=4" --set "$S/End time=1.2e-5" --set "$S/Probe element=3" \
  --set "$S/Cell statistics interval=4" \
  --set "$D/Packing file=" --set "$D/Number of grains=100" --set "$D/Minimum diameter=0.8e-3" \
  --set "$D/Maximum diameter=1.0e-3" --set "$D/Size distribution=uniform diameter" --set "$D/Random seed=3"
OMP_NUM_THREADS=1 "$FD" "$PRM" --output-dir "$W/np1" "$@" > "$W/np1.log" 2>&1 || { cat "$W/np1.log"; exit 1; }
OMP_NUM_THREADS=1 $MPI -np 2 "$FD" "$PRM" --output-dir "$W/np2" "$@" > "$W/np2.log" 2>&1 || { cat "$W/np2.log"; exit 1; }
python3 - "$W/np1/rod.csv" "$W/np2/rod.csv" <<'PY'
# The scene's slice masses, forces and sums are partition-independent, but SolidProblem's point
# strains are not in the last bit (on 2 ranks the end element's eps_yy is -5.4e-20 instead of 0 at
# step 1), so 1 and 2 ranks agree to rounding, not bit for bit: stresses within 1e-6 of the
# pressure, motions within 1e-6 of the amplitude, the same DEM step count (over the full rod the
# DEM amplifies these bits: results/fem_dem_rod.md).
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(a) == len(b) == 13, (len(a), len(b))  # steps 0..12
worst = {}
for ra, rb in zip(a, b):
    for k in ra:
        if k in ("wall_s",) or ra[k] == "":
            continue
        scale = 416e3 if k.startswith("sigma") or k.startswith("reaction") else 1e-4 if k.startswith("u_") else 1.
        worst[k] = max(worst.get(k, 0.), abs(float(ra[k]) - float(rb[k])) / scale)
print("largest 1-vs-2-rank differences (scaled):", {k: "%.1e" % v for k, v in worst.items() if v > 0})
assert all(v < 1e-6 for v in worst.values()), worst
assert a[-1]["dem_steps"] == b[-1]["dem_steps"]
PY
grep -A3 '"dem_steps_per_rank"' "$W/np2/summary.json"
grep '"dem_steps_max_over_mean"' "$W/np2/summary.json"
python3 - "$W/np2/summary.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
r = m["dem_steps_per_rank"]
assert len(r) == 2 and all(x > 0 for x in r), r
assert sum(r) == m["dem_steps"], (r, m["dem_steps"])
assert abs(m["dem_steps_max_over_mean"] - max(r) / (sum(r) / 2)) < 1e-12
print("per rank", r, "max/mean", m["dem_steps_max_over_mean"])
PY
echo "1 and 2 ranks agree"
