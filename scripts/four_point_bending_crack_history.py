#!/usr/bin/python3
"""History of the nonlocal beam's crack in the bottom row (session 11, issue 5): at every VTU frame
of a run (written with Output/VTU frames = N), for the crack cell of the bottom row (the largest
softening strain k_s of the last frame in the cracked half, 33-55 or 55-77 mm):
  sxx       its stress (MPa) and f(x), the law at its regularized strain x (they agree while the
            cell loads);
  x         its regularized strain; the self part alpha k_s and the share c written by the code
            (cell averages of the 2 x 2 Gauss points); share_est, the part of c that comes from the
            other cells, re-estimated from the cell averages with the bell kernel (1 - r^2 / R^2)^2
            (c - share_est is what the crack cell's own other Gauss points pass on), split into
            share_column (the cells above and below, |x_j - x_i| < h / 2) and share_row (the rest);
  opening   the row's inelastic opening sum(k_s h) over the cells within R of the crack and
            l_eff = opening / x;
  law_work  the energy per crack section (J/m^2) that the law would take along the cell's path of x
            from the previous frame, l_eff times the integral of f(x) dx over that stretch (l_eff
            the mean of the two frames'), and law_work_total its sum: what a followed path costs.
            Where a step crosses a snap-back between two frames the run spends less than that
            (the released elastic energy only). Compare h_ref times the area under the law,
            492 J/m^2; the 1D bar of the same law and R dissipates 529 J/m^2
            (scripts/crack_band_beam_law.sh).

    /usr/bin/python3 scripts/four_point_bending_crack_history.py --run "label:output_dir" [--run ...] \\
        --csv results/....csv [--png results/....png]
"""
import argparse
import csv
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import four_point_bending_nonlocal_profiles as prof  # noqa: E402

R = 2.6  # mm, the prm's nonlocal radius
LAW = [(0., 0.), (7.6470588235294e-4, 6.5), (0.0109, 2.15), (0.144, 0.)]  # strain : MPa
NAMES = ["softening strain 1", "nonlocal neighbour share 1", "nonlocal self weight",
         "regularized effective strain 1", "stress_xx"]


HALVES = ((33., 55.), (55., 77.))  # the two plate-side halves of the constant-moment zone (mm)


def law(x):
    xs, fs = zip(*LAW)
    return float(np.interp(x, xs, fs, right=0.))


def law_integral(x0, x1):
    """The integral of the law f(x) dx from x0 to x1 (MPa; exact for the piecewise-linear law)."""
    xs = sorted({x0, x1} | {b for b, _ in LAW if x0 < b < x1})
    return float(np.trapz([law(v) for v in xs], xs)) if x1 > x0 else 0.


def frames(out):
    pvd = ET.parse(os.path.join(out, "solution.pvd")).getroot()
    for ds in pvd.iter("DataSet"):
        yield float(ds.get("timestep")), re.sub(r"\.pvtu$", ".0.vtu", os.path.join(out, ds.get("file")))


def plate_displacement(out, end_disp):
    """Frame time -> the plates' (pivot's) displacement in mm, from history.csv's load factor
    (under opening control the time is the opening's, not the plates')."""
    with open(os.path.join(out, "history.csv")) as f:
        h = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in h])
    lam = np.array([float(r["load_factor"]) for r in h])
    return lambda time: float(np.interp(time, t, lam)) * end_disp * 1e3


