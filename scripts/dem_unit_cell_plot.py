#!/usr/bin/env python3
"""Collects the unit-cell CSVs of scripts/dem_unit_cell.sh into results/ and plots them (PNG)."""
import csv, json, shutil, sys, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]

def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if None not in r.values() and "" not in r.values()]  # a run cut short may leave a partial last line
    return {k: [float(r[k]) for r in rows] for k in rows[0]}

for src, dst in [("compaction/dem_compaction.csv", "dem_unit_cell_compaction.csv"),
                 ("moduli/dem_moduli.csv", "dem_unit_cell_moduli.csv"),
                 ("biaxial/dem_biaxial.csv", "dem_unit_cell_biaxial.csv"),
                 ("simple_shear/dem_simple_shear.csv", "dem_unit_cell_simple_shear.csv")]:
    if os.path.exists(os.path.join(out, src)):
        shutil.copy(os.path.join(out, src), os.path.join(res, dst))

b = read(os.path.join(res, "dem_unit_cell_biaxial.csv"))
ea = [-x * 100 for x in b["F_yy"]]
fig, ax = plt.subplots(2, 2, figsize=(9, 7))
ax[0, 0].plot(ea, [(sx - sy) / 1e3 for sx, sy in zip(b["sigma_xx"], b["sigma_yy"])])
ax[0, 0].set_ylabel("sigma_xx - sigma_yy (kPa)")
ax[0, 1].plot(ea, [-v * 100 for v in b["volumetric_strain"]])
ax[0, 1].set_ylabel("volumetric strain, compression + (%)")
ax[1, 0].plot(ea, b["coordination"], label="Z (all grains)")
ax[1, 0].plot(ea, b["mechanical_coordination"], label="Z without rattlers")
ax[1, 0].set_ylabel("coordination number"); ax[1, 0].legend()
ax[1, 1].plot(ea, [-s / 1e3 for s in b["sigma_xx"]], label="-sigma_xx (confinement)")
ax[1, 1].plot(ea, [-s / 1e3 for s in b["sigma_zz"]], label="-sigma_zz (plane strain)")
ax[1, 1].set_ylabel("stress (kPa)"); ax[1, 1].legend()
for a in ax.flat:
    a.set_xlabel("axial strain -F_yy+1 (%)"); a.grid(alpha=0.3)
fig.suptitle("DEM unit cell, plane-strain biaxial compression at 416 kPa")
fig.tight_layout(); fig.savefig(os.path.join(res, "dem_unit_cell_biaxial.png"), dpi=110)

s = read(os.path.join(res, "dem_unit_cell_simple_shear.csv"))
g = [x * 100 for x in s["F_xy"]]
fig, ax = plt.subplots(2, 2, figsize=(9, 7))
ax[0, 0].plot(g, [x / 1e3 for x in s["sigma_xy"]]); ax[0, 0].set_ylabel("sigma_xy (kPa)")
ax[0, 1].plot(g, [x / 1e3 for x in s["p"]]); ax[0, 1].set_ylabel("mean pressure p (kPa)")
ax[1, 0].plot(g, s["coordination"], label="Z (all grains)")
ax[1, 0].plot(g, s["mechanical_coordination"], label="Z without rattlers")
ax[1, 0].set_ylabel("coordination number"); ax[1, 0].legend()
ax[1, 1].plot(g, [t / p for t, p in zip(s["sigma_xy"], s["p"])]); ax[1, 1].set_ylabel("sigma_xy / p")
for a in ax.flat:
    a.set_xlabel("shear strain gamma_xy (%)"); a.grid(alpha=0.3)
fig.suptitle("DEM unit cell, constant-volume simple shear from 416 kPa")
fig.tight_layout(); fig.savefig(os.path.join(res, "dem_unit_cell_simple_shear.png"), dpi=110)

# key numbers quoted in results/dem_unit_cell.md
def at(xs, ys, x0):
    i = min(range(len(xs)), key=lambda k: abs(xs[k] - x0))
    return ys[i]
ratio = [sy / sx for sx, sy in zip(b["sigma_xx"], b["sigma_yy"])]
k = max(range(len(ratio)), key=lambda i: ratio[i])
print("biaxial: increments %d, not converged %d, max steps/increment %d" % (
    len(ea) - 1, sum(1 for c in b["converged"][1:] if c < 1), max(b["steps"])))
print("biaxial: peak sigma_yy/sigma_xx %.3f at axial strain %.2f %%; at 20 %%: ratio %.3f, vol strain %.2f %%, Z %.2f, porosity %.4f"
      % (ratio[k], ea[k], ratio[-1], -b["volumetric_strain"][-1] * 100, b["coordination"][-1], b["porosity"][-1]))
print("biaxial: sigma_xx range %.1f..%.1f kPa" % (min(b["sigma_xx"][1:]) / 1e3, max(b["sigma_xx"][1:]) / 1e3))
import math
sphi = (ratio[k] - 1) / (ratio[k] + 1)
print("biaxial: peak mobilized friction angle (sigma_yy, sigma_xx) %.1f deg" % math.degrees(math.asin(sphi)))
print("shear: increments %d, not converged %d, max steps/increment %d" % (
    len(g) - 1, sum(1 for c in s["converged"][1:] if c < 1), max(s["steps"])))
for g0 in [0.05, 1, 5, 10, 20]:
    print("shear: gamma %.2f %%: tau %.1f kPa, p %.1f kPa, tau/p %.3f, Z %.2f" % (
        g0, at(g, s["sigma_xy"], g0) / 1e3, at(g, s["p"], g0) / 1e3,
        at(g, s["sigma_xy"], g0) / at(g, s["p"], g0), at(g, s["coordination"], g0)))
print("shear: secant G at first increment %.1f MPa" % ((s["sigma_xy"][1] - s["sigma_xy"][0]) / s["F_xy"][1] / 1e6))
