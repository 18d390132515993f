#!/usr/bin/python3
"""Cost of the damage model and its regularization operators over linear elasticity, side by
side on the same 200 x 200 plate (prm/regularization_cost.prm, issue 3). Runs the four cases in
turn, --rounds times (interleaved, so that load changes on a shared machine hit all alike), and
keeps each case's best qp_updates_per_s. Writes results/regularization_cost.csv
(method,cells,qp_updates_per_s,ratio_to_none) and results/regularization_cost.md.
ratio_to_none = cost per point update relative to the damage model with Regularization = none,
i.e. qp_updates_per_s(none) / qp_updates_per_s(method).

    /usr/bin/python3 scripts/regularization_cost.py [--fracas build/fracas] [--rounds 2]
"""
import argparse
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [("linear elastic", ["Material model/Model name=linear elastic"]),
         ("none", ["Material model/Orthotropic damage/Regularization=none"]),
         ("rescaling", ["Material model/Orthotropic damage/Regularization=rescaling"]),
         ("staggered nonlocal", ["Material model/Orthotropic damage/Regularization=staggered nonlocal"])]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--cells", type=int, default=200)
    ap.add_argument("--scratch", default="/tmp/fracas-regularization-cost")
    ap.add_argument("--results", default=os.path.join(ROOT, "results"))
    a = ap.parse_args()
    best, info = {}, {}
    for rnd in range(a.rounds):
        for name, sets in CASES:
            out = os.path.join(a.scratch, name.replace(" ", "_"))
            cmd = [a.fracas, os.path.join(ROOT, "prm", "regularization_cost.prm"), "--output-dir", out,
                   "--set", "Scene/Box/Cells=%d, %d" % (a.cells, a.cells)]
            for s in sets:
                cmd += ["--set", s]
            p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
            if p.returncode != 0:
                sys.exit("fracas failed for %s:\n%s\n%s" % (name, p.stdout[-2000:], p.stderr[-2000:]))
            with open(os.path.join(out, "summary.json")) as f:
                s = json.load(f)
            q = s["qp_updates_per_s"]
            print("round %d %-20s qp_updates_per_s = %.4g  dissipated = %.4g J" %
                  (rnd, name, q, s["energy"]["dissipated"]))
            best[name] = max(best.get(name, 0.), q)
            info[name] = s
    cells = a.cells * a.cells
    os.makedirs(a.results, exist_ok=True)
    with open(os.path.join(a.results, "regularization_cost.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["method", "cells", "qp_updates_per_s", "ratio_to_none"])
        for name, _ in CASES:
            w.writerow([name, cells, "%.6g" % best[name], "%.4f" % (best["none"] / best[name])])
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=ROOT).stdout.strip()
    with open(os.path.join(a.results, "regularization_cost.md"), "w") as f:
        f.write("# Cost of the regularization operators\n\n")
        f.write("Produced by `/usr/bin/python3 scripts/regularization_cost.py --rounds %d` at commit `%s`, "
                "one process, one core of a shared 2-core machine.\n\n" % (a.rounds, commit))
        f.write("`prm/regularization_cost.prm`: %d x %d plate (2x2 Gauss points per cell), 100 explicit "
                "steps of uniform uniaxial straining through the onset (most updates on the softening "
                "branch); staggered nonlocal with R = 2.5 cell sizes. qp_updates_per_s is from "
                "summary.json (the integrator's internal-force timer: strain, material update, force "
                "assembly, and the nonlocal pre-pass with its ghost exchange). Best of %d interleaved "
                "rounds per case. ratio_to_none = cost per update relative to the damage model with "
                "`none`.\n\n" % (a.cells, a.cells, a.rounds))
        f.write("| method | qp updates / s | cost / cost(none) | cost / cost(linear elastic) |\n|---|---|---|---|\n")
        for name, _ in CASES:
            f.write("| %s | %.4g | %.3f | %.3f |\n" % (name, best[name], best["none"] / best[name],
                                                       best["linear elastic"] / best[name]))
        f.write("\nTargets (issue 3): rescaling <= 1.3 x and staggered nonlocal <= 2 x the cost of none: "
                "rescaling %.3f x, staggered nonlocal %.3f x.\n" %
                (best["none"] / best["rescaling"], best["none"] / best["staggered nonlocal"]))


if __name__ == "__main__":
    main()
