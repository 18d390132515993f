#!/usr/bin/python3
"""One CSV row of the quasi-static solver benchmarks (quasi_static_linear_solvers.sh,
quasi_static_reuse_factorization.sh) from a run's summary.json and history.csv: dofs, steps, wall,
the 'linear solve' timer, solves, factorizations, iterations per solve [, dissipated energy (J, the
beam's 15 mm thickness)], and the largest difference of the load history from the reference run
(relative to its largest load, over the steps both have).
Usage: quasi_static_row.py RUN_DIR REFERENCE_DIR "mesh,open" SOLVER [--dissipation]"""
import csv, json, sys

d, ref, mesh, solver = sys.argv[1:5]
s = json.load(open(d + "/summary.json"))


def loads(p):
    return [float(r["reaction_load_y"]) for r in csv.DictReader(open(p + "/history.csv"))]


a, b = loads(d), loads(ref)
n = min(len(a), len(b))
diff = max(abs(x - y) for x, y in zip(a[:n], b[:n])) / max(abs(y) for y in b[:n])
cols = ["%s,%s,%d,%d,%.2f,%.2f,%d,%d,%.3g" % (mesh, solver, s["dofs"], s["steps"], s["wall_s"], s["timers"]["linear solve"],
                                            s["linear_solves"], s["linear_factorizations"], s["linear_iterations_per_solve"])]
if "--dissipation" in sys.argv[5:]:
    cols.append("%.6f" % (0.015 * s["energy"]["dissipated"]))
cols.append("%.2g" % diff)
print(",".join(cols))
