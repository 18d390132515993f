"""Opening control with the IMPL-EX error control follows the nonlocal beam's snap-back (issue 5,
session 11). Under displacement control the snap-back at the peak is crossed in a few steps: the
load falls by about 100 N in one step, the extrapolated damage overshoots and comes back, and the
dissipated energy (external work - stored energy) has steps where it falls. With Control = opening
and 'IMPL-EX error tolerance' the steps are cut where the extrapolated damage runs away from the
implicit one and the snap-back is followed: results/four_point_bending.md, session 11.

Coarse beam, spreader b = 0.505, staggered nonlocal m = 1 with the share converged in every step
(Nonlocal iterations), IMPL-EX, 0.3125 um base steps:
(i)   with opening + error control 0.05 the run reaches the plates' 0.5 mm, the plate displacement
      falls after the peak (the snap-back is followed; by 0.0045 mm on this mesh, 0.06 mm on the
      medium one), steps were rejected on the IMPL-EX error,
      no step drops the load by more than 25 N, and the negative increments of the dissipated
      energy sum to less than 1 % of it;
(ii)  under displacement control the same beam drops the load by more than 50 N in one step and
      its negative increments are more than 5 times those of (i);
(iii) the peak loads of the two agree within 1 % (the control changes the path after the peak,
      not the peak)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import FIXED_STEP, OPENING_ERROR_CONTROL, QS, B, hinged_plates as plates, run_load  # noqa: E402

BASE = plates(5e-4, ", spreader 0.505") + FIXED_STEP + [
    "Material model/Orthotropic damage/Regularization=staggered nonlocal", "Output/VTU frames=0",
    QS + "Nonlocal iterations=100", QS + "Nonlocal tolerance=1e-6"]

res = {}
for name, extra in (("opening_error_control", OPENING_ERROR_CONTROL), ("displacement_control", [])):
    r = run_load(name, BASE + extra, os.path.join(SCRATCH, "fpb_" + name))
    if r is None:
        continue
    s, c, P = r
    u = np.asarray(c["load_factor"]) * 0.5  # plate (pivot) displacement, mm
    D = np.asarray(c["dissipated"]) * B
    dD = np.diff(D)
    i = int(np.argmax(P))
    res[name] = dict(peak=P[i], drop=float(-np.diff(P).min()), neg=float(-dD[dD < 0.].sum()), end=D[-1],
                     fall=float(u[i] - u[i:].min()), reached=float(u[-1]), s=s)
    print("%s: peak %.2f N, largest one-step load drop %.1f N, negative dissipation increments %.3g J of "
          "%.4f J, plate displacement falls by %.4f mm after the peak, reached %.4f mm"
          % (name, P[i], res[name]["drop"], res[name]["neg"], D[-1], res[name]["fall"], u[-1]))

if "opening_error_control" in res:
    r = res["opening_error_control"]
    # (i)
    check(r["reached"] >= 0.5 - 1e-9, "opening + error control reaches 0.5 mm (%.4f)" % r["reached"])
    check(r["fall"] > 0.002, "the plate displacement falls by %.4f mm after the peak (> 0.002: snap-back followed)"
          % r["fall"])
    check(r["s"].get("implex_rejections", 0) > 0, "%d steps rejected on the IMPL-EX error"
          % r["s"].get("implex_rejections", 0))
    check(r["drop"] < 25., "largest one-step load drop %.1f N < 25 N" % r["drop"])
    check(r["neg"] < 0.01 * r["end"], "negative dissipation increments %.3g J < 1 %% of %.4f J" % (r["neg"], r["end"]))
if len(res) == 2:
    r, d = res["opening_error_control"], res["displacement_control"]
    # (ii)
    check(d["drop"] > 50., "displacement control: largest one-step load drop %.1f N > 50 N" % d["drop"])
    check(d["neg"] > 5. * r["neg"], "displacement control: negative increments %.3g J > 5 x %.3g J"
          % (d["neg"], r["neg"]))
    # (iii)
    check(abs(d["peak"] - r["peak"]) < 0.01 * r["peak"], "peaks %.2f and %.2f N within 1 %%" % (d["peak"], r["peak"]))
finish()
