#!/usr/bin/python3
"""Plots the granular rod (FEM x DEM example b): stress-strain loops at element 9 (shear and axial),
porosity and coordination number of its DEM cell over time. Usage: fem_dem_rod_plot.py RUN_DIR RESULTS_DIR
Writes RESULTS_DIR/fem_dem_rod.csv (the element-9 history) and fem_dem_rod.png."""
import csv, json, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, res = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(os.path.join(run, "rod.csv"))))
def col(k, cell_only=False):
    return np.array([float(r[k]) if r[k] != "" else np.nan for r in rows])
t = col("time") * 1e3
g, ezz = col("gamma_yz"), col("eps_zz")
tau, szz = col("sigma_yz") / 1e3, col("sigma_zz") / 1e3
n, z = col("porosity"), col("coordination")
keep = ["time", "step", "u_end_y", "u_probe_y", "eps_zz", "gamma_yz", "sigma_zz", "sigma_yz", "porosity",
        "coordination", "mechanical_coordination", "dem_steps"]
with open(os.path.join(res, "fem_dem_rod.csv"), "w") as f:
    f.write(",".join(keep) + "\n")
    for r in rows:
        f.write(",".join(r[k] for k in keep) + "\n")
fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
ax[0, 0].plot(g * 100, tau, lw=0.8)
ax[0, 0].set_xlabel("shear strain $\\gamma_{yz}$ (%)"); ax[0, 0].set_ylabel("$\\sigma_{yz}$ (kPa)")
ax[0, 0].set_title("element 9: shear")
ax[0, 1].plot(ezz * 100, -szz, lw=0.8)
ax[0, 1].set_xlabel("axial strain $\\varepsilon_{zz}$ (%)"); ax[0, 1].set_ylabel("$-\\sigma_{zz}$ (kPa)")
ax[0, 1].set_title("element 9: axial (compression +)")
m = ~np.isnan(n)
ax[1, 0].plot(t[m], n[m], ".-", ms=2, lw=0.8)
ax[1, 0].set_xlabel("time (ms)"); ax[1, 0].set_ylabel("porosity"); ax[1, 0].set_title("element 9: porosity")
ax[1, 1].plot(t[m], z[m], ".-", ms=2, lw=0.8)
ax[1, 1].set_xlabel("time (ms)"); ax[1, 1].set_ylabel("coordination number")
ax[1, 1].set_title("element 9: coordination number")
try:
    s = json.load(open(os.path.join(run, "summary.json")))
    mt = s["metrics"]
    fig.suptitle("granular rod, %d elements, %d grains per cell, %d ranks, %d DEM steps" %
                 (s.get("cells", 0), mt.get("grains", 0), s.get("ranks", 1), mt.get("dem_steps", 0)))
except Exception:
    pass
fig.tight_layout()
fig.savefig(os.path.join(res, "fem_dem_rod.png"), dpi=120)

# Ranges of the element-9 history (quoted in results/fem_dem_rod.md).
def rng(x):
    x = x[~np.isnan(x)]
    return [float(x.min()), float(x.max())]
# energy dissipated per unit volume over the run by the shear and axial stress at element 9:
# W = -int sigma : d eps (closed loops: the hysteresis), trapezoidal
Wsh = float(np.sum(0.5 * (col("sigma_yz")[1:] + col("sigma_yz")[:-1]) * np.diff(g)))
Wax = float(np.sum(0.5 * (col("sigma_zz")[1:] + col("sigma_zz")[:-1]) * np.diff(ezz)))
stats = {"gamma_yz": rng(g), "sigma_yz_Pa": rng(col("sigma_yz")), "eps_zz": rng(ezz), "sigma_zz_Pa": rng(col("sigma_zz")),
         "porosity": rng(n), "coordination": rng(z), "mechanical_coordination": rng(col("mechanical_coordination")),
         "shear_work_J_per_m3": Wsh, "axial_work_J_per_m3": Wax, "samples_of_the_cell": int(np.sum(~np.isnan(n)))}
json.dump(stats, open(os.path.join(res, "fem_dem_rod_stats.json"), "w"), indent=1)
print(json.dumps(stats, indent=1))

# The run's summary next to the CSV (the time steps, grains, DEM steps, load balance).
import shutil
shutil.copy(os.path.join(run, "summary.json"), os.path.join(res, "fem_dem_rod_summary.json"))
# With a second run directory (the same rod on another rank count): how far its element-9 history
# is from this one.
if len(sys.argv) > 3:
    other = sys.argv[3]
    rb = list(csv.DictReader(open(os.path.join(other, "rod.csv"))))
    assert len(rb) == len(rows)
    out = {}
    for k, scale in (("sigma_yz", 416e3), ("sigma_zz", 416e3), ("gamma_yz", 1.), ("eps_zz", 1.), ("u_probe_y", 1e-4)):
        d = [abs(float(a[k]) - float(b[k])) / scale for a, b in zip(rows, rb)]
        first = next((i for i, x in enumerate(d) if x > 1e-3), None)
        out[k] = {"max_scaled_difference": max(d), "first_step_above_1e-3": first}
    sb = json.load(open(os.path.join(other, "summary.json")))
    out["other_ranks"] = sb.get("ranks")
    out["other_dem_steps_per_rank"] = sb["metrics"]["dem_steps_per_rank"]
    out["other_dem_steps_max_over_mean"] = sb["metrics"]["dem_steps_max_over_mean"]
    out["other_wall_s"] = sb["timers"]["wall_s"]
    json.dump(out, open(os.path.join(res, "fem_dem_rod_ranks.json"), "w"), indent=1)
    print(json.dumps(out, indent=1))
