#!/usr/bin/env python3
"""Kalthoff plate, staggered nonlocal (R = 3 mm) with the over-nonlocal factor m of
'Material model/Orthotropic damage/Over-nonlocal factor' (m = 1: the seed's operator).
Does a mixture (1 - m) k_s + m <k_s> with m > 1 bring the initial crack angle to 70 +- 5 deg on
every mesh (issue 4)? Runs prm/kalthoff.prm on the structured meshes for each m, one rank, and
writes results/kalthoff_over_nonlocal.{csv,md,png}.

    /usr/bin/python3 scripts/kalthoff_over_nonlocal.py [--fracas build/fracas] [--meshes 50,100,200]
        [--factors 1,1.5,2] [--out output/kalthoff_over_nonlocal] [--reuse]
"""
import argparse, csv, json, os, subprocess, sys, time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("--fracas", default="build/fracas")
ap.add_argument("--meshes", default="50,100,200")
ap.add_argument("--factors", default="1,1.5,2")
ap.add_argument("--out", default="output/kalthoff_over_nonlocal")
ap.add_argument("--results", default="results")
ap.add_argument("--reuse", action="store_true", help="reuse summary.json files already in --out")
a = ap.parse_args()

rows = []
for n in [int(x) for x in a.meshes.split(",")]:
    for m in a.factors.split(","):
        d = os.path.join(a.out, f"n{n}_m{m}")
        s = os.path.join(d, "summary.json")
        if not (a.reuse and os.path.exists(s)):
            cmd = [a.fracas, "prm/kalthoff.prm", "--output-dir", d,
                   "--set", f"Scene/Kalthoff/Cells={n}",
                   "--set", "Material model/Orthotropic damage/Regularization=staggered nonlocal",
                   "--set", f"Material model/Orthotropic damage/Over-nonlocal factor={m}",
                   # the model of this study (before session 14's default): isotropic, strain-driven
                   "--set", "Material model/Orthotropic damage/Effective strain=principal strains",
                   "--set", "Material model/Orthotropic damage/Isotropic damage=true"]
            t0 = time.time()
            r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if r.returncode != 0:
                sys.exit(f"run {d} failed (exit {r.returncode}): {r.stderr[-2000:]}")
            print(f"{d}: {time.time() - t0:.1f} s", flush=True)
        j = json.load(open(s))
        met = j["metrics"]
        rows.append(dict(mesh=f"{n}x{n}", over_nonlocal_factor=float(m),
                         crack_angle_near_deg=met["crack_angle_near_deg"],
                         crack_angle_initial_deg=met["crack_angle_initial_deg"],
                         crack_angle_chord_deg=met["crack_angle_chord_deg"],
                         eroded_cells=met["eroded_cells"],
                         wall_s=float(j.get("wall_time_s", float("nan")))))

os.makedirs(a.results, exist_ok=True)
keys = list(rows[0].keys())
with open(os.path.join(a.results, "kalthoff_over_nonlocal.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys)
    w.writeheader()
    for r in rows:
        w.writerow(r)

fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
for m in sorted(set(r["over_nonlocal_factor"] for r in rows)):
    sel = [r for r in rows if r["over_nonlocal_factor"] == m]
    n = [int(r["mesh"].split("x")[0]) for r in sel]
    ax[0].plot(n, [r["crack_angle_initial_deg"] for r in sel], "o-", label=f"m = {m:g}")
    ax[1].plot(n, [r["crack_angle_chord_deg"] for r in sel], "o-", label=f"m = {m:g}")
for k, t in enumerate(["initial angle (20 mm fit)", "chord angle"]):
    ax[k].axhspan(65, 75, color="0.9")
    ax[k].set_xscale("log")
    ax[k].set_xticks([int(r["mesh"].split("x")[0]) for r in rows if r["over_nonlocal_factor"] == rows[0]["over_nonlocal_factor"]])
    ax[k].get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax[k].minorticks_off()
    ax[k].set_xlabel("cells per side")
    ax[k].set_ylabel("deg from the notch axis")
    ax[k].set_title(t)
ax[0].legend()
fig.tight_layout()
fig.savefig(os.path.join(a.results, "kalthoff_over_nonlocal.png"), dpi=120)

commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
with open(os.path.join(a.results, "kalthoff_over_nonlocal.md"), "w") as f:
    f.write("# Kalthoff plate: the over-nonlocal factor m (issue 4)\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_over_nonlocal.py " + " ".join(sys.argv[1:]) +
            f"` at commit `{commit}`, one rank, on the shared 2-core machine (wall times indicative).\n\n")
    f.write("Staggered nonlocal, R = 3 mm, the seed's data (prm/kalthoff.prm); the law is driven by "
            "(1 - m) k_s + m <k_s> (m = 1: the seed's operator). Angles from the notch axis as in "
            "results/kalthoff.md (near: 10 mm fit, initial: 20 mm fit, chord: tip to the path's end).\n\n")
    f.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
    for r in rows:
        f.write("| " + " | ".join(f"{r[k]:.4g}" if isinstance(r[k], float) else str(r[k]) for k in keys) + " |\n")
    f.write("\nFigure: `kalthoff_over_nonlocal.png`.\n")
print("wrote", os.path.join(a.results, "kalthoff_over_nonlocal.{csv,md,png}"))
