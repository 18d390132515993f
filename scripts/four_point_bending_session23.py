#!/usr/bin/python3
"""Tables and figure of session 23 (scripts/four_point_bending_session23.sh): the beam run past the
snap-backs, to a plate displacement of 1.5 mm, three meshes per method.

    /usr/bin/python3 scripts/four_point_bending_session23.py --end-displacement 1.5e-3 \\
        --run "mesh,method:output_dir" [--run ...] --csv CSV --png PNG --md MD --title "..."

--csv: one row per run: peak load, displacement at the peak, the load and the dissipated energy at
       each plate displacement of --marks (mm), the crack's energy per area and the width of its fully
       damaged zone (damage >= 0.95) in the bottom 2.5 mm at the end, Newton iterations, steps, wall time.
--md:  the spreads (max - min) / min across the meshes of each method (or of each --group), of the peak and of the
       dissipation at every mark (a Markdown table), and the end load as a share of the peak.
--png: per method, load (top) and dissipation (bottom) against the plate displacement, one colour
       per mesh.
From damage_cells.csv (the run's end): the points' own dissipated energy in total, and per crack area in the bottom
2.5 mm of the section (cells within 5 mm of the most dissipating cell with their centre below y = 2.5 mm, a whole
number of rows on every mesh here, over 2.5 mm x the width), where the crack is open on every mesh by the end: the
energy the regularized law gives a fully separated crack (the law's G_f with h_ref = 2.6 mm: 492 J/m^2).
The marks are read on the accepted steps: the dissipation at a mark is interpolated linearly
between the two steps around it (the steps are at most 0.3125 um of opening apart).
"""
import argparse
import csv
import json
import os

import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from four_point_bending_runs_table import B  # noqa: E402  (thickness, m)
from four_point_bending_step_convergence import mesh_size, series  # noqa: E402


def at(d, y, x):
    """y at plate displacement x (mm) on the first crossing of x (the load factor can fall back in a
    snap-back under opening control: the first step at or past x and its predecessor)."""
    i = int(np.argmax(d >= x - 1e-12))
    if d[i] < x - 1e-12:
        return float("nan")
    if i == 0 or d[i] == d[i - 1]:
        return float(y[i])
    w = (x - d[i - 1]) / (d[i] - d[i - 1])
    return float(y[i - 1] + w * (y[i] - y[i - 1]))


def read_cells(out):
    with open(os.path.join(out, "damage_cells.csv")) as f:
        return list(csv.DictReader(f))


def crack_energy(c):
    """(total of the points' dissipated energy (J), energy per crack area in the bottom 2.5 mm (J/m^2)); c: read_cells."""
    x = np.array([float(r["x"]) for r in c])
    y = np.array([float(r["y"]) for r in c])
    w = np.array([float(r["dissipated"]) for r in c]) * B
    xc = x[np.argmax(w)]
    near = (np.abs(x - xc) < 5e-3) & (y < 2.5e-3)
    return float(w.sum()), float(w[near].sum() / (2.5e-3 * B))


