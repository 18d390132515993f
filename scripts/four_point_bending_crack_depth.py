#!/usr/bin/python3
"""Where the nonlocal beam's dissipation goes, per mesh (session 11, issue 5): for each run, in the
cracked half of the constant-moment zone (33-55 or 55-77 mm, the one with the larger dissipation),
  - the dissipation at the end per height band of 1.25 mm (damage_cells.csv: each cell's
    dissipated energy per unit thickness, times the thickness 0.015 m),
  - at every VTU frame, the crack's depth: the height of the highest cell row holding a cell
    whose failure fraction (the largest regularized strain over the failure strain along a
    principal direction) is at least 1 (separated: the law carries no stress there) and at least
    0.0109 / 0.144 (on the fibre-bridged tail of the law or beyond).

    /usr/bin/python3 scripts/four_point_bending_crack_depth.py --run "label:output_dir" [--run ...] \\
        --csv results/....csv --depth-csv results/....csv --png results/....png
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import four_point_bending_nonlocal_profiles as prof  # noqa: E402
from four_point_bending_crack_history import HALVES, frames, plate_displacement  # noqa: E402

B = 0.015
TAIL = 0.0109 / 0.144
BAND = 1.25  # mm


def cracked_half(out):
    d = np.genfromtxt(os.path.join(out, "damage_cells.csv"), delimiter=",", names=True)
    x, y = d["x"] * 1e3, d["y"] * 1e3
    e = d["dissipated"] * B
    tot = [e[(x > lo) & (x < hi)].sum() for lo, hi in HALVES]
    k = int(np.argmax(tot))
    return HALVES[k], x, y, e


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True)
    ap.add_argument("--end-displacement", type=float, default=5e-4, help="m")
    ap.add_argument("--csv", required=True, help="dissipation per height band")
    ap.add_argument("--depth-csv", required=True, help="crack depth per frame")
    ap.add_argument("--png", default=None)
    ap.add_argument("--title", default="", help="figure title (the command and commit that made it)")
    a = ap.parse_args()
    bands, depth = [], []
    for spec in a.run:
        label, out = spec.split(":", 1)
        (lo, hi), x, y, e = cracked_half(out)
        sel = (x > lo) & (x < hi)
        for j in range(int(round(15. / BAND))):
            inb = sel & (y >= j * BAND) & (y < (j + 1) * BAND)
            bands.append(dict(run=label, half_mm="%g-%g" % (lo, hi), y_lo_mm="%.2f" % (j * BAND),
                              y_hi_mm="%.2f" % ((j + 1) * BAND), dissipated_J="%.6g" % e[inb].sum()))
        bands.append(dict(run=label, half_mm="%g-%g" % (lo, hi), y_lo_mm="all", y_hi_mm="all",
                          dissipated_J="%.6g" % e[sel].sum()))
        bands.append(dict(run=label, half_mm="rest", y_lo_mm="all", y_hi_mm="all",
                          dissipated_J="%.6g" % e[~sel].sum()))
        disp = plate_displacement(out, a.end_displacement)
        for t, vtu in frames(out):
            F = prof.cell_fields(vtu, ["failure fraction"])
            cx, cy, ff = F["x"] * 1e3, F["y"] * 1e3, F["failure fraction"]
            s = (cx > lo) & (cx < hi)
            h = float(np.median(np.diff(np.unique(np.round(cy, 6)))))
            top = lambda m: float(cy[s & m].max() + 0.5 * h) if np.any(s & m) else 0.
            depth.append(dict(run=label, disp_mm="%.4f" % disp(t),
                              separated_depth_mm="%.3f" % top(ff >= 1.), tail_depth_mm="%.3f" % top(ff >= TAIL),
                              cell_height_mm="%.4f" % h))
    for name, rows in ((a.csv, bands), (a.depth_csv, depth)):
        with open(name, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    for r in depth:
        print(r)
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
        for spec in a.run:
            label = spec.split(":", 1)[0]
            rb = [r for r in bands if r["run"] == label and r["y_lo_mm"] != "all"]
            yc = [0.5 * (float(r["y_lo_mm"]) + float(r["y_hi_mm"])) for r in rb]
            ax1.plot([float(r["dissipated_J"]) for r in rb], yc, "o-", ms=3, label=label)
            rd = [r for r in depth if r["run"] == label]
            l, = ax2.plot([float(r["disp_mm"]) for r in rd], [float(r["separated_depth_mm"]) for r in rd],
                          "o-", ms=3, label=label + " separated")
            ax2.plot([float(r["disp_mm"]) for r in rd], [float(r["tail_depth_mm"]) for r in rd], "s--", ms=3,
                     color=l.get_color(), lw=0.8)
        ax1.set_xlabel("dissipated energy per 1.25 mm height band, cracked half (J)")
        ax1.set_ylabel("height above the bottom face (mm)")
        ax1.set_title("at 0.5 mm", fontsize=9)
        ax2.set_xlabel("plate (spreader pivot) displacement (mm)")
        ax2.set_ylabel("crack depth (mm)")
        ax2.set_title("solid: failure fraction >= 1 (separated); dashed: on the tail or beyond", fontsize=9)
        for ax in (ax1, ax2):
            ax.grid(alpha=0.3)
        ax1.legend(fontsize=7)
        ax2.legend(fontsize=7)
        if a.title:
            fig.suptitle(a.title, fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=130)


if __name__ == "__main__":
    main()
