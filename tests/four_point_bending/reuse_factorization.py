"""The faster direct solves of session 22. Reuse factorization (Quasi-static newton/Reuse
factorization): the linear solves of a new tangent are GMRES preconditioned by the factors of an
earlier one, and the tangent is factorized only when that stops converging fast. Direct solver
package = cholmod: SuiteSparse's sparse Cholesky in place of KLU, for symmetric positive definite
tangents. The answers must be KLU's to the linear tolerance, the reuse must factorize far less
often, and a tangent CHOLMOD cannot take must stop the run at once with the reason.

Coarse beam, staggered nonlocal (the seed's share), spreader b = 0.505, opening + IMPL-EX error
control 0.05, 0.3125 um base steps, to the plates' 0.5 mm (session 11's run of error_control.py
without the nonlocal iterations), with the direct solver and with the reuse:
(i)   the reuse run factorizes at most a fifth as often as the direct one (which factorizes every
      tangent), and its GMRES solves are counted;
(ii)  peak load within 0.1 %, dissipated energy at the end within 0.5 % (the snap-back path is
      sensitive to round-off: the error control's accept / reject decisions can flip);
(iii) two ranks with the reuse give the one-rank reuse answer within the same bounds;
(iv)  the reuse needs the direct solver: with Linear solver = cg it is refused (exit 2, naming
      the parameter);
(v)   CHOLMOD, alone on one rank and with the reuse on two ranks, gives KLU's answer within the
      bounds of (ii);
(vi)  the implicit stress integration's numerical consistent tangent is not symmetric once the beam
      damages: with CHOLMOD the run stops with exit 3 at the first such step, saying so, without
      cutting the step back (no smaller step makes it symmetric), and keeps the last converged
      state."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import FIXED_STEP, OPENING_ERROR_CONTROL, PRM, QS, B, hinged_plates as plates  # noqa: E402

BASE = plates(5e-4, ", spreader 0.505") + FIXED_STEP + OPENING_ERROR_CONTROL + [
    "Material model/Orthotropic damage/Regularization=staggered nonlocal", "Output/VTU frames=0"]
REUSE = [QS + "Reuse factorization=true", QS + "Linear tolerance=1e-12"]

res = {}
CHOLMOD = [QS + "Direct solver package=cholmod"]
for name, extra, ranks in (("direct", [], 1), ("reuse", REUSE, 1), ("reuse_np2", REUSE, 2),
                           ("cholmod", CHOLMOD, 1), ("cholmod_reuse_np2", CHOLMOD + REUSE, 2)):
    rc, so, se, out = run(PRM, BASE + extra, out=os.path.join(SCRATCH, "fpb_" + name), ranks=ranks)
    check(rc == 0, "%s runs (rc=%d) %s" % (name, rc, se[-300:]))
    if rc:
        continue
    s = summary(out)
    h, c = history(out)
    P = -np.asarray(c["reaction_load_y"]) * B
    res[name] = dict(peak=float(P.max()), end=float(c["dissipated"][-1] * B), s=s)
    print("%s: peak %.3f N, dissipated %.5f J, %d steps, %d solves, %d factorizations, %s reused solves, "
          "%s fallbacks" % (name, P.max(), res[name]["end"], s["steps"], s["linear_solves"],
                            s["linear_factorizations"], s.get("linear_reused_solves"), s.get("linear_reuse_fallbacks")))

if "direct" in res and "reuse" in res:
    d, r = res["direct"], res["reuse"]
    # (i)
    check(d["s"]["linear_factorizations"] >= d["s"]["steps"], "direct: a factorization per step (%d for %d steps)"
          % (d["s"]["linear_factorizations"], d["s"]["steps"]))
    check(r["s"]["linear_factorizations"] <= 0.2 * d["s"]["linear_factorizations"],
          "reuse: %d factorizations <= a fifth of the direct run's %d" % (r["s"]["linear_factorizations"],
                                                                          d["s"]["linear_factorizations"]))
    check(r["s"].get("linear_reused_solves", 0) > 0, "reuse: %d GMRES solves with old factors"
          % r["s"].get("linear_reused_solves", 0))
    # (ii)
    check(abs(r["peak"] - d["peak"]) <= 1e-3 * d["peak"], "peaks %.3f / %.3f N within 0.1 %%" % (r["peak"], d["peak"]))
    check(abs(r["end"] - d["end"]) <= 5e-3 * d["end"], "dissipation %.5f / %.5f J within 0.5 %%" % (r["end"], d["end"]))
if "reuse" in res and "reuse_np2" in res:
    r, p = res["reuse"], res["reuse_np2"]
    # (iii)
    check(abs(p["peak"] - r["peak"]) <= 1e-3 * r["peak"], "2 ranks: peaks %.3f / %.3f N within 0.1 %%"
          % (p["peak"], r["peak"]))
    check(abs(p["end"] - r["end"]) <= 5e-3 * r["end"], "2 ranks: dissipation %.5f / %.5f J within 0.5 %%"
          % (p["end"], r["end"]))

# (v)
for name in ("cholmod", "cholmod_reuse_np2"):
    if "direct" in res and name in res:
        d, c = res["direct"], res[name]
        check(abs(c["peak"] - d["peak"]) <= 1e-3 * d["peak"], "%s: peak %.3f / KLU %.3f N within 0.1 %%"
              % (name, c["peak"], d["peak"]))
        check(abs(c["end"] - d["end"]) <= 5e-3 * d["end"], "%s: dissipation %.5f / KLU %.5f J within 0.5 %%"
              % (name, c["end"], d["end"]))
        check(c["s"].get("direct_solver_package") == "cholmod" and c["s"].get("cholmod_factor_nonzeros", 0) > 0,
              "%s: summary names cholmod, factor nonzeros %s" % (name, c["s"].get("cholmod_factor_nonzeros")))

# (vi)
rc, so, se, out = run(PRM, CHOLMOD + ["Material model/Orthotropic damage/Stress integration=implicit",
                                      "Output/VTU frames=1"], out=os.path.join(SCRATCH, "fpb_cholmod_implicit"))
msg = so + se
check(rc == 3, "cholmod with the implicit consistent tangent: exit 3 (rc=%d)" % rc)
check("not symmetric" in msg and "not retried" in msg, "the message says the tangent is not symmetric and the "
      "step is not retried: %s" % (msg.strip().splitlines()[-2][:300] if msg.strip() else ""))
check(msg.count("cut back") == 0, "no cut-back after the unsuitable tangent (%d)" % msg.count("cut back"))
check(os.path.exists(os.path.join(out, "solution.pvd")) and os.path.exists(os.path.join(out, "history.csv")),
      "the last converged state is written")

# (iv)
rc, so, se, out = run(PRM, [QS + "Reuse factorization=true", QS + "Linear solver=cg"],
                      out=os.path.join(SCRATCH, "fpb_reuse_cg"))
check(rc == 2 and "Reuse factorization" in so + se, "Reuse factorization with cg: exit 2 naming the parameter "
      "(rc=%d): %s" % (rc, (so + se).strip().splitlines()[-1][:200] if (so + se).strip() else ""))
finish()
