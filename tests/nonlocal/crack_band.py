"""Crack-band regression (fast, two meshes of prm/crack_band.prm): with rescaling the dissipated
energy per crack section is G_f within 2 % on N = 10 and 40; with none it is h_e G_f / h_ref
(falls with the element size, 4x between the meshes); staggered nonlocal: the two meshes agree
within 5 %. The full study is scripts/crack_band.py (results/crack_band.md).
Regression of the frozen damage coordinate system (source/material/orthotropic_damage_model.cc):
'none' on 80 elements snaps back dynamically; the cracked element closes and reopens, and with
the DCS following the trial effective strain on those elastic steps the crack healed in
compression, the bar shattered (all 80 cells eroded), the dissipation went negative
(D/(A G_f) = -0.88 to -1.2) and the energy balance was off by 0.2. Now: one element dissipates
h_e G_f / h_ref and the balance closes."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

GF, L, HREF = 100.0, 0.1, 0.025
values = {}
for method in ["rescaling", "none", "staggered nonlocal"]:
    for n in [10, 40]:
        rc, so, se, out = run(prm_path("prm", "crack_band.prm"),
                              sets=["Scene/Crack band bar/Elements=%d" % n,
                                    "Material model/Orthotropic damage/Regularization=" + method],
                              out=os.path.join(SCRATCH, "%s-%d" % (method.replace(" ", "_"), n)))
        check(rc == 0, "%s N=%d runs (rc=%d) %s" % (method, n, rc, se[-300:]))
        if rc != 0:
            continue
        s = summary(out)
        r = s["metrics"]["dissipated_per_area"] / GF
        values[(method, n)] = r
        print("%s N=%d: D/(A G_f) = %.4f" % (method, n, r))
        # The scene's sum over points agrees with the integrator's dissipated energy.
        tot = s["energy"]["dissipated"] / s["metrics"]["crack_section"] / GF
        check(abs(tot - r) < 0.01 * max(abs(r), 1e-12) + 1e-9, "scene and integrator agree (%.6f vs %.6f)" % (r, tot))
        check(s["energy_balance_error_max"] < 0.05, "energy balance %.2e < 5 %%" % s["energy_balance_error_max"])
for n in [10, 40]:
    if ("rescaling", n) in values:
        check(abs(values[("rescaling", n)] - 1) < 0.02, "rescaling N=%d within 2 %% of G_f" % n)
    if ("none", n) in values:
        h = L / n
        expect = h / HREF  # D/A = h g = h G_f / h_ref: the local law's energy in one element
        check(abs(values[("none", n)] / expect - 1) < 0.05,
              "none N=%d: %.4f vs h/h_ref = %.4f (within 5 %%)" % (n, values[("none", n)], expect))
# The snap-back case (see the docstring): before the fix energy error 0.21, 80 eroded cells.
rc, so, se, out = run(prm_path("prm", "crack_band.prm"),
                      sets=["Scene/Crack band bar/Elements=80",
                            "Material model/Orthotropic damage/Regularization=none"],
                      out=os.path.join(SCRATCH, "none-80"))
check(rc == 0, "none N=80 runs (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    s = summary(out)
    r = s["metrics"]["dissipated_per_area"] / GF
    print("none N=80: D/(A G_f) = %.4f, energy error %.2e, eroded %d" %
          (r, s["energy_balance_error_max"], s["eroded_cells"]))
    check(s["energy_balance_error_max"] < 0.02, "none N=80: energy balance %.2e < 2 %%" % s["energy_balance_error_max"])
    check(abs(r / (L / 80 / HREF) - 1) < 0.15, "none N=80: %.4f vs h/h_ref = %.4f (within 15 %%)" % (r, L / 80 / HREF))
    check(s["eroded_cells"] <= 2, "none N=80: the bar breaks once (%d eroded cells)" % s["eroded_cells"])
if ("none", 10) in values and ("none", 40) in values:
    check(values[("none", 40)] < 0.35 * values[("none", 10)], "none falls with the element size")
if ("staggered nonlocal", 10) in values and ("staggered nonlocal", 40) in values:
    a, b = values[("staggered nonlocal", 10)], values[("staggered nonlocal", 40)]
    check(abs(a - b) / (0.5 * (a + b)) < 0.05, "staggered nonlocal N=10 vs 40 within 5 %% (%.4f, %.4f)" % (a, b))
finish()
