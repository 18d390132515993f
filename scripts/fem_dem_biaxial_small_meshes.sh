#!/bin/bash
# Example (d) local on meshes coarser than the study's, from one element up, at the study's slow rate (SLOW=9) and
# with the coarse mesh's time step (0.661 ms, so every mesh sees the same strain increment per step): how far the
# specimen's q falls below the response of its own cell as the number of points grows. Writes
# RES/fem_dem_biaxial_small_meshes.{csv,md} (RES=results); the 8x21 / 10x26 / 12x32 rows come from the runs of
# scripts/fem_dem_biaxial_long.sh in LONG (their own, smaller time steps), the pure-DEM row from DEM_REF.
#   bash scripts/fem_dem_biaxial_small_meshes.sh     # MESHES="1x1 2x5 4x10" OUT=out-fem-dem/biaxial_small JOBS=2
#   ANALYSE_ONLY=1 bash scripts/fem_dem_biaxial_small_meshes.sh
#   A mesh written NXxNY:smooth has a smooth bottom (Rough bottom fraction = 0: only the left corner is held in x), so
#   the homogeneous field meets every boundary condition: session 20's MESHES="1x1 2x5 4x10 8x21:smooth" tells the
#   shortfall that comes with the rough bottom's heterogeneous field from the one that comes with many points.
set -euo pipefail
source scripts/fem_dem_biaxial_lib.sh
MESHES=${MESHES:-1x1 2x5 4x10}
OUT=${OUT:-out-fem-dem/biaxial_small}
LONG=${LONG:-out-fem-dem/biaxial_long_slow9}
DEM_REF=${DEM_REF:-out-dem/cell_size_d_increment/n200_s3}
JOBS=${JOBS:-2}
RES=${RES:-results}
if [ -z "${ANALYSE_ONLY:-}" ]; then
  for entry in $MESHES; do
    mesh=${entry%%:*}
    if [ "$entry" = "$mesh:smooth" ]; then
      biaxial_spawn "$entry" "$OUT/${mesh}_smooth_local" "$mesh" local 0.10 9 --set "Scene/Fem dem biaxial/Time step=0.661e-3" \
        --set "Scene/Fem dem biaxial/Rough bottom fraction=0"
    else
      biaxial_spawn "$entry" "$OUT/${mesh}_local" "$mesh" local 0.10 9 --set "Scene/Fem dem biaxial/Time step=0.661e-3"
    fi
  done
  wait
fi
MESHES="$MESHES" OUT="$OUT" LONG="$LONG" DEM_REF="$DEM_REF" RES="$RES" /usr/bin/python3 - <<'PY'
import json, os, subprocess, sys
sys.path.insert(0, "scripts")
os.environ["FINAL"] = "0.10"
import fem_dem_biaxial as f  # noqa: E402
rows = []
for entry in os.environ["MESHES"].split():
    mesh, _, bottom = entry.partition(":")
    rows.append((mesh, bottom or "rough half", os.path.join(os.environ["OUT"], f"{mesh}_{bottom + '_' if bottom else ''}local")))
for mesh, nxny in [("coarse", "8x21"), ("medium", "10x26"), ("fine", "12x32")]:
    rows.append((nxny, "rough half", os.path.join(os.environ["LONG"], f"{mesh}_local")))
ref = f.read_csv(os.path.join(os.environ["DEM_REF"], "biaxial", "dem_biaxial.csv"))
ref_w = f.window_stats({"axial_strain": -ref["F_yy"]}, -ref["sigma_yy"] - 416e3)
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
head = ["mesh", "bottom", "points", "time_step_ms", "dem_steps_per_point_step"] + \
       [f"q_{100 * a:g}_{100 * b:g}_kPa" for a, b in f.WINDOWS] + [f"below_cell_{100 * a:g}_{100 * b:g}" for a, b in f.WINDOWS]
out = []
for mesh, bottom, d in rows:
    if not os.path.exists(os.path.join(d, "summary.json")):
        print("missing", d, file=sys.stderr)
        continue
    m = json.load(open(os.path.join(d, "summary.json")))["metrics"]
    c = f.read_csv(os.path.join(d, "biaxial.csv"))
    w = f.window_stats(c, 0.5 * (c["q_top"] + c["q_bottom"]))
    nx, ny = (int(x) for x in mesh.split("x"))
    out.append([mesh, bottom, nx * ny, 1e3 * m["time_step"], m["dem_steps"] / (nx * ny * m["steps"])] + [x[0] / 1e3 for x in w] +
               [1 - x[0] / r[0] for x, r in zip(w, ref_w)])
with open(os.path.join(os.environ["RES"], "fem_dem_biaxial_small_meshes.csv"), "w") as fh:
    fh.write(",".join(head) + "\n")
    for r in out:
        fh.write(",".join(str(x) if isinstance(x, (str, int)) else f"{x:.5g}" for x in r) + "\n")
L = ["# Example (d), local: the specimen's q against the number of points\n",
     f"Produced by `MESHES=\"{os.environ['MESHES']}\" bash scripts/fem_dem_biaxial_small_meshes.sh` at commit `{commit}`. "
     "Local runs of `prm/fem_dem_biaxial.prm` at a ninth of its rate to 10 %; " + ", ".join(os.environ["MESHES"].split()) +
     " with the coarse mesh's time step (the same strain increment per step; `:smooth`: Rough bottom fraction = 0), "
     f"the three study meshes from `{os.environ['LONG']}` (their own time steps). Reference: the pure-DEM biaxial test of the "
     f"prm's cell at the same increment (`{os.environ['DEM_REF']}`): "
     + " / ".join(f"{r[0] / 1e3:.0f}" for r in ref_w) + " kPa in the windows below.\n",
     "| mesh | bottom | points | dt (ms) | DEM steps per point and step | " + " | ".join(f"q {100 * a:g}-{100 * b:g} % (kPa)" for a, b in f.WINDOWS) +
     " | below the cell, " + " / ".join(f"{100 * a:g}-{100 * b:g} %" for a, b in f.WINDOWS) + " |",
     "|---|---|---|---|---|" + "---|" * (len(f.WINDOWS) + 1)]
for r in out:
    nw = len(f.WINDOWS)
    L.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.3f} | {r[4]:.1f} | " + " | ".join(f"{x:.0f}" for x in r[5:5 + nw]) + " | " +
             " / ".join(f"{100 * x:.0f} %" for x in r[5 + nw:]) + " |")
open(os.path.join(os.environ["RES"], "fem_dem_biaxial_small_meshes.md"), "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
