#!/usr/bin/python3
"""Copies the CSVs of scripts/dem_paths.sh into results/ (dem_paths_{compaction,triaxial,cyclic}.csv),
plots them (dem_paths_triaxial.png, dem_paths_cyclic.png) and prints the numbers quoted in
results/dem_paths.md.  usage: dem_paths_plot.py OUT_DIR RESULTS_DIR"""
import csv, json, math, os, shutil, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]
for src, dst in [("compaction/dem_compaction.csv", "dem_paths_compaction.csv"),
                 ("triaxial/dem_triaxial.csv", "dem_paths_triaxial.csv"),
                 ("cyclic/dem_cyclic_simple_shear.csv", "dem_paths_cyclic.csv")]:
    if os.path.exists(os.path.join(out, src)):
        shutil.copy(os.path.join(out, src), os.path.join(res, dst))


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if None not in r.values() and "" not in r.values()]
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def summary(name):
    p = os.path.join(out, name, "summary.json")
    return json.load(open(p)) if os.path.exists(p) else {}


c = read(os.path.join(res, "dem_paths_compaction.csv"))
print("packed: p %.1f kPa porosity %.4f Z %.3f Z_mech %.3f I_uf %.4f" %
      (c["p"][-1] / 1e3, c["porosity"][-1], c["coordination"][-1], c["mechanical_coordination"][-1], c["I_uf"][-1]))

# ---- triaxial -----------------------------------------------------------------------------
t = read(os.path.join(res, "dem_paths_triaxial.csv"))
ea = [-math.log(1 + x) * 100 for x in t["F_yy"]]               # true axial strain, %
ratio = [sy / sx if sx != 0 else float("nan") for sx, sy in zip(t["sigma_xx"], t["sigma_yy"])]
k = max(range(len(ratio)), key=lambda i: ratio[i])
phi = math.degrees(math.asin((ratio[k] - 1) / (ratio[k] + 1)))
n = len(ea)
print("triaxial: %d increments, %d not converged, max steps %d, total steps %d" %
      (n - 1, sum(1 for v in t["converged"][1:] if v == 0), max(t["steps"]), sum(t["steps"])))
print("  sigma_xx in [%.1f, %.1f] kPa, sigma_zz in [%.1f, %.1f] kPa" %
      (min(t["sigma_xx"][1:]) / 1e3, max(t["sigma_xx"][1:]) / 1e3, min(t["sigma_zz"][1:]) / 1e3, max(t["sigma_zz"][1:]) / 1e3))
print("  peak sigma_yy/sigma_xx %.3f at %.2f %% (phi_mob %.1f deg), final ratio %.3f at %.1f %%" %
      (ratio[k], ea[k], phi, ratio[-1], ea[-1]))
print("  volumetric strain at end %.2f %% (dilation +), porosity %.4f -> %.4f, Z %.2f -> %.2f (mech %.2f -> %.2f)" %
      (t["volumetric_strain"][-1] * 100, t["porosity"][0], t["porosity"][-1], t["coordination"][0],
       t["coordination"][-1], t["mechanical_coordination"][0], t["mechanical_coordination"][-1]))
fig, ax = plt.subplots(2, 2, figsize=(9, 7))
ax[0, 0].plot(ea, ratio)
ax[0, 0].set_ylabel("sigma_yy / sigma_xx")
ax[0, 1].plot(ea, [-v * 100 for v in t["volumetric_strain"]])
ax[0, 1].set_ylabel("volumetric strain, compression + (%)")
ax[1, 0].plot(ea, t["coordination"], label="Z (all grains)")
ax[1, 0].plot(ea, t["mechanical_coordination"], label="Z without rattlers")
ax[1, 0].legend()
ax[1, 0].set_ylabel("coordination number")
ax[1, 1].plot(ea, [-v / 1e3 for v in t["sigma_xx"]], label="-sigma_xx")
ax[1, 1].plot(ea, [-v / 1e3 for v in t["sigma_zz"]], label="-sigma_zz")
ax[1, 1].set_ylabel("confining stresses (kPa)")
ax[1, 1].legend()
for a in ax.flat:
    a.set_xlabel("true axial strain (%)")
fig.suptitle("DEM triaxial compression, 1000 grains, confinement 416 kPa")
fig.tight_layout()
fig.savefig(os.path.join(res, "dem_paths_triaxial.png"), dpi=110)

# ---- cyclic simple shear ------------------------------------------------------------------
s = read(os.path.join(res, "dem_paths_cyclic.csv"))
g = [x * 100 for x in s["F_xy"]]
tau = [v / 1e3 for v in s["sigma_xy"]]
p = [v / 1e3 for v in s["p"]]
n = len(g) - 1
print("cyclic: %d increments, %d not converged, max steps %d, total steps %d" %
      (n, sum(1 for v in s["converged"][1:] if v == 0), max(s["steps"]), sum(s["steps"])))
q = n // 12 if n % 12 == 0 else None  # increments per quarter (3 cycles)
if q:
    for c_ in range(3):
        i_pos, i_neg, i_end = 4 * q * c_ + q, 4 * q * c_ + 3 * q, 4 * q * (c_ + 1)
        # secant shear modulus over the cycle: (tau(+A) - tau(-A)) / (2 A)
        Gsec = (s["sigma_xy"][i_pos] - s["sigma_xy"][i_neg]) / (s["F_xy"][i_pos] - s["F_xy"][i_neg])
        print("  cycle %d: tau(+A) %.1f kPa tau(-A) %.1f kPa, secant G %.1f MPa, p at end %.1f kPa, gamma at end %.2e" %
              (c_ + 1, tau[i_pos], tau[i_neg], Gsec / 1e6, p[i_end], s["F_xy"][i_end]))
fig, ax = plt.subplots(1, 3, figsize=(13, 4))
ax[0].plot(g, tau)
ax[0].set_xlabel("shear strain gamma_xy (%)")
ax[0].set_ylabel("shear stress tau_xy (kPa)")
ax[1].plot(p, tau)
ax[1].set_xlabel("mean stress p (kPa)")
ax[1].set_ylabel("tau_xy (kPa)")
ax[2].plot(range(len(p)), p, label="p (kPa)")
ax[2].plot(range(len(p)), [z * 100 for z in s["coordination"]], label="100 Z")
ax[2].set_xlabel("increment")
ax[2].legend()
fig.suptitle("DEM cyclic constant-volume simple shear, 1000 grains, amplitude 0.2 %, 3 cycles")
fig.tight_layout()
fig.savefig(os.path.join(res, "dem_paths_cyclic.png"), dpi=110)
