"""Helpers for the regression, mpi and input tests: run build/fracas and read its outputs.

Each test is a small Python script run by ctest as
    /usr/bin/python3 tests/<area>/<name>.py <path to fracas> <scratch directory>
and exits non-zero (with a message) when an assertion fails.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

FRACAS = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else "build/fracas"
SCRATCH = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else "/tmp/fracas-test"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]

failures = []


def run(prm, sets=(), out=None, ranks=1, timeout=600):
    """Runs fracas; returns (returncode, stdout, stderr, output directory)."""
    out = out or os.path.join(SCRATCH, "out")
    if os.path.exists(out):
        shutil.rmtree(out)
    cmd = [FRACAS, prm, "--output-dir", out]
    for s in sets:
        cmd += ["--set", s]
    if ranks > 1:
        cmd = MPIRUN + ["-np", str(ranks)] + cmd
    env = dict(os.environ, OMPI_MCA_rmaps_base_oversubscribe="1")
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, cwd=ROOT)
    return p.returncode, p.stdout, p.stderr, out


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def history(out):
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    cols = {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(header)}
    return header, cols


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)


def prm_path(*parts):
    return os.path.join(ROOT, *parts)


def crack_columns(out, damage=0.5, depth_fraction=0.5):
    """The x of every column of cells in <out>/damage_cells.csv (x,y,damage,...) whose damage
    exceeds `damage` over at least `depth_fraction` of the depth (four-point bending: a crack;
    the bearing damage under the supports is one cell deep and is not one)."""
    cols = {}
    with open(os.path.join(out, "damage_cells.csv")) as f:
        next(f)
        for line in f:
            x, y, w = map(float, line.split(",")[:3])
            cols.setdefault(round(x, 7), []).append(w)
    return sorted(x for x, ws in cols.items() if sum(1 for v in ws if v > damage) >= depth_fraction * len(ws))
