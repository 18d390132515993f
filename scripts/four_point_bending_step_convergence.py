#!/usr/bin/python3
"""Tables and figures of the session-11 study (scripts/four_point_bending_session11.sh): runs of the
four-point beam per mesh, grouped by method and load step (the step study under displacement
control, and the opening + IMPL-EX error control runs).

    /usr/bin/python3 scripts/four_point_bending_step_convergence.py --csv CSV --png PNG \\
        --run "mesh,method,step_um,m:output_dir" [--run ...] [--group medium,h0.8333,fine ...]

mesh: coarse, medium, fine, extra_fine or h<element size in mm> (Mesh = custom).

--csv: one row per run (scripts/four_point_bending_runs_table.py's columns, and from history.csv the
       sums of the positive and of the negative step increments of the dissipated energy, the
       number of steps whose increment is negative and the largest load drop in one step) and, per mesh with
       two or more steps of the same method, a row 'extrapolated' with the dissipation at 0.3 and
       0.5 mm extrapolated to a zero step: first order in the step (IMPL-EX's order), from the two
       smallest steps; with three steps in ratio 2 also the observed order p of the dissipation at
       0.5 mm (column observed_order; empty where the three values do not converge monotonically).
       The extrapolation assumes the two steps are in the asymptotic range: read it with the
       per-step values.
--png: load (top) and dissipation (bottom) against the load-point displacement, one panel per
       mesh, one colour per method and step (--label method=text names them in the legend).
Prints the spreads (max - min) / min of peak and dissipation over the meshes, per method and step
and for the extrapolated values.
"""
import argparse
import csv
import json
import os
import sys
import textwrap

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import four_point_bending_runs_table as rt  # noqa: E402

SIZE_MM = {"coarse": 2.5, "medium": 1.25, "fine": 0.625, "extra_fine": 0.3125}


def mesh_size(mesh):
    """Element size (mm) of a named mesh, or of 'h<size in mm>' (Mesh = custom, e.g. h0.8333)."""
    return SIZE_MM[mesh] if mesh in SIZE_MM else float(mesh[1:])


def series(out, end_disp):
    with open(os.path.join(out, "history.csv")) as f:
        h = list(csv.DictReader(f))
    d = np.array([float(r["load_factor"]) * end_disp * 1e3 for r in h])
    P = np.array([-float(r["reaction_load_y"]) * rt.B for r in h])
    D = np.array([float(r["dissipated"]) * rt.B for r in h])
    return d, P, D


def extrapolated(rows):
    """Per mesh and method: zero-step dissipation, first order from the two smallest steps."""
    out = []
    keys = sorted({(r["mesh"], r["method"]) for r in rows}, key=lambda k: (-mesh_size(k[0]), k[1]))
    for mesh, method in keys:
        rs = sorted([r for r in rows if r["mesh"] == mesh and r["method"] == method],
                    key=lambda r: -float(r["step_um"]))
        if len(rs) < 2:
            continue
        a, b = rs[-2], rs[-1]
        q = float(a["step_um"]) / float(b["step_um"])
        ext = {}
        for col in ("peak_load_N", "dissipated_0_3mm_J", "dissipated_end_J"):
            fa, fb = float(a[col]), float(b[col])
            ext[col] = (q * fb - fa) / (q - 1.)
        p = float("nan")
        if len(rs) >= 3:
            d = [float(r["dissipated_end_J"]) for r in rs[-3:]]
            ratio = [float(rs[-3]["step_um"]) / float(rs[-2]["step_um"]),
                     float(rs[-2]["step_um"]) / float(rs[-1]["step_um"])]
            if abs(ratio[0] - 2.) < 1e-9 and abs(ratio[1] - 2.) < 1e-9 and (d[1] - d[2]) != 0.:
                r_ = (d[0] - d[1]) / (d[1] - d[2])
                # an order only where the three values converge monotonically (r > 1)
                p = np.log2(r_) if r_ > 1. else float("nan")
        row = {k: "" for k in rows[0].keys()}
        row.update(mesh=mesh, method=method, step_um="extrapolated", over_nonlocal_m=a["over_nonlocal_m"],
                   peak_load_N="%.3f" % ext["peak_load_N"], dissipated_0_3mm_J="%.6g" % ext["dissipated_0_3mm_J"],
                   dissipated_end_J="%.6g" % ext["dissipated_end_J"],
                   observed_order="" if np.isnan(p) else "%.2f" % p)
        out.append(row)
    return out


def spreads(rows, label, groups=()):
    for col in ("peak_load_N", "dissipated_end_J"):
        v = {r["mesh"]: float(r[col]) for r in rows}
        for group in [["coarse", "medium", "fine"], ["medium", "fine", "extra_fine"], ["medium", "fine"]] + list(groups):
            if all(m in v for m in group):
                x = [v[m] for m in group]
                print("%s %s spread %s: %.1f %%" % (label, col, "/".join(group), 100. * (max(x) - min(x)) / min(x)))


