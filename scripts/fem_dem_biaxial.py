#!/usr/bin/python3
"""FEM x DEM example (d): plane-strain biaxial compression, local against nonlocal, three meshes
(seed §2.3.5, Figs. 2.15-2.19). Runs prm/fem_dem_biaxial.prm six times (meshes coarse / medium /
fine x local / nonlocal), one run at a time under `nice -n 10`, then writes
results/fem_dem_biaxial.{md,csv,png}, results/fem_dem_biaxial_curves.csv and
results/fem_dem_biaxial_contours.png.

Usage (from the repository root, after `cmake --build build --target fracas-femdem`):
  /usr/bin/python3 scripts/fem_dem_biaxial.py            # run what is missing, then analyse
  /usr/bin/python3 scripts/fem_dem_biaxial.py --analyse  # only analyse the runs in out-fem-dem/biaxial
  --fine-final-strain 0.025: the fine runs only to 2.5 % (same rate and step, stopped earlier)
  extra driver arguments after --, e.g. -- --set "Scene/Fem dem biaxial/Final axial strain=0.03"

Measures (defined here, used in the .md):
- q = (q_top + q_bottom) / 2, the deviatoric stress sigma_axial - p0 from the mean of the top driver's
  and the bottom support's force over the initial area W T (their difference is the inertia).
- post-peak spread at a fixed axial strain past the peak: (max - min) / mean of q over the three
  meshes, for local and for nonlocal; reported at each strain of POST_STRAINS past the latest peak
  plus 0.5 % and as their mean.
- band: the increment of the compressive vertical strain -d eps_yy per element from the snapshot
  at the peak to the last one; the band is the set of elements where it exceeds twice its mean over
  the specimen; its width = its area / its length, the length from the second moments of the band's
  element centres (a uniform strip of length L has variance L^2 / 12 along it): L = sqrt(12 lambda_max).
"""
import csv
import functools
import json
import math
import os
import subprocess
import sys
import textwrap
import time

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FD = os.path.join(ROOT, os.environ.get("BUILD", "build"), "source/femdem/fracas-femdem")
PRM = os.path.join(ROOT, "prm/fem_dem_biaxial.prm")
OUT = os.path.join(ROOT, os.environ.get("OUT", "out-fem-dem/biaxial"))
RES = os.path.join(ROOT, os.environ.get("RES", "results"))
MESHES = [("coarse", 8, 21), ("medium", 10, 26), ("fine", 12, 32)]
if os.environ.get("MESHES"):  # only these (scripts/fem_dem_biaxial_long.sh)
    MESHES = [m for m in MESHES if m[0] in os.environ["MESHES"].split()]
REGS = ["local", "nonlocal"]
POST_STRAINS = [0.01, 0.015, 0.02, 0.025, 0.03, 0.035]
# TAG (e.g. "_long") suffixes every file this script writes in RES; FINAL (e.g. 0.10) is the final axial
# strain of runs made past the prm's 3.5 % (scripts/fem_dem_biaxial_long.sh): the post-peak strains are
# then 1 %, 1.5 %, ..., 3.5 % and every 1 % from 4 % to FINAL, and the table gives the mean past 3.5 % too.
TAG = os.environ.get("TAG", "")
if os.environ.get("FINAL"):
    POST_STRAINS = POST_STRAINS + [e / 100 for e in range(4, int(round(100 * float(os.environ["FINAL"]))) + 1)]
PRODUCER = os.environ.get("PRODUCER", "/usr/bin/python3 scripts/fem_dem_biaxial.py")
W, H, T = 0.04, 0.105, 0.005  # width, height, thickness (m), as in the prm
PRM_FINAL_STRAIN, PRM_LOADING_TIME = 0.035, 0.3  # as in the prm (one rate, Ramp time = 0)
R, ELL = 6.75e-3, 3.375e-3  # as in the prm: Nonlocal radius, Gaussian length


def run_dir(mesh, reg):
    return os.path.join(OUT, f"{mesh}_{reg}")


def run_all(extra, fine_strain=None):
    """fine_strain: run the fine mesh only to this axial strain, at the prm's rate and time step (the
    same trajectory, stopped earlier; used when the machine is too loaded for the full runs)."""
    for mesh, _, _ in MESHES:
        for reg in REGS:
            d = run_dir(mesh, reg)
            if os.path.exists(os.path.join(d, "summary.json")):
                print(f"{mesh} {reg}: done before, kept", flush=True)
                continue
            os.makedirs(d, exist_ok=True)
            S = "Scene/Fem dem biaxial"
            cmd = ["nice", "-n", "10", FD, PRM, "--output-dir", d, "--set", f"{S}/Mesh={mesh}",
                   "--set", f"{S}/Regularization={reg}",
                   "--set", "Material model/Model name=" + ("nonlocal strain increment" if reg == "nonlocal" else "rve-driven")]
            if mesh == "fine" and fine_strain:
                cmd += ["--set", f"{S}/Final axial strain={fine_strain:g}",
                        "--set", f"{S}/Loading time={PRM_LOADING_TIME * fine_strain / PRM_FINAL_STRAIN:.6g}"]
            cmd += extra
            t0 = time.time()
            with open(os.path.join(d, "log"), "w") as log:
                rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT,
                                     env=dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive"))
            with open(os.path.join(d, "time"), "w") as f:
                f.write(f"{time.time() - t0:.1f}\n")
            print(f"{mesh} {reg}: exit {rc}, {time.time() - t0:.0f} s", flush=True)


