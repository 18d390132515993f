#!/usr/bin/python3
"""One row per finished four-point bending run (hinged plates: the load-point displacement is the
load factor times the end displacement): peak load, displacement at the peak, load and dissipation
at 0.3 mm, dissipation at the end, steps and wall time, read from the run's history.csv and
summary.json. Used for the session-7 rows of results/four_point_bending.md (step checks, the extra
fine mesh), whose runs were made one by one (commands there).

    /usr/bin/python3 scripts/four_point_bending_runs_table.py --end-displacement 5e-4 \\
        --run "mesh,method,step_um,m:output_dir" [--run ...] --csv results/....csv \\
        [--png results/....png --title "..." [--reference results/four_point_bending_curves.csv \\
         --reference-method staggered_nonlocal --reference-label "seed expansion"]]

--png overlays the runs' load-displacement curves (one colour per mesh, solid), and with
--reference the curves of one method from a study's curves CSV (dashed, same colours).
"""
import argparse
import csv
import json
import os

import numpy as np

B = 0.015  # thickness (m)


def curve(spec, end_disp):
    label, out = spec.split(":", 1)
    with open(os.path.join(out, "history.csv")) as f:
        h = list(csv.DictReader(f))
    return label, [float(r["load_factor"]) * end_disp * 1e3 for r in h], [-float(r["reaction_load_y"]) * B for r in h]


def plot(a):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"coarse": "C0", "medium": "C1", "fine": "C2", "extra_fine": "C3"}
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for spec in a.run:
        label, d, P = curve(spec, a.end_displacement)
        mesh = label.split(",")[0]
        ax.plot(d, P, color=colours.get(mesh, "k"), label=label.replace(",", " "))
    if a.reference:
        with open(a.reference) as f:
            ref = [r for r in csv.DictReader(f) if r["method"] == a.reference_method]
        for mesh in colours:
            pts = [(float(r["disp_mm"]), float(r["load_N"])) for r in ref if r["mesh"] == mesh]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", color=colours[mesh], lw=0.9,
                        label="%s %s" % (mesh, a.reference_label))
    ax.set_xlabel("load-point displacement (mm)")
    ax.set_ylabel("load P (N)")
    ax.set_title(a.title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.png, dpi=130)


def row(spec, end_disp):
    label, out = spec.split(":", 1)
    mesh, method, step_um, m = label.split(",")
    with open(os.path.join(out, "history.csv")) as f:
        h = list(csv.DictReader(f))
    d = np.array([float(r["load_factor"]) * end_disp * 1e3 for r in h])
    P = np.array([-float(r["reaction_load_y"]) * B for r in h])
    D = np.array([float(r["dissipated"]) * B for r in h])
    i = int(np.argmax(P))
    s = {}
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    return dict(mesh=mesh, method=method, step_um=step_um, over_nonlocal_m=m,
                peak_load_N="%.3f" % P[i], disp_at_peak_mm="%.5f" % d[i],
                load_0_3mm_N="%.2f" % np.interp(0.3, d, P), dissipated_0_3mm_J="%.6g" % np.interp(0.3, d, D),
                reached_mm="%.4f" % d[-1], dissipated_end_J="%.6g" % D[-1],
                steps=s.get("steps", len(h) - 1), wall_s="%.1f" % s.get("wall_s", float("nan")))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True)
    ap.add_argument("--end-displacement", type=float, default=5e-4, help="m")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--title", default="")
    ap.add_argument("--reference", default=None, help="a study's curves CSV (mesh,method,disp_mm,load_N,...)")
    ap.add_argument("--reference-method", default="staggered_nonlocal")
    ap.add_argument("--reference-label", default="reference")
    a = ap.parse_args()
    if a.png:
        plot(a)
    rows = [row(r, a.end_displacement) for r in a.run]
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