def band_width(c, damage=0.95):
    """Mean width (mm) of the fully damaged zone (largest damage variable >= damage) in the bottom 2.5 mm of the beam:
    its area there over 2.5 mm, the cells taken of equal area (110 x 15 mm over their number; the bump is 0.1 %).
    c: read_cells."""
    cell_area = 0.110 * 0.015 / len(c)
    n = sum(1 for r in c if float(r["y"]) < 2.5e-3 and float(r["damage"]) >= damage)
    return n * cell_area / 2.5e-3 * 1e3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True, help="mesh,method:output_dir")
    ap.add_argument("--end-displacement", type=float, default=1.5e-3, help="m")
    ap.add_argument("--marks", default="0.5,0.75,1.0,1.25,1.5", help="plate displacements (mm)")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--md", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--title", default="")
    ap.add_argument("--group", action="append", default=[],
                    help="method=mesh,mesh,mesh: a set of meshes whose spreads to report (default: every mesh of "
                         "each method)")
    a = ap.parse_args()
    marks = [float(x) for x in a.marks.split(",")]
    rows, curves = [], {}
    for spec in a.run:
        label, out = spec.split(":", 1)
        mesh, method = label.split(",")
        d, P, D = series(out, a.end_displacement)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        ip = int(np.argmax(P))
        r = {"mesh": mesh, "h_mm": mesh_size(mesh), "method": method, "peak_load_N": P[ip], "disp_at_peak_mm": d[ip]}
        for m in marks:
            r["load_%gmm_N" % m] = at(d, P, m)
            r["dissipated_%gmm_J" % m] = at(d, D, m)
        cells = read_cells(out)
        tot, ga = crack_energy(cells)
        r.update({"points_dissipated_J": tot, "bottom_2p5mm_energy_per_area_J_m2": ga,
                  "bottom_2p5mm_band_width_mm": band_width(cells)})
        r.update({"reached_mm": d[-1], "newton_iterations": s["newton_iterations"], "steps": s["steps"],
                  "ranks": s["ranks"], "wall_s": s["wall_s"]})
        rows.append(r)
        curves[(mesh, method)] = (d, P, D)
    rows.sort(key=lambda r: (r["method"], -mesh_size(r["mesh"])))
    keys = list(rows[0].keys())
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})

    methods = list(dict.fromkeys(r["method"] for r in rows))
    spread = lambda v: (max(v) - min(v)) / min(v) * 100.
    lines = ["<!-- written by scripts/four_point_bending_session23.py; %s -->" % a.title, "",
             "Spreads (max - min) / min across the meshes, in %; targets 3 % (peak) and 5 % (dissipation):", "",
             "| method | meshes | peak | " + " | ".join("dissipation to %g mm" % m for m in marks) +
             " | end load / peak |",
             "|---|---|---|" + "---|" * len(marks) + "---|"]
    groups = [(g.split("=")[0], g.split("=")[1].split(",")) for g in a.group]
    groups += [(m, [r["mesh"] for r in rows if r["method"] == m]) for m in methods if m not in [g[0] for g in groups]]
    for meth, meshes in groups:
        rs = [r for mesh in meshes for r in rows if r["method"] == meth and r["mesh"] == mesh]
        cells = ["%.1f" % spread([r["peak_load_N"] for r in rs])]
        for m in marks:
            v = [r["dissipated_%gmm_J" % m] for r in rs]
            cells.append("nan" if any(np.isnan(v)) else "%.1f" % spread(v))
        endl = " / ".join("%.1f %%" % (100. * r["load_%gmm_N" % marks[-1]] / r["peak_load_N"]) for r in rs)
        lines.append("| %s | %s | %s | %s |" % (meth, " / ".join(r["mesh"] for r in rs), " | ".join(cells), endl))
    lines += ["", "Per run: peak (N) / dissipation (J) at each mark:", "",
              "| method | mesh | peak | " + " | ".join("%g mm" % m for m in marks) +
              " | bottom 2.5 mm, J/m^2 | band width (mm) | steps | ranks | wall (s) |",
              "|---|---|---|" + "---|" * len(marks) + "---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %s | %.1f | %s | %.0f | %.2f | %d | %d | %.0f |" % (
            r["method"], r["mesh"], r["peak_load_N"],
            " | ".join("%.4f" % r["dissipated_%gmm_J" % m] for m in marks), r["bottom_2p5mm_energy_per_area_J_m2"],
            r["bottom_2p5mm_band_width_mm"], r["steps"], r["ranks"], r["wall_s"]))
    with open(a.md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, len(methods), figsize=(5 * len(methods), 7), squeeze=False, sharex=True)
        colours = {"coarse": "C0", "medium": "C1", "h0.8333": "C4", "fine": "C2", "h0.5": "C5", "extra_fine": "C3"}
        for j, meth in enumerate(methods):
            for (mesh, mm), (d, P, D) in curves.items():
                if mm != meth:
                    continue
                ax[0][j].plot(d, P, color=colours.get(mesh, "k"), lw=0.8, label=mesh)
                ax[1][j].plot(d, D, color=colours.get(mesh, "k"), lw=0.8, label=mesh)
            for m in marks:
                ax[1][j].axvline(m, color="0.85", lw=0.5, zorder=0)
            ax[0][j].set_title(meth)
            ax[0][j].set_ylabel("load (N)")
            ax[1][j].set_ylabel("dissipated energy (J)")
            ax[1][j].set_xlabel("plate displacement (mm)")
            ax[0][j].legend(fontsize=8)
        fig.suptitle(a.title, fontsize=7)
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)


if __name__ == "__main__":
    main()
