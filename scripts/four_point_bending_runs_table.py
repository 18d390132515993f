#!/usr/bin/python3
"""One row per finished four-point bending run (hinged plates: the load-point displacement is the
load factor times the end displacement): peak load, displacement at the peak, load and dissipation
at 0.3 mm, dissipation at the end, steps and wall time, read from the run's history.csv and
summary.json. Used for the session-7 rows of results/four_point_bending.md (step checks, the extra
fine mesh), whose runs were made one by one (commands there).

    /usr/bin/python3 scripts/four_point_bending_runs_table.py --end-displacement 5e-4 \\
        --run "mesh,method,step_um,m:output_dir" [--run ...] --csv results/....csv
"""
import argparse
import csv
import json
import os

import numpy as np

B = 0.015  # thickness (m)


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
    a = ap.parse_args()
    rows = [row(r, a.end_displacement) for r in a.run]
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
