#!/usr/bin/env python3
"""Example (a): merge the pure-DEM and the one-element FEM x DEM curves (scripts/fem_dem_one_element.sh).

Compared quantity: biaxial: deviator q = sigma_xx - sigma_yy (compression negative, so q > 0) against
the axial strain of the cell (-ln F_yy of the laboratory = the element's -eps_yy: both are the integral
of the velocity gradient); simple shear: tau = sigma_xy against gamma. The two runs take the same
increments, so row k of one is compared with row k of the other (matched axial strain).
rel_diff = |fem_dem - dem| / |dem|, pointwise. After the peak a 400-grain cell fluctuates by much more
than 5 % from point to point, so the post-peak curves are also compared as centred moving averages
over WINDOW strain (default 0.5 %), and the fluctuation of each curve about its moving average is
printed. Writes results/fem_dem_one_element.csv (every increment) and results/fem_dem_one_element.png;
prints the numbers. If out/paths (scripts/fem_dem_one_element_paths.sh) exists, the 5e-4 curves of the
first comparison are drawn in the pre-peak panel."""
import csv, math, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]
WINDOW = float(os.environ.get("WINDOW", "0.005"))


def rows(f):
    with open(f) as fh:
        return list(csv.DictReader(fh))


def moving_average(y, w):
    """centred, over w points (fewer at the ends)."""
    if w <= 1:
        return y.copy()
    k = np.ones(w)
    return np.convolve(y, k, "same") / np.convolve(np.ones_like(y), k, "same")


def curves(lab_csv, fe_csv, t):
    lab = rows(lab_csv)[1:]  # row 0 is the initial state
    fe = rows(fe_csv)
    n = min(len(lab), len(fe))
    s_l, s_f, e = [], [], []
    for k in range(n):
        L, F = lab[k], fe[k]
        assert int(L["increment"]) == int(F["increment"]), (t, k)
        if t == "biaxial":
            e.append(-math.log1p(float(L["F_yy"])))
            s_l.append(float(L["sigma_xx"]) - float(L["sigma_yy"]))
            s_f.append(float(F["sigma_xx"]) - float(F["sigma_yy"]))
            # matched axial strain (ln F of the cell differs from the sum of the increments at 2nd order)
            assert abs(e[-1] + float(F["eps_yy"])) < 1e-7, (t, k)
        else:
            e.append(float(L["F_xy"]))
            s_l.append(float(L["sigma_xy"]))
            s_f.append(float(F["sigma_xy"]))
    return map(np.array, (e, s_f, s_l))


def metrics(e, s_f, s_l, label):
    """pointwise and moving-average comparison of s_f against the reference s_l (same rows)."""
    n = len(e)
    rel = np.abs(s_f - s_l) / np.abs(s_l)
    de = e[1] - e[0] if n > 1 else 1.0
    ipk = int(np.argmax(s_l))
    pre, post = rel[: ipk + 1], rel[ipk + 1:]
    big = s_l[: ipk + 1] >= 0.1 * s_l[ipk]
    print(f"  {label}: reference peak {s_l[ipk]/1e3:.1f} kPa at strain {e[ipk]:.5f} (compared peak {s_f.max()/1e3:.1f} "
          f"kPa at {e[int(np.argmax(s_f))]:.5f})")
    print(f"   up to the peak, pointwise rel diff: max {pre.max():.4f} (at strain {e[int(np.argmax(pre))]:.5f}) mean "
          f"{pre.mean():.4f}, {(pre <= 0.03).mean()*100:.1f} % of points within 3 %; where the reference is at least "
          f"10 % of its peak: max {pre[big].max():.4f} mean {pre[big].mean():.4f}, {(pre[big] <= 0.03).mean()*100:.1f} % "
          f"within 3 %; max |diff| / peak {np.abs(s_f - s_l)[: ipk + 1].max() / s_l[ipk]:.4f}")
    # the hardening branch: up to where the reference first comes within 2 % of its peak
    ih = int(np.argmax(s_l >= 0.98 * s_l[ipk]))
    h = rel[: ih + 1]
    print(f"   hardening branch, up to strain {e[ih]:.5f} (reference first within 2 % of its peak): pointwise max "
          f"{h.max():.4f} (at strain {e[int(np.argmax(h))]:.5f}) mean {h.mean():.4f}, {(h <= 0.03).mean()*100:.1f} % within "
          f"3 %; without the first 2 increments (q < {s_l[1]/1e3:.0f} kPa): max {h[2:].max():.4f}")
    for a in [0.0005, 0.001, 0.0015, 0.002, 0.003, 0.004]:
        j = int(np.argmin(np.abs(e - a)))
        if j <= ipk:
            print(f"   at {e[j]*100:.3f} %: {s_f[j]/1e3:.1f} kPa against {s_l[j]/1e3:.1f} kPa, rel {rel[j]:.4f}")
    ma = None
    if len(post):
        w = max(1, int(round(WINDOW / de)))
        ma_f, ma_l = moving_average(s_f, w), moving_average(s_l, w)
        sel = np.arange(n) > ipk + w // 2  # windows that do not reach back over the peak
        rel_ma = np.abs(ma_f - ma_l)[sel] / np.abs(ma_l[sel])
        fl_f, fl_l = (s_f - ma_f)[sel].std(), (s_l - ma_l)[sel].std()
        after = e > e[ipk]
        print(f"   after the peak, pointwise: max {post.max():.4f} mean {post.mean():.4f} "
              f"({(post <= 0.05).mean()*100:.1f} % of points within 5 %); mean q after the peak: "
              f"{s_f[after].mean()/1e3:.1f} against {s_l[after].mean()/1e3:.1f} kPa "
              f"(rel {abs(s_f[after].mean()/s_l[after].mean()-1):.4f})")
        if sel.any():
            print(f"   after the peak, moving averages over {WINDOW*100:.2f} % strain ({w} points), from strain "
                  f"{e[sel][0]:.4f}: max {rel_ma.max():.4f} mean {rel_ma.mean():.4f} "
                  f"({(rel_ma <= 0.05).mean()*100:.1f} % within 5 %); fluctuation about the moving average (std): "
                  f"{fl_f/1e3:.1f} against {fl_l/1e3:.1f} kPa; pointwise std of the difference {np.std((s_f-s_l)[after])/1e3:.1f} kPa")
        ma = (ma_f, ma_l)
    return rel, ma


