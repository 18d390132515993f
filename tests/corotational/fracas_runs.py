"""Issue 6 through the full fracas executable on a 4 x 4 mesh:
1. an inverted element stops with exit 3 and a clear message, never NaN;
2. a free square spinning by 90 deg: corotational keeps the stress at the (tiny) centrifugal
   level, small strain reports the spurious strain of the rotation (about 1);
3. the small-strain limit: a tiny traction gives the same response in both kinematics, up to
   terms of first order in the displacement gradient;
4. the Kinematics switch and Material model = corotational give the same answer."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import check, finish, history, run, summary, SCRATCH  # noqa: E402

PRM = os.path.join(os.path.dirname(os.path.abspath(__file__)), "prm", "box.prm")

# 1. Crush the square to (less than) nothing over 0.05 s: det F reaches the minimum.
rc, out, err, d = run(PRM, [
    "Boundary conditions/Fixed=left: x y",
    "Boundary conditions/Prescribed displacement=right: x = -1.5",
    "Boundary conditions/Ramp time=0.05",
    "Time integrator/Explicit central difference/End time=0.05",
    "Time integrator/Explicit central difference/Energy error limit=1e12",
], out=os.path.join(SCRATCH, "inverted"))
check(rc == 3, "inverted element: exit status 3 (got %d)" % rc)
check("det F" in err and "corotational" in err, "inverted element: message names det F: " + err.strip()[:300])
s = summary(d)
check(s.get("status") == "numerical failure", "inverted element: summary status numerical failure")
_, h = history(d)
finite = all(math.isfinite(v) for col in h.values() for v in col)
check(finite, "inverted element: history.csv has no NaN/inf (%d rows)" % len(h["time"]))

# 2. A free square spinning at omega = 10 rad/s about its centre, for a quarter turn.
omega = 10.0
spin = ["Scene/Box/Initial velocity=-%g*(y-0.5); %g*(x-0.5)" % (omega, omega),
        "Time integrator/Explicit central difference/End time=%.10g" % (0.5 * math.pi / omega),
        "Time integrator/Explicit central difference/Energy error limit=1e12"]
res = {}
for kin in ("corotational", "small strain"):
    rc, out, err, d = run(PRM, spin + ["Finite elements/Kinematics=" + kin],
                          out=os.path.join(SCRATCH, "spin_" + kin.replace(" ", "_")))
    check(rc == 0, "spin (%s): exit 0 (got %d) %s" % (kin, rc, err.strip()[-200:]))
    _, h = history(d)
    res[kin] = h
hc = res["corotational"]
K0 = hc["kinetic"][0]
hs = res["small strain"]
ratio_c = max(hc["internal"]) / K0
# Corner (1, 1) about the centre (0.5, 0.5) turned by 90 deg -> (0, 1), i.e. u = (-1, 0).
ux, uy = hc["corner_ux"][-1], hc["corner_uy"][-1]
sx, sy = hs["corner_ux"][-1], hs["corner_uy"][-1]
print("spin: max internal / initial kinetic energy: corotational %.3g; corner u = (%.6f, %.6f); "
      "small strain corner u = (%.6f, %.6f)" % (ratio_c, ux, uy, sx, sy))
check(ratio_c < 1e-4, "spin: corotational stores no spurious strain energy (%.3g of the kinetic)" % ratio_c)
check(abs(ux + 1.0) < 1e-3 and abs(uy) < 1e-3, "spin: the corner has turned by 90 deg")
# Contrast: in small strain the skew velocity field makes no strain, hence no centripetal force,
# and the corner flies off along its initial tangent, u = t v = (pi/4)(-1, 1).
check(abs(sx + math.pi / 4) < 1e-3 and abs(sy - math.pi / 4) < 1e-3,
      "spin: small strain does not turn (corner on its tangent), the contrast")
check(abs(hc["kinetic"][-1] / K0 - 1) < 1e-3, "spin: kinetic energy kept to 1e-3 (%.3g)" % (hc["kinetic"][-1] / K0 - 1))

# 3. Small-strain limit: traction 190 kPa on the right (strain ~ 1e-6), dynamic response.
tiny = ["Boundary conditions/Fixed=left: x y", "Boundary conditions/Traction=right: 1.9e5, 0.95e5"]
probes = {}
for kin in ("corotational", "small strain"):
    rc, out, err, d = run(PRM, tiny + ["Finite elements/Kinematics=" + kin],
                          out=os.path.join(SCRATCH, "tiny_" + kin.replace(" ", "_")))
    check(rc == 0, "tiny load (%s): exit 0" % kin)
    _, h = history(d)
    probes[kin] = h
a, b = probes["corotational"], probes["small strain"]
umax = max(max(abs(v) for v in b["corner_ux"]), max(abs(v) for v in b["corner_uy"]))
diff = max(max(abs(x - y) for x, y in zip(a["corner_ux"], b["corner_ux"])),
           max(abs(x - y) for x, y in zip(a["corner_uy"], b["corner_uy"])))
print("small-strain limit: max |u| = %.3g m (gradient ~ %.2g), max difference %.3g, relative %.3g"
      % (umax, umax, diff, diff / umax))
check(umax < 1e-5 and umax > 1e-7, "tiny load: displacement gradient about 1e-6")
check(diff / umax < 10 * umax, "tiny load: relative difference %.3g is of the order of the gradient %.3g"
      % (diff / umax, umax))

# 4. The switch and the plugin are the same thing.
rc, out, err, d = run(PRM, tiny + ["Finite elements/Kinematics=small strain",
                                   "Material model/Model name=corotational",
                                   "Material model/Corotational/Base model=linear elastic"],
                      out=os.path.join(SCRATCH, "plugin"))
check(rc == 0, "Material model = corotational runs")
_, h = history(d)
same = max(abs(x - y) for x, y in zip(h["corner_ux"], a["corner_ux"]))
check(same == 0.0, "plugin and Kinematics switch agree bit for bit (diff %.3g)" % same)
check(summary(d)["material"] == "corotational", "summary names the material")
finish()
