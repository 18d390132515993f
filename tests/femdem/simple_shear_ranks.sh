#!/bin/sh
# Adaptive fidelity in the simple-shear scene (seed §2.3.4) on 1 and on 2 MPI ranks: a 3 x 2 block of
# prm/fem_dem_simple_shear_adaptive.prm with generated 100-grain cells. The switching rule is decided on
# values gathered by element, so both runs must switch the same points at the same steps: the same
# shear.csv to rounding, the same DEM points over time, the same switches.csv, the same DEM steps.
# Usage: simple_shear_ranks.sh FRACAS_FEMDEM PRM WORK_DIR MPIEXEC [MPIEXEC OPTIONS...]
set -e
FD=$1; PRM=$2; W=$3; shift 3; MPI="$*"
rm -rf "$W"; mkdir -p "$W"
S="Scene/Fem dem simple shear"; R="Material model/Rve-driven"
set -- --set "$S/Width=0.03" --set "$S/Height=0.02" --set "$S/Thickness=0.01" --set "$S/Elements across=3" \
  --set "$S/Elements over height=2" --set "$S/Final shear strain=2e-3" --set "$S/Loading time=7.2e-3" \
  --set "$S/Ramp time=3.6e-3" --set "$S/Time step=1.2e-4" --set "$S/Mass scaling=100" --set "$S/Imperfect row=2" \
  --set "$S/Imperfect column=2" --set "$S/Output interval=1" --set "$S/Cell statistics interval=20" \
  --set "$S/Adaptive threshold=6e-4"
for c in "RVE 1/Dem elastic" "RVE 2/DEM" "RVE 3/DEM"; do
  set -- "$@" --set "$R/$c/Packing file=" --set "$R/$c/Number of grains=100" --set "$R/$c/Minimum diameter=0.8e-3" \
    --set "$R/$c/Maximum diameter=1.0e-3" --set "$R/$c/Size distribution=uniform diameter" --set "$R/$c/Random seed=3" \
    --set "$R/$c/Maximum relaxation steps=500"
done
set -- "$@" --set "$R/RVE 2/DEM/Grains removed=5"
OMP_NUM_THREADS=1 "$FD" "$PRM" --output-dir "$W/np1" "$@" > "$W/np1.log" 2>&1 || { cat "$W/np1.log"; exit 1; }
OMP_NUM_THREADS=1 $MPI -np 2 "$FD" "$PRM" --output-dir "$W/np2" "$@" > "$W/np2.log" 2>&1 || { cat "$W/np2.log"; exit 1; }
python3 - "$W/np1" "$W/np2" <<'PY'
import csv, json, sys
a, b = (list(csv.DictReader(open(d + "/shear.csv"))) for d in sys.argv[1:3])
assert len(a) == len(b) == 61, (len(a), len(b))  # steps 0..60
worst = {}
for ra, rb in zip(a, b):
    assert ra["dem_points"] == rb["dem_points"], (ra["step"], ra["dem_points"], rb["dem_points"])
    for k in ra:
        if k in ("wall_s", "time", "step") or ra[k] == "":
            continue
        scale = 416e3 if k.startswith(("tau", "sigma", "mean")) else 1e-5 if k.startswith(("u_", "gamma")) else 1.
        worst[k] = max(worst.get(k, 0.), abs(float(ra[k]) - float(rb[k])) / scale)
print("largest 1-vs-2-rank differences (scaled):", {k: "%.1e" % v for k, v in worst.items() if v > 0})
assert all(v < 1e-6 for v in worst.values()), worst
pts = [int(r["dem_points"]) for r in a]
assert pts[0] == 1 and 1 < pts[-1] < 6, pts  # the imperfect cell, then some of the others switch
sa, sb = (list(csv.DictReader(open(d + "/switches.csv"))) for d in sys.argv[1:3])
assert [(r["step_requested"], r["row"], r["column"]) for r in sa] == [(r["step_requested"], r["row"], r["column"]) for r in sb]
assert len(sa) == pts[-1] - 1, (len(sa), pts[-1])
ma, mb = (json.load(open(d + "/summary.json"))["metrics"] for d in sys.argv[1:3])
assert ma["dem_steps"] == mb["dem_steps"] and ma["dem_points_final"] == mb["dem_points_final"] == pts[-1]
r = mb["dem_steps_per_rank"]
assert len(r) == 2 and sum(r) == mb["dem_steps"], r
print("DEM points", pts[-1], "switches", [(x["step_requested"], x["row"], x["column"]) for x in sa], "per rank", r)
PY
echo "1 and 2 ranks agree"
