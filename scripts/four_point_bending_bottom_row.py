#!/usr/bin/python3
"""The bottom row of cells of four-point beam runs at their end (damage_cells.csv): the largest
damage variable and the dissipated energy of each cell of the lowest row between the loading plates,
one column per run, and per run the median damage of the row outside the crack (cells with damage
<= 0.9): how far the diffuse damage went before the crack localized (results/four_point_bending.md,
session 12). Cells raised by an imperfection bump are still the lowest of their column.

    /usr/bin/python3 scripts/four_point_bending_bottom_row.py --csv CSV --run "label:output_dir" [...]
"""
import argparse
import csv
import os

import numpy as np


def bottom_row(out, x_lo=0.0396, x_hi=0.0704):
    """x_lo / x_hi: the inner edges of the loading plates of the prm's beam (38.33 + 1.25 mm and
    symmetric: 39.58 and 70.42 mm), rounded to 0.1 mm."""
    with open(os.path.join(out, "damage_cells.csv")) as f:
        r = np.array([[float(v) for v in row] for row in list(csv.reader(f))[1:]])
    xs = np.unique(np.round(r[:, 0], 9))
    rows = []
    for x in xs[(xs > x_lo) & (xs < x_hi)]:
        c = r[np.isclose(r[:, 0], x, atol=1e-9)]
        rows.append(c[np.argmin(c[:, 1])])  # the lowest cell of the column
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True)
    ap.add_argument("--csv", required=True)
    a = ap.parse_args()
    cols, data = [], []
    for spec in a.run:
        label, out = spec.split(":", 1)
        b = bottom_row(out)
        outside = b[b[:, 2] <= 0.9, 2]
        print("%s: %d cells, median damage outside the crack %.2f, crack cells at x = %s mm"
              % (label, len(b), np.median(outside), ", ".join("%.2f" % (1e3 * x) for x in b[b[:, 2] > 0.9, 0])))
        cols += ["x_mm " + label, "damage " + label, "dissipated_J_per_m " + label]
        data.append(np.column_stack([1e3 * b[:, 0], b[:, 2], b[:, 3]]))
    n = max(len(d) for d in data)
    with open(a.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for i in range(n):
            row = []
            for d in data:
                row += ["%.4f" % v for v in d[i]] if i < len(d) else ["", "", ""]
            w.writerow(row)


if __name__ == "__main__":
    main()
