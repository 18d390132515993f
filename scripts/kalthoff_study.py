#!/usr/bin/python3
"""Kalthoff-Winkler study with prm/kalthoff.prm: structured and unstructured meshes x
regularizations, tables, crack paths and the speed-accuracy plot.

    /usr/bin/python3 scripts/kalthoff_study.py [--fracas build/fracas] [--meshes 25,50,100,200]
        [--methods rescaling,staggered nonlocal] [--none-meshes 100,200] [--unstructured 1.0,2.0]
        [--ranks 1] [--reuse] [--set "Material model/Orthotropic damage/X=Y" ...]

Unstructured quad meshes are made at run time with gmsh from examples/kalthoff/
kalthoff_unstructured.geo (average size in mm). --reuse keeps a run whose output directory
already holds a summary.json written by the same command (runs are kept under
output/kalthoff_study/). Writes results/kalthoff.csv (mesh,method,crack_angle_initial_deg,
crack_angle_chord_deg,initiation_time_us,peak_speed_over_cR,cells,steps,wall_s plus extra
columns), results/kalthoff.md (table; the hand-written findings are kept from the existing file
below the marker line), results/kalthoff_paths_<method>.png and
results/kalthoff_speed_accuracy.png. Every number comes from the runs' summary.json and
crack_path.csv."""
import argparse
import csv
import json
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
ap.add_argument("--meshes", default="25,50,100,200")
ap.add_argument("--methods", default="rescaling,staggered nonlocal")
ap.add_argument("--none-meshes", default="100,200")
ap.add_argument("--unstructured", default="1.0,2.0")
ap.add_argument("--ranks", type=int, default=1)
ap.add_argument("--reuse", action="store_true")
ap.add_argument("--only-run", action="store_true", help="run, do not write results/")
ap.add_argument("--set", action="append", default=[], dest="sets")
ap.add_argument("--skip", action="append", default=[],
                help="leave out one run, as METHOD:MESH, e.g. 'staggered nonlocal:200x200'")
ap.add_argument("--out", default=os.path.join(ROOT, "output", "kalthoff_study"))
ap.add_argument("--name", default="kalthoff", help="results/<name>.{md,csv}, <name>_paths_*.png, ...")
args = ap.parse_args()
MARKER = "## Findings"
TARGET = 70.0


def split(s):
    return [x for x in s.split(",") if x.strip()]


def make_mesh(h_mm):
    d = os.path.join(args.out, "meshes")
    os.makedirs(d, exist_ok=True)
    msh = os.path.join(d, "kalthoff_h%s.msh" % h_mm)
    if not os.path.exists(msh):
        geo = os.path.join(ROOT, "examples", "kalthoff", "kalthoff_unstructured.geo")
        subprocess.run(["gmsh", "-2", "-format", "msh22", "-setnumber", "h", str(float(h_mm) * 1e-3),
                        geo, "-o", msh], check=True, capture_output=True)
    return msh


runs = []  # (mesh label, method, extra --set list)
for method in split(args.methods):
    for n in split(args.meshes):
        runs.append(("%sx%s" % (n, n), method, ["Scene/Kalthoff/Cells=%s" % n]))
    for h in split(args.unstructured):
        runs.append(("unstr %smm" % h, method, ["Scene/Kalthoff/Mesh file=%s" % make_mesh(h)]))
for n in split(args.none_meshes):
    runs.append(("%sx%s" % (n, n), "none", ["Scene/Kalthoff/Cells=%s" % n]))

runs = [r for r in runs if "%s:%s" % (r[1], r[0]) not in args.skip]


def run_dir(mesh, method):
    return os.path.join(args.out, "%s_%s" % (method.replace(" ", "_"), mesh.replace(" ", "_")))


def built_from():
    """The commit of the work tree (the build is assumed to be of it), and whether the tracked
    files differ from it."""
    c = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                       cwd=ROOT).stdout.strip()
    d = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                       text=True, cwd=ROOT).stdout.strip()
    return c + (" (with uncommitted changes)" if d else "")


