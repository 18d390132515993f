"""Four-point bending with the prm's default IMPL-EX stress integration (issue 5, third session):
1. coarse mesh, rescaling, to the end displacement 0.5 mm: no exit 3, one Newton iteration (one
   linear solve) per load step, the peak load against the implicit regression (coarse.py, 417.4 N
   at 0.179 mm) within 1 %, peak and dissipated energy against this test's own committed run
   (reference below), the crack columns between the loading points and the energy balance;
2. the brittle law of robustness.py (zero stress at strain 0.002), which the implicit path cannot
   follow past the peak (clean exit 3 there): IMPL-EX drives the beam through the snap-back to the
   failure of the cross-section (exit 0, end load below 2 % of the peak), no NaN in the history."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

B = 0.015
prm = prm_path("prm", "four_point_bending.prm")
# Reference: this test's run (1 rank) since the prm's 'Damage surface expansion = overflow
# weighted' (session 8). With eq. 4.30, at the commit that made IMPL-EX the prm default: 417.54 N at
# 0.1825 mm, 0.0799578 J (-0.04 %, the same, -0.09 %).
REF = {"peak_load_N": 417.717, "disp_at_peak_mm": 0.1825, "dissipated_J": 0.0800275}
IMPLICIT_PEAK = 417.432  # coarse.py

rc, so, se, out = run(prm, ["Output/VTU frames=0"], out=os.path.join(SCRATCH, "coarse_implex"))
check(rc == 0, "coarse IMPL-EX runs to the end (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    s = summary(out)
    h, c = history(out)
    d = [-x * 1e3 for x in c["load_point_uy"]]
    P = [-x * B for x in c["reaction_load_y"]]
    i = max(range(len(P)), key=lambda k: P[k])
    diss = s["energy"]["dissipated"] * B
    print("peak %.3f N at %.4f mm, dissipated %.6g J to %.3f mm, %d Newton iterations in %d steps"
          % (P[i], d[i], diss, d[-1], s["newton_iterations"], s["steps"]))
    check(abs(d[-1] - 0.5) < 1e-9, "reached 0.5 mm (%.4f)" % d[-1])
    check(s["cutbacks"] == 0 and s["newton_iterations"] <= s["steps"],
          "one linear problem per load step: %d iterations in %d steps, %d cut-backs"
          % (s["newton_iterations"], s["steps"], s["cutbacks"]))
    check(abs(P[i] / IMPLICIT_PEAK - 1) < 0.01, "peak %.2f N within 1 %% of the implicit %.2f N" % (P[i], IMPLICIT_PEAK))
    check(abs(P[i] / REF["peak_load_N"] - 1) < 0.005, "peak %.3f N vs reference %.2f N (0.5 %%)" % (P[i], REF["peak_load_N"]))
    check(abs(d[i] - REF["disp_at_peak_mm"]) < 0.005, "displacement at peak %.4f vs %.4f mm" % (d[i], REF["disp_at_peak_mm"]))
    check(abs(diss / REF["dissipated_J"] - 1) < 0.02, "dissipated %.5g J vs reference %.5g J (2 %%)" % (diss, REF["dissipated_J"]))
    m = s["metrics"]
    cracks = crack_columns(out)
    print("crack columns at x =", ", ".join("%.2f mm" % (x * 1e3) for x in cracks))
    check(len(cracks) > 0 and all(m["x_load_left"] - 1e-6 <= x <= m["x_load_right"] + 1e-6 for x in cracks),
          "every crack column lies between the loading points, plates included")
    check(s["energy_balance_error_max"] < 1e-3, "energy balance %.2e" % s["energy_balance_error_max"])

rc, so, se, out = run(prm, ["Output/VTU frames=0",
                            "Material model/Orthotropic damage/Failure effective strains=0.002, 0.002, 0.002",
                            "Material model/Orthotropic damage/Piecewise linear law=7.6470588235294e-4:6.5e6, 0.002:0"],
                      out=os.path.join(SCRATCH, "brittle_implex"))
check(rc == 0, "brittle beam with IMPL-EX runs to the end (rc=%d) %s" % (rc, se[-300:]))
if os.path.exists(os.path.join(out, "history.csv")):
    h, c = history(out)
    check(all(math.isfinite(x) for col in c.values() for x in col), "history.csv has no NaN/inf")
    P = [-x * B for x in c["reaction_load_y"]]
    print("brittle: peak %.2f N, end load %.3f N at %.3f mm" % (max(P), P[-1], -c["load_point_uy"][-1] * 1e3))
    if rc == 0:
        check(P[-1] < 0.02 * max(P), "the cross-section has failed: end load %.3f N below 2 %% of the peak" % P[-1])
finish()
