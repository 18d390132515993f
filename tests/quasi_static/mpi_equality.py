"""The quasi-static Newton integrator on 2 ranks gives the 1-rank history: the coarse four-point
bending beam (prm/four_point_bending.prm) into damage (0.12 mm, damage starts at about 0.07 mm;
ten load steps of 0.1) with staggered nonlocal
regularization (ghost quadrature points, distributed KLU) and, with rescaling, GMRES + ML AMG.
Same load steps; every column within 1e-6 of its largest magnitude (Newton stops at a tolerance,
so round-off of the partitioned sums can change the last iterate slightly). The nonlocal case also
checks the operator's resolution report (self weights in summary.json, the warning of the coarse mesh)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

base = ["Boundary conditions/Prescribed displacement=load: y = -1.2e-4", "Output/VTU frames=0",
        "Time integrator/Quasi-static newton/Initial step=0.1",
        "Time integrator/Quasi-static newton/Maximum step=0.1",
        "Material model/Orthotropic damage/Stress integration=implicit"]
cases = {
    "nonlocal_klu": base + ["Material model/Orthotropic damage/Regularization=staggered nonlocal"],
    "rescaling_gmres": base + ["Time integrator/Quasi-static newton/Linear solver=gmres"],
}
for name, sets in cases.items():
    prm = prm_path("prm", "four_point_bending.prm")
    r1 = run(prm, sets, out=os.path.join(SCRATCH, name + "-np1"))
    r2 = run(prm, sets, out=os.path.join(SCRATCH, name + "-np2"), ranks=2)
    check(r1[0] == 0 and r2[0] == 0, "%s runs on 1 and 2 ranks (rc %d, %d) %s" % (name, r1[0], r2[0], r2[2][-300:]))
    if r1[0] or r2[0]:
        continue
    check(summary(r2[3])["ranks"] == 2, "%s: the second run used 2 ranks" % name)
    if name == "nonlocal_klu":
        # The operator's resolution report: the self weights over all points (the same on any
        # number of ranks); the coarse mesh (R/h = 1.04) hardly averages and is warned about.
        n1, n2 = summary(r1[3])["nonlocal"], summary(r2[3])["nonlocal"]
        check(0.2 < n1["self_weight_mean"] < 0.3 and n1["self_weight_min"] <= n1["self_weight_mean"] <= n1["self_weight_max"] <= 1.,
              "self weight mean %.4f (min %.4f, max %.4f)" % (n1["self_weight_mean"], n1["self_weight_min"], n1["self_weight_max"]))
        check(all(abs(n1[k] - n2[k]) <= 1e-12 for k in ("self_weight_mean", "self_weight_min", "self_weight_max")),
              "self weights reported alike on 1 and 2 ranks")
        check("hardly averages on this mesh" in r1[1] and "Nonlocal radius" in r1[1],
              "the coarse mesh's poorly resolved average is warned about, naming the parameter")
    h1, c1 = history(r1[3])
    h2, c2 = history(r2[3])
    check(h1 == h2 and len(c1["time"]) == len(c2["time"]), "%s: same columns and load steps" % name)
    worst, where = 0.0, ""
    for col in h1:
        if col in ("newton_iterations", "linear_iterations", "residual", "energy_error"):
            continue
        scale = max(max(abs(x) for x in c1[col]), 1e-300)
        if col.startswith("reaction_"):  # the x reactions are ~0 (statically determinate): use the force scale
            scale = max(scale, max(abs(x) for x in c1["reaction_load_y"]))
        d = max(abs(a - b) for a, b in zip(c1[col], c2[col])) / scale
        if d > worst:
            worst, where = d, col
    check(worst < 1e-6, "%s: largest relative difference %.2e (column %s)" % (name, worst, where or "-"))
    peak = max(-x for x in c1["reaction_load_y"]) * 0.015
    print("%s: peak load %.2f N" % (name, peak))
finish()
