#!/usr/bin/python3
"""Example (d)'s scene with the Dafalias-Manzari model at the points (prm/fem_dem_biaxial_dm.prm): does the
scene form a shear band with a softening continuum, and does the nonlocal strain increment fix its width?
Local and nonlocal on six meshes, coarse (8 x 21, 5 mm) to 32 x 84 (1.25 mm), two runs at a time, then
results/fem_dem_biaxial_dm.{md,csv,png} and results/fem_dem_biaxial_dm_curves.csv.

Usage (repository root, after building `fracas`):
  /usr/bin/python3 scripts/fem_dem_biaxial_dm.py             # run what is missing (about 20 min), then analyse
  /usr/bin/python3 scripts/fem_dem_biaxial_dm.py --analyse   # only analyse the runs in OUT
  OUT=out-fem-dem/biaxial_dm (default)  JOBS=2  MESHES="coarse medium fine 16x42 24x63 32x84"
  NONLOCAL="R l": the nonlocal runs with this kernel (m) instead of the prm's, e.g. the wide kernel of session 27:
  NONLOCAL="20.25e-3 6.75e-3" REGS=nonlocal MESHES="fine 16x42 24x63" OUT=out-fem-dem/biaxial_dm_l6p75 TAG=_l6p75
  (all four sets of session 27: bash scripts/fem_dem_biaxial_dm_study.sh)
  REGS=nonlocal: only these regularizations (default "local nonlocal")
  FRACTION=0.9: the nonlocal runs' Nonlocal fraction m (default 1, the seed's eq. 2.58)
  DT_FACTOR=0.5: every run at this multiple of its time step

Measures:
- q = (q_top + q_bottom) / 2 (the mean of the top's and the bottom's deviator; their difference is inertia),
  smoothed by a 5-row moving mean. Post-peak spread across a set of meshes at a strain: (max - min) / mean.
- The shear strain of an element: gamma = sqrt((eps_xx - eps_yy)^2 + gamma_xy^2) (the largest engineering shear
  strain in the plane). Its increment from the snapshot nearest the peak (or nearest FROM) to the last one, d.
- The band: the elements where d exceeds twice its mean over the specimen. Its width per row: the length of x over
  which d exceeds half of the row's largest d (linear interpolation between element centres), times
  sin(theta), theta the band's inclination to the horizontal from a straight-line fit of the rows' peak positions
  over a straight stretch of the band (theta = 90 degrees is a vertical band). Reported: the median over the rows of
  the band's straight stretch, in mm and in elements (the width over the mesh's h).
- The same for the averaged strain W eps (the nonlocal weights on the element centres), the strain a nonlocal run's
  points see; for a local run it is its field averaged the same way, for comparison.
"""
import csv
import functools
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fem_dem_biaxial import read_csv, smooth  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, os.environ.get("BUILD", "build"), "fracas")
PRM = os.path.join(ROOT, "prm/fem_dem_biaxial_dm.prm")
OUT = os.path.join(ROOT, os.environ.get("OUT", "out-fem-dem/biaxial_dm"))
RES = os.path.join(ROOT, os.environ.get("RES", "results"))
TAG = os.environ.get("TAG", "")
NAMED = {"coarse": (8, 21), "medium": (10, 26), "fine": (12, 32)}
MESHES = os.environ.get("MESHES", "coarse medium fine 16x42 24x63 32x84").split()
REGS = os.environ.get("REGS", "local nonlocal").split()
# LABEL, PRODUCER: the title and the command named in the md, for runs of another prm analysed here
# (scripts/fem_dem_biaxial_16x42.sh: the DEM cells of prm/fem_dem_biaxial.prm on 16 x 42)
LABEL = os.environ.get("LABEL", "Dafalias-Manzari points (e0 = 0.55, p0 = 416 kPa)")
_env = " ".join(f'{k}="{os.environ[k]}"' for k in ("NONLOCAL", "FRACTION", "DT_FACTOR", "FROM", "REGS", "MESHES", "OUT", "TAG")
                if os.environ.get(k))
PRODUCER = os.environ.get("PRODUCER", (_env + " " if _env else "") +
                          "/usr/bin/python3 scripts/fem_dem_biaxial_dm.py (prm/fem_dem_biaxial_dm.prm)")
