"""Bad input: each malformed .prm (or option) gives exit status 2, a message naming the
parameter (or the file), and writes nothing to the output directory."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

base = open(prm_path("prm", "wave_bar.prm")).read()
tmp = tempfile.mkdtemp(dir=SCRATCH if os.path.isdir(SCRATCH) else None)


def variant(name, text):
    path = os.path.join(tmp, name + ".prm")
    with open(path, "w") as f:
        f.write(text)
    return path


cases = [
    # (name, prm text or path, --set overrides, substrings expected in the message)
    ("unknown parameter", base + "set Frobnicate = 1\n", [], ["Frobnicate"]),
    ("out of range", base.replace("set Poisson's ratio = 0.3", "set Poisson's ratio = 0.7"), [], ["Poisson's ratio", "0.7"]),
    ("not a number", base.replace("set Density = 8000", "set Density = heavy"), [], ["Density", "heavy"]),
    ("unbalanced subsection", base + "subsection Output\n", [], ["subsection"]),
    ("unknown scene", base.replace("set Model name = wave bar", "set Model name = kalthof"), [], ["Model name", "kalthof"]),
    ("unknown material", base.replace("set Model name = linear elastic", "set Model name = unobtainium"), [], ["Model name", "unobtainium"]),
    ("missing mesh file", prm_path("tests", "mpi", "loaded_plate.prm"), ["Scene/Box/Mesh file=/nonexistent/plate.msh"], ["Mesh file", "/nonexistent/plate.msh"]),
    ("plane strain in 3D", base, ["Dimension=3", "Plane condition=plane strain"], ["Plane condition", "Dimension = 3"]),
    ("time step above critical", base, ["Time integrator/Explicit central difference/Time step=1e-5"], ["Time step", "exceeds the critical step"]),
    ("unknown boundary", prm_path("tests", "mpi", "loaded_plate.prm"), ["Boundary conditions/Fixed=leftt: x y"], ["Fixed", "leftt"]),
    ("bad component", prm_path("tests", "mpi", "loaded_plate.prm"), ["Boundary conditions/Fixed=left: w"], ["Fixed", "'w'"]),
    ("conflicting constraints", prm_path("tests", "mpi", "loaded_plate.prm"), ["Boundary conditions/Prescribed velocity=left: x = 1"], ["Boundary conditions", "different values"]),
    ("traction arity", prm_path("tests", "mpi", "loaded_plate.prm"), ["Boundary conditions/Traction=right: 1e6"], ["Traction", "2 components"]),
    ("undeclared --set", base, ["Output/Colour=red"], ["Output/Colour"]),
    ("orthotropic not positive definite", prm_path("tests", "mpi", "loaded_plate.prm"), ["Material model/Linear orthotropic/nu12=0.99"], ["Linear orthotropic", "positive definite"]),
    ("missing prm file", "/nonexistent/run.prm", [], ["/nonexistent/run.prm", "cannot open"]),
    # Staggered nonlocal at the extremes of R: smaller than the spacing of the quadrature points
    # (the operator would silently do nothing) and so large that the weights of every pair of
    # points (200 x 200 cells: 160,000 points) exceed the machine's memory.
    ("nonlocal radius below the point spacing", prm_path("prm", "kalthoff.prm"),
     ["Scene/Kalthoff/Cells=25", "Material model/Orthotropic damage/Regularization=staggered nonlocal",
      "Material model/Orthotropic damage/Nonlocal radius=1e-5"],
     ["Orthotropic damage/Nonlocal radius", "has a neighbour within R"]),
    ("nonlocal radius beyond memory", prm_path("prm", "kalthoff.prm"),
     ["Scene/Kalthoff/Cells=200", "Material model/Orthotropic damage/Regularization=staggered nonlocal",
      "Material model/Orthotropic damage/Nonlocal radius=1"],
     ["Orthotropic damage/Nonlocal radius", "GB available"]),
]

for name, text, sets, expected in cases:
    prm = text if (text.endswith(".prm") and "\n" not in text) else variant(name.replace(" ", "_"), text)
    out = os.path.join(SCRATCH, "bad-" + name.replace(" ", "_"))
    rc, so, se, out = run(prm, sets, out=out)
    msg = se.strip().replace("\n", " ")
    check(rc == 2, "%s: exit status %d" % (name, rc))
    check(all(e in se for e in expected), "%s: message names %s: %s" % (name, expected, msg[:240]))
    check(not os.path.exists(out), "%s: nothing written" % name)
    check("fracas: input error" in se, "%s: one clear 'input error' line" % name)

check(len(cases) >= 8, "%d malformed inputs tried" % len(cases))
finish()
