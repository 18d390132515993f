"""summary.json says where the elastic constants came from (issue 8 item 4): "typed" for the
constants of the .prm, the unit cell's one-line account when they were homogenized."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from fracas_test import check, finish, prm_path, run, summary

short = ["Scene/Kalthoff/Cells=25", "Scene/Kalthoff/End time=3e-7", "Output/VTU frames=0"]
D = "Material model/Orthotropic damage/"

rc, so, se, out = run(prm_path("prm", "kalthoff.prm"), short)
check(rc == 0, "typed run exits 0 (rc %d: %s)" % (rc, se[-500:]))
if rc == 0:
    src = summary(out).get("elastic_constants_source")
    check(src == "typed", "typed constants reported as 'typed' (got %r)" % src)

cell = [D + "Elastic constants=unit cell", D + "Unit cell/Cell type=homogeneous",
        D + "Unit cell/Cell size=1, 1", D + "Unit cell/Elements per side=2",
        D + "Unit cell/Phases=steel: isotropic E=190e9, nu=0.3"]
rc, so, se, out = run(prm_path("prm", "kalthoff.prm"), short + cell)
check(rc == 0, "unit-cell run exits 0 (rc %d: %s)" % (rc, se[-500:]))
if rc == 0:
    src = summary(out).get("elastic_constants_source", "")
    check(src.startswith("unit cell"), "homogenized constants reported as the unit cell (got %r)" % src)
finish()
