"""mpirun -np 2 gives the same history.csv as one rank: relative difference below 1e-10 on
every column (relative to the column's largest magnitude), for 2D full, 2D one-point and 3D."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

cases = {
    "plate_2d": (prm_path("tests", "mpi", "loaded_plate.prm"), []),
    "plate_2d_one_point": (prm_path("tests", "mpi", "loaded_plate.prm"), ["Finite elements/Quadrature=one point"]),
    "bar_3d": (prm_path("prm", "wave_bar.prm"),
               ["Dimension=3", "Scene/Wave bar/Cells along=60", "Scene/Wave bar/Cells across=2",
                "Scene/Wave bar/Width=0.05", "Time integrator/Explicit central difference/End time=1e-4",
                "Output/VTU frames=1"]),
}
for name, (prm, sets) in cases.items():
    r1 = run(prm, sets, out=os.path.join(SCRATCH, name + "-np1"))
    r2 = run(prm, sets, out=os.path.join(SCRATCH, name + "-np2"), ranks=2)
    check(r1[0] == 0 and r2[0] == 0, "%s runs on 1 and 2 ranks (rc %d, %d) %s" % (name, r1[0], r2[0], r2[2][-300:]))
    if r1[0] or r2[0]:
        continue
    check(summary(r2[3])["ranks"] == 2, "%s: the second run used 2 ranks" % name)
    h1, c1 = history(r1[3])
    h2, c2 = history(r2[3])
    check(h1 == h2 and len(c1["time"]) == len(c2["time"]), "%s: same columns and rows" % name)
    worst, where = 0.0, ""
    for col in h1:
        scale = max(max(abs(x) for x in c1[col]), 1e-300)
        d = max(abs(a - b) for a, b in zip(c1[col], c2[col])) / scale
        if d > worst:
            worst, where = d, col
    check(worst < 1e-10, "%s: largest relative difference %.2e (column %s)" % (name, worst, where or "-"))
    check(os.path.exists(os.path.join(r2[3], "solution.pvd")), "%s: pvd series written" % name)
finish()
