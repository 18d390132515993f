"""The staggered nonlocal operator through the whole solver on 1 and 2 ranks: prm/crack_band.prm
with N = 20 (the weakened element and its neighbourhood R straddle the partition boundary, so
ghost quadrature points enter the neighbours' share). Dissipated energy and reactions agree.
Both operators: the seed's average of the softening strain, and the average of the strain
('staggered nonlocal strain', session 24), whose field is non-zero at every point."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

for method in ["staggered nonlocal", "staggered nonlocal strain"]:
    sets = ["Scene/Crack band bar/Elements=20",
            "Material model/Orthotropic damage/Regularization=" + method]
    res = {}
    for ranks in [1, 2]:
        rc, so, se, out = run(prm_path("prm", "crack_band.prm"), sets=sets, ranks=ranks,
                              out=os.path.join(SCRATCH, "%s-np%d" % (method.replace(" ", "_"), ranks)))
        check(rc == 0, "%s, %d rank(s) run (rc=%d) %s" % (method, ranks, rc, se[-300:]))
        if rc == 0:
            res[ranks] = summary(out)
    if len(res) == 2:
        a, b = res[1]["metrics"]["dissipated_per_area"], res[2]["metrics"]["dissipated_per_area"]
        print("%s: dissipated per area: 1 rank %.10g, 2 ranks %.10g" % (method, a, b))
        check(a > 50., "%s: the crack dissipated energy (%.4g J/m^2)" % (method, a))
        check(abs(a - b) <= 1e-6 * abs(a), "%s: 1 and 2 ranks agree to 1e-6 (%.3e)" % (method, abs(a - b) / abs(a)))
        ea, eb = res[1]["energy"]["external"], res[2]["energy"]["external"]
        check(abs(ea - eb) <= 1e-5 * abs(ea), "%s: external work agrees to 1e-5 (%.10g vs %.10g)" % (method, ea, eb))
finish()
