#!/usr/bin/env python3
"""Adaptive fidelity on example (c) (scripts/fem_dem_adaptive_shear.sh): OUT/runs lists the runs (all_dem,
all_dem_repeat, the adaptive modes); each run directory has shear.csv, cells.csv and summary.json.

The shear stress tau (bottom reaction / area) of these explicit runs rattles by 10-20 % from step to step (the
undamped platen and the cells' slip events), so the curves are compared as means over windows of the shear
strain gamma (WINDOWS), up to the smallest final gamma of the runs:
  response_rel_diff        = max over the windows of |mean tau_mode - mean tau_all_dem| / mean tau_all_dem;
  response_rel_diff_final  = the same in the last window only;
the all_dem_repeat row is the same measure between two realizations of the all-DEM run: what any mode's
difference must be read against. Cost: DEM steps (adoptions included; deterministic on one thread) and the wall
time of the loading phase (the preparation, packing probes included, excluded and reported), as ratios
all DEM / mode. switches.csv (adaptive runs): each switched point's shear stress before (elastic) and after (its
first state on the DEM cell): the jump the adoption makes, as (after - before) / before. Also: the band row
(largest row-mean shear strain at the last common cell sample) and the platen rise (dilatancy) at that sample,
and the standard deviation of the raw tau from gamma = 3 % to the end of the common range (how much the curve
rattles about its means).

Arguments: OUT RES COMMIT [TAG]. Writes RES/adaptive_fidelity_simple_shear TAG .{csv,md,png} and replaces the rows of
case 'simple shear NXxNYx1 [TAG]' (the mesh of the all-DEM run's parameters.prm, and the tag) in
RES/adaptive_fidelity.csv (the footing rows are left as they are)."""
import csv, json, os, sys, textwrap
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res, commit = sys.argv[1], sys.argv[2], sys.argv[3]
tag = sys.argv[4] if len(sys.argv) > 4 else ""


def prm_value(path, key):
    """The value of 'set key = ...' in a run's parameters.prm (the driver writes every entry once)."""
    for l in open(path):
        t = l.strip()
        if t.startswith(f"set {key} ") or t.startswith(f"set {key}="):
            return t.split("=", 1)[1].strip()
    raise KeyError(key)
WINDOWS = [(0.0, 0.01), (0.01, 0.03), (0.03, 0.06), (0.06, 0.11)]


def read(path):
    with open(path) as fh:
        rd = csv.DictReader(fh)
        r = list(rd)
        names = rd.fieldnames
    return {k: np.array([float(x[k]) if x[k] != "" else np.nan for x in r]) for k in names}


runs = []
for line in open(f"{out}/runs"):
    if not line.strip():
        continue
    name, prm, sets = line.rstrip("\n").split("|")
    d = f"{out}/{name}"
    if not os.path.exists(f"{d}/summary.json"):
        print(f"{name}: no summary.json, skipped")
        continue
    s = json.load(open(f"{d}/summary.json"))
    kv = dict(x.split("=", 1) for x in sets.split(";") if x)
    thr = next((float(v) for k, v in kv.items() if k.endswith("Adaptive threshold")), None)
    probe = next((float(v) for k, v in kv.items() if k.endswith("Probe strain")), None)
    sw = read(f"{d}/switches.csv") if os.path.exists(f"{d}/switches.csv") else None
    if sw is not None and not len(sw.get("row", [])):
        sw = None
    runs.append(dict(name=name, shear=read(f"{d}/shear.csv"), cells=read(f"{d}/cells.csv"), m=s["metrics"], sw=sw,
                     wall=s["timers"]["wall_s"] - s["timers"]["preparation_s"], prep=s["timers"]["preparation_s"],
                     thr=thr, probe=probe, mode="all_dem" if name.startswith("all_dem") else "adaptive"))
by = {r["name"]: r for r in runs}
nx = prm_value(f"{out}/all_dem/parameters.prm", "Elements across")
ny = prm_value(f"{out}/all_dem/parameters.prm", "Elements over height")
CASE = f"simple shear {nx}x{ny}x1" + (f" {tag.lstrip('_')}" if tag else "")  # the tag tells sets of one mesh apart
ref = by["all_dem"]
g_end = min(r["shear"]["gamma"][-1] for r in runs)
windows = [(a, min(b, g_end)) for a, b in WINDOWS if a < g_end]


def window_means(r):
    g, t = r["shear"]["gamma"], r["shear"]["tau_bottom"]
    return np.array([t[(g >= a) & (g < b)].mean() for a, b in windows])


