#!/usr/bin/env python3
"""Tabulates and plots the cell-size study of scripts/dem_cell_size_softening.sh.

For each run OUT/n<N>_s<seed>/biaxial/dem_biaxial.csv (axial strain 1 - F_yy; the lab's Final strain is
logarithmic, 12 % = 11.3 % here): the peak of q (5-increment moving mean), the axial strain at the peak, the
mean q from 9 % to the end (the residual level), the softening
ratio 1 - q_residual / q_peak, the porosity at the start and at the end, and the wall time.
Usage: dem_cell_size_softening.py OUT RESULTS_DIR
"""
import csv, glob, json, os, subprocess, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fem_dem_biaxial import smooth  # noqa: E402

out, res = sys.argv[1], sys.argv[2]
try:
    commit = subprocess.check_output(["git", "rev-parse", "--short", "HEAD"], text=True).strip()
except Exception:
    commit = "unknown"

def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    eps = np.array([-float(r["F_yy"]) for r in rows])
    q = np.array([float(r["q"]) for r in rows])
    n = np.array([float(r["porosity"]) for r in rows])
    z = np.array([float(r["coordination"]) for r in rows])
    return eps, q, n, z

runs = []
for d in sorted(glob.glob(os.path.join(out, "n*_s*"))):
    f = os.path.join(d, "biaxial", "dem_biaxial.csv")
    if not os.path.exists(f):
        print("missing", f, file=sys.stderr)
        continue
    with open(os.path.join(d, "timing.json")) as tf:
        t = json.load(tf)
    eps, q, n, z = load(f)
    qs = smooth(q)
    ip = int(np.argmax(qs))
    band = (eps >= 0.09) & (eps <= 0.12)
    q_res = float(np.mean(q[band])) if band.any() else float("nan")
    mid = (eps >= 0.02) & (eps <= 0.04)
    runs.append(dict(grains=t["grains"], seed=t["seed"], eps=eps, q=q, qs=qs, n=n, z=z,
                     peak_q_kPa=qs[ip] / 1e3, strain_at_peak=eps[ip], q_2_4_kPa=float(np.mean(q[mid])) / 1e3,
                     q_res_kPa=q_res / 1e3, softening=1 - q_res / qs[ip], porosity_0=n[0], porosity_end=n[-1],
                     final_strain=eps[-1], pack_s=t["pack_s"], biaxial_s=t["biaxial_s"]))
    st = os.path.join(d, "biaxial", "summary.json")
    try:
        with open(st) as sf:
            s = json.load(sf)
        runs[-1]["dem_steps"] = int(s["metrics"]["total_steps"])
    except (OSError, KeyError, ValueError):
        runs[-1]["dem_steps"] = 0
    runs[-1]["us_per_grain_step"] = 1e6 * t["biaxial_s"] / max(1, runs[-1]["dem_steps"] * t["grains"])

runs.sort(key=lambda r: (r["grains"], r["seed"]))
cols = ["grains", "seed", "peak_q_kPa", "strain_at_peak", "q_2_4_kPa", "q_res_kPa", "softening",
        "porosity_0", "porosity_end", "final_strain", "pack_s", "biaxial_s", "dem_steps", "us_per_grain_step"]
with open(os.path.join(res, "dem_cell_size_softening.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for r in runs:
        w.writerow([r[c] if isinstance(r[c], (int, str)) else f"{r[c]:.5g}" for c in cols])

fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
for r in runs:
    lab = f"{r['grains']} grains (seed {r['seed']})"
    ax[0].plot(100 * r["eps"], r["qs"] / 1e3, label=lab, lw=1.2)
    ax[1].plot(100 * r["eps"], r["n"], label=lab, lw=1.2)
ax[0].set_xlabel("axial strain 1 - F_yy (%)"); ax[0].set_ylabel("q (kPa), 5-increment moving mean")
ax[1].set_xlabel("axial strain (%)"); ax[1].set_ylabel("porosity")
ax[0].legend(fontsize=8); ax[0].grid(alpha=0.3); ax[1].grid(alpha=0.3)
fig.suptitle("Pure-DEM plane-strain biaxial at 416 kPa, cells of the example (d) grains (0.8-1.0 mm)\n"
             f"bash scripts/dem_cell_size_softening.sh, commit {commit}", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(res, "dem_cell_size_softening.png"), dpi=120)

print("| grains | seed | peak q (kPa) | at strain (%) | mean q 2-4 % (kPa) | mean q 9 % to the end (kPa) | softening | porosity start / end | pack + biaxial wall (s) | biaxial DEM steps | us per grain-step |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for r in runs:
    print(f"| {r['grains']} | {r['seed']} | {r['peak_q_kPa']:.0f} | {100*r['strain_at_peak']:.2f} | {r['q_2_4_kPa']:.0f} | "
          f"{r['q_res_kPa']:.0f} | {100*r['softening']:.1f} % | {r['porosity_0']:.3f} / {r['porosity_end']:.3f} | "
          f"{r['pack_s']:.0f} + {r['biaxial_s']:.0f} | {r['dem_steps']} | {r['us_per_grain_step']:.3f} |")
