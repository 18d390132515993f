"""prm/wave_bar.prm against d'Alembert: arrival time and amplitude at the probe within 2 %,
energy-balance error below 1 % over the run. The metrics of summary.json are recomputed here
from history.csv, independently of the scene's own postprocessing."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

rc, so, se, out = run(prm_path("prm", "wave_bar.prm"), sets=["Output/VTU frames=0"])
check(rc == 0, "wave bar runs (rc=%d) %s" % (rc, se[-300:]))
s = summary(out)
m = s["metrics"]
check(m["arrival_time_rel_error"] < 0.02, "arrival time error %.2e < 2 %%" % m["arrival_time_rel_error"])
check(m["amplitude_rel_error"] < 0.02, "amplitude error %.2e < 2 %%" % m["amplitude_rel_error"])
check(s["energy_balance_error_max"] < 0.01, "energy-balance error %.2e < 1 %%" % s["energy_balance_error_max"])

# Independent recomputation: steel, uniaxial strain, c = sqrt((lambda + 2 mu) / rho).
E, nu, rho, L, x, v0, tr = 190e9, 0.3, 8000.0, 1.0, 0.5, 1.0, 2e-5
c = math.sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho)
h, cols = history(out)
t, v = cols["time"], cols["probe_vx"]
ta = x / c + tr / 2
arr = next(t[i - 1] + (0.5 - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1])
           for i in range(1, len(t)) if v[i - 1] < 0.5 * v0 <= v[i])
check(abs(arr - ta) / ta < 0.02, "recomputed arrival %.4e s vs exact %.4e s" % (arr, ta))
plateau = [vi for ti, vi in zip(t, v) if ta + tr <= ti <= (2 * L - x) / c - tr]
amp = sum(plateau) / len(plateau)
check(abs(amp - v0) < 0.02 * v0, "recomputed plateau %.5f m/s vs %.1f" % (amp, v0))
# Before the front arrives the probe is at rest.
early = [abs(vi) for ti, vi in zip(t, v) if ti < x / c - 4 * tr]
check(max(early) < 0.02 * v0, "probe at rest before the front (max %.2e)" % max(early))

# Mass scaling to twice the critical step: every cell gets 4x the density, so the wave runs at
# c / 2 (arrival at x / (c / 2)) and the added mass is 300 %.
dtc = s["time_step_critical"]
rc, so, se, out = run(prm_path("prm", "wave_bar.prm"),
                      sets=["Output/VTU frames=0", "Finite elements/Mass scaling time step=%.10e" % (2 * dtc),
                            "Time integrator/Explicit central difference/End time=4.4e-4"])
check(rc == 0, "mass-scaled wave bar runs (rc=%d)" % rc)
ms = summary(out)
check(abs(ms["added_mass_fraction"] - 3.0) < 1e-9, "added mass %.6f = 3" % ms["added_mass_fraction"])
check(abs(ms["time_step_critical"] - 2 * dtc) < 1e-9 * dtc, "critical step doubled")
h, cols = history(out)
t, v = cols["time"], cols["probe_vx"]
arr = next(t[i - 1] + (0.5 - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1])
           for i in range(1, len(t)) if v[i - 1] < 0.5 * v0 <= v[i])
ta2 = x / (c / 2) + tr / 2
check(abs(arr - ta2) / ta2 < 0.02, "mass-scaled arrival %.4e s vs x / (c/2) = %.4e s" % (arr, ta2))

# Stiffness-proportional damping with beta = 0.2 dt_c: the critical step falls by
# sqrt(1 + 0.2^2) - 0.2, and the damping work closes the energy balance.
rc, so, se, out = run(prm_path("prm", "wave_bar.prm"),
                      sets=["Output/VTU frames=0", "Time integrator/Explicit central difference/Stiffness damping=%.10e" % (0.2 * dtc)])
check(rc == 0, "stiffness-damped wave bar runs (rc=%d) %s" % (rc, se[-200:]))
ds = summary(out)
check(abs(ds["time_step_critical_damped"] - dtc * (1.04 ** 0.5 - 0.2)) < 1e-9 * dtc, "damped critical step = (sqrt(1.04) - 0.2) dt_c")
check(ds["energy"]["damping"] > 0 and ds["energy_balance_error_max"] < 0.01,
      "damping work %.3e J closes the balance to %.2e" % (ds["energy"]["damping"], ds["energy_balance_error_max"]))
finish()
