"""Robustness of the four-point bending run at the extremes (issue 5):
1. an element much larger than the rescaled law admits (coarse 2.5 mm mesh, h_ref = 0.1 mm, so
   h_max = h_ref (1 + E/|E_t|max) = 2.08 mm) is refused: exit 2 and a message naming the
   parameter and the admissible size;
2. a run driven towards the failure of a cross-section ends cleanly: exit 0 (converged with the
   residual stiffness 1e-4) or exit 3 with a clear message, and no NaN anywhere in history.csv.
   For a fast test the law is made brittle (onset 6.5 MPa, zero stress at strain 0.002) and the
   plates driven to 0.5 mm; measured: a clean exit 3 at the peak (0.114 mm, 297 N), where the
   brittle beam snaps back. (The seed's law has a long tail: at 0.83 mm the load is still 32 %
   of the peak, Newton converging in 3-4 iterations per step; a run to full section failure
   takes several mm and is too slow for the fast suite.)"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

prm = prm_path("prm", "four_point_bending.prm")
rc, so, se, out = run(prm, ["Material model/Orthotropic damage/Reference element size=1e-4", "Output/VTU frames=0"],
                      out=os.path.join(SCRATCH, "too_large"))
msg = so + se
check(rc == 2, "too large an element: exit 2 (got %d)" % rc)
check("Reference element size" in msg and "too large" in msg and "admissible" in msg,
      "the message names the parameter and the admissible size: %s" % msg.strip().splitlines()[-1][:300] if msg.strip() else "no message")

rc, so, se, out = run(prm, ["Boundary conditions/Prescribed displacement=load: y = -5e-4", "Output/VTU frames=1",
                            "Material model/Orthotropic damage/Failure effective strains=0.002, 0.002, 0.002",
                            "Material model/Orthotropic damage/Piecewise linear law=7.6470588235294e-4:6.5e6, 0.002:0",
                            "Time integrator/Quasi-static newton/Maximum step=0.02",
                            # the implicit path and steps this case was written for (the prm's
                            # default is IMPL-EX now; its full-damage run: implex.py)
                            "Material model/Orthotropic damage/Stress integration=implicit",
                            "Time integrator/Quasi-static newton/Initial step=0.005"],
                      out=os.path.join(SCRATCH, "full_damage"))
check(rc in (0, 3), "full damage: exit 0 or 3 (got %d) %s" % (rc, se[-300:]))
if rc == 3:
    check("minimum step" in (so + se), "exit 3 says why (minimum step)")
if os.path.exists(os.path.join(out, "history.csv")):
    h, c = history(out)
    finite = all(math.isfinite(x) for col in c.values() for x in col)
    check(finite, "history.csv has no NaN/inf (%d rows)" % len(c["time"]))
    s = summary(out)
    check(rc != 3 or os.path.exists(os.path.join(out, "solution.pvd")), "exit 3: the last converged state is written (VTU)")
    P = [-x * 0.015 for x in c["reaction_load_y"]]
    print("full damage: rc %d, reached %.3f mm, final load %.2f N (peak %.2f N), max damage %.4f at x = %.1f mm"
          % (rc, -c["load_point_uy"][-1] * 1e3, P[-1], max(P), s.get("metrics", {}).get("max_damage", -1),
             s.get("metrics", {}).get("max_damage_x", 0) * 1e3))
    if rc == 0:
        check(P[-1] < 0.2 * max(P), "the cross-section has failed: final load below 20 %% of the peak")
        check(s["metrics"]["max_damage"] > 0.99, "fully damaged points exist (max damage %.4f)" % s["metrics"]["max_damage"])
else:
    check(False, "history.csv written")
finish()
