"""Four-point bending regression on the coarse mesh (prm/four_point_bending.prm, rescaling,
quasi-static Newton with the implicit stress update, loading plates down by 0.45 mm): peak load, displacement at the peak and
dissipated energy against reference values of a committed run, the crack zone between the loading
points and the energy balance W_ext = stored + dissipated."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

B = 0.015
# Reference: this test's own run (1 rank, prm as committed). Peak and its displacement from the
# first run (0.5 mm, before the damage-coordinate-system fix b53b52a); after that fix Newton stops
# at 0.458 mm on this mesh (exit 3), so the run ends at 0.45 mm and the dissipated energy is the
# post-fix run's (117 load steps, 1145 Newton iterations); its peak matched the old one to 0.04 %.
# Since session 8 the prm grows the damage surface by 'overflow weighted' (smooth in the strain, so
# the implicit Newton iteration behaves as with eq. 4.30: 941 iterations in 111 steps, 8 cutbacks,
# to 0.45 mm); the reference is that run's. With eq. 4.30 (the values above): 417.367 N at 0.1791 mm,
# 0.0712576 J (-0.02 %, +0.0004 mm, -0.27 %).
REF = {"peak_load_N": 417.432, "disp_at_peak_mm": 0.1787, "dissipated_J": 0.0714495}
# The implicit path (Box 4.1 with the numerical consistent tangent) with the load steps this
# reference was made with; the prm's default is IMPL-EX since issue 5's third session (its own
# regression: tests/four_point_bending/implex.py).
IMPLICIT = ["Material model/Orthotropic damage/Stress integration=implicit",
            "Time integrator/Quasi-static newton/Initial step=0.005",
            "Time integrator/Quasi-static newton/Maximum step=0.01"]
rc, so, se, out = run(prm_path("prm", "four_point_bending.prm"),
                      ["Boundary conditions/Prescribed displacement=load: y = -4.5e-4", "Output/VTU frames=0"] + IMPLICIT,
                      out=os.path.join(SCRATCH, "coarse"))
check(rc == 0, "coarse rescaling runs (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    s = summary(out)
    h, c = history(out)
    d = [-x * 1e3 for x in c["load_point_uy"]]
    P = [-x * B for x in c["reaction_load_y"]]
    i = max(range(len(P)), key=lambda k: P[k])
    diss = s["energy"]["dissipated"] * B
    print("peak %.3f N at %.4f mm, dissipated %.6g J, %d Newton iterations in %d steps"
          % (P[i], d[i], diss, s["newton_iterations"], s["steps"]))
    check(abs(P[i] / REF["peak_load_N"] - 1) < 0.01, "peak load %.3f N vs reference %.2f N (1 %%)" % (P[i], REF["peak_load_N"]))
    check(abs(d[i] - REF["disp_at_peak_mm"]) < 0.01, "displacement at peak %.4f mm vs %.3f mm (0.01 mm)" % (d[i], REF["disp_at_peak_mm"]))
    check(abs(diss / REF["dissipated_J"] - 1) < 0.02, "dissipated %.5g J vs reference %.5g J (2 %%)" % (diss, REF["dissipated_J"]))
    m = s["metrics"]
    check(m["x_load_left"] - 2.5e-3 <= m["max_damage_x"] <= m["x_load_right"] + 2.5e-3,
          "most damaged cell between the loading points (x = %.1f mm)" % (m["max_damage_x"] * 1e3))
    # Cracks: columns of cells (same x) with damage > 0.5 over at least half the depth (the
    # bearing damage under the supports is one cell deep and is not a crack).
    cracks = crack_columns(out)
    print("crack columns at x =", ", ".join("%.2f mm" % (x * 1e3) for x in cracks))
    check(len(cracks) > 0 and all(m["x_load_left"] - 1e-6 <= x <= m["x_load_right"] + 1e-6 for x in cracks),
          "every crack column lies in the constant-moment zone between the loading points, plates included")
    check(s["energy_balance_error_max"] < 1e-3, "energy balance %.2e" % s["energy_balance_error_max"])
finish()
