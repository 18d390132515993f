#!/usr/bin/python3
"""The staggered nonlocal study with the over-nonlocal factor m (issue 5, session 6): tables of
scripts/four_point_bending.py runs (hinged plates, staggered nonlocal, coarse / medium / fine)
for several m, side by side, with the spreads across the meshes.

    /usr/bin/python3 scripts/four_point_bending_over_nonlocal.py \
        --runs 1:results,1.5:output/fpb_m15/results,2:output/fpb_m2/results \
        --csv results/four_point_bending_over_nonlocal.csv --png results/four_point_bending_over_nonlocal.png

Each --runs entry is m:DIR, DIR holding four_point_bending.csv and four_point_bending_curves.csv
of a study run (m = 1: the session-5 study in results/). Writes one row per mesh and m: peak
load, displacement at peak, dissipated energy to the end (0.5 mm) and to 0.3 mm, load at 0.3 mm,
Newton iterations, wall time; prints the spreads ((max - min) / mean) over the three meshes and
over medium and fine; the PNG overlays the load-displacement curves (one panel per m).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METHOD = "staggered_nonlocal"
MESHES = ["coarse", "medium", "fine"]


def spread(v):
    return (max(v) - min(v)) / np.mean(v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", required=True)
    a = ap.parse_args()
    runs = [(e.split(":", 1)[0], e.split(":", 1)[1]) for e in a.runs.split(",")]
    rows, curves = [], {}
    for m, d in runs:
        table = {r["mesh"]: r for r in csv.DictReader(open(os.path.join(d, "four_point_bending.csv")))
                 if r["method"] == METHOD}
        cur = {}
        for r in csv.DictReader(open(os.path.join(d, "four_point_bending_curves.csv"))):
            if r["method"] == METHOD:
                cur.setdefault(r["mesh"], []).append((float(r["disp_mm"]), float(r["load_N"]), float(r["dissipated_J"])))
        for mesh in MESHES:
            c = np.array(cur[mesh])
            t = table[mesh]
            rows.append(dict(m=m, mesh=mesh, peak_load_N=float(t["peak_load_N"]),
                             disp_at_peak_mm=float(t["disp_at_peak_mm"]), dissipated_J=float(t["dissipated_J"]),
                             dissipated_0_3mm_J=float(np.interp(0.3, c[:, 0], c[:, 2])),
                             load_0_3mm_N=float(np.interp(0.3, c[:, 0], c[:, 1])),
                             newton_iterations=int(t["newton_iterations"]), wall_s=float(t["wall_s"])))
            curves[(m, mesh)] = c
    with open(a.csv, "w") as f:
        keys = list(rows[0].keys())
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(("%.6g" % r[k]) if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    print("| m | peak coarse / medium / fine (N) | spread | medium-fine | dissipated to 0.5 mm (J) | spread | "
          "medium-fine | load at 0.3 mm (N) |")
    print("|---|---|---|---|---|---|---|---|")
    for m, _ in runs:
        r = {x["mesh"]: x for x in rows if x["m"] == m}
        pk = [r[k]["peak_load_N"] for k in MESHES]
        ds = [r[k]["dissipated_J"] for k in MESHES]
        print("| %s | %s | %.1f %% | %.1f %% | %s | %.1f %% | %.1f %% | %s |" % (
            m, " / ".join("%.1f" % v for v in pk), 100 * spread(pk), 100 * spread(pk[1:]),
            " / ".join("%.4f" % v for v in ds), 100 * spread(ds), 100 * spread(ds[1:]),
            " / ".join("%.1f" % r[k]["load_0_3mm_N"] for k in MESHES)))
    fig, axes = plt.subplots(1, len(runs), figsize=(4.2 * len(runs), 3.6), sharey=True, squeeze=False)
    for k, (m, _) in enumerate(runs):
        ax = axes[0][k]
        for mesh in MESHES:
            c = curves[(m, mesh)]
            ax.plot(c[:, 0], c[:, 1], label=mesh)
        ax.set_title("staggered nonlocal, m = %s" % m, fontsize=9)
        ax.set_xlabel("plate displacement (mm)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("total load P (N)")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
