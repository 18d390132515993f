#!/usr/bin/python3
"""Mesh convergence of the four-point bending runs (issue 5): for each series (method, load step,
over-nonlocal factor m) run on meshes whose element sizes halve (coarse 2.5, medium 1.25, fine
0.625, extra fine 0.3125 mm), the observed order p and the Richardson extrapolation of the peak load
and of the dissipated energy (to 0.3 mm and to the end displacement) from the three finest meshes,

    p = log2((f_1 - f_2) / (f_2 - f_3)),   f_inf = f_3 + (f_3 - f_2) / (2^p - 1),

and each mesh's error against f_inf next to its wall time (the accuracy a user buys with a mesh).
The extrapolation is reported only where the three differences have one sign (monotone
convergence); otherwise p is 'nan' and only the spreads are given.

    /usr/bin/python3 scripts/four_point_bending_convergence.py --rows A.csv [--rows B.csv ...] \\
        --csv results/....csv [--png results/....png] [--md table.md]

The rows CSVs are those of scripts/four_point_bending_runs_table.py.
"""
import argparse
import csv
import math
from collections import OrderedDict

H = OrderedDict([("coarse", 2.5), ("medium", 1.25), ("fine", 0.625), ("extra_fine", 0.3125)])
QUANTITIES = [("peak_load_N", "peak"), ("dissipated_0_3mm_J", "diss. to 0.3 mm"),
              ("dissipated_end_J", "diss. to 0.5 mm")]


def richardson(f):
    """f: values on three meshes, coarse to fine, sizes halving. (p, f_inf) or (nan, nan)."""
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if d1 == 0. or d2 == 0. or (d1 > 0) != (d2 > 0):
        return float("nan"), float("nan")
    p = math.log(d1 / d2, 2.)
    if p <= 0.:
        return p, float("nan")
    return p, f[2] + (f[2] - f[1]) / (2. ** p - 1.)


def spread(v):
    return (max(v) - min(v)) / (sum(v) / len(v))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", action="append", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--md", default=None, help="also write the table as markdown here")
    ap.add_argument("--note", default="", help="a first paragraph for --md (how it was made)")
    a = ap.parse_args()
    series = OrderedDict()
    for path in a.rows:
        with open(path) as f:
            for r in csv.DictReader(f):
                if abs(float(r["reached_mm"]) - 0.5) > 1e-3:
                    continue  # a run that stopped early is not a point of a convergence series
                key = (r["method"], r["step_um"], r["over_nonlocal_m"])
                series.setdefault(key, {})[r["mesh"]] = r
    out, md = [], []
    md.append("| method | step (um) | m | quantity | coarse / medium / fine / extra fine | spread c-m-f | spread m-f-xf | p (m-f-xf) | extrapolated | error c / m / f / xf |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for (method, step, m), runs in series.items():
        meshes = [k for k in H if k in runs]
        for q, qname in QUANTITIES:
            vals = {k: float(runs[k][q]) for k in meshes}
            fin = [k for k in ("medium", "fine", "extra_fine") if k in vals]
            p, finf = richardson([vals[k] for k in fin]) if len(fin) == 3 else (float("nan"), float("nan"))
            smf = spread([vals[k] for k in ("coarse", "medium", "fine")]) if all(k in vals for k in ("coarse", "medium", "fine")) else float("nan")
            sfx = spread([vals[k] for k in fin]) if len(fin) == 3 else float("nan")
            for k in meshes:
                out.append(dict(method=method, step_um=step, over_nonlocal_m=m, quantity=q, mesh=k, h_mm=H[k],
                                value="%.6g" % vals[k], order_p="%.3g" % p, extrapolated="%.6g" % finf,
                                rel_error="%.4f" % ((vals[k] - finf) / finf) if finf == finf else "nan",
                                wall_s=runs[k]["wall_s"]))
            err = " / ".join(("%+.1f %%" % (100 * (vals[k] - finf) / finf) if (k in vals and finf == finf) else "-")
                             for k in H)
            md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                method, step, m, qname, " / ".join(("%.4g" % vals[k]) if k in vals else "-" for k in H),
                ("%.1f %%" % (100 * smf)) if smf == smf else "-", ("%.1f %%" % (100 * sfx)) if sfx == sfx else "-",
                ("%.2f" % p) if p == p else "nan", ("%.4g" % finf) if finf == finf else "-", err))
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
        w.writeheader()
        w.writerows(out)
    print("\n".join(md))
    if a.md:
        with open(a.md, "w") as f:
            f.write((a.note + "\n\n" if a.note else "") + "\n".join(md) + "\n")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
        for (method, step, m), runs in series.items():
            meshes = [k for k in H if k in runs]
            lab = "%s m=%s, %s um" % (method.replace("staggered_nonlocal", "nonlocal"), m, step)
            for ax, (q, qname) in zip(axes[:2], [QUANTITIES[0], QUANTITIES[2]]):
                ax.plot([H[k] for k in meshes], [float(runs[k][q]) for k in meshes], "o-", label=lab)
            fin = [k for k in ("medium", "fine", "extra_fine") if k in runs]
            if len(fin) == 3:
                for q, style in (("peak_load_N", "s--"), ("dissipated_end_J", "o-")):
                    p, finf = richardson([float(runs[k][q]) for k in fin])
                    if finf == finf:
                        axes[2].loglog([float(runs[k]["wall_s"]) for k in meshes],
                                       [max(abs(float(runs[k][q]) / finf - 1) * 100, 1e-2) for k in meshes],
                                       style, label=lab + (" peak" if q == "peak_load_N" else " diss."))
        for ax, t in zip(axes, ["peak load (N)", "dissipated to 0.5 mm (J)",
                                "|error| vs Richardson extrapolation (%)"]):
            ax.set_title(t, fontsize=9)
            ax.grid(alpha=0.3)
        for ax in axes[:2]:
            ax.set_xscale("log")
            ax.set_xticks(list(H.values()))
            ax.set_xticklabels(["%g" % h for h in H.values()])
            ax.minorticks_off()
            ax.set_xlabel("element size h (mm); R = 2.6 mm")
            ax.invert_xaxis()
        axes[2].set_xlabel("wall time (s), one core")
        axes[0].legend(fontsize=6)
        axes[2].legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(a.png, dpi=130)


if __name__ == "__main__":
    main()
