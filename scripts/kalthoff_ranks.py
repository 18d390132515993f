#!/usr/bin/python3
"""Issue 4: `mpirun -np 2` on the Kalthoff plate gives the same crack as one rank. Runs
prm/kalthoff.prm on n x n cells (default 100, the staggered nonlocal default of the prm; any
--set passes through) on 1 and on 2 ranks and compares the crack metrics of summary.json and the
crack path. Writes results/kalthoff_ranks.{md,csv}.

    /usr/bin/python3 scripts/kalthoff_ranks.py [--cells 100] [--set "Material model/...=..."]
"""
import argparse
import csv
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
ap.add_argument("--cells", type=int, default=100)
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--csv", default=os.path.join(ROOT, "results", "kalthoff_ranks.csv"))
ap.add_argument("--md", default=os.path.join(ROOT, "results", "kalthoff_ranks.md"))
args = ap.parse_args()

keys = ["crack_angle_initial_deg", "crack_angle_chord_deg", "crack_angle_near_deg",
        "crack_initiation_time", "peak_crack_speed_over_cR", "eroded_cells", "crack_cells",
        "dissipated_energy", "wall_time"]
runs = {}
for ranks in (1, 2):
    out = os.path.join(ROOT, "output", "kalthoff_ranks", "np%d" % ranks)
    cmd = [args.fracas, os.path.join(ROOT, "prm", "kalthoff.prm"), "--output-dir", out,
           "--set", "Output/VTU frames=0", "--set", "Scene/Kalthoff/Cells=%d" % args.cells]
    for s in args.set:
        cmd += ["--set", s]
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
    s = json.load(open(os.path.join(out, "summary.json")))
    path = open(os.path.join(out, "crack_path.csv")).read()
    runs[ranks] = dict(metrics=s["metrics"], path=path, method=s.get("material", ""))

rows = []
for k in keys:
    a, b = runs[1]["metrics"].get(k), runs[2]["metrics"].get(k)
    rel = abs(a - b) / max(abs(a), 1e-300) if a is not None and b is not None else float("nan")
    rows.append(dict(metric=k, one_rank=a, two_ranks=b, rel_diff=rel))
same_path = runs[1]["path"] == runs[2]["path"]
with open(args.csv, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=["metric", "one_rank", "two_ranks", "rel_diff"])
    w.writeheader()
    w.writerows(rows)
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                        cwd=ROOT).stdout.strip()
dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                       text=True, cwd=ROOT).stdout.strip()
da = abs(runs[1]["metrics"]["crack_angle_initial_deg"] - runs[2]["metrics"]["crack_angle_initial_deg"])
dc = abs(runs[1]["metrics"]["crack_angle_chord_deg"] - runs[2]["metrics"]["crack_angle_chord_deg"])
with open(args.md, "w") as f:
    f.write("# Kalthoff: one rank against two ranks\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_ranks.py --cells %d%s` at commit `%s`%s: "
            "prm/kalthoff.prm (its default regularization unless a --set says otherwise) run with "
            "`build/fracas` and with `mpirun -np 2 build/fracas`.\n\n"
            % (args.cells, "".join(' --set "%s"' % s for s in args.set), commit,
               " (with uncommitted changes)" if dirty else ""))
    f.write("| metric | 1 rank | 2 ranks | relative difference |\n|---|---|---|---|\n")
    for r in rows:
        f.write("| %s | %.10g | %.10g | %.2g |\n" % (r["metric"], r["one_rank"], r["two_ranks"], r["rel_diff"]))
    f.write("\nCrack path (crack_path.csv) identical on 1 and 2 ranks: **%s**. Difference of the initial "
            "angle %.3g deg, of the chord angle %.3g deg (issue 4 asks for at most 0.5 deg). Wall "
            "times are of a shared 2-core machine.\n" % ("yes" if same_path else "no", da, dc))
print(open(args.md).read())
raise SystemExit(0 if da <= 0.5 and dc <= 0.5 else 1)
