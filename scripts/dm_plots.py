#!/usr/bin/python3
"""Plots of the Dafalias-Manzari lab tests and calibration fits (issue #10).
   dm_plots.py lab  results/dafalias_manzari_lab
   dm_plots.py fits results/dafalias_manzari_identifiability [PNG] [DATA_LABEL]
   dm_plots.py edd  results/dafalias_manzari_edd"""
import csv, glob, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}

def label(path):
    b = os.path.basename(path)[:-4]
    e0 = b.split("_e0_")[1].split("_p0_")[0]
    p0 = b.split("_p0_")[1]
    return float(e0), float(p0)

def lab(d):
    out = "results"
    # Undrained TC/TE, loose vs dense at three p'0.
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    colors = {0.86: "tab:red", 0.8: "tab:orange", 0.74: "tab:blue"}
    for f in sorted(glob.glob(d + "/dm_undrained_loose_dense/*.csv")):
        e0, p0 = label(f)
        c = read(f)
        ls = "-" if "compression" in f else "--"
        lab_ = "e0=%.2f" % e0 if ("compression" in f and p0 == 100) else None
        ax[0].plot(c["p"], c["q"], ls, color=colors.get(round(e0, 2), "k"), lw=1, label=lab_)
        ax[1].plot([100 * x for x in c["eps_a"]], c["q"], ls, color=colors.get(round(e0, 2), "k"), lw=1)
    M, cM = 1.34, 0.78 * 1.34
    ax[0].plot([0, 900], [0, M * 900], "k:", lw=0.8)
    ax[0].plot([0, 900], [0, -cM * 900], "k:", lw=0.8)
    ax[0].set_xlim(0, 900); ax[0].set_ylim(-900, 1200)
    ax[0].set_xlabel("p' (kPa)"); ax[0].set_ylabel("q (kPa)")
    ax[0].set_title("Undrained TC (solid) / TE (dashed), p'0 = 40, 100, 300 kPa\nCase 12b; dotted: CSL q = M p', q = -cM p'")
    ax[0].legend()
    ax[1].set_xlabel("axial strain (%)"); ax[1].set_ylabel("q (kPa)"); ax[1].set_ylim(-900, 1200)
    ax[1].set_title("q vs axial strain")
    fig.tight_layout(); fig.savefig(out + "/dafalias_manzari_undrained.png", dpi=120); plt.close(fig)

    # Drained CTC: q - eps_a and e - p'.
    fig, ax = plt.subplots(1, 3, figsize=(16, 5))
    cmap = {0.86: "tab:red", 0.8: "tab:orange", 0.74: "tab:green", 0.64: "tab:blue"}
    for f in sorted(glob.glob(d + "/dm_drained_loose_dense/*.csv")):
        e0, p0 = label(f)
        c = read(f)
        col = cmap.get(round(e0, 2), "k")
        l = "e0=%.2f" % e0 if p0 == 100 else None
        ax[0].plot([100 * x for x in c["eps_a"]], [q / p0 for q in c["q"]], color=col, lw=1, label=l)
        ax[1].plot([100 * x for x in c["eps_a"]], [100 * x for x in c["eps_v"]], color=col, lw=1)
        ax[2].semilogx(c["p"], c["e"], color=col, lw=1)
    import math
    ps = [10 * 1.05 ** k for k in range(100)]
    ax[2].semilogx(ps, [0.912 - 0.113 * (p / 101.325) ** 0.12 for p in ps], "k--", lw=1, label="CSL eq. 3.8")
    ax[0].set_xlabel("axial strain (%)"); ax[0].set_ylabel("q / p'0"); ax[0].legend()
    ax[0].set_title("Drained CTC (const. sigma3), p'0 = 40, 100, 300 kPa")
    ax[1].set_xlabel("axial strain (%)"); ax[1].set_ylabel("volumetric strain (%, compression +)")
    ax[2].set_xlabel("p' (kPa)"); ax[2].set_ylabel("e"); ax[2].legend(); ax[2].set_title("e - p' paths to the CSL")
    fig.tight_layout(); fig.savefig(out + "/dafalias_manzari_drained.png", dpi=120); plt.close(fig)

    # Cyclic undrained simple shear.
    for f in glob.glob(d + "/dm_cyclic_simple_shear/*.csv"):
        c = read(f)
        fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
        ax[0].plot(c["sigma_v"], c["tau"], lw=0.6); ax[0].set_xlabel("sigma'_v (kPa)"); ax[0].set_ylabel("tau (kPa)")
        ax[0].set_title("Undrained cyclic simple shear, +-7.4 kPa, p'0 = 80 kPa, e0 = 0.736")
        ax[1].plot([100 * g for g in c["gamma"]], c["tau"], lw=0.6); ax[1].set_xlabel("gamma (%)"); ax[1].set_ylabel("tau (kPa)")
        ax[2].plot([100 * g for g in c["gamma"]], c["du"], lw=0.6); ax[2].set_xlabel("gamma (%)"); ax[2].set_ylabel("pore-pressure change (kPa)")
        fig.tight_layout(); fig.savefig(out + "/dafalias_manzari_cyclic.png", dpi=120); plt.close(fig)
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(c["cycle"], [u / 80 for u in c["du"]], lw=0.6); ax.set_xlabel("cycles"); ax.set_ylabel("du / p'0")
        ax.set_title("Pore-pressure build-up"); fig.tight_layout()
        fig.savefig(out + "/dafalias_manzari_cyclic_ru.png", dpi=120); plt.close(fig)

    # Other drivers.
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8))
    for f in sorted(glob.glob(d + "/dm_other_paths/*.csv")):
        e0, p0 = label(f)
        c = read(f)
        name = os.path.basename(f).split("_e0_")[0].replace("_", " ")
        x = c["gamma"] if "simple" in name else c["eps_a"]
        ax[0].plot([100 * v for v in x], c["eta"], lw=1, label="%s e0=%.2f" % (name, e0))
        ax[1].plot(c["p"], c["q"], lw=1)
    ax[0].set_xlabel("axial strain or gamma (%)"); ax[0].set_ylabel("eta = q/p'"); ax[0].legend(fontsize=7)
    ax[1].set_xlabel("p' (kPa)"); ax[1].set_ylabel("q (kPa)")
    fig.tight_layout(); fig.savefig(out + "/dafalias_manzari_other_paths.png", dpi=120); plt.close(fig)

    # Convergence table.
    c = read("results/dafalias_manzari_convergence.csv") if False else None
    with open("results/dafalias_manzari_convergence.csv") as fh:
        rows = list(csv.DictReader(fh))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for t in sorted(set(r["test"] for r in rows)):
        rr = [r for r in rows if r["test"] == t]
        ax.loglog([float(r["rate_evaluations"]) for r in rr], [max(float(r["rel_error_q"]), 1e-16) for r in rr], "o-", label=t)
    ax.set_xlabel("rate evaluations"); ax.set_ylabel("relative error in q (vs STOL=1e-10)")
    ax.legend(); ax.set_title("Modified Euler substepping: error vs cost"); fig.tight_layout()
    fig.savefig("results/dafalias_manzari_convergence.png", dpi=120); plt.close(fig)