def read_csv(path):
    with open(path) as f:
        r = csv.DictReader(f)
        rows = list(r)
    return {k: np.array([float(x[k]) if x[k] != "" else np.nan for x in rows]) for k in rows[0].keys()}


def smooth(y, n=5):
    if len(y) < n:
        return y
    k = np.ones(n) / n
    p = np.pad(y, (n // 2, n // 2), mode="edge")
    return np.convolve(p, k, mode="valid")


def row_means(el, target=None):
    """The element snapshot nearest to axial strain `target` (None: the last one): its strain and the mean -eps_yy of each element
    row, bottom first (used by the past-3.5 % table and by scripts/fem_dem_biaxial_rate.py)."""
    steps = np.unique(el["step"])
    strain_of = {st: el["axial_strain"][el["step"] == st][0] for st in steps}
    st = steps[-1] if target is None else min(steps, key=lambda x: abs(strain_of[x] - target))
    sel = el["step"] == st
    rows = el["row"][sel]
    v = -el["eps_yy"][sel]
    return strain_of[st], np.array([v[rows == j].mean() for j in range(1, int(rows.max()) + 1)])


WINDOWS = [(0.01, 0.035), (0.035, 0.06), (0.06, 0.08), (0.08, 0.10)]  # of axial strain, for runs past 3.5 %


def window_stats(c, q, wins=WINDOWS):
    """Mean and standard deviation of q in each window of axial strain (None where the run has no sample)."""
    e = c["axial_strain"]
    out = []
    for a, b in wins:
        sel = (e >= a) & (e <= b)
        out.append((q[sel].mean(), q[sel].std()) if sel.any() else None)
    return out


@functools.lru_cache(maxsize=None)  # read once, for the plot and the table
def dem_references():
    """Pure-DEM plane-strain biaxial tests of 200-grain cells (scripts/dem_cell_size_softening.sh) in the directories
    of DEM_REF (space-separated): {(directory, seed): (axial strain, q = -sigma_yy - p0, porosity, strain increment)}.
    Seed 3 is the cell of the prm (same generator and parameters: its porosity matches the FEM x DEM cell's).
    A directory with several seeds also gets (directory, "mean"): q averaged over its seeds at the same strains (the
    homogeneous response of a specimen whose points start from those packings, e.g. Packing variants)."""
    refs = {}
    for base in os.environ.get("DEM_REF", "").split():
        mine = []
        for d in sorted(os.listdir(os.path.join(ROOT, base)), key=lambda d: (len(d), d)):
            f = os.path.join(ROOT, base, d, "biaxial", "dem_biaxial.csv")
            if not (d.startswith("n200_s") and os.path.exists(f)):
                continue
            inc = [ln.split("=")[1].strip() for ln in open(os.path.join(ROOT, base, d, "biaxial.prm"))
                   if ln.strip().startswith("set Strain increment")][0]
            c = read_csv(f)
            refs[(base, int(d[len("n200_s"):]))] = (-c["F_yy"], -c["sigma_yy"] - 416e3, c["porosity"][0], inc)
            mine.append(refs[(base, int(d[len("n200_s"):]))])
        if len(mine) > 1:
            e = mine[0][0][mine[0][0] <= min(r[0][-1] for r in mine)]
            refs[(base, "mean")] = (e, np.mean([np.interp(e, r[0], r[1]) for r in mine], axis=0),
                                    np.mean([r[2] for r in mine]), mine[0][3])
    return refs


def _splitmix(z):
    z = (z + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    return z ^ (z >> 31)


def point_variants(run, el):
    """The packing variant of each element row of el (DemRVE::variant_of): elements.csv's column where the build wrote
    it, else the same hash of the point's position (the element centre, z = T / 2) recomputed here. Returns (n, the
    random seed of variant 0, variants), n, the seed and the map seed read from the run's parameters.prm (the first
    DEM RVE's 'Packing variants', 'Random seed' and 'Variant map seed')."""
    found = {}
    for ln in open(os.path.join(run, "parameters.prm")):
        k = ln.split("=")[0].strip()
        if k in ("set Packing variants", "set Random seed", "set Variant map seed") and k not in found:
            found[k] = int(ln.split("=")[1])
    # runs made before Packing variants existed have neither entry: one packing
    n, base, seed = found.get("set Packing variants", 1), found.get("set Random seed", 0), found.get("set Variant map seed", 0)
    if "variant" in el:
        return n, base, el["variant"].astype(int)
    if n == 1:
        return n, base, np.zeros(len(el["step"]), int)
    out = []
    for x, y in zip(el["x_center"], el["y_center"]):
        h = _splitmix(seed)
        for c in (x, y, 0.5 * T):
            h = _splitmix(h ^ (int(round(c * 1e9)) & 0xFFFFFFFFFFFFFFFF))
        out.append(h % n)
    return n, base, np.array(out)


def variant_table(runs):
    """For runs with Packing variants > 1: per variant, its points and their mean -eps_yy and max |gamma_xy| at the end,
    beside the pure-DEM window means of q at 1-3.5 % and 8-10 % of its seed (DEM_REF), to see whether the weak packings
    take the strain."""
    L = []
    refs = dem_references()
    for (m, reg), r in sorted(runs.items()):
        el = r["el"]
        n, base, var = point_variants(run_dir(m, reg), el)
        if n == 1:
            continue
        if not L:
            L += ["", "## Packing variants: the strain each variant's points take\n",
                  "Points by the packing variant they started from (seed = Random seed + variant). At the last element "
                  "snapshot: mean -eps_yy of the variant's points against the specimen mean, and their largest |gamma_xy|. "
                  "Pure DEM: that seed's window means of q at 1-3.5 % and 8-10 % (`DEM_REF`), where it was run.\n",
                  "| run | variant (seed) | points | -eps_yy / specimen mean at the end | max abs gamma_xy at the end | "
                  "pure DEM q 1-3.5 % / 8-10 % (kPa) |", "|---|---|---|---|---|---|"]
        last = el["step"] == el["step"].max()
        e = -el["eps_yy"][last]
        g = np.abs(el["gamma_xy"][last])
        v = var[last]
        for k in range(n):
            sel = v == k
            seed = base + k
            ref = [w for (_, s), w in refs.items() if s == seed]
            dem = "-"
            if ref:
                w = window_stats({"axial_strain": ref[0][0]}, ref[0][1])
                dem = " / ".join(f"{x[0] / 1e3:.0f}" if x else "-" for x in (w[0], w[3]))
            L.append(f"| {m} {reg} | {k} ({seed}) | {sel.sum()} | " +
                     (f"{e[sel].mean() / e.mean():.3f} | {100 * g[sel].max():.2f} % | " if sel.any() else "- | - | ") + dem + " |")
    return L


def band(el, peak_strain):
    """Band of the increment of -eps_yy from the snapshot at the peak to the last one."""
    steps = np.unique(el["step"])
    strain_of = {s: el["axial_strain"][el["step"] == s][0] for s in steps}
    s_peak = min(steps, key=lambda s: abs(strain_of[s] - peak_strain))
    s_last = steps[-1]
    a = el["step"] == s_peak
    b = el["step"] == s_last
    order_a = np.lexsort((el["column"][a], el["row"][a]))
    order_b = np.lexsort((el["column"][b], el["row"][b]))
    x = el["x_center"][b][order_b]
    y = el["y_center"][b][order_b]
    d = -(el["eps_yy"][b][order_b] - el["eps_yy"][a][order_a])
    nx = int(el["column"].max())
    ny = int(el["row"].max())
    area_el = (W / nx) * (H / ny)
    mean = d.mean()
    out = dict(peak_snapshot_strain=strain_of[s_peak], last_strain=strain_of[s_last], mean_increment=mean,
               max_over_mean=d.max() / mean if mean > 0 else np.nan)

    def zone_width(zone, tag):
        out[f"{tag}zone_elements"] = int(zone.sum())
        if zone.sum() >= 3:
            P = np.c_[x[zone], y[zone]]
            C = np.cov(P.T, bias=True)
            lam, vec = np.linalg.eigh(C)
            L = math.sqrt(12 * lam[-1])
            A = zone.sum() * area_el
            ang = math.degrees(math.atan2(vec[1, -1], vec[0, -1])) % 180
            out.update({f"{tag}width_mm": 1e3 * A / L, f"{tag}length_mm": 1e3 * L, f"{tag}angle_deg": ang})
        else:
            out.update({f"{tag}width_mm": np.nan, f"{tag}length_mm": np.nan, f"{tag}angle_deg": np.nan})

    zone_width(d > 2 * mean, "")  # the band: above twice the mean
    zone_width(d > 0.5 * (mean + d.max()), "half_")  # a diffuse zone: above half-way from the mean to the max
    return out, (x, y, d, nx, ny, strain_of[s_last])


def kernel_spectrum():
    """Smallest eigenvalue and self weight of the normalized Gaussian weights on the three meshes."""
    rows = []
    for mesh, nx, ny in MESHES:
        hx, hy = W / nx, H / ny
        X, Y = np.meshgrid((np.arange(nx) + 0.5) * hx, (np.arange(ny) + 0.5) * hy)
        P = np.c_[X.ravel(), Y.ravel()]
        r = np.linalg.norm(P[:, None] - P[None], axis=2)
        for name, ell in [("R/3 (default)", R / 3), ("R/2 (this study)", ELL)]:
            w = np.where(r < R, np.exp(-(r / ell) ** 2), 0.0)
            dsum = w.sum(1)
            S = w / np.sqrt(dsum[:, None] * dsum[None])
            cb = np.array([(-1.0) ** (i + j) for j in range(ny) for i in range(nx)])
            seen = np.abs((w / dsum[:, None]) @ cb).mean()  # a checkerboard increment as the cells see it
            rows.append((mesh, name, np.linalg.eigvalsh(S).min(), np.median(np.diag(w) / dsum), seen))
    return rows


def foot(fig):
    """The command and the commit at the foot of a figure (after its tight_layout), wrapped to its width."""
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    lines = textwrap.wrap(f"{PRODUCER}   (commit {commit})", width=int(20 * fig.get_figwidth()))
    fig.subplots_adjust(bottom=fig.subplotpars.bottom + 0.025 * len(lines))
    fig.text(0.5, 0.004, "\n".join(lines), ha="center", va="bottom", fontsize=6, color="0.3")


def analyse():
    os.makedirs(RES, exist_ok=True)
    runs = {}
    for mesh, nx, ny in MESHES:
        for reg in REGS:
            d = run_dir(mesh, reg)
            if not os.path.exists(os.path.join(d, "summary.json")):
                continue
            s = json.load(open(os.path.join(d, "summary.json")))
            c = read_csv(os.path.join(d, "biaxial.csv"))
            el = read_csv(os.path.join(d, "elements.csv"))
            q = 0.5 * (c["q_top"] + c["q_bottom"])
            qs = smooth(q)
            ip = int(np.argmax(qs))
            wall = float(open(os.path.join(d, "time")).read()) if os.path.exists(os.path.join(d, "time")) else s["timers"]["wall_s"]
            b, field = band(el, c["axial_strain"][ip])
            runs[(mesh, reg)] = dict(nx=nx, ny=ny, s=s, c=c, el=el, q=q, qs=qs, peak_q=qs[ip], peak_strain=c["axial_strain"][ip],
                                     band=b, field=field, wall=wall)
    if not runs:
        print("no runs found in", OUT)
        return
    # post-peak spreads
    latest_peak = max(r["peak_strain"] for r in runs.values())
    strains = [e for e in POST_STRAINS if e >= latest_peak + 0.005]
    spreads = {}
    for reg in REGS:
        have = [m for m, _, _ in MESHES if (m, reg) in runs]
        rows = []
        for e in strains:
            vals = []
            for m in have:
                r = runs[(m, reg)]
                if r["c"]["axial_strain"][-1] >= e - 1e-9:
                    vals.append(np.interp(e, r["c"]["axial_strain"], r["qs"]))
            if len(vals) == 3:
                rows.append((e, vals, (max(vals) - min(vals)) / np.mean(vals)))
        spreads[reg] = rows
    # CSV of the runs
    with open(os.path.join(RES, f"fem_dem_biaxial{TAG}.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["mesh", "regularization", "elements_x", "elements_y", "points", "time_step", "steps", "peak_q",
                    "peak_axial_strain", "final_axial_strain"] + [f"q_at_{e:g}" for e in POST_STRAINS] +
                   ["band_width_mm", "band_length_mm", "band_angle_deg", "band_elements", "band_max_over_mean",
                    "zone_half_width_mm", "zone_half_angle_deg", "zone_half_elements", "nonlocal_self_weight_mean", "dem_steps", "dem_relaxations_not_converged", "wall_s",
                    "max_top_bottom_mismatch_after_ramp", "stopped_early"])
        for (m, reg), r in runs.items():
            mt = r["s"]["metrics"]
            qat = [np.interp(e, r["c"]["axial_strain"], r["qs"]) if r["c"]["axial_strain"][-1] >= e - 1e-9 else np.nan
                   for e in POST_STRAINS]
            b = r["band"]
            w.writerow([m, reg, r["nx"], r["ny"], r["nx"] * r["ny"], mt["time_step"], mt["steps"], f"{r['peak_q']:.6g}",
                        f"{r['peak_strain']:.6g}", f"{r['c']['axial_strain'][-1]:.6g}"] + [f"{v:.6g}" for v in qat] +
                       [f"{b['width_mm']:.4g}", f"{b['length_mm']:.4g}", f"{b['angle_deg']:.4g}", b["zone_elements"],
                        f"{b['max_over_mean']:.4g}", f"{b['half_width_mm']:.4g}", f"{b['half_angle_deg']:.4g}",
                        b["half_zone_elements"], f"{mt.get('nonlocal_self_weight_mean', 1.0):.4g}", mt["dem_steps"],
                        mt["dem_relaxations_not_converged"], f"{r['wall']:.1f}",
                        f"{mt['max_top_bottom_mismatch_after_ramp']:.4g}", mt["stopped_early"]])
    with open(os.path.join(RES, f"fem_dem_biaxial{TAG}_curves.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["mesh", "regularization", "axial_strain", "q_top", "q_bottom", "q", "q_smoothed", "volumetric_strain"])
        for (m, reg), r in runs.items():
            c = r["c"]
            for k in range(len(c["step"])):
                w.writerow([m, reg, f"{c['axial_strain'][k]:.6g}", f"{c['q_top'][k]:.6g}", f"{c['q_bottom'][k]:.6g}",
                            f"{r['q'][k]:.6g}", f"{r['qs'][k]:.6g}", f"{c['volumetric_strain'][k]:.6g}"])
    # stress-strain plot
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, reg in zip(axs, REGS):
        for (m, nx, ny), col in zip(MESHES, ["C0", "C1", "C2"]):
            if (m, reg) not in runs:
                continue
            r = runs[(m, reg)]
            ax.plot(100 * r["c"]["axial_strain"], r["q"] / 1e3, color=col, alpha=0.25, lw=0.8)
            ax.plot(100 * r["c"]["axial_strain"], r["qs"] / 1e3, color=col, label=f"{m} {nx}x{ny}")
        shown = [(key, v) for key, v in dem_references().items() if key[1] in (3, "mean")]
        for k, ((_, seed), (e, q, _, inc)) in enumerate(shown):
            n = 2 * int(round(0.001 / (e[1] - e[0]))) + 1  # a centred moving mean over about 0.2 % of strain
            ax.plot(100 * e, smooth(q, n) / 1e3, color=["k", "0.5"][k % 2], ls="--", lw=0.9,
                    label=f"pure DEM, {'the prm cell' if seed == 3 else 'mean of the seeds'}, increment {inc}")
        for e in strains:
            ax.axvline(100 * e, color="0.85", lw=0.6, zorder=0)
        ax.set_title(f"{reg}" + (f" (R = {1e3 * R:g} mm, l = {1e3 * ELL:g} mm)" if reg == "nonlocal" else ""))
        ax.set_xlabel("axial strain (%)")
        ax.legend()
    axs[0].set_ylabel("q = sigma_axial - p0 (kPa)")
    fig.suptitle("FEM x DEM plane-strain biaxial, p0 = 416 kPa (faint: raw, bold: 5-row moving mean)")
    fig.tight_layout()
    foot(fig)
    fig.savefig(os.path.join(RES, f"fem_dem_biaxial{TAG}.png"), dpi=120)
    # contours: total compressive vertical strain at the last snapshot, and its increment since the peak
    fig, axs = plt.subplots(2, 2 * len(MESHES), figsize=(14 * len(MESHES) / 3 + 1, 7.5), squeeze=False)
    for i, reg in enumerate(REGS):
        for j, (m, nx, ny) in enumerate(MESHES):
            for k, what in enumerate(["total", "since peak"]):
                ax = axs[i, 2 * j + k]
                ax.set_aspect("equal")
                ax.set_xticks([])
                ax.set_yticks([])
                if (m, reg) not in runs:
                    ax.set_title(f"{m} {reg}: not run", fontsize=8)
                    continue
                r = runs[(m, reg)]
                el = r["el"]
                last = el["step"] == el["step"].max()
                x, y, d, nx_, ny_, e_last = r["field"]
                if what == "total":
                    o = np.lexsort((el["column"][last], el["row"][last]))
                    v = -el["eps_yy"][last][o]
                else:
                    v = d
                im = ax.pcolormesh(np.linspace(0, 1e3 * W, nx_ + 1), np.linspace(0, 1e3 * H, ny_ + 1),
                                   100 * v.reshape(ny_, nx_), cmap="viridis", shading="flat")
                plt.colorbar(im, ax=ax, fraction=0.08, pad=0.02)
                ttl = f"{m} {reg}\n-eps_yy (%) " + ("at " + f"{100 * e_last:.1f} %" if what == "total" else "since peak")
                if what != "total" and not np.isnan(r["band"]["width_mm"]):
                    ttl += f"\nband {r['band']['width_mm']:.1f} mm"
                ax.set_title(ttl, fontsize=8)
    fig.tight_layout()
    foot(fig)
    fig.savefig(os.path.join(RES, f"fem_dem_biaxial{TAG}_contours.png"), dpi=110)
    write_md(runs, spreads, strains)


def write_md(runs, spreads, strains):
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    L = []
    names = [m for m, _, _ in MESHES]
    meshes_title = "three meshes" if len(names) == 3 else (" and ".join(names) + (" meshes" if len(names) > 1 else " mesh only"))
    L.append(f"# FEM x DEM example (d): plane-strain biaxial compression, local against nonlocal, {meshes_title}\n")
    out_rel = os.path.relpath(OUT, ROOT)
    L.append(f"Seed §2.3.5 (Figs. 2.15-2.19). Produced by `{PRODUCER}` at commit "
             f"`{commit}` (the runs of `prm/fem_dem_biaxial.prm`, outputs in `{out_rel}/`); "
             f"numbers: `results/fem_dem_biaxial{TAG}.csv`, curves: `results/fem_dem_biaxial{TAG}_curves.csv`, plots: "
             f"`results/fem_dem_biaxial{TAG}.png` (q against axial strain), `results/fem_dem_biaxial{TAG}_contours.png` "
             "(compressive vertical strain per element).\n")
    L.append("PLACEHOLDER_SESSIONS")
    any_run = next(iter(runs.values()))
    mt = any_run["s"]["metrics"]
    L.append("## Set-up\n")
    L.append(f"- 40 mm x 105 mm x 5 mm, one one-point hex through the thickness (plane strain: u_z = 0, the two z faces tied), "
             f"scene `fem dem biaxial`; every point a DEM cell of **{mt.get('grains', '?')} grains** (0.8-1.0 mm, generated "
             "at 416 kPa; the cell is 4.1 mm across, which bounds its compression at about 20 % before it is thinner than three "
             "contact cut-offs).")
    L.append("- Top: u_y prescribed (displacement control) at one velocity from the start, every node starting with the "
             "homogeneous solution's vertical velocity -v y / H (`Ramp time = 0`: no wave runs down from the top), u_x free. "
             "Sides: the constant confining pressure p0 = 416 kPa as nodal forces over the reference tributary lengths. **Bottom (asymmetric, ours; the seed shows it "
             "only in a figure): u_y = 0 everywhere, u_x = 0 on the left half (rough), free on the right half (smooth).** "
             "A bottom with only one corner pinned would let the homogeneous field meet every condition, and identical cells "
             "would never localize.")
    L.append(f"- Meshes: " + ", ".join(f"{m} {nx} x {ny} ({1e3 * W / nx:.2f} x {1e3 * H / ny:.2f} mm, {nx * ny} points)"
                                        for m, nx, ny in MESHES) + ". All element sizes are below R = 6.75 mm: the "
             "`nonlocal strain increment` refuses an R with no neighbour within it, so the 10 mm elements of a 4 x 10 mesh "
             "cannot be run nonlocal with the seed's 2R = 13.5 mm.")
    damping = (f"Mass damping c = {mt['mass_damping']:g} 1/s referred to {mt.get('damping_reference', 'rest')}"
               + (f" (damping ratio {mt['coarse_damping_ratio']:.4f} at the highest coarse mode)" if "coarse_damping_ratio" in mt else "")
               if mt.get("mass_damping", 0) > 0 else "no coarse damping")
    L.append(f"- Coarse mass scaling x{mt['mass_scaling']:g}, time step 0.9 x the critical step of each mesh, {damping}; "
             f"loading time {mt['loading_time']:g} s = {mt['loading_time_in_axial_periods']:.1f} axial periods of the column "
             f"(4 H / c_p with the probed P-wave modulus), to {100 * mt['final_axial_strain']:.1f} % axial strain.")
    L.append("- **Nonlocal:** the decorator `nonlocal strain increment` (seed eq. 2.58) around `rve-driven`, R = 6.75 mm "
             "(2R = 13.5 mm), **Gaussian kernel with l = R/2 = 3.375 mm** (`Gaussian length`, new) instead of the default "
             "l = R/3. With l = R/3 the average is nearly the identity on meshes this machine affords (median self weight "
             "below; a neighbour 5 mm away gets exp(-(5/2.25)^2) = 0.007 of the self weight), so the local and nonlocal runs "
             "would be the same run. The bell kernel is refused by its own growth on the explicit path (README, wave bar).\n")
    L.append("Weights of the nonlocal average on the three meshes (normalized weight matrix, from this script):\n")
    L.append("| mesh | kernel | smallest eigenvalue | median self weight | a checkerboard increment as the cells see it |\n"
             "|---|---|---|---|---|")
    for m, name, ev, sw, cbs in kernel_spectrum():
        L.append(f"| {m} | Gaussian l = {name} | {ev:+.3f} | {sw:.3f} | {cbs:.3f} |")
    L.append("")
    L.append("## Runs\n")
    L.append("| mesh | regularization | points | dt (ms) | steps | peak q (kPa) | at strain (%) | final strain (%) | "
             "band width (mm) | band elements | band max/mean | DEM steps | wall (s) | top-bottom mismatch | stopped early |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (m, reg), r in runs.items():
        mt = r["s"]["metrics"]
        b = r["band"]
        L.append(f"| {m} | {reg} | {r['nx'] * r['ny']} | {1e3 * mt['time_step']:.3f} | {mt['steps']} | {r['peak_q'] / 1e3:.0f} | "
                 f"{100 * r['peak_strain']:.2f} | {100 * r['c']['axial_strain'][-1]:.2f} | {b['width_mm']:.1f} | "
                 f"{b['zone_elements']} | {b['max_over_mean']:.2f} | {mt['dem_steps']:.3g} | {r['wall']:.0f} | "
                 f"{mt['max_top_bottom_mismatch_after_ramp']:.3f} | {mt['stopped_early']} |")
    L.append("")
    L.append("## Post-peak spread across the three meshes\n")
    if len(MESHES) < 3:
        L.append("Not computed: only " + ", ".join(m for m, _, _ in MESHES) + " run here.\n")
    else:
        L.append("(max - min) / mean of q (5-row moving mean of (q_top + q_bottom) / 2) at fixed axial strains past the latest "
                 "peak + 0.5 %:\n")
        L.append("| axial strain (%) | local: q coarse / medium / fine (kPa) | local spread | nonlocal: q (kPa) | nonlocal spread |")
        L.append("|---|---|---|---|---|")
        loc = {e: (v, s) for e, v, s in spreads.get("local", [])}
        nlo = {e: (v, s) for e, v, s in spreads.get("nonlocal", [])}
        for e in strains:
            a = loc.get(e)
            b = nlo.get(e)
            fa = (" / ".join(f"{x / 1e3:.0f}" for x in a[0]), f"{100 * a[1]:.1f} %") if a else ("-", "-")
            fb = (" / ".join(f"{x / 1e3:.0f}" for x in b[0]), f"{100 * b[1]:.1f} %") if b else ("-", "-")
            L.append(f"| {100 * e:.1f} | {fa[0]} | {fa[1]} | {fb[0]} | {fb[1]} |")
        ml = np.mean([s for _, _, s in spreads.get("local", [])]) if spreads.get("local") else np.nan
        mn = np.mean([s for _, _, s in spreads.get("nonlocal", [])]) if spreads.get("nonlocal") else np.nan
        L.append(f"| **mean** | | **{100 * ml:.1f} %** | | **{100 * mn:.1f} %** |")
        late_l = [s for e, _, s in spreads.get("local", []) if e > 0.035 + 1e-9]
        late_n = [s for e, _, s in spreads.get("nonlocal", []) if e > 0.035 + 1e-9]
        if late_l or late_n:
            fl = f"{100 * np.mean(late_l):.1f} %" if late_l else "-"
            fn = f"{100 * np.mean(late_n):.1f} %" if late_n else "-"
            L.append(f"| **mean past 3.5 %** | | **{fl}** | | **{fn}** |")
        L.append("")
    L.append("## Band width per mesh\n")
    L.append("The band: elements whose increment of -eps_yy from the peak snapshot to the last exceeds twice its specimen "
             "mean; width = band area / band length, length = sqrt(12 x the largest second moment of the band's element "
             "centres). It cannot be less than about one element.\n")
    L.append("A second measure for a diffuse zone: the elements above half-way from the mean to the maximum "
             "increment, the same area / length; its angle is that of the zone's long axis from the x axis (0: horizontal).\n")
    L.append("| regularization | measure | " + " | ".join(f"{m} ({1e3 * W / nx:.1f} mm el.)" for m, nx, _ in MESHES) +
             " | spread |")
    L.append("|---|---|" + "---|" * len(MESHES) + "---|")
    for reg in REGS:
        for tag, label in [("", "> 2 x mean"), ("half_", "> (mean + max) / 2")]:
            ws = [runs[(m, reg)]["band"][tag + "width_mm"] if (m, reg) in runs else np.nan for m, _, _ in MESHES]
            ns = [runs[(m, reg)]["band"][tag + "zone_elements"] if (m, reg) in runs else 0 for m, _, _ in MESHES]
            an = [runs[(m, reg)]["band"][tag + "angle_deg"] if (m, reg) in runs else np.nan for m, _, _ in MESHES]
            good = [x for x in ws if not np.isnan(x)]
            sp = (max(good) - min(good)) / np.mean(good) if len(good) == 3 else np.nan
            L.append(f"| {reg} | {label} | " + " | ".join(f"{x:.1f} mm ({n} el., {a:.0f} deg)" for x, n, a in zip(ws, ns, an)) +
                     f" | {100 * sp:.0f} % |")
    if os.environ.get("FINAL"):
        L.append("")
        L.append("## Past 3.5 %: q by strain window and the strain over the height\n")
        L.append("q: mean and standard deviation of the raw q = (q_top + q_bottom) / 2 in each window of axial strain. "
                 "Thirds: the mean -eps_yy of the bottom, middle and top thirds of the element rows at the element "
                 "snapshot nearest to the strain; top / bottom: their ratio. max |gamma_xy|: of an element at that snapshot. "
                 "Row zigzag: the mean over the interior rows of |p_j - (p_j-1 + p_j+1) / 2| / mean p, p the row means of "
                 "-eps_yy: a row-by-row alternation, which a smooth field does not have.\n")
        wins = WINDOWS
        L.append("| mesh | regularization | " + " | ".join(f"q {100 * a:g}-{100 * b:g} % (kPa)" for a, b in wins) +
                 " | thirds at 4 % | at 7 % | at the end | top / bottom at the end | max abs gamma_xy at the end | "
                 "row zigzag at 4 % / 7 % / the end |")
        L.append("|---|---|" + "---|" * (len(wins) + 6))
        for (m, reg), r in runs.items():
            qw = [f"{x[0] / 1e3:.0f} ± {x[1] / 1e3:.0f}" if x else "-" for x in window_stats(r["c"], r["q"])]
            el = r["el"]
            thirds, zigzag = [], []
            for target in [0.04, 0.07, None]:
                _, prof = row_means(el, target)
                zigzag.append(np.mean(np.abs(prof[1:-1] - 0.5 * (prof[:-2] + prof[2:]))) / prof.mean())
                rows_ = np.arange(1, len(prof) + 1)
                thirds.append([prof[(rows_ > k * len(prof) / 3) & (rows_ <= (k + 1) * len(prof) / 3)].mean() for k in range(3)])
            last = el["step"] == el["step"].max()
            L.append(f"| {m} | {reg} | " + " | ".join(qw) + " | " +
                     " | ".join(" / ".join(f"{100 * x:.1f}" for x in th) for th in thirds) +
                     f" | {thirds[-1][2] / thirds[-1][0]:.2f} | {100 * np.abs(el['gamma_xy'][last]).max():.2f} % | "
                     + " / ".join(f"{z:.3f}" for z in zigzag) + " |")
        refs = dem_references()
        for (base, seed), (e, q, n0, inc) in refs.items():
            qw = [f"{x[0] / 1e3:.0f} ± {x[1] / 1e3:.0f}" if x else "-" for x in window_stats({"axial_strain": e}, q)]
            name = "mean of the seeds above" if seed == "mean" else f"seed {seed}{' (the prm cell)' if seed == 3 else ''}"
            L.append(f"| pure DEM, 200 grains, {name}, porosity {n0:.5f}, "
                     f"increment {inc} (`{base}`) | homogeneous | " + " | ".join(qw) + " | - | - | - | - | - | - |")
        if refs:
            L.append("")
            L.append("The pure-DEM rows: plane-strain biaxial tests of single 200-grain cells (`scripts/dem_cell_size_softening.sh`), "
                     "q = -sigma_yy - p0 with sigma_xx servo-held at p0, relaxed to I_uf 0.01 per increment of axial strain "
                     "(the FEM x DEM cells: 0.05, at most 300 steps). Seed 3 is the prm's cell (porosity "
                     f"{next(iter(runs.values()))['s']['metrics'].get('porosity', float('nan')):.5f} in the FEM x DEM runs): "
                     "the response of the specimen if it deformed homogeneously. The increment 8.57e-6 is the axial strain "
                     "of one coarse time step at this rate.")
        if len(MESHES) >= 2:
            L.append("")
            L.append("Spread of those window means across the meshes, (max - min) / mean:\n")
            L.append("| regularization | " + " | ".join(f"{100 * a:g}-{100 * b:g} %" for a, b in wins) +
                     " | mean past 3.5 % |")
            L.append("|---|" + "---|" * (len(wins) + 1))
            for reg in REGS:
                ws = [window_stats(runs[(m, reg)]["c"], runs[(m, reg)]["q"]) for m, _, _ in MESHES if (m, reg) in runs]
                sp = []
                for k in range(len(wins)):
                    v = [w[k][0] for w in ws if w[k]]
                    sp.append((max(v) - min(v)) / np.mean(v) if len(v) == len(MESHES) else np.nan)
                L.append(f"| {reg} | " + " | ".join(f"{100 * x:.1f} %" for x in sp) + f" | {100 * np.mean(sp[1:]):.1f} % |")
        # REPEAT (scripts/fem_dem_biaxial_long.sh): MESH:REG:DT entries, each run again in OUT/repeat_MESH_REG
        reps = [x.split(":")[:2] for x in os.environ.get("REPEAT", "").split()]
        if reps:
            L.append("")
            L.append("### The scatter of one run: a repeat with a perturbed time step\n")
            L.append("The same run again with the coarse time step set a little below the automatic 0.9 x critical "
                     "(`Scene/Fem dem biaxial/Time step`). The response of a DEM cell is chaotic, so this perturbation "
                     "gives another realization of the cells' slip events. |difference| / mean of the two window means; a "
                     "spread across meshes below it cannot be told from the scatter of one run.\n")
            L.append("| run | dt original / repeat (ms) | peak q original / repeat (kPa) | " +
                     " | ".join(f"q {100 * a:g}-{100 * b:g} %: original / repeat (kPa), difference" for a, b in wins) +
                     " | mean difference past 3.5 % |")
            L.append("|---|---|---|" + "---|" * (len(wins) + 1))
            for m, reg in reps:
                d = os.path.join(OUT, f"repeat_{m}_{reg}")
                if (m, reg) not in runs or not os.path.exists(os.path.join(d, "summary.json")):
                    L.append(f"| {m} {reg} | repeat in {os.path.relpath(d, ROOT)} not found or not finished |" + " - |" * (len(wins) + 2))
                    continue
                r = runs[(m, reg)]
                c = read_csv(os.path.join(d, "biaxial.csv"))
                q = 0.5 * (c["q_top"] + c["q_bottom"])
                dt_rep = json.load(open(os.path.join(d, "summary.json")))["metrics"]["time_step"]
                a0, a1 = window_stats(r["c"], r["q"]), window_stats(c, q)
                diffs = [abs(x[0] - y[0]) / (0.5 * (x[0] + y[0])) if x and y else np.nan for x, y in zip(a0, a1)]
                cells = [f"{x[0] / 1e3:.0f} / {y[0] / 1e3:.0f}, {100 * dd:.1f} %" if x and y else "-"
                         for x, y, dd in zip(a0, a1, diffs)]
                L.append(f"| {m} {reg} | {1e3 * r['s']['metrics']['time_step']:.3f} / {1e3 * dt_rep:.3f} | "
                         f"{r['peak_q'] / 1e3:.0f} / {np.max(smooth(q)) / 1e3:.0f} | " + " | ".join(cells) +
                         f" | {100 * np.nanmean(diffs[1:]):.1f} % |")
    L += variant_table(runs)
    L.append("")
    L.append("PLACEHOLDER_DISCUSSION\n")
    text = "\n".join(L)
    md = os.path.join(RES, f"fem_dem_biaxial{TAG}.md")
    # keep a hand-written discussion (between the markers) across re-analyses
    if os.path.exists(md):
        old = open(md).read()
        if "<!-- discussion -->" in old:
            disc = old[old.index("<!-- discussion -->"):old.index("<!-- /discussion -->") + len("<!-- /discussion -->")]
            text = text.replace("PLACEHOLDER_DISCUSSION", disc)
    text = text.replace("PLACEHOLDER_DISCUSSION", "<!-- discussion -->\n(discussion to be written)\n<!-- /discussion -->")
    # and the hand-written sections of later sessions (between their markers), above the set-up
    sessions = ""
    if os.path.exists(md):
        old = open(md).read()
        if "<!-- sessions -->" in old:
            sessions = old[old.index("<!-- sessions -->"):old.index("<!-- /sessions -->") + len("<!-- /sessions -->")] + "\n\n"
    text = text.replace("PLACEHOLDER_SESSIONS\n", sessions)
    open(md, "w").write(text + "\n")
    print(text)


if __name__ == "__main__":
    args = sys.argv[1:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    fine = None
    if "--fine-final-strain" in args:
        fine = float(args[args.index("--fine-final-strain") + 1])
    if "--analyse" not in args:
        run_all(extra, fine)
    analyse()
