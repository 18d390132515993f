#!/usr/bin/env python3
"""FEM x DEM example (d): two field measures from a run's elements.csv that the analysis of
scripts/fem_dem_biaxial.py does not tabulate.
  lateral scatter: the standard deviation over the points of sigma_xx / p0 at one element snapshot, averaged over the
                   snapshots in an axial strain window (session 20's measure of the coarse mesh's ringing: in
                   equilibrium every row carries p0 on average);
  row means:       the mean -eps_yy of each element row, bottom to top, at the snapshot nearest to a strain;
  final tilt:      the top platen's tilt (rad) in the last row of biaxial.csv (0 for a platen that does not tilt).
Only complete snapshots (every element) are read.

Usage: /usr/bin/python3 scripts/fem_dem_biaxial_field_stats.py [--at 0.033] [--p0 416e3] [--csv F] LABEL:RUN_DIR ...
Prints a table and writes it to F as CSV (columns label, scatter_1_3p5, scatter_3p5_10, at_strain, row_means_pct, final_tilt)."""
import argparse, csv
from collections import defaultdict
import numpy as np


def stats(d, at, p0):
    sxx, eyy, eps = defaultdict(list), defaultdict(dict), {}
    for r in csv.DictReader(open(d + "/elements.csv")):
        s = int(r["step"])
        sxx[s].append(float(r["sigma_xx"]))
        eyy[s][int(r["row"])] = eyy[s].get(int(r["row"]), []) + [-float(r["eps_yy"])]
        eps[s] = float(r["axial_strain"])
    n = max(len(v) for v in sxx.values())
    full = [s for s in sxx if len(sxx[s]) == n]
    win = lambda a, b: np.mean([np.std(sxx[s]) / p0 for s in full if a <= eps[s] < b])
    s_at = min(full, key=lambda s: abs(eps[s] - at))
    rows = [np.mean(eyy[s_at][j]) for j in sorted(eyy[s_at])]
    last = list(csv.DictReader(open(d + "/biaxial.csv")))[-1]
    return win(0.01, 0.035), win(0.035, 0.10 + 1e-9), eps[s_at], rows, float(last.get("top_tilt") or 0.)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--at", type=float, default=0.033)
    ap.add_argument("--p0", type=float, default=416e3)
    ap.add_argument("--csv", default="")
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    out = []
    for spec in a.runs:
        label, d = spec.split(":", 1)
        s1, s2, e, rows, tilt = stats(d, a.at, a.p0)
        out.append((label, s1, s2, e, rows, tilt))
        print(f"{label}: lateral scatter 1-3.5 % {s1:.3f}, 3.5-10 % {s2:.3f}; row means of -eps_yy (%) at {100 * e:.2f} %, "
              "bottom to top: " + " ".join("%.1f" % (100 * v) for v in rows) + f"; final tilt {tilt:.4f}")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("label,scatter_1_3p5,scatter_3p5_10,at_strain,row_means_pct,final_tilt\n")
            for label, s1, s2, e, rows, tilt in out:
                f.write(f"{label},{s1:.4f},{s2:.4f},{e:.5f}," + " ".join("%.2f" % (100 * v) for v in rows) + f",{tilt:.5f}\n")


if __name__ == "__main__":
    main()
