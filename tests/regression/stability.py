"""Stability at the extremes of the time step. A clamped square in free vibration (smooth and
rough initial velocity, no external work): at 0.9 of the critical step the energy stays bounded
over 10,000 steps; at 1.1 (forced) the growth is detected and the run stops with exit status 3,
a message, and the output written so far."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

prm = prm_path("tests", "regression", "prm", "stability_box.prm")
S = "Time integrator/Explicit central difference/"

# 0.9: 10,000 steps. The critical step of the 12x12 mesh is h / c_d = 1.4738e-7 s.
rc, so, se, out = run(prm, sets=[S + "Safety factor=0.9", S + "End time=%.6e" % (10000 * 0.9 * 1.4738035516780872e-07)])
check(rc == 0, "0.9 x critical runs (rc=%d) %s" % (rc, se[-300:]))
s = summary(out)
check(s["steps"] >= 10000, "%d steps" % s["steps"])
h, c = history(out)
total = [k + w for k, w in zip(c["kinetic"], c["internal"])]
e0 = total[0]
check(max(total) < 1.05 * e0 and min(total) > 0.95 * e0,
      "energy bounded: min %.4f, max %.4f of the initial" % (min(total) / e0, max(total) / e0))
check(s["energy_balance_error_max"] < 0.02, "energy-balance error %.2e" % s["energy_balance_error_max"])

# 1.1, forced: detected, exit 3.
rc, so, se, out = run(prm, sets=[S + "Safety factor=1.1", S + "Force time step=true", S + "End time=1e-4"])
check(rc == 3, "1.1 x critical stops with exit 3 (rc=%d)" % rc)
check("energy-balance error" in se and "1.100 x the critical" in se, "message names the cause: " + se.strip()[:200])
s = summary(out)
check(s["status"] == "numerical failure" and s["failure_step"] < 100, "summary records the failure at step %s" % s.get("failure_step"))
h, c = history(out)
check(len(c["time"]) >= 1, "history.csv keeps the steps before the failure")

# 1.1 without forcing: refused as input error before anything is written.
rc, so, se, out = run(prm, sets=[S + "Safety factor=1.1", S + "End time=1e-4"])
check(rc == 2 and "exceeds the critical step" in se and not os.path.exists(out),
      "unforced 1.1 refused with exit 2: " + se.strip()[:200])
finish()
