"""The geometric imperfection of the four-point beam (Scene/Four point bending/Imperfection depth
fraction; issue 5, session 12). Without it, the constant-moment zone is uniform up to the spreader's
1 % moment gradient and the crack localizes near the right loading point, after a diffuse damage
whose extent depends on the solver's path (results/four_point_bending.md, session 12). The bump
(depth 1 % smaller at midspan, cosine of half width 5 mm) is a function of x, the same on every mesh.

Coarse beam, spreader b = 0.505, rescaling, IMPL-EX, opening + error control 0.05:
(i)   with the bump the most damaged cell lies at midspan (within one element, 2.6 mm) and the run
      reaches the plates' 0.5 mm; without it the crack is at least 10 mm away from midspan
      (measured: at the right loading plate);
(ii)  the bump lowers the elastic stiffness only slightly: the load at the first step differs by
      less than 2 % (and by more than nothing: the mesh moved);
(iii) a bump that reaches under a loading plate, and a fraction out of range, are refused with
      exit 2 naming the parameter."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import FIXED_STEP, OPENING_ERROR_CONTROL, PRM, hinged_plates as plates, run_load  # noqa: E402

SC = "Scene/Four point bending/"
BASE = plates(5e-4, ", spreader 0.505") + FIXED_STEP + OPENING_ERROR_CONTROL + [
    "Material model/Orthotropic damage/Regularization=rescaling", "Output/VTU frames=0"]

res = {}
for name, extra in (("bump", [SC + "Imperfection depth fraction=0.01"]), ("uniform", [])):
    r = run_load(name, BASE + extra, os.path.join(SCRATCH, "fpb_imperfection_" + name))
    if r is None:
        continue
    s, c, P = r
    res[name] = dict(x=s["metrics"]["max_damage_x"], P1=P[1], peak=P.max(),
                     reached=float(np.asarray(c["load_factor"])[-1] * 0.5))
    print("%s: most damaged cell at x = %.2f mm, peak %.2f N, first-step load %.4f N, reached %.4f mm"
          % (name, 1e3 * res[name]["x"], res[name]["peak"], P[1], res[name]["reached"]))
if "bump" in res:
    r = res["bump"]
    check(abs(r["x"] - 0.055) < 2.6e-3, "with the bump the crack is at midspan: x = %.2f mm" % (1e3 * r["x"]))
    check(r["reached"] >= 0.5 - 1e-9, "with the bump the run reaches 0.5 mm (%.4f)" % r["reached"])
if "uniform" in res:
    check(abs(res["uniform"]["x"] - 0.055) > 10e-3, "without it the crack is away from midspan: x = %.2f mm"
          % (1e3 * res["uniform"]["x"]))
if len(res) == 2:
    d = abs(res["bump"]["P1"] / res["uniform"]["P1"] - 1.)
    check(0. < d < 0.02, "first-step loads differ by %.3g (0 < . < 2 %%)" % d)

for what, sets, param in (
        ("a bump under a loading plate", [SC + "Imperfection depth fraction=0.01", SC + "Imperfection half width=0.02"],
         "Imperfection position"),
        ("a fraction out of range", [SC + "Imperfection depth fraction=0.5"], "Imperfection depth fraction")):
    rc, so, se, out = run(PRM, sets + ["Output/VTU frames=0"], out=os.path.join(SCRATCH, "fpb_imperfection_bad"))
    msg = so + se
    check(rc == 2 and param in msg, "%s: exit 2 naming '%s' (rc=%d): %s"
          % (what, param, rc, msg.strip().splitlines()[-1][:200] if msg.strip() else ""))
finish()
