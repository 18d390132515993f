"""Nonlocal iterations (Time integrator/Quasi-static newton/Nonlocal iterations, issue 5; not in the
seed): after a load step has converged with the seed's staggered share (the neighbours' values of
the last converged step, eq. 4.44), the share is recomputed from the neighbours' values of the
step itself and the step re-solved, until the share stops changing: the converged nonlocal model
at every step instead of a lagged one.

Coarse four-point beam, spreader b = 0.51, over-nonlocal m = 2, IMPL-EX (the prm's default), to
0.5 mm at 2.5 um and at 0.625 um per step:
(i)   every step of an iterated run ends with a share change below the tolerance, with at least
      one extra pass per step on average (the share does change within a step);
(ii)  the dissipated energy of the iterated runs moves less than half as much between the two
      steps as the staggered runs' (the lag of the staggered share is the step error it removes);
(iii) at the smaller step the two schemes are closer together than at the larger one (both tend
      to the same limit);
(iv)  2 ranks give the one-rank answer with the iterations (load curve to 1e-8 of the peak);
(v)   a negative iteration count, and iterations with a material that has no nonlocal operator
      (rescaling), are refused with exit 2, naming the parameter, before any output."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import B, PRM, hinged_plates as plates  # noqa: E402

QS = "Time integrator/Quasi-static newton/"
BASE = plates(5e-4, ", spreader 0.51") + [
    "Material model/Orthotropic damage/Regularization=staggered nonlocal",
    "Material model/Orthotropic damage/Over-nonlocal factor=2", "Output/VTU frames=0"]
TOL = 1e-6


def sets(step, iterations):
    return BASE + [QS + "Initial step=%g" % step, QS + "Maximum step=%g" % step,
                   QS + "Nonlocal iterations=%d" % iterations, QS + "Nonlocal tolerance=%g" % TOL]


D = {}
curves = {}
for step in (0.005, 0.00125):
    for it in (0, 50):
        name = "nl_iter_%g_%d" % (step, it)
        rc, so, se, out = run(PRM, sets(step, it), out=os.path.join(SCRATCH, name))
        check(rc == 0, "%s runs (rc=%d) %s" % (name, rc, se[-300:]))
        if rc:
            continue
        s = summary(out)
        h, c = history(out)
        check(c["time"][-1] >= 1 - 1e-9, "%s: ran to 0.5 mm" % name)
        D[(step, it)] = s["energy"]["dissipated"] * B
        curves[(step, it)] = c["reaction_load_y"]
        if it:
            # (i)
            check(s["nonlocal_steps_not_converged"] == 0 and s["nonlocal_final_change_max"] <= TOL,
                  "%s: every step's share converged (largest final change %.2e, tolerance %g)"
                  % (name, s["nonlocal_final_change_max"], TOL))
            check(s["nonlocal_extra_passes_per_step"] >= 1.,
                  "%s: %.2f extra passes per step" % (name, s["nonlocal_extra_passes_per_step"]))
        else:
            check("nonlocal_extra_passes" not in s, "%s: the staggered run makes no extra pass" % name)
        print("%s: dissipated %.5g J, peak %.2f N, Newton iterations %d"
              % (name, D[(step, it)], -min(c["reaction_load_y"]) * B, s["newton_iterations"]))

if len(D) == 4:
    stag = abs(D[(0.005, 0)] - D[(0.00125, 0)])
    itd = abs(D[(0.005, 50)] - D[(0.00125, 50)])
    # (ii)
    check(itd < 0.5 * stag, "step 2.5 -> 0.625 um: the iterated dissipation moves by %.4g J, the staggered "
          "by %.4g J (less than half asked)" % (itd, stag))
    # (iii)
    big, small = abs(D[(0.005, 50)] - D[(0.005, 0)]), abs(D[(0.00125, 50)] - D[(0.00125, 0)])
    check(small < big, "iterated - staggered: %.4g J at 0.625 um, %.4g J at 2.5 um" % (small, big))

# (iv) two ranks
rc, so, se, out2 = run(PRM, sets(0.005, 50), out=os.path.join(SCRATCH, "nl_iter_np2"), ranks=2)
check(rc == 0, "2 ranks run (rc=%d) %s" % (rc, se[-300:]))
if rc == 0 and (0.005, 50) in curves:
    h, c2 = history(out2)
    c1 = curves[(0.005, 50)]
    peak = max(abs(v) for v in c1)
    diff = max(abs(a - b) for a, b in zip(c1, c2["reaction_load_y"])) if len(c1) == len(c2["reaction_load_y"]) else float("inf")
    check(diff <= 1e-8 * peak, "2 ranks = 1 rank with the iterations (largest load difference %.2e of the peak)"
          % (diff / peak))

# (v) refusal
rc, so, se, out = run(PRM, BASE + [QS + "Nonlocal iterations=-1"], out=os.path.join(SCRATCH, "nl_iter_bad"))
check(rc == 2 and "Nonlocal iterations" in se, "a negative iteration count: exit 2 naming the parameter (rc=%d) %s"
      % (rc, se[-200:]))
rc, so, se, out = run(PRM, plates(5e-4) + ["Material model/Orthotropic damage/Regularization=rescaling",
                                           QS + "Nonlocal iterations=5"], out=os.path.join(SCRATCH, "nl_iter_resc"))
check(rc == 2 and "Nonlocal iterations" in se and not os.path.exists(out),
      "iterations without a nonlocal operator: exit 2 naming the parameter, nothing written (rc=%d) %s"
      % (rc, se[-200:]))
finish()
