#!/usr/bin/python3
"""FEM x DEM example (c), the simple-shear shear band (seed §2.3.4): plots and numbers.
Usage: fem_dem_simple_shear_plot.py RUN_DIR RESULTS_DIR [CONTROL_RUN_DIR or -] [PREFIX]
Reads RUN_DIR/{shear.csv,cells.csv,summary.json}; writes RESULTS_DIR/fem_dem_simple_shear.csv (the global
history at the cell-sample rows), fem_dem_simple_shear_profile.csv (row averages over the height at the
sample nearest the profile strain, 12 % or the last one), fem_dem_simple_shear.png, and
fem_dem_simple_shear_numbers.json (band, rotations, cost, the pure-DEM extrapolation) that the .md quotes.

Band: the rows whose mean point shear strain exceeds half way from the global shear strain to the row
maximum (and, as a second measure, whose porosity change since the start exceeds half the largest row
change in magnitude: a loose imperfect layer compacts); rotations inside / outside use the first; thickness = number of such rows x row height (the coarse mesh resolves the band to one row,
9.83 mm), also in mean grain diameters of the packing; and the full width at half maximum (above the median
row) of the two row profiles, interpolated linearly between row centres (finer than a row, but the mesh
does not resolve it). CONTROL_RUN_DIR: the same run without the imperfect cell, compared.
Cost comparison (an extrapolation, not a run): the pure-DEM specimen of the same volume has
N = (1 - n) V / E[pi d^3 / 6] grains (n, the size range: the packing); its cost is N grains x the DEM steps
it needs x the DEM cost per grain-step measured in this run; the steps are taken (A) as the DEM steps per
unit strain of this run's cells (a lower bound: a large specimen needs more for its waves to cross), and
(B) from a quasi-static inertial number I = 1e-3 at the cells' fine time step."""
import csv, json, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, res = sys.argv[1], sys.argv[2]
ctrl = sys.argv[3] if len(sys.argv) > 3 and sys.argv[3] != "-" else None
pre = sys.argv[4] if len(sys.argv) > 4 else "fem_dem_simple_shear"
PROFILE_STRAIN = 0.12

def read(path):
    rows = list(csv.DictReader(open(path)))
    return {k: np.array([float(r[k]) if r[k] != "" else np.nan for r in rows]) for k in rows[0]}

s = read(os.path.join(run, "shear.csv"))
c = read(os.path.join(run, "cells.csv"))
summ = json.load(open(os.path.join(run, "summary.json")))
m = summ["metrics"]
wall = summ["timers"]["wall_s"]
ny = int(c["row"].max()); nx = int(c["column"].max())
H = 0.118; hy = float(2 * c["y_center"][c["row"] == 1][0])
H = hy * ny

# global history at the rows with cell statistics
have = np.isfinite(s["porosity"])
keep = ["gamma", "tau_bottom", "tau_top", "sigma_v_bottom", "mean_stress", "porosity", "coordination",
        "mechanical_coordination", "kinetic_over_work", "dem_steps", "wall_s"]
with open(os.path.join(res, pre + ".csv"), "w") as f:
    f.write(",".join(keep) + "\n")
    for i in np.nonzero(have)[0]:
        f.write(",".join("%.8g" % s[k][i] for k in keep) + "\n")

steps = np.unique(c["step"])
imp_rows = ",".join(str(int(r)) for r in np.unique(c["row"][c["slot"] == 1])) or "none"
def at_step(st):
    sel = c["step"] == st
    return {k: v[sel] for k, v in c.items()}
def rows_avg(d, k):
    return np.array([np.mean(d[k][d["row"] == r]) for r in range(1, ny + 1)])
g_of = {st: at_step(st)["gamma"][0] for st in steps}
target = min(steps, key=lambda st: abs(g_of[st] - PROFILE_STRAIN))
d0, dp, dl = at_step(steps[0]), at_step(target), at_step(steps[-1])
gam_p = g_of[target]
n0, npf = rows_avg(d0, "porosity"), rows_avg(dp, "porosity")
gx_p = rows_avg(dp, "gamma_xy")
rot0, rotp = rows_avg(d0, "mean_rotation"), rows_avg(dp, "mean_rotation")
dn = npf - n0
adn = np.abs(dn)  # a loose imperfect layer compacts: the band's porosity may fall
band_n = adn > 0.5 * adn.max() if adn.max() > 0 else np.zeros(ny, bool)
thr_g = gam_p + 0.5 * (gx_p.max() - gam_p)
band_g = gx_p > thr_g
y = (np.arange(ny) + 0.5) * hy
def fwhm(v):
    b, k = np.median(v), int(np.argmax(v))
    h = b + 0.5 * (v[k] - b)
    lo, hi = k, k
    while lo > 0 and v[lo - 1] > h: lo -= 1
    while hi < ny - 1 and v[hi + 1] > h: hi += 1
    ylo = y[lo] - 0.5 * hy if lo == 0 else y[lo - 1] + (h - v[lo - 1]) / (v[lo] - v[lo - 1]) * hy
    yhi = y[hi] + 0.5 * hy if hi == ny - 1 else y[hi] + (v[hi] - h) / (v[hi] - v[hi + 1]) * hy
    return float(yhi - ylo), float(ylo), float(yhi)
