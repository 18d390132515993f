#!/usr/bin/python3
"""Session 22: the dissipated energy (J) against the crack opening (mm) of the extra fine nonlocal beam with Minimum
step 1e-8 to the end (CHOLMOD with the reuse of old factors, two ranks) beside session 17's probe with the same
settings (KLU, one rank, run to 0.13 mm; its values from results/four_point_bending_min_step_probe.csv) and this
session's fine and medium runs (tolerance 0.02). Two runs of one model that differ only by round-off in the linear
solves: how far apart they are measures how sensitive the snap-back path is.
Usage: four_point_bending_session22_paths.py OUT22 CSV"""
import csv, sys
import numpy as np

out22, dst = sys.argv[1:]
B = 0.015  # thickness (m): history.csv is per unit thickness


def series(p):
    h = list(csv.DictReader(open(p + "/history.csv")))
    return np.array([float(r["time"]) for r in h]), B * np.array([float(r["dissipated"]) for r in h])


runs = {"extra_fine_min_step_1e-8_cholmod_reuse_np2": out22 + "/x8_xfine/staggered_nonlocal-extra_fine",
        "fine_tol0.02": out22 + "/si02_fine/staggered_nonlocal-fine",
        "medium_tol0.02": out22 + "/si02_medium/staggered_nonlocal-medium"}
data = {k: series(p) for k, p in runs.items()}
probe = {float(r["opening_mm"]): float(r["dissipated_J_extra_fine_tol0.02_min_step_1e-8"])
         for r in csv.DictReader(l for l in open("results/four_point_bending_min_step_probe.csv") if not l.startswith("#"))}
with open(dst, "w") as f:
    f.write("# /usr/bin/python3 scripts/four_point_bending_session22_paths.py %s %s\n" % tuple(sys.argv[1:]))
    f.write("opening_mm,dissipated_J_probe_session17_klu," + ",".join("dissipated_J_" + k for k in runs) +
            ",rel_diff_run_vs_probe\n")
    for t in [0.08, 0.09, 0.1, 0.105, 0.11, 0.115, 0.12, 0.125, 0.13, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]:
        vals = ["%.5f" % np.interp(t, *data[k]) if t <= data[k][0][-1] + 1e-12 else "" for k in runs]
        p = probe.get(t)
        rel = "%.4f" % (np.interp(t, *data["extra_fine_min_step_1e-8_cholmod_reuse_np2"]) / p - 1.) if p else ""
        f.write("%.3f,%s,%s,%s\n" % (t, "%.5f" % p if p else "", ",".join(vals), rel))
print(open(dst).read())
