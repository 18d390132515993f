"""Softening under displacement control with the quasi-static Newton integrator: the crack-band
bar of prm/crack_band.prm (bilinear law, G_f = 100 J/m^2, h_ref = 25 mm). With rescaling the
dissipated energy per crack section is G_f within 2 % on N = 10 and 40 elements (the explicit
integrator gives the same within 2 %: tests/nonlocal/crack_band.py), the peak force is f_t A
within 1 %, and the run ends past full separation (the crack element is eroded; the tangent stays
regular). Staggered nonlocal: the two meshes agree within 5 %. The secant tangent converges on
the elastic branch but not past the onset of softening (a secant iteration under displacement
control cannot follow a negative tangent): it must stop cleanly with exit 3 and the minimum-step
message, with the elastic part of the history written."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

GF, FT, L = 100.0, 3e6, 0.1
QS = ["Time integrator/Model name=quasi-static newton",
      "Time integrator/Quasi-static newton/End time=4e-3",
      "Time integrator/Quasi-static newton/Initial step=0.01",
      "Time integrator/Quasi-static newton/Maximum step=0.01"]
iters = {}
values = {}
for method, n, tangent in [("rescaling", 10, "numerical consistent"), ("rescaling", 40, "numerical consistent"),
                           ("rescaling", 10, "secant"), ("staggered nonlocal", 10, "numerical consistent"),
                           ("staggered nonlocal", 40, "numerical consistent")]:
    name = "%s-%d-%s" % (method.replace(" ", "_"), n, tangent.split()[0])
    rc, so, se, out = run(prm_path("prm", "crack_band.prm"),
                          sets=QS + ["Scene/Crack band bar/Elements=%d" % n,
                                     "Material model/Orthotropic damage/Regularization=" + method,
                                     "Material model/Orthotropic damage/Tangent=" + tangent],
                          out=os.path.join(SCRATCH, name))
    if tangent == "secant":
        check(rc in (0, 3), "%s: exit 0 or a clean exit 3 (rc=%d)" % (name, rc))
        if rc == 3:
            check("minimum step" in se, "%s: exit 3 names the minimum step" % name)
            h, c = history(out)
            check(c["time"][-1] > 3.2e-4, "%s: converged up to the onset (t = %.3g s)" % (name, c["time"][-1]))
            continue
    check(rc == 0, "%s runs (rc=%d) %s" % (name, rc, se[-400:]))
    if rc:
        continue
    s = summary(out)
    h, c = history(out)
    r = s["metrics"]["dissipated_per_area"] / GF
    values[(method, n, tangent)] = r
    iters[(method, n, tangent)] = s["newton_iterations"]
    W = L / n * (1 - 0.01)
    peak = max(c["reaction_right_x"])
    print("%s: D/(A G_f) = %.4f, peak/(f_t A) = %.4f, Newton iterations %d in %d steps, cut-backs %d"
          % (name, r, peak / (FT * W), s["newton_iterations"], s["steps"], s["cutbacks"]))
    if method == "rescaling":
        check(abs(r - 1) < 0.02, "%s: dissipated per area within 2 %% of G_f (%.4f)" % (name, r))
        check(abs(peak / (FT * W) - 1) < 0.01, "%s: peak force f_t A within 1 %%" % name)
    check(c["time"][-1] >= 4e-3 * (1 - 1e-9), "%s: ran to the end displacement" % name)
    check(all(x == x for x in c["reaction_right_x"]), "%s: no NaN in the reactions" % name)
a, b = values.get(("staggered nonlocal", 10, "numerical consistent")), values.get(("staggered nonlocal", 40, "numerical consistent"))
if a and b:
    check(abs(a - b) / (0.5 * (a + b)) < 0.05, "staggered nonlocal N=10 vs 40 within 5 %% (%.4f, %.4f)" % (a, b))
finish()
