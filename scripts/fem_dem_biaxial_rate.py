#!/usr/bin/env python3
"""Profiles of scripts/fem_dem_biaxial_rate.sh: the coarse biaxial at the prm's rate and slower, and with
more or less DEM relaxation per coarse step.

For each case run OUT/coarse_local_<case>: the row means of the compressive vertical strain -eps_yy over the
height at the element snapshot nearest to each of 1, 2, 3, 4 % axial strain; the gradient index
(mean of the top three rows - mean of the bottom three rows) / mean of all rows at the last snapshot (0 for
a uniform field); the largest |gamma_xy| of an element; peak q and mean q between 2 % and the end (q = mean of
the top and bottom forces, as scripts/fem_dem_biaxial.py); the largest top-bottom force mismatch; DEM steps;
wall time. Writes RES/fem_dem_biaxial_rate.csv (one row per run), RES/fem_dem_biaxial_rate_profiles.csv and
RES/fem_dem_biaxial_rate.png; DEM steps per point and 1 % of axial strain measure the relaxation the cells get.
Usage: fem_dem_biaxial_rate.py OUT RES case1 case2 ...
"""
import csv, json, os, subprocess, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res, cases = sys.argv[1], sys.argv[2], sys.argv[3:]
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
P0 = 416e3


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fem_dem_biaxial import read_csv as read, row_means, smooth  # noqa: E402


runs, prof_rows = [], []
for k in cases:
    d = os.path.join(out, f"coarse_local_{k}")
    if not os.path.exists(os.path.join(d, "summary.json")):
        print("missing run", d, file=sys.stderr)
        continue
    s = json.load(open(os.path.join(d, "summary.json")))["metrics"]
    c = read(os.path.join(d, "biaxial.csv"))
    el = read(os.path.join(d, "elements.csv"))
    q = 0.5 * (c["q_top"] + c["q_bottom"])
    qs = smooth(q)
    profiles = {}
    for target in [0.01, 0.02, 0.03, 0.04, None]:
        e_snap, prof = row_means(el, target)
        profiles[round(e_snap, 4)] = prof
        for j, v in enumerate(prof):
            prof_rows.append([k, f"{e_snap:.5g}", j + 1, f"{v:.6g}"])
    last = profiles[max(profiles)]
    grad = (last[-3:].mean() - last[:3].mean()) / last.mean()
    ml = el["step"] == el["step"].max()
    wall = float(open(os.path.join(d, "time")).read())
    late = c["axial_strain"] >= 0.02
    runs.append(dict(case=k, loading_time=s["loading_time"], axial_periods=s["loading_time_in_axial_periods"],
                     steps=s["steps"], final_strain=c["axial_strain"][-1], peak_q_kPa=qs.max() / 1e3,
                     mean_q_2pc_end_kPa=q[late].mean() / 1e3, gradient_index=grad,
                     top3_over_bottom3=last[-3:].mean() / last[:3].mean(),
                     max_abs_gamma_xy=np.abs(el["gamma_xy"][ml]).max(),
                     mismatch=s["max_top_bottom_mismatch_after_ramp"], dem_steps=s["dem_steps"],
                     relaxations_not_converged=s["dem_relaxations_not_converged"], wall_s=wall,
                     dem_steps_per_point_and_percent=s["dem_steps"] / (el["row"][ml].size * 100 * c["axial_strain"][-1]),
                     stopped_early=s["stopped_early"], c=c, qs=qs, profiles=profiles))

cols = ["case", "loading_time", "axial_periods", "steps", "final_strain", "peak_q_kPa", "mean_q_2pc_end_kPa",
        "gradient_index", "top3_over_bottom3", "max_abs_gamma_xy", "mismatch", "dem_steps",
        "relaxations_not_converged", "dem_steps_per_point_and_percent", "wall_s", "stopped_early"]
with open(os.path.join(res, "fem_dem_biaxial_rate.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for r in runs:
        w.writerow([r[c] if isinstance(r[c], (int, bool, str)) else f"{r[c]:.5g}" for c in cols])
with open(os.path.join(res, "fem_dem_biaxial_rate_profiles.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["case", "axial_strain", "row", "row_mean_minus_eps_yy"])
    w.writerows(prof_rows)

fig, ax = plt.subplots(1, 2, figsize=(13, 5.2))
for r, col in zip(runs, ["C0", "C1", "C2", "C3", "C4", "C5"]):
    lab = f"{r['case']} ({r['axial_periods']:.0f} axial periods, {r['dem_steps_per_point_and_percent']:.0f} DEM steps per point and %)"
    ax[0].plot(100 * r["c"]["axial_strain"], r["qs"] / 1e3, color=col, label=lab)
    key = max(r["profiles"])
    prof = r["profiles"][key]
    y = (np.arange(len(prof)) + 0.5) / len(prof) * 105
    ax[1].plot(100 * prof, y, color=col, marker="o", ms=3, label=f"{lab}, at {100 * key:.1f} %")
    k2 = min(r["profiles"], key=lambda e: abs(e - 0.02))
    ax[1].plot(100 * r["profiles"][k2], y, color=col, ls="--", lw=0.9)
ax[0].set_xlabel("axial strain (%)"); ax[0].set_ylabel("q (kPa), 5-row moving mean"); ax[0].legend(fontsize=7)
ax[1].set_xlabel("row mean of -eps_yy (%) (dashed: at 2 %)"); ax[1].set_ylabel("height (mm)"); ax[1].legend(fontsize=7)
for a in ax:
    a.grid(alpha=0.3)
fig.suptitle("FEM x DEM biaxial, coarse local: the prm's loading rate and slower (same mass scaling), more or less DEM relaxation\n"
             f"bash scripts/fem_dem_biaxial_rate.sh, commit {commit}", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(res, "fem_dem_biaxial_rate.png"), dpi=120)

print("| case | loading time (s) | axial periods | coarse steps | DEM steps per point and 1 % | peak q (kPa) | mean q from 2 % (kPa) | "
      "top 3 / bottom 3 rows | gradient index | max abs gamma_xy | top-bottom mismatch | DEM steps | wall (s) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in runs:
    print(f"| {r['case']} | {r['loading_time']:.3g} | {r['axial_periods']:.1f} | {r['steps']} | "
          f"{r['dem_steps_per_point_and_percent']:.0f} | {r['peak_q_kPa']:.0f} | "
          f"{r['mean_q_2pc_end_kPa']:.0f} | {r['top3_over_bottom3']:.2f} | {r['gradient_index']:.2f} | "
          f"{100 * r['max_abs_gamma_xy']:.2f} % | {r['mismatch']:.3f} | {r['dem_steps']:.3g} | {r['wall_s']:.0f} |")
for r in runs:
    for e, p in sorted(r["profiles"].items()):
        print(f"{r['case']} at {100 * e:.2f} %: " + " ".join(f"{100 * v:.1f}" for v in p))
