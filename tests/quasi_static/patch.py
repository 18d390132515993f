"""Linear elastic patch test of the quasi-static Newton integrator (tests/quasi_static/patch.prm):
a distorted plate under a prescribed end displacement converges in exactly one Newton iteration
per load step, with the uniform uniaxial stress E u / L (reaction E u / L * L_y per unit
thickness) and the lateral contraction -nu u L_y / L at the free corner, for the direct solver and
for CG with ML AMG (whose iterations are reported)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

E, NU, U, LX, LY = 200e9, 0.3, 2e-4, 0.2, 0.1
for solver in ["direct", "cg", "gmres"]:
    rc, so, se, out = run(prm_path("tests", "quasi_static", "patch.prm"),
                          sets=["Time integrator/Quasi-static newton/Linear solver=" + solver],
                          out=os.path.join(SCRATCH, solver))
    check(rc == 0, "%s: runs (rc=%d) %s" % (solver, rc, se[-400:]))
    if rc:
        continue
    s = summary(out)
    h, c = history(out)
    check(s["steps"] == 4, "%s: 4 load steps (%d)" % (solver, s["steps"]))
    check(s["newton_iterations"] == s["steps"], "%s: one Newton iteration per step (%d in %d steps)"
          % (solver, s["newton_iterations"], s["steps"]))
    R = c["reaction_right_x"][-1]
    expect = E * U / LX * LY
    check(abs(R / expect - 1) < 1e-8, "%s: reaction %.10g vs E u/L L_y = %.10g" % (solver, R, expect))
    uy = c["corner_uy"][-1]
    check(abs(uy / (-NU * U * LY / LX) - 1) < 1e-8, "%s: corner u_y %.6e vs -nu u L_y/L" % (solver, uy))
    check(abs(c["energy_error"][-1]) < 1e-8, "%s: external work = stored energy (%.2e)" % (solver, c["energy_error"][-1]))
    if solver != "direct":
        check(s["linear_iterations"] >= 2 * s["linear_solves"], "%s: AMG-Krylov iterations reported (%d over %d solves)"
              % (solver, s["linear_iterations"], s["linear_solves"]))
finish()
