#!/bin/sh
# The biaxial scene (seed §2.3.5) with DEM cells driven by the nonlocal strain increment on 1 and on
# 2 MPI ranks: the same curve to rounding (the nonlocal average crosses the partition), the same DEM
# step count, and the DEM steps of each rank in summary.json.
# Usage: biaxial_ranks.sh FRACAS_FEMDEM PRM WORK_DIR MPIEXEC [MPIEXEC OPTIONS...]
set -e
FD=$1; PRM=$2; W=$3; shift 3; MPI="$*"
rm -rf "$W"; mkdir -p "$W"
S="Scene/Fem dem biaxial"; D="Material model/Rve-driven/RVE 1/DEM"; N="Material model/Nonlocal strain increment"
set -- --set "$S/Width=0.02" --set "$S/Height=0.04" --set "$S/Thickness=0.01" --set "$S/Mesh=2x4" \
  --set "$S/Final axial strain=1e-3" --set "$S/Loading time=3.6e-3" --set "$S/Ramp time=1.8e-3" \
  --set "$S/Slow strain=0" --set "$S/Time step=1.2e-4" --set "$S/Mass scaling=100" --set "$S/Output interval=1" --set "$S/Element output interval=10" \
  --set "$N/Nonlocal radius=0.015" --set "$N/Gaussian length=0.0075" \
  --set "$D/Number of grains=100" --set "$D/Minimum diameter=0.8e-3" --set "$D/Maximum diameter=1.0e-3" \
  --set "$D/Random seed=3"
OMP_NUM_THREADS=1 "$FD" "$PRM" --output-dir "$W/np1" "$@" > "$W/np1.log" 2>&1 || { cat "$W/np1.log"; exit 1; }
OMP_NUM_THREADS=1 $MPI -np 2 "$FD" "$PRM" --output-dir "$W/np2" "$@" > "$W/np2.log" 2>&1 || { cat "$W/np2.log"; exit 1; }
python3 - "$W/np1" "$W/np2" <<'PY'
import csv, json, sys
a, b = (list(csv.DictReader(open(d + "/biaxial.csv"))) for d in sys.argv[1:3])
assert len(a) == len(b) == 31, (len(a), len(b))  # steps 0..30
worst = {}
for ra, rb in zip(a, b):
    for k in ra:
        if k in ("wall_s", "time", "step") or ra[k] == "":
            continue
        scale = 416e3 if k.startswith(("sigma", "q_", "mean")) else 1e-3 if k.startswith(("u_", "axial", "lateral", "vol")) else 1.
        worst[k] = max(worst.get(k, 0.), abs(float(ra[k]) - float(rb[k])) / scale)
print("largest 1-vs-2-rank differences (scaled):", {k: "%.1e" % v for k, v in worst.items() if v > 0})
assert all(v < 1e-6 for v in worst.values()), worst
assert a[-1]["dem_steps"] == b[-1]["dem_steps"]
assert float(a[-1]["q_top"]) > 20e3, a[-1]["q_top"]
m = json.load(open(sys.argv[2] + "/summary.json"))["metrics"]
r = m["dem_steps_per_rank"]
assert len(r) == 2 and all(x > 0 for x in r), r
assert sum(r) == m["dem_steps"], (r, m["dem_steps"])
assert m["nonlocal_self_weight_max"] < 0.95, m["nonlocal_self_weight_max"]
print("per rank", r, "max/mean", m["dem_steps_max_over_mean"], "self weight", m["nonlocal_self_weight_mean"])
PY
echo "1 and 2 ranks agree"