run_commits = set()
rows = []
for mesh, method, sets in runs:
    out = run_dir(mesh, method)
    cmd = [args.fracas, os.path.join(ROOT, "prm", "kalthoff.prm"), "--output-dir", out,
           "--set", "Output/VTU frames=0",
           "--set", "Material model/Orthotropic damage/Regularization=%s" % method]
    for s in sets + args.sets:
        cmd += ["--set", s]
    if args.ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks)] + cmd
    stamp = os.path.join(out, "command.txt")
    have = (args.reuse and os.path.exists(os.path.join(out, "summary.json")) and
            os.path.exists(stamp) and open(stamp).read() == " ".join(cmd))
    if not have:
        print(" ".join(cmd), flush=True)
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if p.returncode != 0:
            print(p.stdout[-2000:], p.stderr[-2000:])
            rows.append(dict(mesh=mesh, method=method, status="failed rc=%d" % p.returncode))
            continue
        with open(stamp, "w") as f:
            f.write(" ".join(cmd))
        with open(os.path.join(out, "commit.txt"), "w") as f:
            f.write(built_from())
    cfile = os.path.join(out, "commit.txt")
    run_commits.add(open(cfile).read().strip() if os.path.exists(cfile) else "not recorded")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    m = s["metrics"]
    path = []
    with open(os.path.join(out, "crack_path.csv")) as f:
        for r in list(csv.reader(f))[1:]:
            path.append((float(r[0]), float(r[1])))
    rows.append(dict(
        mesh=mesh, method=method,
        crack_angle_initial_deg=m["crack_angle_initial_deg"],
        crack_angle_chord_deg=m["crack_angle_chord_deg"],
        initiation_time_us=m["crack_initiation_time"] * 1e6,
        peak_speed_over_cR=m.get("peak_front_speed_resolved_over_cR", float("nan")),
        speed_window_us=m.get("peak_front_speed_resolved_window", float("nan")) * 1e6,
        peak_length_speed_over_cR=m["peak_crack_speed_over_cR"],
        cells=s["cells"], steps=s["steps"], wall_s=m["wall_time"],
        crack_angle_near_deg=m.get("crack_angle_near_deg", float("nan")),
        peak_length_speed_smoothed_over_cR=m.get("peak_crack_speed_smoothed_over_cR", float("nan")),
        peak_front_speed_over_cR=m.get("peak_front_speed_over_cR", ""),
        peak_front_speed_smoothed_over_cR=m.get("peak_front_speed_smoothed_over_cR", ""),
        dissipated_J_per_m=m["dissipated_energy"], eroded_cells=m["eroded_cells"],
        crack_cells=m["crack_cells"], crack_main_branch_cells=m.get("crack_main_branch_cells", ""),
        crack_exited=m["crack_exited"],
        notch_y_mm=m["notch_y"] * 1e3, notch_tip_x_mm=m["notch_tip_x"] * 1e3,
        energy_error_max=s["energy_balance_error_max"], status="ok", path=path))
    r = rows[-1]
    print("  %s %s -> near %.1f, initial %.1f, chord %.1f deg, t_i %.2f us, v/cR %.2f (smoothed %.2f), "
          "wall %.0f s" % (mesh, method, r["crack_angle_near_deg"], r["crack_angle_initial_deg"],
                            r["crack_angle_chord_deg"], r["initiation_time_us"], r["peak_speed_over_cR"],
                            r["peak_length_speed_smoothed_over_cR"], r["wall_s"]), flush=True)

if args.only_run:
    raise SystemExit(0)

cols = ["mesh", "method", "crack_angle_initial_deg", "crack_angle_chord_deg", "initiation_time_us",
        "peak_speed_over_cR", "cells", "steps", "wall_s", "crack_angle_near_deg", "speed_window_us",
        "peak_front_speed_over_cR", "peak_front_speed_smoothed_over_cR", "peak_length_speed_over_cR",
        "peak_length_speed_smoothed_over_cR",
        "dissipated_J_per_m", "eroded_cells", "crack_cells",
        "crack_main_branch_cells", "crack_exited", "notch_y_mm", "notch_tip_x_mm", "energy_error_max", "status"]
