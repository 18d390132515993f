#!/usr/bin/python3
"""Kalthoff-Winkler study: structured meshes x regularizations with prm/kalthoff.prm.

    /usr/bin/python3 scripts/kalthoff_study.py [--fracas build/fracas] [--meshes 25,50,100,200]
                                              [--methods rescaling,none] [--ranks 1]

Writes results/kalthoff.csv (mesh,method,crack_angle_initial_deg,crack_angle_chord_deg,
initiation_time_us,peak_speed_over_cR,cells,steps,wall_s plus extra columns), results/kalthoff.md
and results/kalthoff_paths_<method>.png. Every number comes from the runs' summary.json and
crack_path.csv; the runs are kept under output/kalthoff_study/."""
import argparse
import csv
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
ap.add_argument("--meshes", default="25,50,100,200")
ap.add_argument("--methods", default="rescaling,none")
ap.add_argument("--ranks", type=int, default=1)
ap.add_argument("--out", default=os.path.join(ROOT, "output", "kalthoff_study"))
args = ap.parse_args()

rows = []
for method in args.methods.split(","):
    for n in [int(x) for x in args.meshes.split(",")]:
        out = os.path.join(args.out, "%s_%d" % (method.replace(" ", "_"), n))
        cmd = [args.fracas, os.path.join(ROOT, "prm", "kalthoff.prm"), "--output-dir", out,
               "--set", "Scene/Kalthoff/Cells=%d" % n, "--set", "Output/VTU frames=0",
               "--set", "Material model/Orthotropic damage/Regularization=%s" % method]
        if args.ranks > 1:
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks)] + cmd
        print(" ".join(cmd), flush=True)
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if p.returncode != 0:
            print(p.stdout[-2000:], p.stderr[-2000:])
            rows.append(dict(mesh="%dx%d" % (n, n), method=method, status="failed rc=%d" % p.returncode))
            continue
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        m = s["metrics"]
        path = []
        with open(os.path.join(out, "crack_path.csv")) as f:
            for r in list(csv.reader(f))[1:]:
                path.append((float(r[0]), float(r[1])))
        rows.append(dict(
            mesh="%dx%d" % (n, n), method=method,
            crack_angle_initial_deg=m["crack_angle_initial_deg"],
            crack_angle_chord_deg=m["crack_angle_chord_deg"],
            initiation_time_us=m["crack_initiation_time"] * 1e6,
            peak_speed_over_cR=m["peak_crack_speed_over_cR"],
            cells=s["cells"], steps=s["steps"], wall_s=m["wall_time"],
            dissipated_J_per_m=m["dissipated_energy"], eroded_cells=m["eroded_cells"],
            crack_cells=m["crack_cells"], crack_exited=m["crack_exited"],
            notch_y_mm=m["notch_y"] * 1e3, notch_tip_x_mm=m["notch_tip_x"] * 1e3,
            energy_error_max=s["energy_balance_error_max"], status="ok", path=path))
        print("  -> initial %.1f deg, chord %.1f deg, t_i %.2f us, v/cR %.3f, wall %.1f s"
              % (m["crack_angle_initial_deg"], m["crack_angle_chord_deg"],
                 m["crack_initiation_time"] * 1e6, m["peak_crack_speed_over_cR"], m["wall_time"]),
              flush=True)

cols = ["mesh", "method", "crack_angle_initial_deg", "crack_angle_chord_deg", "initiation_time_us",
        "peak_speed_over_cR", "cells", "steps", "wall_s", "dissipated_J_per_m", "eroded_cells",
        "crack_cells", "crack_exited", "notch_y_mm", "notch_tip_x_mm", "energy_error_max", "status"]
os.makedirs(os.path.join(ROOT, "results"), exist_ok=True)
with open(os.path.join(ROOT, "results", "kalthoff.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for r in rows:
        w.writerow([("%.4g" % r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in cols])

for method in args.methods.split(","):
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot([0, 0.05], [0.025, 0.025], "k-", lw=2, label="notch")
    for r in rows:
        if r["method"] == method and r["status"] == "ok" and r["path"]:
            xs, ys = zip(*r["path"])
            ax.plot(xs, ys, "-o", ms=2, label=r["mesh"])
    ax.set_xlim(0, 0.1)
    ax.set_ylim(0, 0.1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Kalthoff crack paths, %s" % method)
    ax.legend(fontsize=7)
    fig.savefig(os.path.join(ROOT, "results", "kalthoff_paths_%s.png" % method.replace(" ", "_")), dpi=120)
    plt.close(fig)

commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                        cwd=ROOT).stdout.strip()
dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                       text=True, cwd=ROOT).stdout.strip()
with open(os.path.join(ROOT, "results", "kalthoff.md"), "w") as f:
    f.write("# Kalthoff-Winkler replay (prm/kalthoff.prm)\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_study.py --meshes %s --methods %s --ranks %d` "
            "at commit `%s`%s, on the shared 2-core development machine (wall times are "
            "indicative only: other jobs were running).\n\n"
            % (args.meshes, args.methods, args.ranks, commit, " (with uncommitted changes)" if dirty else ""))
    f.write("Half model, plane strain, v0 = 16.5 m/s, ramp 0.1 us, 90 us; isotropic damage from "
            "the in-plane principal strains, bilinear law, h_ref = 3 mm for rescaling, erosion at "
            "95 % of the failure strain. Angles from the notch axis (+x): *initial* = line fit of "
            "the crack cells within 20 mm of the tip, *chord* = tip to the end of the path. The "
            "crack is the set of eroded cells connected to the notch tip. Initiation time = first "
            "crack-tip sample (every 0.25 us) with an eroded cell at the tip. Structured meshes "
            "snap the notch to grid lines (notch_y_mm, notch_tip_x_mm columns).\n\n")
    f.write("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n")
    for r in rows:
        f.write("| " + " | ".join(("%.4g" % r[c]) if isinstance(r.get(c), float) else str(r.get(c, ""))
                                  for c in cols) + " |\n")
    f.write("\nReference: experiment about 70 deg; seed 69.8 deg (rescaling), 65.2 deg (nonlocal); "
            "c_R = 2803 m/s.\n\nFigures: " + ", ".join(
                "`kalthoff_paths_%s.png`" % m.replace(" ", "_") for m in args.methods.split(",")) + "\n")
print("wrote results/kalthoff.csv, results/kalthoff.md")
