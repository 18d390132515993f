"""Kalthoff replay regression on the 50 x 50 mesh (prm/kalthoff.prm, 90 us), with rescaling and with
the main job's staggered nonlocal operator (about a second each): the crack angles, the initiation
time, the dissipated energy and the eroded-cell count are compared with the committed values of
tests/kalthoff/reference_50.json, each with its stated tolerance (absolute for angles and times,
relative for energy and counts). Also: the crack leaves from the notch tip upwards within the
issue's 70 +- 5 deg, below the Rayleigh speed, the energy balance closes, and history.csv carries
the eroded_cells column that agrees with summary.json."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "reference_50.json")) as f:
    ref = json.load(f)

for method, values in ref["methods"].items():
    def c(cond, msg, tag="[%s] " % method):
        check(cond, tag + msg)

    rc, so, se, out = run(prm_path("prm", "kalthoff.prm"),
                          sets=["Scene/Kalthoff/Cells=50", "Output/VTU frames=0",
                                "Material model/Orthotropic damage/Regularization=" + method])
    c(rc == 0, "kalthoff 50x50 runs (rc=%d) %s" % (rc, se[-400:]))
    if rc != 0:
        continue
    s = summary(out)
    m = s["metrics"]
    for key, spec in values.items():
        got, want = m[key], spec["value"]
        if "abs" in spec:
            ok = abs(got - want) <= spec["abs"]
            c(ok, "%s = %.6g vs reference %.6g (abs tol %.3g)" % (key, got, want, spec["abs"]))
        else:
            ok = abs(got - want) <= spec["rel"] * abs(want)
            c(ok, "%s = %.6g vs reference %.6g (rel tol %.3g)" % (key, got, want, spec["rel"]))
    c(m["crack_cells"] > 0, "a crack grows from the notch tip (%d cells)" % m["crack_cells"])
    c(m["crack_end_y"] > m["notch_y"], "the crack runs upwards (ends at y = %.4f m)" % m["crack_end_y"])
    c(65 <= m["crack_angle_initial_deg"] <= 75,
          "initial angle %.1f deg within 70 +- 5 (issue 4)" % m["crack_angle_initial_deg"])
    if method == "rescaling":  # the nonlocal band has a second branch down to the symmetry edge
        c(m["crack_main_branch_cells"] == m["crack_cells"],
              "unbranched crack (%d of %d cells on the main branch)" % (m["crack_main_branch_cells"], m["crack_cells"]))
    c(0 < m["peak_crack_speed_over_cR"] < 1, "peak crack speed %.3f c_R below c_R" % m["peak_crack_speed_over_cR"])
    # The study's peak speed: the front over the resolved window (2 mm cells: h / (0.1 c_R) = 7.1 us).
    c(abs(m["peak_front_speed_resolved_window"] - 2e-3 / (0.1 * m["rayleigh_speed"])) < 1e-9,
          "resolved speed window %.3g s = h / (0.1 c_R)" % m["peak_front_speed_resolved_window"])
    c(0 < m["peak_front_speed_resolved_over_cR"] < 1,
          "resolved front speed %.3f c_R below c_R" % m["peak_front_speed_resolved_over_cR"])
    # Near-tip angle and smoothed speed are reported; pairs 10 us apart are a subset of pairs 3 us
    # apart, so the smoothed peak can never exceed the 3 us one.
    c(-1 <= m["crack_angle_near_deg"] <= 180, "near-tip angle reported (%.1f deg)" % m["crack_angle_near_deg"])
    c(0 < m["peak_crack_speed_smoothed_over_cR"] <= m["peak_crack_speed_over_cR"] + 1e-12,
          "smoothed peak speed %.3f c_R <= 3 us peak %.3f c_R" % (m["peak_crack_speed_smoothed_over_cR"],
                                                               m["peak_crack_speed_over_cR"]))
    c(s["energy_balance_error_max"] < 0.05, "energy-balance error %.2e < 5 %%" % s["energy_balance_error_max"])
    h, cols = history(out)
    c("eroded_cells" in cols, "history.csv has an eroded_cells column")
    if "eroded_cells" in cols:
        e = cols["eroded_cells"]
        c(all(b >= a for a, b in zip(e, e[1:])), "eroded_cells never decreases")
        c(int(e[-1]) == s["eroded_cells"], "history eroded_cells %d == summary %d" % (e[-1], s["eroded_cells"]))
    for name in ("crack_path.csv", "crack_tip.csv"):
        c(os.path.exists(os.path.join(out, name)), name + " written")
finish()
