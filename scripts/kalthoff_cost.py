#!/usr/bin/python3
"""Cost of the two regularizations on the Kalthoff plate, measured side by side: prm/kalthoff.prm
on n x n cells, shortened to --end seconds, runs alternating rescaling / staggered nonlocal
(--repeat times each, one after the other, one rank). Writes results/kalthoff_cost.{md,csv}.

    /usr/bin/python3 scripts/kalthoff_cost.py [--cells 200] [--end 1e-5] [--repeat 2]
"""
import argparse
import csv
import json
import os
import resource
import statistics
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
ap.add_argument("--cells", type=int, default=200)
ap.add_argument("--end", type=float, default=1e-5)
ap.add_argument("--repeat", type=int, default=2)
args = ap.parse_args()
methods = ["rescaling", "staggered nonlocal"]
rows = []
for k in range(args.repeat):
    for method in methods:
        out = os.path.join(ROOT, "output", "kalthoff_cost", "%s_%d" % (method.replace(" ", "_"), k))
        cmd = [args.fracas, os.path.join(ROOT, "prm", "kalthoff.prm"), "--output-dir", out,
               "--set", "Output/VTU frames=0", "--set", "Scene/Kalthoff/Cells=%d" % args.cells,
               "--set", "Scene/Kalthoff/End time=%g" % args.end,
               "--set", "Material model/Orthotropic damage/Regularization=%s" % method]
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        s = json.load(open(os.path.join(out, "summary.json")))
        wall = s["metrics"]["wall_time"]
        setup_share = s["timers"].get("setup", 0.) / wall
        # CPU of the set-up and of the steps, split by the wall-clock share of the setup timer;
        # the full run (90 us) is extrapolated from the steps' CPU per step.
        steps_full = s["steps"] * 9e-5 / args.end
        cpu_setup, cpu_steps = cpu * setup_share, cpu * (1 - setup_share)
        rows.append(dict(method=method, repeat=k, cells=s["cells"], steps=s["steps"], wall_s=wall,
                         cpu_s=cpu, cpu_setup_s=cpu_setup, cpu_per_step_s=cpu_steps / s["steps"],
                         cpu_full_run_estimate_s=cpu_setup + cpu_steps / s["steps"] * steps_full))
        print(rows[-1], flush=True)
with open(os.path.join(ROOT, "results", "kalthoff_cost.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
med = {m: statistics.median(r["cpu_s"] for r in rows if r["method"] == m) for m in methods}
step = {m: statistics.median(r["cpu_per_step_s"] for r in rows if r["method"] == m) for m in methods}
full = {m: statistics.median(r["cpu_full_run_estimate_s"] for r in rows if r["method"] == m) for m in methods}
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                        cwd=ROOT).stdout.strip()
with open(os.path.join(ROOT, "results", "kalthoff_cost.md"), "w") as f:
    f.write("# Kalthoff: cost of staggered nonlocal against rescaling, side by side\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_cost.py --cells %d --end %g --repeat %d` at "
            "commit `%s`: prm/kalthoff.prm on %dx%d cells, shortened to %g s (the full 90 us runs did not "
            "fit the session on the shared machine), runs alternating one after the other on one rank "
            "(the machine was shared with other jobs and heavily loaded, so wall times mean little: "
            "the ratios are of the CPU time of each run, user + system, from getrusage; the "
            "set-up, which includes the nonlocal neighbour search, is split off by the wall-clock "
            "share of its timer, and the full 90 us run is extrapolated from the CPU per step).\n\n"
            % (args.cells, args.end, args.repeat, commit, args.cells, args.cells, args.end))
    keys = list(rows[0].keys())
    f.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
    for r in rows:
        f.write("| " + " | ".join(("%.4g" % r[k]) if isinstance(r[k], float) else str(r[k]) for k in keys) + " |\n")
    f.write("\nRatios nonlocal / rescaling (medians): CPU of the short run %.2f; CPU per step %.2f; "
            "estimated CPU of the full 90 us run %.2f (target <= 1.5).\n"
            % (med["staggered nonlocal"] / med["rescaling"], step["staggered nonlocal"] / step["rescaling"],
               full["staggered nonlocal"] / full["rescaling"]))
print("ratios %.3f %.3f %.3f" % (med["staggered nonlocal"] / med["rescaling"],
                                 step["staggered nonlocal"] / step["rescaling"],
                                 full["staggered nonlocal"] / full["rescaling"]))
