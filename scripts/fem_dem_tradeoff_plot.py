#!/usr/bin/env python3
"""Speed-accuracy trade of the DEM RVE (scripts/fem_dem_tradeoff.sh). For each grain count N and
I_uf threshold: the shear-stress curve tau(gamma) of one element in constant-volume simple shear.
err_relax: RMS over increments of |tau - tau(N, I_uf = 0.002)| / max|tau(N, 0.002)| (the relaxation
error at fixed N); err_ref: the same against the reference (800 grains, 0.002), which also contains
the packing-to-packing (size) variation. Cost: DEM particle-steps (grains x pseudo-time steps) and
wall seconds of the loading (packing and probes excluded)."""
import csv, json, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]
Ns, Is = [200, 400, 800], ["0.05", "0.01", "0.002"]
d = {}
for n in Ns:
    for i in Is:
        p = f"{out}/n{n}_iuf{i}"
        with open(f"{p}/history.csv") as fh:
            r = list(csv.DictReader(fh))
        s = json.load(open(f"{p}/summary.json"))
        d[n, i] = dict(g=np.array([float(x["strain"]) for x in r]), t=np.array([float(x["sigma_xy"]) for x in r]),
                       steps=s["metrics"]["dem_steps"], grains=s["metrics"]["grains"],
                       unconv=s["metrics"]["dem_relaxations_not_converged"],
                       wall=s["timers"]["wall_seconds"] - s["timers"]["preparation_seconds"])
ref = d[800, "0.002"]
rows = []
for n in Ns:
    loc = d[n, "0.002"]
    for i in Is:
        c = d[n, i]
        er = np.sqrt(np.mean((c["t"] - loc["t"]) ** 2)) / np.max(np.abs(loc["t"]))
        ef = np.sqrt(np.mean((c["t"] - ref["t"]) ** 2)) / np.max(np.abs(ref["t"]))
        rows.append((n, i, c["steps"], c["steps"] * c["grains"], c["wall"], c["unconv"], er, ef, np.max(c["t"])))
with open(f"{res}/fem_dem_tradeoff.csv", "w") as fh:
    fh.write("grains,I_uf,dem_steps,particle_steps,wall_s,relaxations_not_converged,err_relax,err_ref,peak_tau_Pa\n")
    for r in rows:
        fh.write(f"{r[0]},{r[1]},{r[2]},{r[3]},{r[4]:.2f},{r[5]},{r[6]:.5f},{r[7]:.5f},{r[8]:.1f}\n")
        print(r)
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
for n, st in zip(Ns, ["o-", "s-", "^-"]):
    sel = [r for r in rows if r[0] == n]
    ax[0].loglog([r[3] for r in sel], [max(r[7], 1e-4) for r in sel], st, label=f"{n} grains (vs 800, 0.002)")
    ax[0].loglog([r[3] for r in sel], [max(r[6], 1e-4) for r in sel], st.replace("-", "--"), alpha=0.6,
                 label=f"{n} grains (vs own 0.002)")
    for i in Is:
        ax[1].plot(d[n, i]["g"] * 100, d[n, i]["t"] / 1e3, label=f"N={n}, I_uf={i}", lw=1)
ax[0].set_xlabel("cost: DEM particle-steps"); ax[0].set_ylabel("RMS error of tau / peak")
ax[0].grid(alpha=0.3, which="both"); ax[0].legend(fontsize=7)
ax[1].set_xlabel("gamma (%)"); ax[1].set_ylabel("tau_xy (kPa)"); ax[1].grid(alpha=0.3); ax[1].legend(fontsize=6)
fig.tight_layout(); fig.savefig(f"{res}/fem_dem_tradeoff.png", dpi=120)
