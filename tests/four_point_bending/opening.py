"""Indirect displacement control (Time integrator/Quasi-static newton/Control = opening) on the
coarse four-point beam with IMPL-EX: the pseudo time drives the elongation of the bottom fibre
between the probes opening_left / opening_right (5 mm outside the loading plates), and the load
factor of the plate displacement is solved for in each step (two linear solves).
1. The brittle law of robustness.py / implex.py (zero stress at strain 0.002) snaps back: under
   plate control IMPL-EX can only jump across it; with opening control the plate displacement
   falls after the peak (measured at the commit that added it: peak 312.7 N at 0.120 mm, back to
   0.077 mm while the opening grows, then the section fails: 0.78 N at 0.5 mm), exit 0, no NaN,
   the energy balance closes to 1 % (erosion of the failed cells, below) and the run ends at load
   factor 1 (0.5 mm).
2. The fibre-cement beam of the prm (no snap-back on this mesh): the same peak as under plate
   control (implex.py reference 417.72 N; with eq. 4.30 417.54 N) within 1 %, to 0.5 mm.
   Its two solves per step share one factorization; MUMPS and CG + AMG give the same history.
3. Stopped by 'Maximum steps' (exit 3), summary.json keeps the counters.
4. Opening control needs IMPL-EX and existing probes: exit 2 with the parameter named."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

B = 0.015
prm = prm_path("prm", "four_point_bending.prm")
QN = "Time integrator/Quasi-static newton/"
OPEN = ["Output/VTU frames=0", QN + "Control=opening", QN + "Opening probes=opening_left, opening_right",
        QN + "Opening end=5e-4"]
BRITTLE = ["Material model/Orthotropic damage/Failure effective strains=0.002, 0.002, 0.002",
           "Material model/Orthotropic damage/Piecewise linear law=7.6470588235294e-4:6.5e6, 0.002:0"]


def curves(out):
    h, c = history(out)
    d = [-x * 1e3 for x in c["load_point_uy"]]
    P = [-x * B for x in c["reaction_load_y"]]
    o = [(b - a) * 1e3 for a, b in zip(c["opening_left_ux"], c["opening_right_ux"])]
    return c, d, P, o


rc, so, se, out = run(prm, OPEN + BRITTLE, out=os.path.join(SCRATCH, "brittle_opening"))
check(rc == 0, "brittle beam under opening control runs to the end (rc=%d) %s" % (rc, se[-300:]))
if os.path.exists(os.path.join(out, "history.csv")):
    c, d, P, o = curves(out)
    check(all(math.isfinite(x) for col in c.values() for x in col), "history.csv has no NaN/inf")
    i = max(range(len(P)), key=lambda k: P[k])
    back = min(d[i:])
    print("brittle, opening control: peak %.2f N at %.4f mm, plate back to %.4f mm, end %.3f N at %.3f mm "
          "(opening %.4f mm)" % (P[i], d[i], back, P[-1], d[-1], o[-1]))
    check(back < 0.8 * d[i], "snap-back followed: the plate displacement falls to %.4f mm after the peak at %.4f mm"
          % (back, d[i]))
    check(all(o[k + 1] > o[k] for k in range(len(o) - 1)), "the opening grows in every step")
    if rc == 0:
        s = summary(out)
        check(abs(d[-1] - 0.5) < 1e-9 and abs(c["load_factor"][-1] - 1) < 1e-12,
              "ends at load factor 1 (%.4f mm)" % d[-1])
        check(P[-1] < 0.02 * P[i], "the cross-section has failed: end load %.3f N" % P[-1])
        # The 12 cells of the two failed columns erode at full damage (Erosion threshold = 1): the
        # residual-stiffness force they carried vanishes between two steps, which the trapezoidal
        # external work does not see (measured 5.8e-3 here, 7.2e-4 under plate control; 3e-15 on
        # the ductile beam below, where nothing erodes).
        check(s["energy_balance_error_max"] < 1e-2, "energy balance %.2e" % s["energy_balance_error_max"])

rc, so, se, out = run(prm, OPEN, out=os.path.join(SCRATCH, "coarse_opening"))
check(rc == 0, "fibre-cement beam under opening control runs to the end (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    c, d, P, o = curves(out)
    i = max(range(len(P)), key=lambda k: P[k])
    print("fibre cement, opening control: peak %.2f N at %.4f mm, end %.2f N at %.3f mm" % (P[i], d[i], P[-1], d[-1]))
    check(abs(P[i] / 417.717 - 1) < 0.01, "peak %.2f N within 1 %% of plate control (417.72 N)" % P[i])
    check(abs(d[-1] - 0.5) < 1e-9, "reached 0.5 mm")
    check(summary(out)["energy_balance_error_max"] < 1e-9, "energy balance %.1e" % summary(out)["energy_balance_error_max"])

    # The two solves of a step share K: one factorization per step. The other linear solvers on
    # the same run: MUMPS and CG + AMG (whose first solve, from the state at rest, has a zero
    # right-hand side: it used to stop as an AztecOO breakdown) give the same load history.
    s = summary(out)
    check(s["linear_solves"] == 2 * s["steps"] and s["linear_factorizations"] == s["steps"],
          "one factorization per step (%d solves, %d factorizations, %d steps)"
          % (s["linear_solves"], s["linear_factorizations"], s["steps"]))
    for name, extra in (("mumps", [QN + "Direct solver package=mumps"]), ("cg", [QN + "Linear solver=cg"])):
        rc2, so2, se2, out2 = run(prm, OPEN + extra, out=os.path.join(SCRATCH, "coarse_opening_" + name))
        check(rc2 == 0, "%s: runs to the end (rc=%d) %s" % (name, rc2, se2[-300:]))
        if rc2 == 0:
            P2 = [-x * B for x in history(out2)[1]["reaction_load_y"]]
            diff = max(abs(a - b) for a, b in zip(P, P2)) / max(P) if len(P2) == len(P) else float("inf")
            print("%s: %d steps, largest load difference from KLU %.2e of the peak" % (name, len(P2) - 1, diff))
            check(diff < 1e-7, "%s: the same load history as KLU (%.2e)" % (name, diff))

# Stopped by 'Maximum steps' (exit 3): summary.json still has the run's counters.
rc, so, se, out = run(prm, OPEN + [QN + "Maximum steps=20"], out=os.path.join(SCRATCH, "opening_max_steps"))
check(rc == 3, "Maximum steps = 20: exit 3 (rc=%d)" % rc)
if rc == 3:
    s = summary(out)
    check(s.get("steps") == 20 and s.get("linear_solves") == 40 and s.get("linear_factorizations") == 20,
          "exit 3: summary.json has the counters (steps %s, solves %s, factorizations %s)"
          % (s.get("steps"), s.get("linear_solves"), s.get("linear_factorizations")))

rc, so, se, out = run(prm, OPEN + ["Material model/Orthotropic damage/Stress integration=implicit"],
                      out=os.path.join(SCRATCH, "opening_implicit"))
check(rc == 2 and "Control" in so + se, "opening control without IMPL-EX is refused (rc=%d)" % rc)
rc, so, se, out = run(prm, OPEN + [QN + "Opening probes=opening_left, nowhere"],
                      out=os.path.join(SCRATCH, "opening_probe"))
check(rc == 2 and "nowhere" in so + se, "an unknown probe is refused (rc=%d)" % rc)
finish()