def history(label, out, end_disp):
    fr = list(frames(out))
    disp = plate_displacement(out, end_disp)
    last = prof.cell_fields(fr[-1][1], NAMES)
    x, y = last["x"] * 1e3, last["y"] * 1e3
    ys = np.unique(np.round(y, 6))
    bottom = np.isclose(y, ys[0])
    ks = last["softening strain 1"]
    lo, hi = max(HALVES, key=lambda b: ks[bottom & (x > b[0]) & (x < b[1])].sum())
    row = np.where(bottom & (x > lo) & (x < hi))[0]
    i = row[np.argmax(ks[row])]
    h = float(np.median(np.diff(np.sort(x[row]))))
    near = row[np.abs(x[row] - x[i]) < R]
    r2 = (x - x[i]) ** 2 + (y - y[i]) ** 2
    wgt = np.where(r2 < R * R, (1. - r2 / (R * R)) ** 2, 0.)  # equal cell areas: the area cancels
    column = np.abs(x - x[i]) < 0.5 * h
    others = wgt.copy()
    others[i] = 0.
    rows, G, prev = [], 0., None
    for t, vtu in fr:
        F = prof.cell_fields(vtu, NAMES)
        k = F["softening strain 1"]
        c_est = float((others * k).sum() / wgt.sum())
        c_col = float((others * column * k).sum() / wgt.sum())
        opening = float(k[near].sum() * h)  # mm
        s = float(F["stress_xx"][i] / 1e6)
        xr = float(F["regularized effective strain 1"][i])
        l_eff = opening / xr if xr > 0 else float("nan")
        dG = 0.
        if prev is not None and xr > prev[0] and prev[1] > 0.:
            dG = 0.5 * (l_eff + prev[1]) * law_integral(prev[0], xr) * 1e3  # MPa mm = 1e3 J/m^2
        G += dG
        if opening > 0.:
            prev = (xr, l_eff)
        rows.append(dict(run=label, disp_mm="%.4f" % disp(t), cell_x_mm="%.3f" % x[i],
                         sxx_MPa="%.4f" % s, law_at_x_MPa="%.4f" % law(xr), x="%.5g" % xr,
                         self_part="%.5g" % (F["nonlocal self weight"][i] * k[i]),
                         share="%.5g" % F["nonlocal neighbour share 1"][i], share_est="%.5g" % c_est,
                         share_column="%.5g" % c_col, share_row="%.5g" % (c_est - c_col),
                         opening_mm="%.5f" % opening, l_eff_mm="%.3f" % l_eff,
                         law_work_J_m2="%.1f" % dG, law_work_total_J_m2="%.1f" % G))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True)
    ap.add_argument("--end-displacement", type=float, default=5e-4, help="m")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--title", default="", help="figure title (the command and commit that made it)")
    a = ap.parse_args()
    allrows = []
    for spec in a.run:
        label, out = spec.split(":", 1)
        allrows += history(label, out, a.end_displacement)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(allrows[0].keys()))
        w.writeheader()
        w.writerows(allrows)
    for r in allrows:
        print(" ".join("%s=%s" % kv for kv in r.items() if kv[0] != "run"), r["run"])
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(13, 4))
        xs = np.linspace(0., 0.16, 400)
        ax1.plot(xs, [law(v) for v in xs], "k:", lw=0.8, label="law f(x)")
        for spec in a.run:
            label = spec.split(":", 1)[0]
            rs = [r for r in allrows if r["run"] == label]
            g = lambda k: np.array([float(r[k]) for r in rs])
            l, = ax1.plot(g("x"), g("sxx_MPa"), "o-", ms=2.5, lw=0.9, label=label)
            ax2.plot(g("opening_mm"), g("sxx_MPa"), "o-", ms=2.5, lw=0.9, color=l.get_color(), label=label)
            ax3.plot(g("disp_mm"), g("x"), "-", color=l.get_color(), label=label + ": x")
            ax3.plot(g("disp_mm"), g("share_column"), "--", color=l.get_color(), lw=0.8,
                     label=label + ": share of the cells above / below")
            ax3.plot(g("disp_mm"), g("share_row"), ":", color=l.get_color(), lw=0.8,
                     label=label + ": share of the other cells")
        ax1.set_xlabel("regularized strain x of the crack cell")
        ax1.set_ylabel("stress sxx (MPa)")
        ax2.set_xlabel("inelastic opening of the bottom row within R (mm)")
        ax2.set_ylabel("stress sxx of the crack cell (MPa)")
        ax3.set_xlabel("plate (spreader pivot) displacement (mm)")
        ax3.set_ylabel("regularized strain x of the crack cell and parts of it")
        for ax in (ax1, ax2, ax3):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=5)
        if a.title:
            fig.suptitle(a.title, fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=130)


if __name__ == "__main__":
    main()