with open(os.path.join(res, pre + "_profile.csv"), "w") as f:
    f.write("row,y_mm,porosity_start,porosity_at_profile,gamma_xy_at_profile,mean_rotation_start,"
            "mean_rotation_at_profile,in_band_porosity,in_band_shear\n")
    for r in range(ny):
        f.write("%d,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%d\n" % (r + 1, y[r] * 1e3, n0[r], npf[r], gx_p[r], rot0[r],
                                                        rotp[r], band_n[r], band_g[r]))

# grain diameters of the packing (uniform in diameter between d_min and d_max) for the band and the count
# the band's history: row averages of the point shear strain and porosity at every sample
with open(os.path.join(res, pre + "_rows.csv"), "w") as f:
    f.write("step,gamma," + ",".join("gamma_xy_row%d" % r for r in range(1, ny + 1)) + "," +
            ",".join("porosity_row%d" % r for r in range(1, ny + 1)) + "\n")
    for st in steps:
        d = at_step(st)
        f.write("%d,%.6f," % (st, g_of[st]) + ",".join("%.6f" % v for v in rows_avg(d, "gamma_xy")) + "," +
                ",".join("%.6f" % v for v in rows_avg(d, "porosity")) + "\n")
d_min, d_max = 0.43e-3, 1.18e-3
d_mean = 0.5 * (d_min + d_max)
Ed3 = (d_max ** 4 - d_min ** 4) / (4 * (d_max - d_min))
W, T = 0.0506, 0.0127
V = W * H * T
n_pack = m["porosity"]
N_pure = (1 - n_pack) * V / (math.pi / 6 * Ed3)

# rotations: cells of the band rows (shear-strain measure) against the others, at the profile and last sample
def rot_split(d):
    inb = np.isin(d["row"].astype(int), np.nonzero(band_g)[0] + 1)
    return float(np.mean(d["mean_rotation"][inb])) if inb.any() else float("nan"), \
           float(np.mean(d["mean_rotation"][~inb])), float(np.mean(d["max_rotation"][inb])) if inb.any() else float("nan"), \
           float(np.mean(d["max_rotation"][~inb]))

grains = m["grains"]; n_points = nx * ny
dem_steps = m["dem_steps"]
grain_steps = 0.
for st in [steps[-1]]:
    d = at_step(st)
