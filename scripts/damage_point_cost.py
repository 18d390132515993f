#!/usr/bin/python3
"""Point-level cost of the orthotropic damage update per regularization (no mesh).

Runs build/tests/damage/damage_point_cost and writes results/damage_point_cost.{csv,md}.
Usage: /usr/bin/python3 scripts/damage_point_cost.py [BUILD_DIR]
"""
import csv, os, subprocess, sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build")
out = os.path.join(root, "results")
os.makedirs(out, exist_ok=True)
path = os.path.join(out, "damage_point_cost.csv")
subprocess.run([os.path.join(build, "tests", "damage", "damage_point_cost"), path], check=True)
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                        text=True).stdout.strip()
rows = list(csv.DictReader(open(path)))
with open(os.path.join(out, "damage_point_cost.md"), "w") as f:
    f.write("# Cost of the orthotropic damage update at the material point\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/damage_point_cost.py` (runs "
            "`build/tests/damage/damage_point_cost`, Release build) at commit `%s`, on the shared "
            "2-core development machine (other jobs running: ratios are indicative).\n\n" % commit)
    f.write("16000 plane-strain quadrature points (4000 'cells' of 4 points per `evaluate()`), material axes "
            "at 30 degrees, best of 15 interleaved repetitions. 'elastic': strains below the onset; "
            "'softening': every point on the softening branch (the worst case).\n\n")
    f.write("| state | method | qp updates / s | time / 'none' |\n|---|---|---|---|\n")
    for state in ("elastic", "softening"):
        none = [float(r["qp_updates_per_s"]) for r in rows if r["state"] == state and r["method"] == "none"][0]
        for r in rows:
            if r["state"] == state:
                f.write("| %s | %s | %.3g | %.3g |\n" % (state, r["method"], float(r["qp_updates_per_s"]),
                                                         none / float(r["qp_updates_per_s"])))
    f.write("\n'linear elastic (C:eps)' is a bare `SymmetricTensor<4,2> * SymmetricTensor<2,2>` on the same "
            "strains, with no material interface around it: a lower bound, not the lead's linear elastic "
            "material. The issue's targets (rescaling <= 1.3x, staggered nonlocal <= 2x the cost of `none`) are "
            "about whole finite-element steps on a 200x200 plate and need the solver; here `staggered nonlocal` "
            "is only the point-level hook (self weight 0.3 and a neighbours' share written into the committed "
            "state beforehand), without the neighbour sums a mesh-level operator adds.\n")
print("wrote results/damage_point_cost.{csv,md}")
