"""A gmsh .msh mesh (unstructured quads, physical tags as boundary names) relaxed to the static
uniaxial-tension solution: the corner displacement is t L / E and the reaction on the left
balances the traction, both within 0.5 %."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

rc, so, se, out = run(prm_path("tests", "regression", "gmsh_plate.prm"))
check(rc == 0, "gmsh plate runs (rc=%d) %s" % (rc, se[-300:]))
s = summary(out)
check(s["cells"] > 100, "mesh read from the .msh file: %d cells" % s["cells"])
h, c = history(out)
t, L, E = 1e6, 0.1, 190e9
ux = c["corner_ux"][-1]
check(abs(ux - t * L / E) < 0.005 * t * L / E, "corner u_x %.5e m vs t L / E = %.5e m" % (ux, t * L / E))
rx = c["reaction_left_x"][-1]
check(abs(rx + t * L) < 0.005 * t * L, "left reaction %.5e N/m balances -t L = %.5e" % (rx, -t * L))
import glob
csvs = sorted(glob.glob(os.path.join(out, "cells-*-r0.csv")))
check(len(csvs) == 2 and os.path.exists(os.path.join(out, "solution.pvd")), "both writers wrote their frames")
rows = [l.split(",") for l in open(csvs[-1]).read().splitlines()[2:]]
sxx = [float(r[2]) for r in rows]
check(len(rows) == s["cells"] and max(abs(v - t) for v in sxx) < 0.01 * t,
      "cell csv: %d cells, stress_xx = t within 1 %% (worst %.4e)" % (len(rows), max(abs(v - t) for v in sxx)))
finish()