table = []
fig, axes = plt.subplots(1, 3, figsize=(16, 4.4))
for t in ["biaxial", "simple_shear"]:
    e, s_f, s_l = curves(f"{out}/lab_{t}/dem_{t}.csv", f"{out}/fe_{t}/history.csv", t)
    n = len(e)
    de = e[1] - e[0] if n > 1 else 1.0
    print(f"{t}: {n} increments of {de:.3g}")
    rel, ma = metrics(e, s_f, s_l, "FEM x DEM against pure DEM")
    for k in range(n):
        table.append((t.replace("_", " "), e[k], s_f[k], s_l[k], rel[k]))
    if ma:
        ma_f, ma_l = ma
    post = rel[int(np.argmax(s_l)) + 1:]
    # the pure-DEM test against itself: the same test with increments twice as large (a noise floor)
    p2 = f"{out}/lab_biaxial_2e-5/dem_biaxial.csv"
    noise = None
    if t == "biaxial" and os.path.exists(p2):
        lr = rows(p2)[1:]
        e2 = np.array([-math.log1p(float(r["F_yy"])) for r in lr])
        q2 = np.array([float(r["sigma_xx"]) - float(r["sigma_yy"]) for r in lr])
        idx = [int(np.argmin(np.abs(e - x))) for x in e2]
        ok = np.array([abs(e[j] - x) < 1e-7 for j, x in zip(idx, e2)])
        idx = np.array(idx)[ok]
        metrics(e2[ok], q2[ok], s_l[idx], "pure DEM with increments 2e-5 against pure DEM (1e-5): noise floor")
        noise = (e2, q2)
    if t == "biaxial":
        ax = axes[0]
        ax.plot(e * 100, s_l / 1e3, "k-", lw=0.6, label="pure DEM (laboratory)")
        ax.plot(e * 100, s_f / 1e3, "r-", lw=0.6, alpha=0.7, label="FEM x DEM, one element")
        if noise is not None:
            ax.plot(noise[0] * 100, noise[1] / 1e3, "-", color="0.6", lw=0.6, label="pure DEM, increments 2e-5")
        if len(post):
            ax.plot(e * 100, ma_l / 1e3, "k--", lw=1.5, label=f"DEM, moving average {WINDOW*100:.1f} %")
            ax.plot(e * 100, ma_f / 1e3, "r--", lw=1.5, label=f"FEM x DEM, moving average")
        ax.set_title(f"plane-strain biaxial at 416 kPa, 400 grains, increments {de:.0e}")
        ax = axes[1]
        m = e <= 0.012
        ax.plot(e[m] * 100, s_l[m] / 1e3, "k-", label=f"pure DEM, increments {de:.0e}")
        ax.plot(e[m] * 100, s_f[m] / 1e3, "r-", label=f"FEM x DEM, flat face, {de:.0e}")
        p = f"{out}/paths"
        if os.path.isdir(p) and os.path.exists(f"{p}/lab/dem_biaxial.csv") and os.path.exists(f"{p}/fe_free/history.csv"):
            lr = rows(f"{p}/lab/dem_biaxial.csv")[1:]
            fr = rows(f"{p}/fe_free/history.csv")
            el = np.array([-math.log1p(float(r["F_yy"])) for r in lr])
            ql = np.array([float(r["sigma_xx"]) - float(r["sigma_yy"]) for r in lr])
            ef = np.array([-float(r["eps_yy"]) for r in fr])
            qf = np.array([float(r["sigma_xx"]) - float(r["sigma_yy"]) for r in fr])
            ax.plot(el[el <= 0.012] * 100, ql[el <= 0.012] / 1e3, "ko:", ms=3, label="pure DEM, 5e-4")
            ax.plot(ef[ef <= 0.012] * 100, qf[ef <= 0.012] / 1e3, "rs:", ms=3, label="FEM x DEM, free face, 5e-4")
        ax.set_title("biaxial up to 1.2 %: the increment size")
        for ax in axes[:2]:
            ax.set_xlabel("axial strain (%)")
            ax.set_ylabel("q = sigma_xx - sigma_yy (kPa)")
    else:
        ax = axes[2]
        ax.plot(e * 100, s_l / 1e3, "k-", label="pure DEM (laboratory)")
        ax.plot(e * 100, s_f / 1e3, "r--", label="FEM x DEM, one element")
        ax.set_xlabel("shear strain gamma (%)")
        ax.set_ylabel("tau_xy (kPa)")
        ax.set_title(f"constant-volume simple shear, increments {de:.0e}")
for ax in axes:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(f"{res}/fem_dem_one_element.png", dpi=120)
with open(f"{res}/fem_dem_one_element.csv", "w") as fh:
    fh.write("test,strain,stress_fem_dem,stress_dem,rel_diff\n")
    for r in table:
        fh.write(f"{r[0]},{r[1]:.6g},{r[2]:.8g},{r[3]:.8g},{r[4]:.6g}\n")