def plot(a, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    meshes = sorted({s.split(",")[0] for s in a.run}, key=lambda m: -mesh_size(m))
    variants = []  # one colour per (method, step), in the order of --run
    for spec in a.run:
        v = tuple(spec.split(":", 1)[0].split(",")[1:3])
        if v not in variants:
            variants.append(v)
    panels = ["all meshes"] if a.overlay else meshes
    fig, axes = plt.subplots(2, len(panels), figsize=(9 if a.overlay else 4.2 * len(panels), 7 if a.overlay else 6.5),
                             sharex=True, sharey="row", squeeze=False)
    for spec in a.run:
        label, out = spec.split(":", 1)
        mesh, method, step_um, m = label.split(",")
        d, P, D = series(out, a.end_displacement)
        if a.overlay:  # one colour per mesh
            j = 0
            kw = dict(color="C%d" % (meshes.index(mesh) % 10), lw=0.9,
                      ls=["-", "--", ":", "-."][variants.index((method, step_um)) % 4],
                      label="%s (%.4g mm), %s" % (mesh, mesh_size(mesh), a.labels.get(method, method)))
        else:
            j = meshes.index(mesh)
            kw = dict(color="C%d" % (variants.index((method, step_um)) % 10), lw=0.9,
                      label="%s, %s um" % (a.labels.get(method, method), step_um))
        axes[0, j].plot(d, P, **kw)
        axes[1, j].plot(d, D, **kw)
    for j, mesh in enumerate(panels):
        axes[0, j].set_title(mesh if a.overlay else "%s mesh" % mesh, fontsize=9)
        axes[1, j].set_xlabel("load-point displacement (mm)")
        for i in range(2):
            axes[i, j].grid(alpha=0.3)
        axes[0, j].legend(fontsize=6, loc="upper right")
    axes[0, 0].set_ylabel("load P (N)")
    if a.title:
        fig.suptitle("\n".join(textwrap.wrap(a.title, 120)), fontsize=8)
    axes[1, 0].set_ylabel("dissipated energy (J)")
    fig.tight_layout()
    fig.savefig(png, dpi=130)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True)
    ap.add_argument("--end-displacement", type=float, default=5e-4, help="m")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--label", action="append", default=[], help="method=legend text")
    ap.add_argument("--overlay", action="store_true", help="--png: every mesh in one panel, one colour per mesh, one line style per method")
    ap.add_argument("--group", action="append", default=[],
                    help="comma-separated meshes whose spread is also printed (e.g. medium,h0.8333,fine)")
    ap.add_argument("--title", default="", help="figure title (the command and commit that made it)")
    ap.add_argument("--localization", action="store_true",
                    help="add the crack's position (crack_x_mm: the most damaged cell) and the share of the "
                         "dissipation outside the cracked cells (diffuse_share: damage <= 0.9) from summary.json")
    ap.add_argument("--opening-mm", default="",
                    help="comma-separated openings (mm; opening-controlled runs: Opening end * time, with "
                         "Opening end = 1 mm) at which to add the dissipation, monotone in the opening where the "
                         "plate displacement is not: columns dissipated_at_opening_<v>mm_J, empty past the "
                         "run's end")
    a = ap.parse_args()
    a.labels = dict(l.split("=", 1) for l in a.label)
    rows = [rt.row(s, a.end_displacement) for s in a.run]
    for r, spec in zip(rows, a.run):
        d, P, D = series(spec.split(":", 1)[1], a.end_displacement)
        dD = np.diff(D)
        r["dissipation_increments_positive_J"] = "%.6g" % dD[dD > 0.].sum()
        r["dissipation_increments_negative_J"] = "%.6g" % dD[dD < 0.].sum()
        r["steps_negative_dissipation"] = int((dD < 0.).sum())
        r["largest_load_drop_N"] = "%.2f" % -np.diff(P).min()
        r["observed_order"] = ""
        levels = [float(x) for x in a.opening_mm.split(",") if x]
        if levels:
            with open(os.path.join(spec.split(":", 1)[1], "history.csv")) as f:
                t = np.array([float(q["time"]) for q in csv.DictReader(f)])  # opening / Opening end (1 mm)
        for v, name in zip(levels, [x for x in a.opening_mm.split(",") if x]):
            ok = "opening" in r["method"] and t[-1] >= v  # time is the opening under opening control only
            r["dissipated_at_opening_%smm_J" % name] = ("%.6g" % np.interp(v, t, D)) if ok else ""
        if a.localization:  # empty for a run stopped before its end (no summary.json)
            r["crack_x_mm"] = r["diffuse_share"] = ""
            sj = os.path.join(spec.split(":", 1)[1], "summary.json")
            if os.path.exists(sj):
                with open(sj) as f:
                    m = json.load(f)["metrics"]
                r["crack_x_mm"] = "%.2f" % (1e3 * m["max_damage_x"])
                tot = m["dissipated_cracked_cells"] + m["dissipated_other_cells"]
                r["diffuse_share"] = "%.3f" % (m["dissipated_other_cells"] / tot if tot > 0. else float("nan"))
    ext = extrapolated(rows)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows + ext)
    for r in rows + ext:
        print(", ".join("%s=%s" % kv for kv in r.items()))
    for key in sorted({(r["method"], r["step_um"]) for r in rows}):
        spreads([r for r in rows if (r["method"], r["step_um"]) == key], "%s, %s um:" % key,
                [g.split(",") for g in a.group])
    for method in sorted({r["method"] for r in ext}):
        spreads([r for r in ext if r["method"] == method], "%s, extrapolated:" % method)
    if a.png:
        plot(a, a.png)


if __name__ == "__main__":
    main()
