"""'Regularization = staggered nonlocal strain' on the four-point beam (issue 5, session 24; not in
the seed): the medium mesh (R/h = 2.1) with session 23's settings (spreader b = 0.505, the 1 % bump,
opening + IMPL-EX error control at tolerance 0.02, 0.3125 um base steps) to the plates' 0.5 mm.
(i)   it reaches 0.5 mm with the energy balance closed to 1 %;
(ii)  peak, its displacement and the dissipation to 0.5 mm are those of the study's run of the same
      beam to 1.5 mm (scripts/four_point_bending_session24.sh, results/four_point_bending_nonlocal_strain.md),
      whose opening steps up to 0.5 mm are this run's: 398.24 N at 0.300 mm, 0.07546 J;
(iii) the operator averages the strain at every point: its peak is above the seed's operator's on
      the same mesh (329.5 N, session 23) by more than 10 % (the averaged strain at the bottom fibre lags
      the local one in the bending gradient), and the most damaged cell lies between the loading points."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import FIXED_STEP, QS, B, hinged_plates as plates, run_load  # noqa: E402

SETS = plates(5e-4, ", spreader 0.505") + FIXED_STEP + [
    "Scene/Four point bending/Mesh=medium", "Scene/Four point bending/Imperfection depth fraction=0.01",
    "Material model/Orthotropic damage/Regularization=staggered nonlocal strain", "Output/VTU frames=0",
    QS + "Control=opening", QS + "Opening probes=opening_left, opening_right", QS + "Opening end=1e-3",
    QS + "IMPL-EX error tolerance=0.02"]
REF = {"peak_load_N": 398.238, "disp_at_peak_mm": 0.3001, "dissipated_0p5mm_J": 0.07546}
SEED_OPERATOR_PEAK = 329.5

r = run_load("medium, staggered nonlocal strain", SETS, os.path.join(SCRATCH, "fpb_nonlocal_strain"))
if r is not None:
    s, c, P = r
    u = np.asarray(c["load_factor"]) * 0.5  # pivot displacement, mm
    D = np.asarray(c["dissipated"]) * B
    i = int(np.argmax(P))
    print("peak %.3f N at %.4f mm, dissipated %.6g J at %.4f mm, %d steps, energy balance %.2e"
          % (P[i], u[i], D[-1], u[-1], s["steps"], s["energy_balance_error_max"]))
    check(abs(u[-1] - 0.5) < 1e-6, "reaches 0.5 mm (%.4f)" % u[-1])
    check(s["energy_balance_error_max"] < 0.01, "energy balance %.2e < 1 %%" % s["energy_balance_error_max"])
    check(abs(P[i] / REF["peak_load_N"] - 1) < 0.005, "peak %.3f N vs %.3f N (0.5 %%)" % (P[i], REF["peak_load_N"]))
    check(abs(u[i] - REF["disp_at_peak_mm"]) < 0.005, "displacement at the peak %.4f vs %.4f mm" % (u[i], REF["disp_at_peak_mm"]))
    check(abs(D[-1] / REF["dissipated_0p5mm_J"] - 1) < 0.02,
          "dissipation to 0.5 mm %.5f J vs %.5f J (2 %%)" % (D[-1], REF["dissipated_0p5mm_J"]))
    check(P[i] > 1.1 * SEED_OPERATOR_PEAK, "peak %.1f N above 1.1 x the seed operator's %.1f N" % (P[i], SEED_OPERATOR_PEAK))
    m = s["metrics"]
    check(m["x_load_left"] <= m["max_damage_x"] <= m["x_load_right"],
          "most damaged cell between the loading points (x = %.1f mm)" % (m["max_damage_x"] * 1e3))
finish()
