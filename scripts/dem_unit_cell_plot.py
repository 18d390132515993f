#!/usr/bin/env python3
"""Collects the unit-cell CSVs of scripts/dem_unit_cell.sh into results/ and plots them (PNG)."""
import csv, json, shutil, sys, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]

def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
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
