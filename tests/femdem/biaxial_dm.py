"""prm/fem_dem_biaxial_dm.prm: example (d)'s scene with Dafalias-Manzari points (results/fem_dem_biaxial_dm.md).

- The coarse local run to 10 %: it completes, peaks near 4 % at the study's value and softens.
- The fine local run completes with the prm's Hardening denominator floor (1e-4); with the model's default (1e-7) it
  stops early on a point whose substepping stalls (the reason the prm sets the floor).
- The nonlocal weights' eigenvalue check: the prm's Gaussian (l = 3.375 mm cut at 3 l) on 16 x 42 has no negative
  eigenvalue and no warning; cut at 2 l (Nonlocal radius = 6.75 mm) the run warns and reports a bound below -5e-3.
Run: /usr/bin/python3 tests/femdem/biaxial_dm.py build/fracas SCRATCH
"""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import ROOT, SCRATCH, check, finish, run, summary  # noqa: E402

PRM = os.path.join(ROOT, "prm/fem_dem_biaxial_dm.prm")
S = "Scene/Fem dem biaxial"
N = "Material model/Nonlocal strain increment"


def curve(out):
    with open(os.path.join(out, "biaxial.csv")) as f:
        rows = list(csv.DictReader(f))
    return [float(r["axial_strain"]) for r in rows], [0.5 * (float(r["q_top"]) + float(r["q_bottom"])) for r in rows]


# coarse, local, to 10 %
rc, so, se, out = run(PRM, out=os.path.join(SCRATCH, "coarse"))
check(rc == 0, f"coarse local run exits 0 (rc {rc})")
m = summary(out)["metrics"]
check(not m["stopped_early"], "coarse local run reaches 10 %")
e, q = curve(out)
k = max(range(len(q)), key=lambda i: q[i])
print(f"coarse: peak q {q[k] / 1e3:.0f} kPa at {100 * e[k]:.2f} %, q at the end {q[-1] / 1e3:.0f} kPa")
check(abs(q[k] / 3.99e6 - 1) < 0.03, "peak q within 3 % of the study's 3995 kPa (results/fem_dem_biaxial_dm.md)")
check(0.03 < e[k] < 0.05, "the peak lies between 3 and 5 % axial strain")
check(q[-1] < 0.75 * q[k], "q has lost more than a quarter of its peak by 10 % (softening)")

# fine, local: the prm's floor against the model's default
fine = [f"{S}/Mesh=fine", f"{S}/Time step=1.3125e-4", f"{S}/Element output interval=228"]
rc, so, se, out = run(PRM, fine, out=os.path.join(SCRATCH, "fine"))
check(rc == 0 and not summary(out)["metrics"]["stopped_early"], "fine local run reaches 10 % with the prm's floor")
rc, so, se, out = run(PRM, fine + ["Material model/Dafalias manzari/Hardening denominator floor=1e-7"],
                      out=os.path.join(SCRATCH, "fine_default_floor"))
m = summary(out)["metrics"]
check(m["stopped_early"] and "too many substeps" in m.get("stop_reason", ""),
      "with the default floor the fine run stops early on a stalled substepping, and says so")

# the eigenvalue check of the nonlocal weights, on 16 x 42 (set-up and a few steps)
short = [f"{S}/Mesh=16x42", f"{S}/Time step=1e-4", f"{S}/Final axial strain=0.001", f"{S}/Loading time=0.00857",
         f"{S}/Regularization=nonlocal", "Material model/Model name=nonlocal strain increment"]
rc, so, se, out = run(PRM, short, out=os.path.join(SCRATCH, "nl_3l"))
b = summary(out)["metrics"]["nonlocal_weights_smallest_eigenvalue_bound"]
print(f"cut at 3 l: bound {b:.5f}")
check(rc == 0 and b > -1e-3 and "negative eigenvalue" not in so + se, "the prm's kernel: no negative eigenvalue, no warning")
rc, so, se, out = run(PRM, short + [f"{N}/Nonlocal radius=6.75e-3"], out=os.path.join(SCRATCH, "nl_2l"))
b = summary(out)["metrics"]["nonlocal_weights_smallest_eigenvalue_bound"]
print(f"cut at 2 l: bound {b:.5f}")
check(rc == 0 and b < -5e-3, "cut at 2 l: the bound is below -5e-3 (exact -0.0074, tests/nonlocal/operator.cc)")
check("negative eigenvalue" in so + se and f"{N}/Nonlocal radius" in so + se,
      "cut at 2 l: the warning names the parameter")
finish()