def band(r):
    """Row of the largest row-mean gamma_xy and the platen rise, at the last cell sample with gamma <= g_end."""
    c = r["cells"]
    steps = np.unique(c["step"])
    ok = [st for st in steps if c["gamma"][c["step"] == st][0] <= g_end + 1e-12]
    st = ok[-1]
    sel = c["step"] == st
    rows = np.unique(c["row"][sel])
    gm = np.array([c["gamma_xy"][sel & (c["row"] == k)].mean() for k in rows])
    sh = r["shear"]
    k = np.argmin(np.abs(sh["step"] - st))
    return int(rows[np.argmax(gm)]), gm.max() / max(c["gamma"][sel][0], 1e-300), sh["u_top_y"][k], sh["gamma"][k]


ref_w = window_means(ref)
rows = []
for r in runs:
    w = window_means(r)
    rel = np.abs(w - ref_w) / ref_w
    brow, bratio, rise, g_at = band(r)
    sh = r["shear"]
    steps = r["m"]["dem_steps"]
    # the shear stress a point sheds (or gains) when its DEM cell takes over: (tau after - tau before) / tau before
    jumps = (r["sw"]["tau_after"] - r["sw"]["tau_before"]) / np.abs(r["sw"]["tau_before"]) if r["sw"] is not None else None
    g, t = sh["gamma"], sh["tau_bottom"]
    late = (g >= 0.03) & (g < g_end)
    rows.append(dict(case=CASE, tau_std_late=t[late].std(), switches=0 if jumps is None else len(jumps),
                     jump_median=np.median(jumps) if jumps is not None else np.nan,
                     jump_min=np.min(jumps) if jumps is not None else np.nan,
                     first_switch_gamma=np.min(r["sw"]["gamma"]) if r["sw"] is not None else np.nan, mode=r["name"], dem_points_final=int(r["m"].get("dem_points_final", sh["dem_points"][-1])),
                     wall_s=r["wall"], response_rel_diff=rel.max(), threshold=r["thr"] if r["thr"] else "",
                     probe_strain=r["probe"] if r["probe"] else "", dem_steps=steps,
                     adoptions=r["m"].get("dem_adoptions", 0), adoption_steps=r["m"].get("dem_adoption_steps", 0),
                     cost_ratio_wall=ref["wall"] / r["wall"], cost_ratio_dem_steps=ref["m"]["dem_steps"] / steps,
                     response_rel_diff_final=rel[-1], windows=w, rel=rel, band_row=brow, band_ratio=bratio,
                     platen_rise_mm=rise * 1e3, gamma_at=g_at, prep=r["prep"], gamma_end=sh["gamma"][-1],
                     dem_share_mean=np.nanmean(sh["dem_share"]), stopped=r["m"].get("stopped_early", False)))

# ---- the case's rows of adaptive_fidelity.csv (the columns of the footing table; theirs left empty)
main_csv = f"{res}/adaptive_fidelity.csv"
with open(main_csv) as fh:
    rd = csv.DictReader(fh)
    header, kept = rd.fieldnames, [x for x in rd if x["case"] != CASE]
