#!/usr/bin/env python3
"""Four-point bending: the process zone over the depth of the beam, per method and mesh, from the damage_cells.csv
(x, y, damage, dissipated in J per unit thickness) that each run writes at its end (1.5 mm for the session 23-25 runs).

For each slab of the depth (SLAB mm thick, from the bottom face) and each run:
  G      the slab's dissipated energy per unit crack area, J/m^2: the energy of the cells within HALF mm of the slab's
         most dissipating column, divided by the slab thickness (against G_f = 492 J/m^2 of the law);
  cols80 the number of element columns that hold 80 % of that energy (the fewest, largest first), and
  w80    cols80 x h in mm: the process zone's width (one element column: w80 = h).
The bottom slab also holds the diffuse damage of the constant-moment span, which the HALF window leaves out.

Usage (repository root): /usr/bin/python3 scripts/four_point_bending_zone_profile.py [--csv F --md F] RUN...
  RUN = label,method,h_mm:directory (the run's output directory with damage_cells.csv).
Without RUN: the session 23-25 runs of output/fpb23, fpb24, fpb25 (rescaling, the seed's nonlocal, the nonlocal strain
operator, none) on 0.8333 / fine / 0.5 / extra fine; writes results/four_point_bending_zone_profile.{csv,md}."""
import argparse, os, subprocess
import numpy as np

SLAB, HALF, DEPTH, GF = 3e-3, 7.5e-3, 15e-3, 492.0
MESHES = [("h0.8333", "h0p8333", "custom", 0.8333), ("fine", "fine", "fine", 0.625), ("h0.5", "h0p5", "custom", 0.5),
          ("extra_fine", "extra_fine", "extra_fine", 0.3125)]


def default_runs():
    runs = []
    for method, prefix, base in [("rescaling", "rs", "output/fpb23"), ("staggered_nonlocal", "nl", "output/fpb23"),
                                 ("staggered_nonlocal_strain", "ns", "output/fpb24"), ("none", "no", "output/fpb25")]:
        for label, run, mesh, h in MESHES:
            b = "output/fpb25" if (method, label) in [("rescaling", "extra_fine")] else base
            if method == "none" and label == "fine":
                b = "output/fpb23"
            runs.append((label, method, h, f"{b}/{prefix}_{run}/{method}-{mesh}"))
    return runs


def profile(d, h):
    r = np.genfromtxt(os.path.join(d, "damage_cells.csv"), delimiter=",", names=True)
    x, y, e = r["x"], r["y"], r["dissipated"]
    rows = []
    for k, y0 in enumerate(np.arange(0., DEPTH - 1e-12, SLAB)):
        m = (y >= y0) & (y < y0 + SLAB)
        cols = np.round(x[m] / (1e-3 * h)).astype(int)
        per_col = {}
        for c, v in zip(cols, e[m]):
            per_col[c] = per_col.get(c, 0.) + v
        c_max = max(per_col, key=per_col.get)
        near = {c: v for c, v in per_col.items() if abs(c - c_max) * h * 1e-3 <= HALF}
        tot = sum(near.values())
        acc, n80 = 0., 0
        for v in sorted(near.values(), reverse=True):
            acc += v
            n80 += 1
            if acc >= 0.8 * tot:
                break
        rows.append(dict(slab=k, y0_mm=1e3 * y0, G=tot / SLAB, cols80=n80, w80_mm=n80 * h))
    return rows, e.sum()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", default="results/four_point_bending_zone_profile.csv")
    ap.add_argument("--md", default="results/four_point_bending_zone_profile.md")
    ap.add_argument("runs", nargs="*")
    a = ap.parse_args()
    runs = [(s.split(":", 1)[0].split(",")[0], s.split(":", 1)[0].split(",")[1], float(s.split(":", 1)[0].split(",")[2]),
             s.split(":", 1)[1]) for s in a.runs] if a.runs else default_runs()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    out, missing = [], []
    for label, method, h, d in runs:
        if not os.path.exists(os.path.join(d, "damage_cells.csv")):
            missing.append(d)
            continue
        rows, tot = profile(d, h)
        for r in rows:
            out.append(dict(method=method, mesh=label, h_mm=h, R_over_h=2.6 / h, total_J_per_m=tot, **r))
    with open(a.csv, "w") as f:
        keys = ["method", "mesh", "h_mm", "R_over_h", "total_J_per_m", "slab", "y0_mm", "G", "cols80", "w80_mm"]
        f.write(",".join(keys) + "\n")
        for r in out:
            f.write(",".join(("%.6g" % r[k]) if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    nslab = int(round(DEPTH / SLAB))
    L = ["# Four-point bending: the process zone over the depth, per method and mesh\n",
         f"Produced by `/usr/bin/python3 scripts/four_point_bending_zone_profile.py` at commit `{commit}` from the "
         "`damage_cells.csv` of each run at its end (1.5 mm): session 23's rescaling and seed's nonlocal runs "
         "(`output/fpb23`), session 24's nonlocal strain runs (`output/fpb24`), session 25's `none` and extra fine "
         "rescaling runs (`output/fpb25`); numbers in `four_point_bending_zone_profile.csv`. R = h_ref = 2.6 mm.\n",
         f"Per {SLAB * 1e3:g} mm slab of the depth (from the bottom face): G = the energy of the cells within "
         f"{HALF * 1e3:g} mm of the slab's most dissipating column per unit crack area (J/m^2; G_f = {GF:g}), and w80 = "
         "the width of the fewest element columns that hold 80 % of it (one column: w80 = h).\n",
         "| method | mesh (R/h) | " + " | ".join(f"G {SLAB * 1e3 * k:g}-{SLAB * 1e3 * (k + 1):g} mm" for k in range(nslab)) +
         " | " + " | ".join(f"w80 {SLAB * 1e3 * k:g}-{SLAB * 1e3 * (k + 1):g} mm" for k in range(nslab)) + " |",
         "|---|---|" + "---|" * (2 * nslab)]
    for method in dict.fromkeys(r["method"] for r in out):
        for label in dict.fromkeys(r["mesh"] for r in out if r["method"] == method):
            rr = [r for r in out if r["method"] == method and r["mesh"] == label]
            L.append(f"| {method} | {label} ({rr[0]['R_over_h']:.1f}) | " + " | ".join("%.0f" % r["G"] for r in rr) + " | " +
                     " | ".join("%.2f (%d)" % (r["w80_mm"], r["cols80"]) for r in rr) + " |")
    if missing:
        L.append("\nMissing (not on this machine, left out): " + ", ".join(f"`{m}`" for m in missing))
    open(a.md, "w").write("\n".join(L) + "\n")
    print("\n".join(L))


if __name__ == "__main__":
    main()
