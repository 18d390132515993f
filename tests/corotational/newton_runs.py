"""Issue 6: the quasi-static Newton integrator with corotational kinematics, through the fracas
executable, on the large-deflection cantilever of prm/corotational_cantilever_newton.prm on a
coarse 40 x 2 mesh (PL^2/EI = 2, tip rotation about 50 deg):
(a) Newton reproduces the dynamic-relaxation answer (explicit central differences with mass
    damping, prm/corotational_cantilever.prm) on the same mesh;
(b) Newton converges quadratically: the residual sequence of one load step;
(c) small strain on the same mesh is far off (the contrast; linear PL^3/3EI);
(d) 1 and 2 MPI ranks give the same answer.
The tangent itself is checked against central differences in tests/corotational/tangent.cc."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import check, finish, history, run, summary, SCRATCH, ROOT  # noqa: E402

NEWTON = os.path.join(ROOT, "prm", "corotational_cantilever_newton.prm")
DR = os.path.join(ROOT, "prm", "corotational_cantilever.prm")
EI = 1e8 * 0.05 ** 3 / 12.0
alpha = 2.0
traction = "Boundary conditions/Traction=right: 0, %.12g" % (-alpha * EI / 0.05)
mesh = "Scene/Box/Cells=40, 2"

# (a) Newton (10 load steps) and dynamic relaxation on the same mesh.
rc, out, err, d = run(NEWTON, [mesh, traction], out=os.path.join(SCRATCH, "newton"))
check(rc == 0, "Newton corotational: exit 0 (got %d) %s" % (rc, err.strip()[-300:]))
s = summary(d)
_, h = history(d)
newton = -h["tip_uy"][-1]
print("Newton: tip deflection %.6f, %d steps, %d iterations, max %d in a step" %
      (newton, s["steps"], s["newton_iterations"], s["max_newton_iterations_in_a_step"]))
check(s["steps"] == 10 and s["cutbacks"] == 0, "Newton: 10 load steps, no cut-back")
check(s["max_newton_iterations_in_a_step"] <= 6, "Newton: at most 6 iterations per load step")

rc, out, err, d = run(DR, [mesh, traction, "Time integrator/Explicit central difference/Energy error limit=1e3"],
                      out=os.path.join(SCRATCH, "dr"))
check(rc == 0, "dynamic relaxation: exit 0 (got %d) %s" % (rc, err.strip()[-300:]))
_, h = history(d)
dr = -h["tip_uy"][-1]
rel = abs(newton - dr) / dr
print("dynamic relaxation: tip deflection %.6f; Newton vs DR relative difference %.2e" % (dr, rel))
check(dr > 0.4, "the deflection is large (%.3f L)" % dr)
check(rel < 1e-3, "Newton reproduces dynamic relaxation (%.2e)" % rel)

# (b) One load step from rest to PL^2/EI = 1 at once (tip rotation ~ 30 deg), tight tolerance:
# the residual sequence, normalized by the force scale, must fall quadratically at the end.
rc, out, err, d = run(NEWTON, [mesh, "Boundary conditions/Traction=right: 0, %.12g" % (-EI / 0.05),
                               "Time integrator/Quasi-static newton/Initial step=1",
                               "Time integrator/Quasi-static newton/Maximum step=1",
                               "Time integrator/Quasi-static newton/Residual tolerance=1e-12",
                               "Time integrator/Quasi-static newton/Absolute tolerance=0",
                               "Time integrator/Quasi-static newton/Verbose=true"],
                      out=os.path.join(SCRATCH, "one_step"))
check(rc == 0, "one load step: exit 0 (got %d) %s" % (rc, err.strip()[-300:]))
res = [(float(m.group(1)), float(m.group(2)))
       for m in re.finditer(r"iteration \d+ \|r\| = (\S+) reference (\S+)", out)]
ref = max(r[1] for r in res)
seq = [r[0] / ref for r in res]
print("one load step, |r| / reference per iteration: " + ", ".join("%.2e" % x for x in seq))
# Quadratic: over the last three iterates r_{k+1} = C r_k^2 with the same C (a wrong tangent
# gives r_{k+1} = c r_k, linear), and the observed order
# p = ln(r_{k+1} / r_k) / ln(r_k / r_{k-1}) of the last iteration is 2.
r3, r2, r1 = seq[-3:]
C1, C2 = r2 / r3 ** 2, r1 / r2 ** 2
p = math.log(r1 / r2) / math.log(r2 / r3)
print("last three |r|/ref: %.2e %.2e %.2e; r_{k+1} / r_k^2 = %.0f, %.0f; observed order %.2f" % (r3, r2, r1, C1, C2, p))
check(r3 < 1e-4, "the last three iterates are in the asymptotic range")
check(max(C1, C2) / min(C1, C2) < 3 and max(C1, C2) < 1e4, "r_{k+1} = C r_k^2 with one C: quadratic")
check(p > 1.7, "observed order of the last iteration about 2 (%.2f)" % p)
check(seq[-1] < 1e-12, "converged to 1e-12 relative")
check(len(seq) <= 10, "within 9 iterations from rest (%d)" % (len(seq) - 1))

# (d) 1 vs 2 ranks: the same equilibrium (ghosted finite-strain kinematics, collective failure).
rc, out, err, d = run(NEWTON, [mesh, traction], out=os.path.join(SCRATCH, "newton_np2"), ranks=2)
check(rc == 0, "Newton corotational on 2 ranks: exit 0 (got %d) %s" % (rc, err.strip()[-300:]))
_, h = history(d)
rel2 = abs(-h["tip_uy"][-1] - newton) / newton
print("2 ranks: tip deflection %.15f (1 rank %.15f), relative difference %.1e" % (-h["tip_uy"][-1], newton, rel2))
check(rel2 < 1e-10, "1 and 2 ranks agree (%.1e)" % rel2)

# (c) Contrast: small strain on the same mesh.
rc, out, err, d = run(NEWTON, [mesh, traction, "Finite elements/Kinematics=small strain"],
                      out=os.path.join(SCRATCH, "small"))
check(rc == 0, "Newton small strain: exit 0")
_, h = history(d)
small = -h["tip_uy"][-1]
print("small strain: tip deflection %.6f (corotational %.6f)" % (small, newton))
check(small > 1.2 * newton, "small strain overestimates the large deflection")
finish()
