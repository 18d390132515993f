#!/usr/bin/env python3
"""Adaptive fidelity table and plot (scripts/fem_dem_adaptive.sh): footing stress against settlement
for all DEM, adaptive and all elastic; response_rel_diff = max over increments of
|p_mode - p_all_dem| / max |p_all_dem - p0| (p0 the initial footing stress, so the measure is relative
to the load carried beyond the initial state). wall_s: the loading phase (the packing and the stiffness
probes, the same in every mode, are excluded and reported separately)."""
import csv, json, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, res = sys.argv[1], sys.argv[2]
modes = ["all_dem", "adaptive", "all_elastic"]
data = {}
for m in modes:
    with open(f"{out}/{m}/history.csv") as fh:
        r = list(csv.DictReader(fh))
    s = json.load(open(f"{out}/{m}/summary.json"))
    data[m] = dict(e=np.array([float(x["strain"]) for x in r]), p=np.array([float(x["response"]) for x in r]),
                   share=np.array([float(x["dem_share"]) for x in r]), npts=int(r[-1]["dem_points"]),
                   wall=s["timers"]["wall_seconds"] - s["timers"]["preparation_seconds"],
                   prep=s["timers"]["preparation_seconds"], steps=s["metrics"]["dem_steps"])
ref = data["all_dem"]
p0 = -416e3
scale = np.max(np.abs(ref["p"] - p0))
with open(f"{res}/adaptive_fidelity.csv", "w") as fh:
    fh.write("case,mode,dem_points_final,wall_s,response_rel_diff\n")
    for m in modes:
        d = data[m]
        rel = np.max(np.abs(d["p"] - ref["p"])) / scale
        d["rel"] = rel
        fh.write(f"footing 4x2x1,{m},{d['npts']},{d['wall']:.2f},{rel:.5f}\n")
        print(f"{m}: DEM points final {d['npts']}/8, loading wall {d['wall']:.1f} s (prep {d['prep']:.1f} s), "
              f"DEM steps {d['steps']}, response rel diff {rel:.4f}, cost ratio all_dem/this "
              f"{ref['wall']/d['wall']:.2f}, DEM-step ratio {ref['steps']/max(d['steps'],1):.2f}")
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
for m, st in zip(modes, ["k-", "r--", "b:"]):
    d = data[m]
    ax[0].plot(d["e"] * 100, -d["p"] / 1e3, st, label=m)
    ax[1].plot(d["e"] * 100, d["share"], st, label=m)
ax[0].set_xlabel("footing settlement / height (%)"); ax[0].set_ylabel("mean footing pressure (kPa)")
ax[1].set_xlabel("footing settlement / height (%)"); ax[1].set_ylabel("share of DEM points")
for a in ax:
    a.grid(alpha=0.3); a.legend()
fig.tight_layout(); fig.savefig(f"{res}/adaptive_fidelity.png", dpi=120)