W, H = 0.04, 0.105
H_COARSE, DT_COARSE, OUT_EVERY, EL_EVERY = 0.005, 2e-4, 30, 150  # as in the prm (coarse)
R, ELL = 10.125e-3, 3.375e-3  # as in the prm
if os.environ.get("NONLOCAL"):  # "R l" (m): another kernel for the nonlocal runs (with its own OUT and TAG)
    R, ELL = (float(v) for v in os.environ["NONLOCAL"].split())
# FROM=0.01: the band's increment from the snapshot nearest this axial strain instead of the peak (the DEM runs, whose
# peak is a noisy plateau from about 0.5 % to 3.5 %)
FROM = float(os.environ["FROM"]) if os.environ.get("FROM") else None
FRACTION = float(os.environ.get("FRACTION", "1"))
DT_FACTOR = float(os.environ.get("DT_FACTOR", "1"))  # times the time step (and the output intervals / it)  # Nonlocal fraction m of the nonlocal runs (1: the seed's eq. 2.58)
POST = [0.05, 0.06, 0.07, 0.08, 0.09, 0.10]
SETS = [("coarse / medium / fine", ["coarse", "medium", "fine"]), ("16x42 / 24x63 / 32x84", ["16x42", "24x63", "32x84"]),
        ("fine to 32x84 (four)", ["fine", "16x42", "24x63", "32x84"])]


def dims(mesh):
    if mesh in NAMED:
        return NAMED[mesh]
    nx, ny = mesh.split("x")
    return int(nx), int(ny)


def h_of(mesh):
    nx, ny = dims(mesh)
    return min(W / nx, H / ny)


def run_dir(mesh, reg):
    return os.path.join(OUT, f"{mesh}_{reg}")


def command(mesh, reg):
    f = h_of(mesh) / H_COARSE * DT_FACTOR
    S = "Scene/Fem dem biaxial"
    cmd = [EXE, PRM, "--output-dir", run_dir(mesh, reg), "--set", f"{S}/Mesh={mesh}", "--set",
           f"{S}/Time step={DT_COARSE * f:.6g}", "--set", f"{S}/Output interval={max(1, round(OUT_EVERY / f))}",
           "--set", f"{S}/Element output interval={max(1, round(EL_EVERY / f))}"]
    if reg == "nonlocal":
        N = "Material model/Nonlocal strain increment"
        cmd += ["--set", f"{S}/Regularization=nonlocal", "--set", "Material model/Model name=nonlocal strain increment",
                "--set", f"{N}/Nonlocal radius={R:.6g}", "--set", f"{N}/Gaussian length={ELL:.6g}",
                "--set", f"{N}/Nonlocal fraction={FRACTION:g}"]
    return cmd


def run_all():
    jobs = int(os.environ.get("JOBS", "2"))
    todo = [(m, r) for m in MESHES for r in REGS if not os.path.exists(os.path.join(run_dir(m, r), "summary.json"))]
    running = []
    env = dict(os.environ, OMP_NUM_THREADS="1")
    while todo or running:
        while todo and len(running) < jobs:
            m, r = todo.pop(0)
            os.makedirs(run_dir(m, r), exist_ok=True)
            log = open(os.path.join(run_dir(m, r), "log"), "w")
            running.append((m, r, time.time(), subprocess.Popen(["nice", "-n", "10"] + command(m, r), stdout=log,
                                                                 stderr=subprocess.STDOUT, env=env)))
        for item in list(running):
            m, r, t0, p = item
            if p.poll() is not None:
                with open(os.path.join(run_dir(m, r), "time"), "w") as f:
                    f.write(f"{time.time() - t0:.1f}\n")
                print(f"{m} {r}: rc {p.returncode}, {time.time() - t0:.0f} s", flush=True)
                running.remove(item)
        time.sleep(1)


def grid(el, step, key):
    m = el["step"] == step
    nx, ny = int(el["column"].max()), int(el["row"].max())
    F = np.zeros((ny, nx))
    F[el["row"][m].astype(int) - 1, el["column"][m].astype(int) - 1] = el[key][m]
    return F


def shear(el, step):
    return np.hypot(grid(el, step, "eps_xx") - grid(el, step, "eps_yy"), grid(el, step, "gamma_xy"))


