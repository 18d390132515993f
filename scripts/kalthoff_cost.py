#!/usr/bin/python3
"""Cost of the two regularizations on the Kalthoff plate, measured side by side: prm/kalthoff.prm
on n x n cells to --end seconds (default: the full 90 us), runs alternating rescaling / staggered
nonlocal (--repeat times each, one after the other, one rank). With --baseline-fracas a third
variant runs the staggered nonlocal method with another build (e.g. an older commit) in the same
alternation, so that a change of the operator is measured side by side too.
Writes results/kalthoff_cost.{md,csv}.

    /usr/bin/python3 scripts/kalthoff_cost.py [--cells 200] [--end 9e-5] [--repeat 1] \
        [--baseline-fracas OLD/build/fracas --baseline-label "dense, 0f70637"]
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
ap.add_argument("--baseline-fracas", default=None)
ap.add_argument("--baseline-label", default="baseline build")
ap.add_argument("--cells", type=int, default=200)
ap.add_argument("--end", type=float, default=9e-5)
ap.add_argument("--repeat", type=int, default=1)
ap.add_argument("--csv", default=os.path.join(ROOT, "results", "kalthoff_cost.csv"))
ap.add_argument("--md", default=os.path.join(ROOT, "results", "kalthoff_cost.md"))
args = ap.parse_args()

variants = [("rescaling", "rescaling", args.fracas), ("staggered nonlocal", "staggered nonlocal", args.fracas)]
if args.baseline_fracas:
    variants.append(("staggered nonlocal (%s)" % args.baseline_label, "staggered nonlocal", args.baseline_fracas))
rows = []
for k in range(args.repeat):
    for label, method, exe in variants:
        out = os.path.join(ROOT, "output", "kalthoff_cost", "%s_%d" % (
            label.replace(" ", "_").replace("(", "").replace(")", "").replace(",", ""), k))
        cmd = [exe, os.path.join(ROOT, "prm", "kalthoff.prm"), "--output-dir", out,
               "--set", "Output/VTU frames=0", "--set", "Scene/Kalthoff/Cells=%d" % args.cells,
               "--set", "Scene/Kalthoff/End time=%g" % args.end,
               "--set", "Material model/Orthotropic damage/Regularization=%s" % method]
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        s = json.load(open(os.path.join(out, "summary.json")))
        m, t = s["metrics"], s["timers"]
        wall = m["wall_time"]
        # CPU split by the wall-clock shares of the timers (one rank, so the shares carry over).
        share = lambda key: t.get(key, 0.) / wall
        nl = s.get("nonlocal", {})
        rows.append(dict(variant=label, repeat=k, cells=s["cells"], steps=s["steps"], wall_s=wall, cpu_s=cpu,
                         cpu_setup_s=cpu * share("setup"), cpu_nonlocal_setup_s=cpu * share("nonlocal setup"),
                         cpu_nonlocal_prepass_s=cpu * share("nonlocal pre-pass"),
                         cpu_per_step_s=cpu * (1 - share("setup")) / s["steps"],
                         mean_neighbours=nl.get("mean_neighbours", float("nan")),
                         rows_summed_fraction=nl.get("mean_fraction_of_rows_summed", float("nan")),
                         crack_angle_initial_deg=m.get("crack_angle_initial_deg", float("nan")),
                         crack_angle_chord_deg=m.get("crack_angle_chord_deg", float("nan")),
                         dissipated=m.get("dissipated_energy", float("nan"))))
        print(rows[-1], flush=True)
with open(args.csv, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
labels = [v[0] for v in variants]
med = {l: statistics.median(r["cpu_s"] for r in rows if r["variant"] == l) for l in labels}
step = {l: statistics.median(r["cpu_per_step_s"] for r in rows if r["variant"] == l) for l in labels}
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                        cwd=ROOT).stdout.strip()
cmdline = "/usr/bin/python3 scripts/kalthoff_cost.py --cells %d --end %g --repeat %d" % (args.cells, args.end, args.repeat)
if args.baseline_fracas:
    cmdline += " --baseline-fracas %s --baseline-label \"%s\"" % (args.baseline_fracas, args.baseline_label)
# Keep the hand-written part of an existing file (from the first '## ... (hand-written)' heading).
handwritten = ""
if os.path.exists(args.md):
    old = open(args.md).read()
    at = [i for i, line in enumerate(old.splitlines(True)) if line.startswith("## ") and "hand-written" in line]
    if at:
        handwritten = "".join(old.splitlines(True)[at[0]:])
with open(args.md, "w") as f:
    f.write("# Kalthoff: cost of staggered nonlocal against rescaling, side by side\n\n")
    f.write("Produced by `%s` at commit `%s`: prm/kalthoff.prm on %dx%d cells to %g s, the variants run "
            "alternating one after the other on one rank. The machine is shared (2 cores, other jobs), "
            "so the ratios are of the CPU time of each run (user + system, getrusage), split into set-up, "
            "nonlocal set-up and nonlocal pre-pass by the wall-clock shares of their timers.\n\n"
            % (cmdline, commit, args.cells, args.cells, args.end))
    keys = list(rows[0].keys())
    f.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
    for r in rows:
        f.write("| " + " | ".join(("%.4g" % r[k]) if isinstance(r[k], float) else str(r[k]) for k in keys) + " |\n")
    f.write("\nRatios to rescaling (medians of CPU): ")
    f.write("; ".join("%s: whole run %.2f, per step %.2f" % (l, med[l] / med["rescaling"], step[l] / step["rescaling"])
                      for l in labels[1:]))
    f.write(" (target for staggered nonlocal: <= 1.5).\n")
    if handwritten:
        f.write("\n" + handwritten)
for l in labels[1:]:
    print("%s / rescaling: whole run %.3f, per step %.3f" % (l, med[l] / med["rescaling"], step[l] / step["rescaling"]))
