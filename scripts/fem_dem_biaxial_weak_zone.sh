#!/bin/bash
# FEM x DEM example (d), one trial: does a weak zone start a band in the biaxial test? Runs
# prm/fem_dem_biaxial.prm on the coarse mesh, local, with the points within 5 mm of the specimen's
# centre served from the start by the same 200-grain cell with 4 grains removed (2 %, the share of the
# simple shear's imperfect cell), then writes results/fem_dem_biaxial_weak_zone.csv: per element its
# centre, slot (1: the weak cell) and -eps_yy and gamma_xy at the peak-region sample (axial strain
# about 1.2 %) and at the end (3.5 %). Run from the repository root after
# cmake --build build --target fracas-femdem; OUT=out-fem-dem/biaxial_weak. About 1 min on one core.
set -euo pipefail
B=${BUILD:-build}
OUT=${OUT:-out-fem-dem/biaxial_weak}
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
S="Scene/Fem dem biaxial"
R2="Material model/Rve-driven/RVE 2"
args=(--set "$S/Mesh=coarse" --set "$S/Regularization=local" --set "Material model/Model name=rve-driven"
      --set "$S/Weak zone radius=5e-3" --set "$S/Weak zone x=0.5" --set "$S/Weak zone y=0.5" --set "$S/Weak zone RVE=2"
      --set "$R2/Model name=DEM")
# RVE 2: RVE 1 of the prm (the generated 200-grain cell) with 4 grains removed
for k in "Number of grains=200" "Minimum diameter=0.8e-3" "Maximum diameter=1.0e-3" "Size distribution=uniform diameter" \
         "Random seed=3" "Friction=0.5" "Contact damping=0.12" "Body damping=0.0" "Unbalanced force tolerance=0.05" \
         "Maximum relaxation steps=300" "Minimum relaxation steps=10" "Apply steps=10" "Maximum strain increment=5e-4" \
         "Grains removed=4"; do
  args+=(--set "$R2/DEM/$k")
done
d=$OUT/coarse_local
mkdir -p $d
nice -n 10 $B/source/femdem/fracas-femdem prm/fem_dem_biaxial.prm --output-dir $d "${args[@]}" > $d/log
/usr/bin/python3 - $d results/fem_dem_biaxial_weak_zone.csv "$(git rev-parse --short HEAD)" <<'PY'
import csv, json, sys
d, out, rev = sys.argv[1:]
rows = list(csv.DictReader(open(d + "/elements.csv")))
steps = sorted({int(r["step"]) for r in rows})
mid = min(steps, key=lambda s: abs(float(next(r for r in rows if int(r["step"]) == s)["axial_strain"]) - 0.012))
at = lambda s: {(int(r["row"]), int(r["column"])): r for r in rows if int(r["step"]) == s}
a, b = at(mid), at(steps[-1])
with open(out, "w") as f:
    f.write("# bash scripts/fem_dem_biaxial_weak_zone.sh, build of %s; samples at axial strain %s and %s\n"
            % (rev, next(iter(a.values()))["axial_strain"], next(iter(b.values()))["axial_strain"]))
    f.write("row,column,x_mm,y_mm,slot,minus_eps_yy_mid,gamma_xy_mid,minus_eps_yy_end,gamma_xy_end\n")
    for k in sorted(b):
        f.write("%d,%d,%.3f,%.3f,%d,%.5f,%.5f,%.5f,%.5f\n" % (k[0], k[1], 1e3 * float(b[k]["x_center"]),
                1e3 * float(b[k]["y_center"]), int(float(b[k]["slot"])), -float(a[k]["eps_yy"]),
                float(a[k]["gamma_xy"]), -float(b[k]["eps_yy"]), float(b[k]["gamma_xy"])))
s = json.load(open(d + "/summary.json"))["metrics"]
print("weak zone points", s["weak_zone_points"], "peak q", s.get("peak_q"), "dem steps", s.get("dem_steps"))
PY
