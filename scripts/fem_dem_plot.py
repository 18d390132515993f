#!/usr/bin/env python3
"""Example (a): merge the pure-DEM and the one-element FEM x DEM curves (scripts/fem_dem_one_element.sh).

Compared quantity: biaxial: deviator q = sigma_xx - sigma_yy (compression negative, so q > 0) against
the axial strain of the cell (-(F_yy - 1) of the laboratory); simple shear: tau = sigma_xy against gamma. rel_diff = |fem_dem - dem| / |dem|.
Writes results/fem_dem_one_element.csv and results/fem_dem_one_element.png; prints the numbers."""
import csv, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]


def rows(f):
    with open(f) as fh:
        return list(csv.DictReader(fh))


table = []
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
for ax, t in zip(axes, ["biaxial", "simple_shear"]):
    lab = rows(f"{out}/lab_{t}/dem_{t}.csv")[1:]  # row 0 is the initial state
    fe = rows(f"{out}/fe_{t}/history.csv")
    n = min(len(lab), len(fe))
    s_l, s_f, e = [], [], []
    for k in range(n):
        L, F = lab[k], fe[k]
        if t == "biaxial":
            e.append(-float(L["F_yy"]))
            s_l.append(float(L["sigma_xx"]) - float(L["sigma_yy"]))
            s_f.append(float(F["sigma_xx"]) - float(F["sigma_yy"]))
        else:
            e.append(float(L["F_xy"]))
            s_l.append(float(L["sigma_xy"]))
            s_f.append(float(F["sigma_xy"]))
        # same increment of the same size on both sides (the cell compounds the increments, so its
        # strain, used as the abscissa, is 1 - exp(-sum) rather than the sum the FE reports)
        assert int(L["increment"]) == int(F["increment"]), (t, k)
    s_l, s_f, e = map(np.array, (s_l, s_f, e))
    rel = np.abs(s_f - s_l) / np.abs(s_l)
    for k in range(n):
        table.append((t.replace("_", " "), e[k], s_f[k], s_l[k], rel[k]))
    ipk = int(np.argmax(s_l))
    pre, post = rel[: ipk + 1], rel[ipk + 1:]
    print(f"{t}: increments {n}, peak {s_l[ipk]/1e3:.1f} kPa at strain {e[ipk]:.4f} (FEM x DEM peak "
          f"{s_f.max()/1e3:.1f} kPa at {e[int(np.argmax(s_f))]:.4f}); rel diff up to the peak: max {pre.max():.4f} "
          f"mean {pre.mean():.4f}; after: max {post.max() if len(post) else float('nan'):.4f} mean "
          f"{post.mean() if len(post) else float('nan'):.4f}; share of points within 3 %/5 %: "
          f"{(pre <= 0.03).mean():.3f} / {(post <= 0.05).mean() if len(post) else float('nan'):.3f}")
    ax.plot(e * 100, s_l / 1e3, "k-", label="pure DEM (laboratory)")
    ax.plot(e * 100, s_f / 1e3, "r--", label="FEM x DEM, one element")
    ax.set_xlabel("axial strain (%)" if t == "biaxial" else "shear strain gamma (%)")
    ax.set_ylabel("q = sigma_xx - sigma_yy (kPa)" if t == "biaxial" else "tau_xy (kPa)")
    ax.set_title(t.replace("_", " ") + " at 416 kPa, 400 grains")
    ax.grid(alpha=0.3)
    ax.legend()
fig.tight_layout()
fig.savefig(f"{res}/fem_dem_one_element.png", dpi=120)
with open(f"{res}/fem_dem_one_element.csv", "w") as fh:
    fh.write("test,strain,stress_fem_dem,stress_dem,rel_diff\n")
    for r in table:
        fh.write(f"{r[0]},{r[1]:.6g},{r[2]:.8g},{r[3]:.8g},{r[4]:.6g}\n")