def fits(d, png="results/dafalias_manzari_fits.png", data_label="data (2% noise)"):
    path = d + "/dafalias_manzari_fits.csv"
    if not os.path.exists(path):
        path = d + "/fits.csv"
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    tests = []
    for r in rows:
        if r["test"] not in tests:
            tests.append(r["test"])
    n = len(tests)
    fig, ax = plt.subplots(2, n, figsize=(2.6 * n, 6), squeeze=False)
    for k, t in enumerate(tests):
        rr = [r for r in rows if r["test"] == t]
        x = [100 * float(r["x"]) for r in rr]
        for j, (a, b, c, lab_) in enumerate([("q_data", "q_start", "q_calibrated", "q (kPa)"),
                                            ("y2_data", "y2_start", "y2_calibrated", rr[0]["y2_name"])]):
            A = ax[j][k]
            A.plot(x, [float(r[a]) for r in rr], "k.", ms=3, label=data_label)
            A.plot(x, [float(r[b]) for r in rr], "b--", lw=1, label="start (clipped to the axes)")
            A.plot(x, [float(r[c]) for r in rr], "r-", lw=1,
                   label="calibrated" if rr[0]["set"] == "training" else "prediction")
            A.set_ylabel(lab_ if lab_ != "p" else "p' (kPa)")
            A.tick_params(labelsize=7)
            # Axes fitted to data and calibrated curve; a far-off start is clipped (its direction
            # still shows), so that the fit itself stays readable.
            v = [float(r[a]) for r in rr] + [float(r[c]) for r in rr]
            lo, hi = min(v), max(v)
            pad = 0.15 * (hi - lo) if hi > lo else 0.05 * abs(hi) + 1e-3
            A.set_ylim(lo - pad, hi + pad)
        ax[0][k].set_title("%s\n%s e0=%s p0=%s" % (rr[0]["set"], rr[0]["type"].replace("triaxial", "tx"), rr[0]["e0"], rr[0]["p0"]), fontsize=7)
        ax[1][k].set_xlabel("strain (%)", fontsize=7)
    ax[0][0].legend(fontsize=6)
    for k, t in enumerate(tests):
        if [r for r in rows if r["test"] == t][0]["set"] == "verification":
            ax[0][k].legend(fontsize=6)
            break
    fig.tight_layout(); fig.savefig(png, dpi=110); plt.close(fig)

def edd(d):
    """The DEM virtual tests of the EDD: q and e against axial strain, and e against p."""
    with open(d + "/manifest.csv") as fh:
        man = list(csv.DictReader(fh))
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for m in man:
        c = read(os.path.join(d, m["file"]))
        ls = "-" if m["set"] == "training" else "--"
        col = "tab:blue" if float(m["e0"]) < 0.6 else "tab:red"
        lab_ = "%s %s e0=%.3f p0=%.0f" % (m["source"], m["set"], float(m["e0"]), float(m["p0"]))
        ax[0].plot([100 * x for x in c["eps_a"]], c["q"], ls, color=col, lw=1, alpha=0.5 + float(m["p0"]) / 1000, label=lab_)
        ax[1].plot([100 * x for x in c["eps_a"]], c["e"], ls, color=col, lw=1, alpha=0.5 + float(m["p0"]) / 1000)
        ax[2].plot(c["p"], c["e"], ls, color=col, lw=1, alpha=0.5 + float(m["p0"]) / 1000)
    ax[0].set_xlabel("axial strain (%)"); ax[0].set_ylabel("q (kPa)"); ax[0].legend(fontsize=6)
    ax[1].set_xlabel("axial strain (%)"); ax[1].set_ylabel("e")
    ax[2].set_xlabel("p' (kPa)"); ax[2].set_ylabel("e"); ax[2].set_xscale("log")
    ax[0].set_title("DEM drained triaxial (constant sigma3), 1000 grains\nblue: dense (compaction friction 0), red: loose (0.5); dashed: verification", fontsize=8)
    fig.tight_layout(); fig.savefig("results/dafalias_manzari_edd.png", dpi=110); plt.close(fig)

if __name__ == "__main__":
    {"lab": lab, "fits": fits, "edd": edd}[sys.argv[1]](*sys.argv[2:])
