"""IMPL-EX (Material model/Orthotropic damage/Stress integration = impl-ex) on the crack-band bar
of prm/crack_band.prm under displacement control (10 elements, rescaling, bilinear law,
G_f = 100 J/m^2): at most one Newton iteration per load step (each step is a linear problem), and
the dissipated energy per crack section approaches the implicit answer (numerical consistent
tangent, the same bar as softening_bar.py) as the load step shrinks: within 1 % of it with 1600
steps, and closer than with 100 steps. Measured at the commit that added it: 0.987 / 1.026 /
1.008 G_f with 100 / 400 / 1600 steps, implicit 1.005 G_f (the convergence is not monotone: the
error is first order in the step, with the jump of the extrapolated damage at the onset)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

GF, FT, L, N = 100.0, 3e6, 0.1, 10
QS = ["Time integrator/Model name=quasi-static newton",
      "Time integrator/Quasi-static newton/End time=4e-3",
      "Scene/Crack band bar/Elements=%d" % N]


def steps(frac):
    return ["Time integrator/Quasi-static newton/Initial step=%g" % frac,
            "Time integrator/Quasi-static newton/Maximum step=%g" % frac,
            "Time integrator/Quasi-static newton/Minimum step=%g" % frac]


rc, so, se, out = run(prm_path("prm", "crack_band.prm"),
                      QS + steps(0.01)[:2] + ["Material model/Orthotropic damage/Tangent=numerical consistent"],
                      out=os.path.join(SCRATCH, "implicit"))
check(rc == 0, "implicit bar runs (rc=%d) %s" % (rc, se[-300:]))
ref = summary(out)["metrics"]["dissipated_per_area"] / GF if rc == 0 else None
err = {}
for frac in (0.01, 0.000625):
    rc, so, se, out = run(prm_path("prm", "crack_band.prm"),
                          QS + steps(frac) + ["Material model/Orthotropic damage/Stress integration=impl-ex"],
                          out=os.path.join(SCRATCH, "implex-%g" % frac))
    check(rc == 0, "IMPL-EX step %g runs to the end (rc=%d) %s" % (frac, rc, se[-300:]))
    if rc:
        continue
    s = summary(out)
    h, c = history(out)
    r = s["metrics"]["dissipated_per_area"] / GF
    peak = max(c["reaction_right_x"]) / (FT * L / N * (1 - 0.01))
    print("IMPL-EX step %g: D/(A G_f) = %.4f (implicit %s), peak/(f_t A) = %.4f, %d Newton iterations in %d steps"
          % (frac, r, "%.4f" % ref if ref else "?", peak, s["newton_iterations"], s["steps"]))
    check(s["newton_iterations"] <= s["steps"], "step %g: at most one Newton iteration per step" % frac)
    check(s["energy_balance_error_max"] < 1e-6, "step %g: energy balance %.1e" % (frac, s["energy_balance_error_max"]))
    check(all(x == x for x in c["reaction_right_x"]), "step %g: no NaN" % frac)
    if frac < 0.001:  # IMPL-EX overshoots the peak by a lag of one step: 9 % with 100 steps
        check(abs(peak - 1) < 0.02, "step %g: peak force f_t A within 2 %% (%.4f)" % (frac, peak))
    if ref:
        err[frac] = abs(r - ref)
if ref and len(err) == 2:
    check(err[0.000625] < 0.01, "1600 steps: within 1 %% of the implicit dissipation (%.4f)" % err[0.000625])
    check(err[0.000625] < err[0.01], "the error falls with the step (%.4f -> %.4f)" % (err[0.01], err[0.000625]))
finish()
