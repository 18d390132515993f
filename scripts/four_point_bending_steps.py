#!/usr/bin/python3
"""Load-step convergence of the four-point bending study (issue 5): the same 9 runs
(scripts/four_point_bending.py) with IMPL-EX under plate displacement control at three uniform
load steps, 1.25 / 0.625 / 0.3125 um, read from their tables, and the first-order Richardson
extrapolation to a zero step (IMPL-EX is first order in the step: v_0 = 2 v(h/4) - v(h/2)), with
the spreads across the three meshes per method for each step and for the extrapolation.

    /usr/bin/python3 scripts/four_point_bending_steps.py \
        --tables results/four_point_bending_step_1250nm.csv,results/four_point_bending_step_check.csv,results/four_point_bending.csv \
        --steps-um 1.25,0.625,0.3125 --out results/four_point_bending_steps.csv

Writes the CSV (mesh,method,quantity,value per step...,extrapolated,observed_order) and prints a
markdown table of the spreads.
"""
import argparse
import csv
import math


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tables", required=True)
    ap.add_argument("--steps-um", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    tables = a.tables.split(",")
    steps = [float(s) for s in a.steps_um.split(",")]
    data = []
    for t in tables:
        data.append({(r["mesh"], r["method"]): r for r in csv.DictReader(open(t))})
    keys = [k for k in data[-1] if all(k in d for d in data)]
    rows = []
    for mesh, method in keys:
        for q in ("peak_load_N", "dissipated_J", "disp_at_peak_mm"):
            v = [float(d[(mesh, method)][q]) for d in data]
            ext = 2 * v[-1] - v[-2]
            d1, d2 = v[-3] - v[-2], v[-2] - v[-1]
            order = math.log2(d1 / d2) if d1 * d2 > 0 and d2 != 0 else float("nan")
            rows.append(dict(mesh=mesh, method=method, quantity=q, values=v, extrapolated=ext, order=order))
    with open(a.out, "w") as f:
        f.write("mesh,method,quantity," + ",".join("step_%gum" % s for s in steps) + ",extrapolated,observed_order\n")
        for r in rows:
            f.write("%s,%s,%s,%s,%.6g,%.3g\n" % (r["mesh"], r["method"], r["quantity"],
                                                  ",".join("%.6g" % x for x in r["values"]), r["extrapolated"], r["order"]))
    spr = lambda v: (max(v) - min(v)) / (sum(v) / len(v))
    print("| method | quantity | " + " | ".join("%g um" % s for s in steps) + " | extrapolated |")
    print("|---|---|" + "---|" * (len(steps) + 1))
    for method in ("rescaling", "staggered_nonlocal", "none"):
        for q in ("peak_load_N", "dissipated_J"):
            sel = [r for r in rows if r["method"] == method and r["quantity"] == q]
            if len(sel) < 3:
                continue
            cols = ["%.1f %%" % (100 * spr([r["values"][k] for r in sel])) for k in range(len(steps))]
            cols.append("%.1f %%" % (100 * spr([r["extrapolated"] for r in sel])))
            print("| %s | %s | %s |" % (method, q, " | ".join(cols)))
    print()
    print("| mesh | method | peak (N) per step | extrapolated peak | order | dissipated (J) per step | extrapolated | order |")
    print("|---|---|---|---|---|---|---|---|")
    for mesh, method in keys:
        p = [r for r in rows if (r["mesh"], r["method"], r["quantity"]) == (mesh, method, "peak_load_N")][0]
        d = [r for r in rows if (r["mesh"], r["method"], r["quantity"]) == (mesh, method, "dissipated_J")][0]
        print("| %s | %s | %s | %.1f | %.2g | %s | %.4f | %.2g |" % (
            mesh, method, " / ".join("%.1f" % x for x in p["values"]), p["extrapolated"], p["order"],
            " / ".join("%.4f" % x for x in d["values"]), d["extrapolated"], d["order"]))


if __name__ == "__main__":
    main()
