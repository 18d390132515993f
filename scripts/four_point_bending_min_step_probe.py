#!/usr/bin/python3
"""Session 17's minimum-step probe of the extra fine nonlocal beam: the dissipated energy (J) against the crack
opening (mm; time under opening control) of the probe (tolerance 0.02, Minimum step 1e-8 instead of 1e-7, run to
an opening of 0.13 mm by scripts/four_point_bending_session17.sh with PROBE=1) beside session 16's run (0.02, 1e-7),
this session's run at 0.01 and session 15's fine and 0.5 mm runs at 0.01, up to where the probe got.
Usage: four_point_bending_min_step_probe.py OUT15 OUT16 OUT17 CSV"""
import csv, sys
import numpy as np

out15, out16, out17, dst = sys.argv[1:]
runs = {"fine_tol0.01": out15 + "/sx01_fine/staggered_nonlocal-fine",
        "h0.5_tol0.01": out15 + "/sx01_h0p5/staggered_nonlocal-custom",
        "extra_fine_tol0.02": out16 + "/si02_xfine/staggered_nonlocal-extra_fine",
        "extra_fine_tol0.01": out17 + "/sx01_xfine/staggered_nonlocal-extra_fine",
        "extra_fine_tol0.02_min_step_1e-8": out17 + "/probe_min1e-8"}
B = 0.015  # thickness (m): history.csv is per unit thickness
data = {}
for k, p in runs.items():
    h = list(csv.DictReader(open(p + "/history.csv")))
    data[k] = (np.array([float(r["time"]) for r in h]), B * np.array([float(r["dissipated"]) for r in h]))
reached = data["extra_fine_tol0.02_min_step_1e-8"][0][-1]
with open(dst, "w") as f:
    f.write("# /usr/bin/python3 scripts/four_point_bending_min_step_probe.py %s; the probe reached %.4f mm in %d steps\n"
            % (" ".join(sys.argv[1:]), reached, len(data["extra_fine_tol0.02_min_step_1e-8"][0])))
    f.write("opening_mm," + ",".join("dissipated_J_" + k for k in runs) + "\n")
    for t in [0.08, 0.09, 0.1, 0.105, 0.11, 0.115, 0.12, 0.125, 0.13]:
        if t <= reached + 1e-12:
            f.write("%.3f," % t + ",".join("%.5f" % np.interp(t, *data[k]) for k in runs) + "\n")
print(open(dst).read())
