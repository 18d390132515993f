#!/usr/bin/python3
"""Where the four-point beams dissipate (issue 5, session 4): reads <out>/<method>-<mesh>/
damage_cells.csv of a scripts/four_point_bending.py study (x, y, largest damage variable and the
cell's dissipated energy per unit thickness, written by the scene's postprocess) and splits the
dissipated energy at the end displacement into the crack columns (cell centres within plate/2 +
2.5 mm of a loading point: one coarse cell), the bearing zones (within plate/2 + 5 mm of a
support: the overhang and two coarse cells) and the rest (the
diffuse band along the bottom of the constant-moment zone); counts the crack width in cells
(damage > 0.9) at mid-depth, the crack columns' share in the top half of the depth (y > 7.5 mm,
where the loading-plate corners act), and the load and dissipation when the bottom-fibre opening
between the probes opening_left / opening_right reaches 0.2 mm (history.csv) for each crack and the depth of the diffuse band (mm from the bottom
of the cells at midspan with damage > 0.1).

    /usr/bin/python3 scripts/four_point_bending_split.py --out output/fpb_quarter [--csv results/four_point_bending_split.csv]
        [--crack-halfwidth-mm 2.5]

--crack-halfwidth-mm widens the crack columns beyond plate/2 (session 5, hinged plates: the
cracks form up to 5 mm inside the loading plates' edges, so 6 mm is used there).
"""
import argparse
import csv
import os

import numpy as np

B = 0.015  # thickness (m)
X_LOAD = (38.3333, 71.6667)
X_SUP = (5.0, 105.0)
PLATE = 2.5  # mm


def split(path, crack_halfwidth=2.5):
    d = np.loadtxt(path, delimiter=",", skiprows=1)
    x, y, w, D = d[:, 0] * 1e3, d[:, 1] * 1e3, d[:, 2], d[:, 3] * B
    hx = np.min(np.diff(np.unique(np.round(x, 5))))
    crack = np.zeros(len(x), bool)
    for c in X_LOAD:
        crack |= np.abs(x - c) < 0.5 * PLATE + crack_halfwidth
    bearing = np.zeros(len(x), bool)
    for c in X_SUP:
        bearing |= np.abs(x - c) < 0.5 * PLATE + 5.0
    rest = ~crack & ~bearing
    ys = np.unique(np.round(y, 5))
    row = np.abs(y - ys[len(ys) // 2]) < 1e-6
    widths = [int(np.sum(row & (np.abs(x - c) < 8) & (w > 0.9))) for c in X_LOAD]
    xm = x[np.argmin(np.abs(x - 55.0))]
    mid = (np.abs(x - xm) < 1e-6) & (w > 0.1)
    depth = float(np.max(y[mid]) + 0.5 * (ys[1] - ys[0])) if np.any(mid) else 0.0
    return dict(total=D.sum(), crack=D[crack].sum(), crack_top=D[crack & (y > 7.5)].sum(), bearing=D[bearing].sum(), rest=D[rest].sum(),
                widths=widths, h=hx, diffuse_depth=depth)


def at_opening(out, opening_mm=0.2):
    """Load (N) and dissipated energy (J) when the bottom-fibre opening between the probes
    opening_left / opening_right first reaches opening_mm (history.csv, linear interpolation)."""
    rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
    if "opening_right_ux" not in rows[0]:
        return float("nan"), float("nan")
    o = [(float(r["opening_right_ux"]) - float(r["opening_left_ux"])) * 1e3 for r in rows]
    for k in range(1, len(o)):
        if o[k] >= opening_mm > o[k - 1]:
            f = (opening_mm - o[k - 1]) / (o[k] - o[k - 1])
            g = lambda key, sc: sc * ((1 - f) * float(rows[k - 1][key]) + f * float(rows[k][key]))
            return g("reaction_load_y", -B), g("dissipated", B)
    return float("nan"), float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="output/fpb_quarter")
    ap.add_argument("--csv", default="")
    ap.add_argument("--crack-halfwidth-mm", type=float, default=2.5)
    a = ap.parse_args()
    lines = ["mesh,method,h_mm,dissipated_J,crack_columns_J,bearing_zones_J,rest_J,crack_width_cells_left,"
             "crack_width_cells_right,diffuse_depth_mm,crack_columns_top_half_J,load_N_at_opening_0_2mm,"
             "dissipated_J_at_opening_0_2mm"]
    print("| method | mesh | total (J) | crack columns (top half) | bearing zones | rest (diffuse) | crack widths at mid-depth (cells) | diffuse band depth at midspan | load / dissipated at a bottom opening of 0.2 mm |")
    print("|---|---|---|---|---|---|---|---|---|")
    for method in ("rescaling", "staggered_nonlocal", "none"):
        for mesh in ("coarse", "medium", "fine"):
            f = os.path.join(a.out, "%s-%s" % (method, mesh), "damage_cells.csv")
            if not os.path.exists(f):
                continue
            s = split(f, a.crack_halfwidth_mm)
            P2, D2 = at_opening(os.path.dirname(f))
            print("| %s | %s | %.4f | %.4f (%.4f) | %.4f | %.4f | %d / %d (%.2f / %.2f mm) | %.2f mm | %.1f N / %.4f J |" % (
                method, mesh, s["total"], s["crack"], s["crack_top"], s["bearing"], s["rest"], s["widths"][0], s["widths"][1],
                s["widths"][0] * s["h"], s["widths"][1] * s["h"], s["diffuse_depth"], P2, D2))
            lines.append("%s,%s,%.4f,%.6g,%.6g,%.6g,%.6g,%d,%d,%.3f,%.6g,%.2f,%.6g" % (
                mesh, method, s["h"], s["total"], s["crack"], s["bearing"], s["rest"], s["widths"][0],
                s["widths"][1], s["diffuse_depth"], s["crack_top"], P2, D2))
    if a.csv:
        open(a.csv, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
