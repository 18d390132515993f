#!/usr/bin/python3
"""Tables and figure of the session-10 study (scripts/four_point_bending_session10.sh): the staggered
nonlocal beam with 'Nonlocal iterations' (the share converged within each load step) against
session 9's staggered runs (the share of the last converged step, seed eq. 4.44).

    /usr/bin/python3 scripts/four_point_bending_nonlocal_iterations.py --csv CSV \\
        --staggered results/four_point_bending_spreader.csv --png PNG --band BAND_CSV \\
        --run "mesh,method,step_um,m:output_dir" [--run ...]

--csv:   the table of scripts/four_point_bending_runs_table.py (read and rewritten) gains the
         passes per step and the largest final share change (summary.json) and the staggered
         run's peak and dissipation at the same mesh, m and step (--staggered, spreader 0.505).
--png:   load-displacement, one panel per m: iterated (solid) and staggered (dashed, session 9's
         curves CSV beside --staggered), one colour per mesh.
--band:  per iterated run at 0.3125 um and its last VTU frame: in three cell rows (bottom, quarter
         and mid depth) of the cracked half, the inelastic opening sum(k_s h) (material axis 1),
         the cells holding 90 % of it, the largest regularized strain x there and
         l_eff = opening / x (the length over which the operator spreads the opening).
Prints the spreads (max - min) / min of peak and dissipation over coarse / medium / fine and
medium / fine / extra fine.
"""
import argparse
import csv
import json
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import four_point_bending_nonlocal_profiles as prof  # noqa: E402

MESHES = ["coarse", "medium", "fine", "extra_fine"]
COLOURS = {"coarse": "C0", "medium": "C1", "fine": "C2", "extra_fine": "C3"}


def band_rows(out, label):
    pvd = ET.parse(os.path.join(out, "solution.pvd")).getroot()
    ds = list(pvd.iter("DataSet"))[-1]
    t = float(ds.get("timestep"))
    vtu = re.sub(r"\.pvtu$", ".0.vtu", os.path.join(out, ds.get("file")))
    F = prof.cell_fields(vtu, ["softening strain 1", "regularized effective strain 1"])
    x, y = F["x"] * 1e3, F["y"] * 1e3
    ks, xr = F["softening strain 1"], F["regularized effective strain 1"]
    ys = np.unique(np.round(y, 6))
    rows = []
    for name, yr in (("bottom", ys[0]), ("quarter", ys[len(ys) // 4]), ("mid", ys[len(ys) // 2])):
        halves = [np.where(np.isclose(y, yr) & (x > lo) & (x < hi))[0] for lo, hi in ((33., 55.), (55., 77.))]
        sel = max(halves, key=lambda s: ks[s].sum())  # the cracked half
        sel = sel[np.argsort(x[sel])]
        h = float(np.median(np.diff(x[sel])))
        k = ks[sel]
        opening = float(k.sum() * h)
        srt = np.sort(k)[::-1]
        n90 = int(np.searchsorted(np.cumsum(srt), 0.9 * srt.sum()) + 1)
        i = int(np.argmax(k))
        rows.append(dict(run=label, disp_mm="%.3f" % (t * 0.5), row=name, y_mm="%.3f" % yr, h_mm="%.4f" % h,
                         inelastic_opening_mm="%.4f" % opening, cells_90pct=n90, width_90pct_mm="%.3f" % (n90 * h),
                         x_at_crack="%.5g" % xr[sel][i],
                         l_eff_mm="%.3f" % (opening / xr[sel][i] if xr[sel][i] > 0 else float("nan"))))
    return rows


def spread(v):
    return (max(v) - min(v)) / min(v) if v and min(v) > 0 else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", action="append", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--staggered", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--band", default=None)
    a = ap.parse_args()
    out_of = {spec.split(":", 1)[0]: spec.split(":", 1)[1] for spec in a.run}
    with open(a.staggered) as f:
        stag = [r for r in csv.DictReader(f) if r["method"] == "staggered_nonlocal_spreader_0.505"]
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        label = ",".join([r["mesh"], r["method"], r["step_um"], r["over_nonlocal_m"]])
        with open(os.path.join(out_of[label], "summary.json")) as f:
            s = json.load(f)
        r["extra_passes_per_step"] = "%.2f" % s.get("nonlocal_extra_passes_per_step", float("nan"))
        r["final_share_change_max"] = "%.3g" % s.get("nonlocal_final_change_max", float("nan"))
        r["steps_share_not_converged"] = s.get("nonlocal_steps_not_converged", "")
        match = [q for q in stag if q["mesh"] == r["mesh"] and q["over_nonlocal_m"] == r["over_nonlocal_m"]
                 and abs(float(q["step_um"]) - float(r["step_um"])) < 1e-9]
        r["staggered_peak_load_N"] = match[0]["peak_load_N"] if match else ""
        r["staggered_dissipated_end_J"] = match[0]["dissipated_end_J"] if match else ""
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    for m in ("1", "2"):
        for scheme, src, meth in (("iterated", rows, "staggered_nonlocal_iterated"),
                                  ("staggered", stag, "staggered_nonlocal_spreader_0.505")):
            sel = {r["mesh"]: r for r in src if r["over_nonlocal_m"] == m and r["method"] == meth
                   and abs(float(r["step_um"]) - 0.3125) < 1e-9}
            for trio in (MESHES[:3], MESHES[1:]):
                if all(t in sel for t in trio):
                    P = [float(sel[t]["peak_load_N"]) for t in trio]
                    D = [float(sel[t]["dissipated_end_J"]) for t in trio]
                    print("m = %s %-9s %-26s peak %s (%.1f %%)  dissipation %s (%.1f %%)"
                          % (m, scheme, "/".join(trio), "/".join("%.1f" % p for p in P), 100 * spread(P),
                             "/".join("%.4f" % d for d in D), 100 * spread(D)))

    if a.band:
        band = []
        for spec in a.run:
            label, out = spec.split(":", 1)
            if ",0.3125," in label and "tol" not in label:
                band += band_rows(out, label.replace(",", " "))
        with open(a.band, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(band[0].keys()))
            w.writeheader()
            w.writerows(band)
        for b in band:
            print(" ".join("%s" % v for v in b.values()))

    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        curves_csv = a.staggered.replace(".csv", "_curves.csv")
        with open(curves_csv) as f:
            ref = [r for r in csv.DictReader(f) if r["plates"] == "spreader 0.505" and r["method"] == "staggered_nonlocal"]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
        for ax, m in zip(axes, ("1", "2")):
            for spec in a.run:
                label, out = spec.split(":", 1)
                mesh, method, step, mm = label.split(",")
                if mm != m or step != "0.3125" or "tol" in method:
                    continue
                with open(os.path.join(out, "history.csv")) as f:
                    h = list(csv.DictReader(f))
                ax.plot([float(r["load_factor"]) * 0.5 for r in h], [-float(r["reaction_load_y"]) * 0.015 for r in h],
                        color=COLOURS[mesh], label="%s iterated" % mesh)
            for mesh in MESHES:
                pts = [(float(r["disp_mm"]), float(r["load_N"])) for r in ref if r["mesh"] == mesh and r["over_nonlocal_m"] == m]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", color=COLOURS[mesh], lw=0.8,
                            label="%s staggered (session 9)" % mesh)
            ax.set_title("staggered nonlocal, m = %s, 0.3125 um steps, spreader b = 0.505" % m, fontsize=9)
            ax.set_xlabel("load-point displacement (mm)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[0].set_ylabel("load P (N)")
        fig.tight_layout()
        fig.savefig(a.png, dpi=130)


if __name__ == "__main__":
    main()