grain_steps = dem_steps * grains  # the imperfect cell has fewer grains: an upper bound by 25 / 200 on one cell
cost_per_grain_step = wall / grain_steps
gam_end = float(s["gamma"][-1])
steps_per_strain = dem_steps / n_points / gam_end  # mean DEM steps of one cell per unit shear strain
pure_A = N_pure * steps_per_strain * PROFILE_STRAIN * cost_per_grain_step
ours_at = wall * PROFILE_STRAIN / gam_end
# (B) quasi-static pure DEM: inertial number I = gamma_dot d / sqrt(p / rho_s) = 1e-3
rho_s, p = 2650., 416e3
gdot = 1e-3 * math.sqrt(p / rho_s) / d_mean
dt_f = m["fine_time_step"]
steps_B = PROFILE_STRAIN / gdot / dt_f
pure_B = N_pure * steps_B * cost_per_grain_step
num = {
    "imperfect_rows": imp_rows, "profile_sample_step": int(target), "profile_shear_strain": gam_p,
    "band_rows_porosity": [int(r) + 1 for r in np.nonzero(band_n)[0]],
    "band_rows_shear": [int(r) + 1 for r in np.nonzero(band_g)[0]],
    "band_thickness_mm_porosity": float(band_n.sum() * hy * 1e3),
    "band_thickness_mm_shear": float(band_g.sum() * hy * 1e3),
    "band_thickness_grain_diameters_porosity": float(band_n.sum() * hy / d_mean),
    "band_thickness_grain_diameters_shear": float(band_g.sum() * hy / d_mean),
    "fwhm_porosity_change_mm": fwhm(adn)[0] * 1e3, "fwhm_porosity_change_band_mm": [v * 1e3 for v in fwhm(adn)[1:]],
    "fwhm_shear_strain_mm": fwhm(gx_p)[0] * 1e3, "fwhm_shear_strain_band_mm": [v * 1e3 for v in fwhm(gx_p)[1:]],
    "fwhm_porosity_change_grain_diameters": fwhm(adn)[0] / d_mean, "fwhm_shear_strain_grain_diameters": fwhm(gx_p)[0] / d_mean,
    "row_height_mm": hy * 1e3, "mean_grain_diameter_mm": d_mean * 1e3,
    "max_row_shear_over_global": float(gx_p.max() / gam_p) if gam_p > 0 else float("nan"),
    "row_of_max_shear": int(np.argmax(gx_p)) + 1, "row_of_max_porosity_change": int(np.argmax(adn)) + 1, "porosity_change_of_that_row": float(dn[np.argmax(adn)]),
    "rotation_mean_in_out_at_profile": rot_split(dp)[:2], "rotation_max_in_out_at_profile": rot_split(dp)[2:],
    "rotation_mean_in_out_last": rot_split(dl)[:2], "rotation_mean_start": float(np.mean(d0["mean_rotation"])),
    "peak_tau_kPa": float(np.nanmax(s["tau_bottom"]) / 1e3), "gamma_at_peak": float(s["gamma"][np.nanargmax(s["tau_bottom"])]),
    "final_gamma": gam_end, "wall_s": wall, "dem_steps": dem_steps, "grains_per_cell": grains,
    "grain_steps": grain_steps, "cost_per_grain_step_s": cost_per_grain_step,
    "dem_steps_per_cell_per_unit_strain": steps_per_strain,
    "pure_dem_volume_m3": V, "pure_dem_grains": N_pure, "packing_porosity": n_pack,
    "fem_dem_wall_to_profile_strain_s": ours_at,
    "pure_dem_A_same_steps_per_strain_s": pure_A, "ratio_A": pure_A / ours_at,
    "pure_dem_B_inertial_number_steps": steps_B, "pure_dem_B_s": pure_B, "ratio_B": pure_B / ours_at,
}
if ctrl:
    cc = read(os.path.join(ctrl, "cells.csv")); cs_ = read(os.path.join(ctrl, "shear.csv"))
    cst = np.unique(cc["step"]); ct = min(cst, key=lambda st: abs(cc["gamma"][cc["step"] == st][0] - PROFILE_STRAIN))
    dc = {k: v[cc["step"] == ct] for k, v in cc.items()}; dc0 = {k: v[cc["step"] == cst[0]] for k, v in cc.items()}
    gc = rows_avg(dc, "gamma_xy"); dnc = rows_avg(dc, "porosity") - rows_avg(dc0, "porosity")
    num["control"] = {"profile_shear_strain": float(dc["gamma"][0]), "row_of_max_shear": int(np.argmax(gc)) + 1,
                      "max_row_shear_over_global": float(gc.max() / dc["gamma"][0]),
                      "row_of_max_porosity_increase": int(np.argmax(dnc)) + 1,
                      "row_shear_strain_profile": [float(v) for v in gc],
                      "peak_tau_kPa": float(np.nanmax(cs_["tau_bottom"]) / 1e3),
                      "gamma_at_peak": float(cs_["gamma"][np.nanargmax(cs_["tau_bottom"])]),
                      "final_gamma": float(cs_["gamma"][-1]),
                      "wall_s": json.load(open(os.path.join(ctrl, "summary.json")))["timers"]["wall_s"]}
# quasi-staticity per strain window: top driver against bottom reaction, vertical stress, kinetic energy
win = {}
for lo, hi in [(0.005, 0.03), (0.03, 0.06), (0.06, 1.0)]:
    sel = (s["gamma"] >= lo) & (s["gamma"] < hi)
    if sel.sum() < 3:
        continue
    tb, tt, sv = s["tau_bottom"][sel], s["tau_top"][sel], s["sigma_v_bottom"][sel]
    win["%g-%g" % (lo, min(hi, gam_end))] = {
        "tau_bottom_mean_kPa": float(tb.mean() / 1e3), "tau_bottom_std_kPa": float(tb.std() / 1e3),
        "top_minus_bottom_mean_rel": float((tt - tb).mean() / tb.mean()),
        "top_minus_bottom_rms_rel": float(np.sqrt(((tt - tb) ** 2).mean()) / tb.mean()),
        "sigma_v_mean_kPa": float(sv.mean() / 1e3), "sigma_v_std_kPa": float(sv.std() / 1e3),
        "mean_stress_mean_kPa": float(s["mean_stress"][sel].mean() / 1e3),
        "kinetic_over_work_max": float(np.nanmax(s["kinetic_over_work"][sel]))}
    # the points' own mean stresses (the material), against the reactions above: with Mass damping the difference is
    # the damping's drag on the nodes between the band and the bottom
    if "tau_points" in s:
        win["%g-%g" % (lo, min(hi, gam_end))].update({
            "tau_points_mean_kPa": float(s["tau_points"][sel].mean() / 1e3),
            "sigma_yy_points_mean_kPa": float(-s["sigma_yy_points"][sel].mean() / 1e3)})
