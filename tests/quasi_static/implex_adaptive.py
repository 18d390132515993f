"""Adaptive load steps on the IMPL-EX error (Time integrator/Quasi-static newton/IMPL-EX error
tolerance; Oliver, Huespe & Cante 2008) on the crack-band bar of implex_bar.py (10 elements,
rescaling, bilinear law, G_f = 100 J/m^2, displacement control): a step whose largest difference
between the implicitly updated and the extrapolated damage exceeds the tolerance is rejected and
retried smaller. As the tolerance shrinks, the dissipated energy per crack section approaches the
implicit answer (numerical consistent tangent, uniform 1 % steps) and the peak force the
strength (measured at the commit that added it, D/(A G_f) against 1.0051 implicit: 0.9874 /
0.9929 / 0.9964 with tolerances 0.2 / 0.02 / 0.002 in 100 / 118 / 283 steps; 0.9993 / 1.0023 with
5e-4 / 1e-4 in 763 / 2724 steps: the error falls about like tol^0.3, slowly, because the measure
is the damage, whose error weighs more in the stress as w -> 1; peak/(f_t A) 1.089 / 1.017 /
1.001), with the step large (the Maximum step, 1 %) where nothing is damaged; the control
rejects steps; it never ends with exit 3. With the control on, a material without IMPL-EX is
refused (exit 2) with a message naming the parameter."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

GF, FT, L, N = 100.0, 3e6, 0.1, 10
QS = ["Time integrator/Model name=quasi-static newton",
      "Time integrator/Quasi-static newton/End time=4e-3",
      "Scene/Crack band bar/Elements=%d" % N]
BAR = prm_path("prm", "crack_band.prm")

rc, so, se, out = run(BAR, QS + ["Time integrator/Quasi-static newton/Initial step=0.01",
                                 "Time integrator/Quasi-static newton/Maximum step=0.01",
                                 "Material model/Orthotropic damage/Tangent=numerical consistent"],
                      out=os.path.join(SCRATCH, "implicit"))
check(rc == 0, "implicit bar runs (rc=%d) %s" % (rc, se[-300:]))
ref = summary(out)["metrics"]["dissipated_per_area"] / GF if rc == 0 else None

res = {}
for tol in (0.2, 0.02, 0.002):
    rc, so, se, out = run(BAR, QS + ["Time integrator/Quasi-static newton/Initial step=0.01",
                                     "Time integrator/Quasi-static newton/Maximum step=0.01",
                                     "Time integrator/Quasi-static newton/Minimum step=1e-6",
                                     "Time integrator/Quasi-static newton/IMPL-EX error tolerance=%g" % tol,
                                     "Material model/Orthotropic damage/Stress integration=impl-ex"],
                          out=os.path.join(SCRATCH, "adaptive-%g" % tol))
    check(rc == 0, "tolerance %g: runs to the end (rc=%d) %s" % (tol, rc, se[-300:]))
    if rc:
        continue
    s = summary(out)
    h, c = history(out)
    r = s["metrics"]["dissipated_per_area"] / GF
    peak = max(c["reaction_right_x"]) / (FT * L / N * (1 - 0.01))
    res[tol] = (r, peak, s["steps"], s["implex_rejections"])
    print("tolerance %g: D/(A G_f) = %.4f (implicit %s), peak/(f_t A) = %.4f, %d steps, %d rejected, "
          "%d forced, largest error %.3g"
          % (tol, r, "%.4f" % ref if ref else "?", peak, s["steps"], s["implex_rejections"],
             s["implex_forced_accepts"], s["implex_error_max"]))
    check(s["newton_iterations"] <= s["steps"] + s["implex_rejections"] + s["cutbacks"],
          "tolerance %g: at most one Newton iteration per attempt" % tol)
    check(s["energy_balance_error_max"] < 1e-6, "tolerance %g: energy balance %.1e" % (tol, s["energy_balance_error_max"]))
    check(s["implex_forced_accepts"] == 0, "tolerance %g: no step forced at the minimum" % tol)
if ref and len(res) == 3:
    e = {t: abs(v[0] - ref) for t, v in res.items()}
    check(e[0.002] < 0.01, "tolerance 0.002: dissipation within 1 %% of the implicit one (%.4f)" % e[0.002])
    check(e[0.002] < e[0.02] < e[0.2], "the dissipation error falls with the tolerance (%.4f -> %.4f -> %.4f)"
          % (e[0.2], e[0.02], e[0.002]))
    check(abs(res[0.002][1] - 1) < abs(res[0.2][1] - 1) and abs(res[0.002][1] - 1) < 0.01,
          "the peak approaches f_t A (%.4f -> %.4f)" % (res[0.2][1], res[0.002][1]))
    check(res[0.002][3] > 0 and res[0.002][2] > res[0.2][2], "a tighter tolerance rejects steps and takes more")

rc, so, se, out = run(BAR, QS + ["Time integrator/Quasi-static newton/IMPL-EX error tolerance=0.01"],
                      out=os.path.join(SCRATCH, "refused"))
check(rc == 2 and "IMPL-EX error tolerance" in so + se, "without impl-ex the control is refused (rc=%d)" % rc)
finish()