with open(main_csv, "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=header)
    w.writeheader()
    for x in kept:
        w.writerow(x)
    for x in rows:
        mode = "all_dem" if x["mode"] == "all_dem" else x["mode"]
        w.writerow({k: ("" if k not in x else (f"{x[k]:.5f}" if isinstance(x[k], float) else x[k])) for k in header}
                   | {"mode": mode})

# ---- this case's own table
cols = ["mode", "threshold", "probe_strain", "dem_points_final", "dem_share_mean", "dem_steps", "adoptions",
        "adoption_steps", "cost_ratio_dem_steps", "wall_s", "cost_ratio_wall", "response_rel_diff",
        "response_rel_diff_final", "band_row", "band_ratio", "platen_rise_mm", "gamma_end", "tau_std_late", "switches",
        "first_switch_gamma", "jump_median", "jump_min"]
wcols = [f"tau_{a*100:g}_{b*100:.3g}pct_kPa" for a, b in windows]
with open(f"{res}/adaptive_fidelity_simple_shear{tag}.csv", "w") as fh:
    fh.write(",".join(cols + wcols) + "\n")
    for x in rows:
        vals = [x[c] for c in cols] + list(x["windows"] / 1e3)
        fh.write(",".join(f"{v:.6g}" if isinstance(v, (float, np.floating)) else str(v) for v in vals) + "\n")

cmd = (f"SET=\"{os.environ['SET']}\" " if os.environ.get("SET") else "") + (f"TAG={tag} " if tag else "") + \
    (f"MODES=\"{os.environ['MODES']}\" " if os.environ.get("MODES") else "") + "bash scripts/fem_dem_adaptive_shear.sh"
with open(f"{res}/adaptive_fidelity_simple_shear{tag}.md", "w") as fh:
    fh.write(f"# Adaptive fidelity on example (c), the simple-shear band ({CASE}): table\n\nGenerated by `{cmd}` "
             f"(analysis `scripts/fem_dem_adaptive_shear.py`) at commit `{commit}`; numbers also in "
             f"`adaptive_fidelity_simple_shear{tag}.csv`, figure `adaptive_fidelity_simple_shear{tag}.png`. The reading is in "
             "`adaptive_fidelity.md`.\n\n")
    fh.write("Window means of tau (kPa) over the shear strain, and the largest relative difference from all DEM:\n\n")
    fh.write("| mode | threshold | probe | " + " | ".join(f"{a*100:g}-{b*100:.3g} %" for a, b in windows)
             + " | max rel. diff | DEM points end | DEM steps | cost ratio (steps) | wall s | cost ratio (wall) "
               "| tau std from 3 % (kPa) | band row (x global) | platen rise mm | switches: first at gamma, tau jump median / min |\n")
    fh.write("|" + "---|" * (3 + len(windows) + 10) + "\n")
    for x in rows:
        fh.write(f"| {x['mode']} | {x['threshold']} | {x['probe_strain']} | "
                 + " | ".join(f"{v/1e3:.0f}" for v in x["windows"])
                 + f" | {x['response_rel_diff']*100:.1f} % | {x['dem_points_final']} | {x['dem_steps']:,} | "
                   f"{x['cost_ratio_dem_steps']:.2f} | {x['wall_s']:.0f} | {x['cost_ratio_wall']:.2f} | "
                   f"{x['tau_std_late']/1e3:.0f} | "
                   f"{x['band_row']} ({x['band_ratio']:.1f}) | {x['platen_rise_mm']:.2f} | "
                   + (f"{x['switches']}: {x['first_switch_gamma']*100:.2f} %, {x['jump_median']*100:+.0f} / "
                      f"{x['jump_min']*100:+.0f} %" if x["switches"] else "-") + " |\n")
    preps = ", ".join("%s %.1f s" % (x["mode"], x["prep"]) for x in rows)
    fh.write(f"\nCommon range: gamma up to {g_end*100:.2f} % (the smallest final gamma of the runs); band row and "
             f"platen rise at the last cell sample in it. Preparation (packing load, stiffness probes) excluded from "
             f"wall: {preps}.\n")

# ---- figure
fig, ax = plt.subplots(1, 3, figsize=(17, 4.8))
for r in runs:
    g, t = r["shear"]["gamma"], r["shear"]["tau_bottom"]
    k = max(1, int(round(0.002 / max(np.median(np.diff(g)), 1e-12))))  # moving mean over 0.2 % of gamma
    ts = np.convolve(t, np.ones(k) / k, mode="same")
    ls = "-" if r["mode"] == "all_dem" else "--"
    ax[0].plot(g * 100, ts / 1e3, ls, lw=1.2, label=r["name"])
    ax[1].plot(g * 100, r["shear"]["dem_share"], ls, lw=1.2, label=r["name"])
for (a, b) in windows:
    ax[0].axvline(b * 100, color="0.85", lw=0.6)
ax[0].set(xlabel="shear strain gamma (%)", ylabel="tau, bottom reaction (kPa), moving mean over 0.2 %",
          title="shear stress")
ax[1].set(xlabel="shear strain gamma (%)", ylabel="share of points on a DEM cell", title="DEM share")
for x in rows:
    ax[2].scatter(x["cost_ratio_dem_steps"], x["response_rel_diff"] * 100)
    ax[2].annotate(x["mode"], (x["cost_ratio_dem_steps"], x["response_rel_diff"] * 100), fontsize=7)
ax[2].axhline(2, color="r", lw=0.8, ls=":")
ax[2].axvline(5, color="r", lw=0.8, ls=":")
ax[2].set(xscale="log", xlabel="cost ratio all DEM / mode (DEM steps)", ylabel="max window difference (%)",
          title="accuracy against cost (target: right of 5, below 2)")
ax[0].legend(fontsize=7)
fig.suptitle("\n".join(textwrap.wrap(f"Adaptive fidelity on example (c), {CASE}: {cmd}, commit {commit}", 200)),
             fontsize=9)
fig.tight_layout()
fig.savefig(f"{res}/adaptive_fidelity_simple_shear{tag}.png", dpi=110)
for x in rows:
    print(x["mode"], f"rel {x['response_rel_diff']*100:.1f} %", f"steps ratio {x['cost_ratio_dem_steps']:.2f}",
          f"dem pts {x['dem_points_final']}", f"band row {x['band_row']}", [f"{v/1e3:.0f}" for v in x["windows"]])