num["windows"] = win
json.dump(num, open(os.path.join(res, pre + "_numbers.json"), "w"), indent=1)
print(json.dumps(num, indent=1))

fig, ax = plt.subplots(2, 3, figsize=(14, 8))
gp = s["gamma"] * 100
ax[0, 0].plot(gp, s["tau_bottom"] / 1e3, label="bottom reaction / area")
ax[0, 0].plot(gp, s["tau_top"] / 1e3, lw=0.7, label="top driver / area")
ax[0, 0].plot(gp, s["sigma_v_bottom"] / 1e3, lw=0.7, label="vertical stress (bottom)")
if ctrl:
    ax[0, 0].plot(cs_["gamma"] * 100, cs_["tau_bottom"] / 1e3, "k--", lw=0.8, label="no imperfect cell (bottom)")
ax[0, 0].set_xlabel("shear strain u_x(top)/h (%)"); ax[0, 0].set_ylabel("kPa"); ax[0, 0].legend(fontsize=8)
ax[0, 0].set_title("shear stress (Fig. 2.10)")
ax[0, 1].plot(gp, s["mean_stress"] / 1e3); ax[0, 1].set_xlabel("shear strain (%)")
ax[0, 1].set_ylabel("mean stress of the points (kPa)"); ax[0, 1].set_title("mean stress (Fig. 2.11)")
ax[0, 2].plot(gp[have], s["porosity"][have], "o-", ms=3, label="porosity")
ax2 = ax[0, 2].twinx()
ax2.plot(gp[have], s["coordination"][have], "s-", ms=3, color="C1", label="coordination")
ax[0, 2].set_xlabel("shear strain (%)"); ax[0, 2].set_ylabel("porosity (mean of the cells)")
ax2.set_ylabel("coordination number", color="C1"); ax[0, 2].set_title("porosity, coordination (Figs. 2.12-2.13)")
ax[1, 0].plot(n0, y * 1e3, "o-", label="start")
ax[1, 0].plot(npf, y * 1e3, "s-", label="gamma = %.1f %%" % (gam_p * 100))
for r in np.nonzero(band_g)[0]:
    ax[1, 0].axhspan(r * hy * 1e3, (r + 1) * hy * 1e3, color="0.9")
ax[1, 0].set_xlabel("porosity (row average)"); ax[1, 0].set_ylabel("height (mm)"); ax[1, 0].legend(fontsize=8)
ax[1, 0].set_title("porosity profile (Fig. 2.14a)")
drawn = set()  # two target strains can share the nearest snapshot: draw it (and its legend entry) once
for k, gt in enumerate([0.005, 0.015, 0.04, PROFILE_STRAIN]):
    st = min(steps, key=lambda x: abs(g_of[x] - gt))
    if st in drawn:
        continue
    drawn.add(st)
    ax[1, 1].semilogx(rows_avg(at_step(st), "gamma_xy") * 100, y * 1e3, "o-", ms=3, color="C%d" % k,
                      label="gamma = %.1f %%" % (g_of[st] * 100))
if ctrl:
    ax[1, 1].semilogx(gc * 100, y * 1e3, "k^--", ms=3, label="no imperfect cell, %.1f %%" % (dc["gamma"][0] * 100))
ax[1, 1].axhspan((int(imp_rows.split(",")[0]) - 1) * hy * 1e3 if imp_rows != "none" else 0,
                 int(imp_rows.split(",")[0]) * hy * 1e3 if imp_rows != "none" else 0, color="0.9")
ax[1, 1].legend(fontsize=7)
ax[1, 1].set_xlabel("point shear strain gamma_xy, row average (%)"); ax[1, 1].set_ylabel("height (mm)")
ax[1, 1].set_title("row shear strain (shaded: imperfect row %s)" % imp_rows)
gs = np.array([g_of[st] for st in steps]) * 100
ins, outs = [], []
for st in steps:
    a = rot_split(at_step(st)); ins.append(a[0]); outs.append(a[1])
ax[1, 2].plot(gs, ins, "o-", ms=3, label="cells in the band rows")
ax[1, 2].plot(gs, outs, "s-", ms=3, label="cells outside")
ax[1, 2].set_xlabel("shear strain (%)"); ax[1, 2].set_ylabel("mean |rotation| of the grains (rad)")
ax[1, 2].legend(fontsize=8); ax[1, 2].set_title("grain rotations (Fig. 2.14b)")
if os.environ.get("FIG_TITLE"):  # the command and build (scripts/fem_dem_simple_shear.sh sets it)
    fig.suptitle(os.environ["FIG_TITLE"] + " (run: " + os.path.basename(os.path.normpath(run)) + ")", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(res, pre + ".png"), dpi=110)