os.makedirs(os.path.join(ROOT, "results"), exist_ok=True)
with open(os.path.join(ROOT, "results", args.name + ".csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for r in rows:
        w.writerow([("%.4g" % r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in cols])

methods = []
for r in rows:
    if r["method"] not in methods:
        methods.append(r["method"])
for method in methods:
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot([0, 0.05], [0.025, 0.025], "k-", lw=2, label="notch")
    ax.plot([0.05, 0.05 + 0.075 / math.tan(math.radians(TARGET))], [0.025, 0.1], "k:", lw=1,
            label="70 deg from the tip")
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
    fig.savefig(os.path.join(ROOT, "results", "%s_paths_%s.png" % (args.name, method.replace(" ", "_"))), dpi=120)
    plt.close(fig)

# Speed-accuracy: angle error and crack speed against wall time.
fig, axs = plt.subplots(1, 3, figsize=(14, 4.2))
marks = {"rescaling": "o", "staggered nonlocal": "s", "none": "^"}
colors = {"rescaling": "C0", "staggered nonlocal": "C3", "none": "C2"}
for method in methods:
    ok = [r for r in rows if r["method"] == method and r["status"] == "ok"]
    if not ok:
        continue
    t = [r["wall_s"] for r in ok]
    c = colors.get(method, "k")
    axs[0].plot(t, [abs(r["crack_angle_initial_deg"] - TARGET) for r in ok], marks.get(method, "x"),
                color=c, label=method + " (initial, 20 mm fit)")
    axs[0].plot(t, [abs(r["crack_angle_chord_deg"] - TARGET) for r in ok], marks.get(method, "x"),
                color=c, mfc="none", label=method + " (chord)")
    axs[1].plot(t, [r["peak_length_speed_over_cR"] for r in ok], marks.get(method, "x"), color=c, mfc="none",
                label=method + " (3 us window)")
    axs[1].plot(t, [r["peak_length_speed_smoothed_over_cR"] for r in ok], marks.get(method, "x"), color=c,
                label=method + " (10 us window)")
    front = [r for r in ok if r.get("peak_front_speed_over_cR", "") != ""]
    axs[2].plot([r["wall_s"] for r in front], [r["peak_front_speed_over_cR"] for r in front],
                marks.get(method, "x"), color=c, mfc="none", label=method + " (3 us window)")
    axs[2].plot([r["wall_s"] for r in front], [r["peak_front_speed_smoothed_over_cR"] for r in front],
                marks.get(method, "x"), color=c, label=method + " (10 us window)")
    axs[2].plot([r["wall_s"] for r in front], [r["peak_speed_over_cR"] for r in front], "+", color=c,
                ms=9, label=method + " (resolved window)")
    for r in ok:
        axs[0].annotate(r["mesh"], (r["wall_s"], abs(r["crack_angle_initial_deg"] - TARGET)), fontsize=6)
        axs[1].annotate(r["mesh"], (r["wall_s"], r["peak_length_speed_smoothed_over_cR"]), fontsize=6)
    for r in front:
        axs[2].annotate(r["mesh"], (r["wall_s"], r["peak_front_speed_over_cR"]), fontsize=6)
for ax in axs:
    ax.set_xscale("log")
    ax.set_xlabel("wall time (s, 1 rank, shared machine)")
    ax.legend(fontsize=6)
axs[0].set_yscale("symlog", linthresh=1)
axs[0].set_ylim(0, 200)
axs[0].axhline(5, color="k", ls=":", lw=1)
axs[0].set_ylabel("|crack angle - 70 deg| (deg)")
for ax, what in ((axs[1], "connected length"), (axs[2], "front along the main branch")):
    ax.set_yscale("log")
    ax.axhline(1, color="k", ls=":", lw=1)
    ax.set_ylabel("peak crack speed / c_R")
    ax.set_title(what, fontsize=9)
fig.suptitle("Kalthoff: accuracy and crack speed against cost")
fig.tight_layout()
fig.savefig(os.path.join(ROOT, "results", args.name + "_speed_accuracy.png"), dpi=120)
plt.close(fig)

written_at = built_from()
# The damage drive as the runs read it (their parameters.prm).
drive = "damage drive unknown"
for mesh, method, sets in runs:
    prm_out = os.path.join(run_dir(mesh, method), "parameters.prm")
    if os.path.exists(prm_out):
        got = {}
        for line in open(prm_out):
            t = line.strip()
            for key in ("Effective strain", "Isotropic damage"):
                if t.startswith("set " + key + " "):
                    got[key] = t.split("=", 1)[1].strip()
        drive = "damage from the in-plane %s (%s damage)" % (
            got.get("Effective strain", "?"),
            "isotropic" if got.get("Isotropic damage") == "true" else "orthotropic")
        break
md = os.path.join(ROOT, "results", args.name + ".md")
findings = ""
if os.path.exists(md):
    old = open(md).read()
    if MARKER in old:
        findings = old[old.index(MARKER):]
with open(md, "w") as f:
    f.write("# Kalthoff-Winkler replay (prm/kalthoff.prm)\n\n")
    extra = "".join(' --set "%s"' % s for s in args.sets) + "".join(' --skip "%s"' % s for s in args.skip)
    if args.name != "kalthoff":
        extra += " --name %s --out %s" % (args.name, os.path.relpath(args.out, ROOT))
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_study.py --meshes %s --methods \"%s\" "
            "--none-meshes %s --unstructured %s --ranks %d%s`; runs made at commit %s (tables written "
            "at %s), on the shared 2-core development machine (wall times are indicative only: "
            "other jobs were running).\n\n"
            % (args.meshes, args.methods, args.none_meshes, args.unstructured, args.ranks, extra,
               ", ".join("`%s`" % c for c in sorted(run_commits)), written_at))
    f.write("Half model, plane strain, v0 = 16.5 m/s, ramp 0.1 us, 90 us; " + drive + ", tension only, bilinear "
            "law, erosion at 95 % of the failure strain; the material data of prm/kalthoff.prm. "
            "Angles from the notch axis (+x): *near* = total-least-squares line through the main-branch "
            "cells within 10 mm of the tip, *initial* = the same within 20 mm, *chord* = tip to the end "
            "of the path. The crack is the set of eroded cells connected to the notch tip; its main "
            "branch (crack_main_branch_cells) the cells near the longest way through it from the tip, "
            "and the path the main-branch cells binned along that way. Initiation time = first crack-tip sample "
            "(every 0.25 us) with an eroded cell at the tip. Crack front = the farthest position "
            "along the final main branch eroded so far (from each cell's erosion time); it counts a "
            "segment eroding ahead of the tip when it erodes and not when it joins. "
            "peak_speed_over_cR = its largest growth over at least speed_window_us = max(3 us, "
            "h / (0.1 c_R)), h the mean main-branch cell size, the window over which one cell of "
            "quantization is at most 0.1 c_R (peak_front_speed_resolved_over_cR); "
            "peak_front_speed(_smoothed)_over_cR = the same over at least 3 us (10 us); "
            "peak_length_speed(_smoothed)_over_cR = the growth of the length of the crack path "
            "connected to the tip over at least 3 us (10 us), which jumps when a segment joins. "
            "Structured meshes snap the notch to grid lines "
            "(notch_y_mm, notch_tip_x_mm); unstructured meshes come from "
            "examples/kalthoff/kalthoff_unstructured.geo.\n\n")
    f.write("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n")
    for r in rows:
        f.write("| " + " | ".join(("%.4g" % r[c]) if isinstance(r.get(c), float) else str(r.get(c, ""))
                                  for c in cols) + " |\n")
    f.write("\nReference: experiment about 70 deg; seed 69.8 deg (rescaling), 65.2 deg (nonlocal); "
            "c_R = 2803 m/s.\n\nFigures: " + ", ".join(
                "`%s_paths_%s.png`" % (args.name, m.replace(" ", "_")) for m in methods) +
            ", `%s_speed_accuracy.png`\n\n" % args.name)
    f.write(findings if findings else MARKER + " (hand-written)\n\n(to be written)\n")
print("wrote results/%s.csv, results/%s.md" % (args.name, args.name))
