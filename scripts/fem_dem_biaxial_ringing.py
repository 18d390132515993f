#!/usr/bin/python3
"""Analysis of scripts/fem_dem_biaxial_ringing.sh (its header says what the runs are): per run, the window means of
q = (q_top + q_bottom) / 2 against the pure-DEM cell, and the lateral-stress scatter of the points. Environment: RUNS
(the script's entries), DEM_REF (a pure-DEM run directory of scripts/dem_cell_size_softening.sh), RES."""
import json
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
os.environ.setdefault("FINAL", "0.10")
import fem_dem_biaxial as f  # noqa: E402

ROOT = f.ROOT
P0 = 416e3
RES = os.path.join(ROOT, os.environ.get("RES", "results"))
runs = [ln.split("|") for ln in os.environ["RUNS"].splitlines() if ln.strip()]
ref = f.read_csv(os.path.join(ROOT, os.environ["DEM_REF"], "biaxial", "dem_biaxial.csv"))
ref_e, ref_q = -ref["F_yy"], -ref["sigma_yy"] - P0
ref_w = f.window_stats({"axial_strain": ref_e}, ref_q)
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()


def scatter(el, a=0.01, b=0.035):
    """Mean over the element snapshots with axial strain in [a, b] of the std over the points of sigma_xx / p0."""
    out = []
    for st in np.unique(el["step"]):
        sel = el["step"] == st
        if a <= el["axial_strain"][sel][0] <= b:
            out.append(np.std(el["sigma_xx"][sel]) / P0)
    return float(np.mean(out)) if out else np.nan


rows = []
for label, d, mesh, c, reference, bottom in runs:
    d = os.path.join(ROOT, d)
    if not os.path.exists(os.path.join(d, "summary.json")):
        print("missing (not finished):", d, file=sys.stderr)
        continue
    s = json.load(open(os.path.join(d, "summary.json")))["metrics"]
    cc = f.read_csv(os.path.join(d, "biaxial.csv"))
    el = f.read_csv(os.path.join(d, "elements.csv"))
    q = 0.5 * (cc["q_top"] + cc["q_bottom"])
    w = f.window_stats(cc, q)
    npts = len(el["step"][el["step"] == 0])
    rows.append(dict(label=label, mesh=mesh, points=npts, c=float(c), reference=reference, bottom=bottom,
                     dt=s["time_step"], w=w, below=[1 - x[0] / r[0] if x else np.nan for x, r in zip(w, ref_w)],
                     scatter=scatter(el), e=cc["axial_strain"], q=q, dem=s["dem_steps"] / (npts * s["steps"]),
                     wall=float(open(os.path.join(d, "time")).read()) if os.path.exists(os.path.join(d, "time")) else np.nan,
                     dir=os.path.relpath(d, ROOT)))

W = f.WINDOWS
head = ["run", "mesh", "points", "bottom", "mass_damping", "damping_reference", "time_step_ms", "sigma_xx_scatter_1_3.5"] + \
       [f"q_{100 * a:g}_{100 * b:g}_kPa" for a, b in W] + [f"below_cell_{100 * a:g}_{100 * b:g}" for a, b in W] + \
       ["dem_steps_per_point_step", "wall_s", "directory"]
with open(os.path.join(RES, "fem_dem_biaxial_ringing.csv"), "w") as fh:
    fh.write(f"# bash scripts/fem_dem_biaxial_ringing.sh (commit {commit})\n" + ",".join(head) + "\n")
    for r in rows:
        vals = [r["label"], r["mesh"], r["points"], r["bottom"], r["c"], r["reference"], 1e3 * r["dt"], r["scatter"]] + \
               [x[0] / 1e3 if x else np.nan for x in r["w"]] + r["below"] + [r["dem"], r["wall"], r["dir"]]
        fh.write(",".join(str(v) if isinstance(v, (str, int)) else f"{v:.5g}" for v in vals) + "\n")

L = ["# Example (d): the specimen against its own cell, and the coarse mesh's ringing\n",
     f"Produced by `bash scripts/fem_dem_biaxial_ringing.sh` at commit `{commit}` (the runs: its header). Local runs of "
     "`prm/fem_dem_biaxial.prm`, every point the prm's 200-grain cell, a ninth of the prm's rate, to 10 %. Reference: "
     f"the pure-DEM biaxial test of that cell at the same axial increment per step (`{os.environ['DEM_REF']}`): "
     + " / ".join(f"{x[0] / 1e3:.0f}" for x in ref_w) + " kPa in the four windows.\n",
     "Lateral scatter: the std over the points of sigma_xx / p0, averaged over the element snapshots from 1 to 3.5 %. "
     "In equilibrium every point of a row carries sigma_xx = p0 (each vertical cut holds the side force), so on the "
     "smooth-bottom meshes the scatter is the coarse mesh's ringing.\n",
     "| run | points | bottom | c (1/s), reference | lateral scatter | " +
     " | ".join(f"q {100 * a:g}-{100 * b:g} % (kPa)" for a, b in W) + " | below the cell, " +
     " / ".join(f"{100 * a:g}-{100 * b:g} %" for a, b in W) + " | DEM steps per point and step | wall (s) |",
     "|---|---|---|---|---|" + "---|" * (len(W) + 3)]
for r in rows:
    L.append(f"| {r['label']} | {r['points']} | {r['bottom']} | " + (f"{r['c']:g}, {r['reference']}" if r["c"] else "0") +
             f" | {r['scatter']:.3f} | " + " | ".join(f"{x[0] / 1e3:.0f}" if x else "-" for x in r["w"]) + " | " +
             " / ".join(f"{100 * x:.0f} %" if not np.isnan(x) else "-" for x in r["below"]) +
             f" | {r['dem']:.1f} | {r['wall']:.0f} |")
open(os.path.join(RES, "fem_dem_biaxial_ringing.md"), "w").write("\n".join(L) + "\n")
print("\n".join(L))

fig, axs = plt.subplots(1, 2, figsize=(12, 4.6))
n = 2 * int(round(0.001 / (ref_e[1] - ref_e[0]))) + 1
axs[0].plot(100 * ref_e, f.smooth(ref_q, n) / 1e3, "k--", lw=1.2, label="pure DEM, the prm cell")
for k, r in enumerate(rows):
    axs[0].plot(100 * r["e"], f.smooth(r["q"], 9) / 1e3, color=plt.cm.tab20(k % 20), lw=0.9, label=r["label"])
    axs[1].scatter(r["scatter"], r["w"][0][0] / 1e3, color=plt.cm.tab20(k % 20))
    axs[1].annotate(r["label"], (r["scatter"], r["w"][0][0] / 1e3), fontsize=7, xytext=(3, 3), textcoords="offset points")
axs[1].axhline(ref_w[0][0] / 1e3, color="k", ls="--", lw=1, label="pure DEM cell")
axs[0].set_xlabel("axial strain (%)")
axs[0].set_ylabel("q (kPa), moving mean")
axs[0].legend(fontsize=7)
axs[1].set_xlabel("lateral scatter of the points, std(sigma_xx) / p0, 1-3.5 %")
axs[1].set_ylabel("mean q 1-3.5 % (kPa)")
axs[1].legend(fontsize=7)
fig.suptitle("Example (d), local, one cell at every point: the specimen's q against the coarse mesh's ringing")
fig.text(0.01, 0.005, f"bash scripts/fem_dem_biaxial_ringing.sh   (commit {commit})", fontsize=7)
fig.tight_layout(rect=(0, 0.03, 1, 1))
fig.savefig(os.path.join(RES, "fem_dem_biaxial_ringing.png"), dpi=120)
