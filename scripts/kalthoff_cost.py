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
        subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
        s = json.load(open(os.path.join(out, "summary.json")))
        rows.append(dict(method=method, repeat=k, cells=s["cells"], steps=s["steps"],
                         wall_s=s["metrics"]["wall_time"], qp_updates_per_s=s.get("qp_updates_per_s", float("nan"))))
        print(rows[-1], flush=True)
with open(os.path.join(ROOT, "results", "kalthoff_cost.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
med = {m: statistics.median(r["wall_s"] for r in rows if r["method"] == m) for m in methods}
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                        cwd=ROOT).stdout.strip()
with open(os.path.join(ROOT, "results", "kalthoff_cost.md"), "w") as f:
    f.write("# Kalthoff: cost of staggered nonlocal against rescaling, side by side\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_cost.py --cells %d --end %g --repeat %d` at "
            "commit `%s`: prm/kalthoff.prm on %dx%d cells, shortened to %g s (the full 90 us runs did not "
            "fit the session on the shared machine), runs alternating one after the other on one rank "
            "(the machine was shared with other jobs: the ratio, not the absolute times, is the "
            "result; the nonlocal set-up, the neighbour search, is included).\n\n"
            % (args.cells, args.end, args.repeat, commit, args.cells, args.cells, args.end))
    f.write("| method | repeat | cells | steps | wall_s | qp_updates_per_s |\n|---|---|---|---|---|---|\n")
    for r in rows:
        f.write("| %s | %d | %d | %d | %.2f | %.4g |\n" % (r["method"], r["repeat"], r["cells"], r["steps"],
                                                         r["wall_s"], r["qp_updates_per_s"]))
    f.write("\nMedian wall time: rescaling %.2f s, staggered nonlocal %.2f s; ratio nonlocal / rescaling "
            "= %.2f (target <= 1.5).\n" % (med["rescaling"], med["staggered nonlocal"],
                                           med["staggered nonlocal"] / med["rescaling"]))
print("ratio %.3f" % (med["staggered nonlocal"] / med["rescaling"]))