def half_width_x(row, xc):
    """Length of x over which row exceeds half its maximum (the contiguous stretch around the maximum)."""
    k = int(np.argmax(row))
    half = 0.5 * row[k]
    lo = k
    while lo > 0 and row[lo - 1] > half:
        lo -= 1
    hi = k
    while hi < len(row) - 1 and row[hi + 1] > half:
        hi += 1
    dx = xc[1] - xc[0]
    left = xc[lo] - dx * (row[lo] - half) / (row[lo] - row[lo - 1]) if lo > 0 else xc[0] - dx / 2
    right = xc[hi] + dx * (row[hi] - half) / (row[hi] - row[hi + 1]) if hi < len(row) - 1 else xc[-1] + dx / 2
    return right - left, lo == 0 or hi == len(row) - 1


def band_measure(d):
    """Width of the band of d (ny x nx) on its longest straight stretch (see the module doc)."""
    ny, nx = d.shape
    xc = (np.arange(nx) + 0.5) * W / nx
    yc = (np.arange(ny) + 0.5) * H / ny
    xpk = np.array([xc[int(np.argmax(d[j]))] for j in range(ny)])
    # straight stretches: runs of rows over which the peak moves monotonically (one segment of a reflected band)
    best = (0, 0)
    j0 = 0
    sgn = 0
    for j in range(1, ny + 1):
        s = 0 if j == ny else int(np.sign(xpk[j] - xpk[j - 1]))
        if j == ny or (s != 0 and sgn != 0 and s != sgn):
            if j - j0 > best[1] - best[0]:
                best = (j0, j)
            j0 = j - 1
            sgn = s
        elif s != 0:
            sgn = s
    a, b = best
    rows = list(range(a, b))
    if len(rows) < 3:
        return dict(theta_deg=np.nan, width_mm=np.nan, width_elements=np.nan, rows=0, y_from=np.nan, y_to=np.nan)
    slope = np.polyfit(yc[rows], xpk[rows], 1)[0]  # dx/dy
    theta = math.atan2(1.0, abs(slope))  # to the horizontal
    wx = []
    for j in rows:
        w, at_edge = half_width_x(d[j], xc)
        if not at_edge:
            wx.append(w)
    if not wx:
        return dict(theta_deg=math.degrees(theta), width_mm=np.nan, width_elements=np.nan, rows=0,
                    y_from=yc[a], y_to=yc[b - 1])
    w = float(np.median(wx)) * math.sin(theta)
    return dict(theta_deg=math.degrees(theta), width_mm=1e3 * w, width_elements=w / min(W / nx, H / ny),
                rows=len(wx), y_from=1e3 * yc[a], y_to=1e3 * yc[b - 1])


@functools.lru_cache(maxsize=None)
def kernel(nx, ny, r_cut, ell):
    """The unnormalized Gaussian weights a_IJ = exp(-r^2 / ell^2), cut at r_cut, between the element centres (one
    point per element, uniform volumes, as the scene's one-point mesh)."""
    X, Y = np.meshgrid((np.arange(nx) + 0.5) * W / nx, (np.arange(ny) + 0.5) * H / ny)
    P = np.c_[X.ravel(), Y.ravel()]
    d = np.sqrt(((P[:, None, :] - P[None, :, :]) ** 2).sum(-1))
    return np.where(d < r_cut, np.exp(-(d / ell) ** 2), 0.0)


@functools.lru_cache(maxsize=None)
def weights(nx, ny):
    """The scene's normalized weights alpha*_IJ (the kernel of the runs). The accumulated averaged strain of a point
    is W eps exactly: W is fixed and the neighbours' increments are the current step's
    (NonlocalRequest::current_strain_increment)."""
    a = kernel(nx, ny, R, ELL)
    return a / a.sum(1, keepdims=True)


def smallest_eigenvalue(nx, ny, r_cut, ell):
    """The exact smallest eigenvalue of the normalized weights, from their symmetric form a_IJ / sqrt(D_I D_J)."""
    a = kernel(nx, ny, r_cut, ell)
    D = a.sum(1)
    return float(np.linalg.eigvalsh(a / np.sqrt(np.outer(D, D))).min())


def averaged_shear(el, step, Wm):
    ny, nx = grid(el, step, "eps_xx").shape
    f = [Wm @ grid(el, step, k).ravel() for k in ("eps_xx", "eps_yy", "gamma_xy")]
    return np.hypot(f[0] - f[1], f[2]).reshape(ny, nx)


def analyse():
    runs = {}
    for m in MESHES:
        for r in REGS:
            d = run_dir(m, r)
            if not os.path.exists(os.path.join(d, "summary.json")):
                continue
            s = json.load(open(os.path.join(d, "summary.json")))["metrics"]
            c = read_csv(os.path.join(d, "biaxial.csv"))
            el = read_csv(os.path.join(d, "elements.csv"))
            q = 0.5 * (c["q_top"] + c["q_bottom"])
            qs = smooth(q)
            ip = int(np.argmax(qs))
            steps = np.unique(el["step"])
            strain_of = {st: el["axial_strain"][el["step"] == st][0] for st in steps}
            sp = min(steps, key=lambda st: abs(strain_of[st] - (FROM if FROM is not None else c["axial_strain"][ip])))
            sl = steps[-1]
            dg = shear(el, sl) - shear(el, sp)
            wall = float(open(os.path.join(d, "time")).read()) if os.path.exists(os.path.join(d, "time")) else np.nan
            # the band of the averaged strain, the strain the nonlocal run's points see (for both runs: the local run's
            # field averaged as if it were nonlocal, for comparison)
            Wm = weights(*dims(m))
            dga = averaged_shear(el, sl, Wm) - averaged_shear(el, sp, Wm)
            runs[(m, r)] = dict(s=s, c=c, q=q, qs=qs, ip=ip, dg=dg, bm=band_measure(dg), bma=band_measure(dga),
                                wall=wall,
                                peak_snap=strain_of[sp], last=strain_of[sl])
    if not runs:
        print("no runs in", OUT)
        return
    os.makedirs(RES, exist_ok=True)
    with open(os.path.join(RES, f"fem_dem_biaxial_dm{TAG}.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["mesh", "regularization", "elements_x", "elements_y", "h_mm", "R_over_h", "time_step", "steps",
                    "stopped_early", "final_axial_strain", "peak_q", "peak_axial_strain"] + [f"q_at_{e:g}" for e in POST] +
                   ["shear_incr_mean", "shear_incr_max_over_mean", "band_elements_above_2x_mean", "band_theta_deg",
                    "band_width_mm", "band_width_elements", "band_rows", "averaged_band_theta_deg",
                    "averaged_band_width_mm", "nonlocal_self_weight_mean", "nonlocal_weights_smallest_eigenvalue_bound",
                    "wall_s"])
        for (m, r), v in runs.items():
            nx, ny = dims(m)
            c, s, bm = v["c"], v["s"], v["bm"]
            qat = [np.interp(e, c["axial_strain"], v["qs"]) if c["axial_strain"][-1] >= e - 1e-9 else np.nan for e in POST]
            dg = v["dg"]
            w.writerow([m, r, nx, ny, f"{1e3 * h_of(m):.4g}", f"{R / h_of(m):.3g}", f"{s['time_step']:.6g}", s["steps"],
                        s["stopped_early"], f"{c['axial_strain'][-1]:.6g}", f"{v['qs'][v['ip']]:.6g}",
                        f"{c['axial_strain'][v['ip']]:.6g}"] + [f"{x:.6g}" for x in qat] +
                       [f"{dg.mean():.5g}", f"{dg.max() / dg.mean():.4g}", int((dg > 2 * dg.mean()).sum()),
                        f"{bm['theta_deg']:.3g}", f"{bm['width_mm']:.3g}", f"{bm['width_elements']:.3g}", bm["rows"],
                        f"{v['bma']['theta_deg']:.3g}", f"{v['bma']['width_mm']:.3g}",
                        f"{s.get('nonlocal_self_weight_mean', 1.0):.3g}",
                        f"{s.get('nonlocal_weights_smallest_eigenvalue_bound', np.nan):.3g}", f"{v['wall']:.1f}"])
    with open(os.path.join(RES, f"fem_dem_biaxial_dm{TAG}_curves.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["mesh", "regularization", "axial_strain", "q", "q_smoothed", "volumetric_strain"])
        for (m, r), v in runs.items():
            c = v["c"]
            for k in range(len(c["step"])):
                w.writerow([m, r, f"{c['axial_strain'][k]:.6g}", f"{v['q'][k]:.6g}", f"{v['qs'][k]:.6g}",
                            f"{c['volumetric_strain'][k]:.6g}"])
    spreads = {}
    for name, ms in SETS:
        for r in REGS:
            row = []
            for e in POST:
                vals = [np.interp(e, runs[(m, r)]["c"]["axial_strain"], runs[(m, r)]["qs"]) for m in ms
                        if (m, r) in runs and runs[(m, r)]["c"]["axial_strain"][-1] >= e - 1e-9]
                row.append((max(vals) - min(vals)) / np.mean(vals) if len(vals) == len(ms) else np.nan)
            widths = [runs[(m, r)]["bm"]["width_mm"] for m in ms if (m, r) in runs]
            widths_avg = [runs[(m, r)]["bma"]["width_mm"] for m in ms if (m, r) in runs]
            spreads[(name, r)] = (row, widths, widths_avg)
    plot(runs)
    write_md(runs, spreads)


def plot(runs):
    cols = ["C0", "C1", "C2", "C3", "C4", "C5"]
    fig, axs = plt.subplots(1, len(REGS), figsize=(5.5 * len(REGS), 4.2), sharey=True, squeeze=False)
    axs = axs[0]
    for ax, r in zip(axs, REGS):
        for m, col in zip(MESHES, cols):
            if (m, r) in runs:
                v = runs[(m, r)]
                ax.plot(100 * v["c"]["axial_strain"], v["qs"] / 1e3, color=col, label=f"{m} (h = {1e3 * h_of(m):.2g} mm)")
        ax.set_title(r + (f" (R = {1e3 * R:g} mm, l = {1e3 * ELL:g} mm, m = {FRACTION:g})" if r == "nonlocal" else ""))
        ax.set_xlabel("axial strain (%)")
        ax.legend(fontsize=8)
    axs[0].set_ylabel("q (kPa), 5-row moving mean")
    fig.suptitle(f"Example (d)'s scene with {LABEL}")
    fig.tight_layout()
    fig.text(0.01, 0.005, PRODUCER + "  (commit " + commit() + ")", fontsize=6)
    fig.savefig(os.path.join(RES, f"fem_dem_biaxial_dm{TAG}.png"), dpi=120)
    fig, axs = plt.subplots(len(REGS), len(MESHES), figsize=(2.2 * len(MESHES) + 1, 4.5 * len(REGS)), squeeze=False)
    for i, r in enumerate(REGS):
        for j, m in enumerate(MESHES):
            ax = axs[i, j]
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            if (m, r) not in runs:
                ax.set_title(f"{m} {r}: not run", fontsize=8)
                continue
            v = runs[(m, r)]
            nx, ny = dims(m)
            im = ax.pcolormesh(np.linspace(0, 1e3 * W, nx + 1), np.linspace(0, 1e3 * H, ny + 1), 100 * v["dg"],
                               cmap="viridis", shading="flat")
            plt.colorbar(im, ax=ax, fraction=0.1, pad=0.02)
            bm = v["bm"]
            ax.set_title(f"{m} {r}\nshear strain (%), {100 * v['peak_snap']:.1f} to {100 * v['last']:.1f} %\nband {bm['width_mm']:.1f} mm"
                         f" at {bm['theta_deg']:.0f} deg", fontsize=7)
    fig.tight_layout()
    fig.text(0.01, 0.003, PRODUCER + "  (commit " + commit() + ")", fontsize=6)
    fig.savefig(os.path.join(RES, f"fem_dem_biaxial_dm{TAG}_contours.png"), dpi=110)


@functools.lru_cache(maxsize=None)
def commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    except OSError:
        return "?"


def write_md(runs, spreads):
    L = [f"# Example (d)'s scene with {LABEL} (issue 11){' ' + TAG if TAG else ''}", "",
         f"**Made by** `{PRODUCER}` (commit {commit()});"
         f" runs in `{os.path.relpath(OUT, ROOT)}`; table `results/fem_dem_biaxial_dm{TAG}.csv`, curves"
         f" `results/fem_dem_biaxial_dm{TAG}_curves.csv`, plots `results/fem_dem_biaxial_dm{TAG}.png` and"
         f" `_contours.png`. Measures: see the script's docstring.", "",
         "| mesh | reg | h (mm) | R/h | peak q (kPa) at (%) | q at 6 / 8 / 10 % (kPa) | largest shear incr (%) | max/mean | elements > 2x mean |"
         " band theta (deg) | band width (mm) | (elements) | averaged strain's band width (mm) | wall (s) |", "|" + "---|" * 14]
    for (m, r), v in runs.items():
        c, bm = v["c"], v["bm"]
        qat = [np.interp(e, c["axial_strain"], v["qs"]) / 1e3 if c["axial_strain"][-1] >= e - 1e-9 else np.nan
               for e in (0.06, 0.08, 0.10)]
        stop = " (stopped at %.1f %%)" % (100 * c["axial_strain"][-1]) if v["s"]["stopped_early"] else ""
        L.append(f"| {m} | {r} | {1e3 * h_of(m):.2f} | {R / h_of(m):.2f} | {v['qs'][v['ip']] / 1e3:.0f} at"
                 f" {100 * c['axial_strain'][v['ip']]:.2f}{stop} | " + " / ".join("-" if np.isnan(x) else f"{x:.0f}" for x in qat) +
                 f" | {100 * v['dg'].max():.0f} | {v['dg'].max() / v['dg'].mean():.2f} | {int((v['dg'] > 2 * v['dg'].mean()).sum())} |"
                 f" {bm['theta_deg']:.0f} | {bm['width_mm']:.1f} | {bm['width_elements']:.1f} | {v['bma']['width_mm']:.1f} |"
                 f" {v['wall']:.0f} |")
    L += ["", "Mean q (kPa) in the axial strain windows 1-3.5 / 3.5-6 / 6-8 / 8-10 % (the windows of results/fem_dem_biaxial.md):",
          "", "| mesh | reg | q windows (kPa) |", "|---|---|---|"]
    for (m, r), v in runs.items():
        e, q = v["c"]["axial_strain"], v["q"]
        wins = []
        for a, b in ((0.01, 0.035), (0.035, 0.06), (0.06, 0.08), (0.08, 0.10)):
            sel = (e >= a) & (e <= b + 1e-9)
            wins.append(f"{q[sel].mean() / 1e3:.0f}" if sel.any() and e[-1] >= b - 1e-9 else "-")
        L.append(f"| {m} | {r} | " + " / ".join(wins) + " |")
    L += ["", "Post-peak spread of q, (max - min) / mean, in %, and the band widths (mm):", "",
          "| meshes | reg | " + " | ".join(f"{100 * e:g} %" for e in POST) + " | band widths (mm) | averaged strain's (mm) |",
          "|" + "---|" * (4 + len(POST))]
    for (name, r), (row, widths, widths_avg) in spreads.items():
        L.append(f"| {name} | {r} | " + " | ".join(f"{100 * x:.1f}" for x in row) + " | " +
                 " / ".join(f"{x:.1f}" for x in widths) + " | " + " / ".join(f"{x:.1f}" for x in widths_avg) + " |")
    L += ["", f"Smallest eigenvalue of the nonlocal weights on each mesh (exact, on the element centres; the runs print an"
          f" upper bound): the kernel of these runs (l = {1e3 * ELL:g} mm cut at {1e3 * R:g} mm) and the same Gaussian cut at"
          f" 2 l (prm/fem_dem_biaxial.prm's R = {2e3 * ELL:g} mm).", "",
          "| mesh | this kernel | cut at 2 l | bound printed by the nonlocal run (of 1 - m + m lambda) |", "|---|---|---|---|"]
    for m in MESHES:
        nx, ny = dims(m)
        b = runs[(m, "nonlocal")]["s"].get("nonlocal_weights_smallest_eigenvalue_bound", np.nan) if (m, "nonlocal") in runs else np.nan
        L.append(f"| {m} | {smallest_eigenvalue(nx, ny, R, ELL):.4f} | {smallest_eigenvalue(nx, ny, 2 * ELL, ELL):.4f} | {b:.4f} |")
    with open(os.path.join(RES, f"fem_dem_biaxial_dm{TAG}.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print("\n".join(L))


if __name__ == "__main__":
    if "--analyse" not in sys.argv:
        run_all()
    analyse()
