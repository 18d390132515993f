#!/usr/bin/python3
"""Issue 6: the large-deflection cantilever by the quasi-static Newton integrator with
corotational kinematics, vs the elastica, with the cost ratio Newton-corotational /
Newton-small-strain and the wall-time ratio Newton / dynamic relaxation measured side by side in
this one run (results/corotational.{csv,md}).

    /usr/bin/python3 scripts/corotational_cantilever_newton.py [build/fracas] [--no-dr] [--reuse]

Same strip, material, mesh (160 x 8, full Q1) and dead tip load P = alpha EI / L^2 as the
dynamic-relaxation study (scripts/corotational_cantilever.py); the load is ramped linearly over
10 load steps (prm/corotational_cantilever_newton.prm). For alpha = 1, 2, 5: Newton corotational,
then Newton small strain, one after the other. Then (unless --no-dr) one dynamic-relaxation run,
alpha = 1 corotational, for the Newton / DR wall-time ratio on the same machine state.
Rows newton_corotational_PL2EI_<alpha> and newton_small_strain_PL2EI_<alpha> replace earlier
newton_* rows of results/corotational.csv; the other rows are kept.
"""
import csv
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from corotational_elastica import elastica  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRACAS = os.path.abspath(next((a for a in sys.argv[1:] if not a.startswith("--")),
                              os.path.join(ROOT, "build", "fracas")))
REUSE = "--reuse" in sys.argv
NO_DR = "--no-dr" in sys.argv
REUSE_DR = "--reuse-dr" in sys.argv  # rerun the Newton cases, tabulate the DR run made before
REPEATS = 3  # each Newton pair is run this often; the fastest repeat gives the times
OUT = os.path.join(ROOT, "output", "corotational_newton")
NEWTON = os.path.join(ROOT, "prm", "corotational_cantilever_newton.prm")
DR = os.path.join(ROOT, "prm", "corotational_cantilever.prm")
E, h, L = 1e8, 0.05, 1.0
EI = E * h ** 3 / 12.0
CSV = os.path.join(ROOT, "results", "corotational.csv")


def run(tag, prm, sets, reuse=False):
    out = os.path.join(OUT, tag)
    cmd = [FRACAS, prm, "--output-dir", out]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    if not ((REUSE or reuse) and os.path.exists(os.path.join(out, "summary.json"))):
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if p.returncode != 0:
            raise SystemExit("%s failed (%d): %s" % (tag, p.returncode, p.stderr[-1000:]))
    wall = time.time() - t0
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    return s, rows, wall


def newton_case(alpha, kinematics, repeat=0):
    P = alpha * EI / L ** 2
    tag = "newton_%s_%g" % (kinematics.replace(" ", "_"), alpha) + ("_r%d" % repeat if repeat else "")
    s, rows, wall = run(tag, NEWTON, ["Boundary conditions/Traction=right: 0, %.12g" % (-P / h),
                                      "Finite elements/Kinematics=" + kinematics])
    t = s.get("timers", {})
    res = dict(alpha=alpha, P=P, kinematics=kinematics, deflection=-float(rows[-1]["tip_uy"]) / L,
               steps=s["steps"], iterations=s["newton_iterations"],
               max_iterations=s["max_newton_iterations_in_a_step"],
               wall=s.get("wall_s", wall), wall_total=s.get("wall_time_s", wall),
               assembly=t.get("assemble tangent", float("nan")) + t.get("residual", 0.),
               solve=t.get("linear solve", float("nan")), qp_updates=s["qp_updates"],
               solves=s["linear_solves"])
    # Every evaluation assembles the tangent (no line search): steps + iterations evaluations.
    res["evaluations"] = res["qp_updates"] / (160 * 8 * 4)
    res["per_evaluation"] = res["assembly"] / res["evaluations"]
    print("%-34s delta/L = %.6f  steps %d  iterations %d (max %d)  wall %.2f s (run %.2f s)  assembly %.2f s  solve %.2f s"
          % (tag, res["deflection"], res["steps"], res["iterations"], res["max_iterations"], res["wall"], res["wall_total"],
             res["assembly"], res["solve"]), flush=True)
    return res


def main():
    os.makedirs(OUT, exist_ok=True)
    ref = {a: elastica(a)[0] for a in (1, 2, 5)}
    results = []
    for alpha in (1, 2, 5):
        pairs = [(newton_case(alpha, "corotational", r), newton_case(alpha, "small strain", r))
                 for r in range(REPEATS)]
        # Same answer every repeat; the times of the least disturbed (fastest) repeat.
        c = dict(min(pairs, key=lambda p: p[0]["wall"])[0])
        s = dict(min(pairs, key=lambda p: p[1]["wall"])[1])
        for key in ("wall", "wall_total", "per_evaluation"):
            c[key + "_range"] = (min(p[0][key] for p in pairs), max(p[0][key] for p in pairs))
            s[key + "_range"] = (min(p[1][key] for p in pairs), max(p[1][key] for p in pairs))
            c[key] = c[key + "_range"][0]
            s[key] = s[key + "_range"][0]
        results.append((c, s))
    # Load-step sensitivity (the hypoelastic mid-point update integrates along the load path):
    # alpha = 5 in 5, 10 (above) and 20 equal steps.
    steps_study = []
    for n in (5, 20):
        P = 5 * EI / L ** 2
        s, rows, wall = run("newton_corotational_5_steps%d" % n, NEWTON, [
            "Boundary conditions/Traction=right: 0, %.12g" % (-P / h),
            "Time integrator/Quasi-static newton/Initial step=%g" % (1. / n),
            "Time integrator/Quasi-static newton/Maximum step=%g" % (1. / n)])
        steps_study.append((n, -float(rows[-1]["tip_uy"]) / L, s["steps"], s["newton_iterations"],
                            s["max_newton_iterations_in_a_step"], s["cutbacks"]))
    dr = None
    if not NO_DR:
        P = EI / L ** 2
        s, rows, wall = run("dr_corotational_1", DR, [
            "Scene/Box/Cells=160, 8", "Boundary conditions/Traction=right: 0, %.12g" % (-P / h),
            "Time integrator/Explicit central difference/Energy error limit=1e3"], reuse=REUSE_DR)
        dr = dict(deflection=-float(rows[-1]["tip_uy"]) / L, wall=s.get("wall_time_s", wall), steps=s["steps"])
        print("dynamic relaxation alpha = 1: delta/L = %.6f  steps %d  wall %.1f s"
              % (dr["deflection"], dr["steps"], dr["wall"]), flush=True)

    # CSV: keep the other rows, replace the newton_* ones.
    with open(CSV) as f:
        old = [r for r in csv.reader(f)]
    header, keep = old[0], [r for r in old[1:] if not r[0].startswith("newton_")]
    new = []
    for c, s in results:
        a = c["alpha"]
        ratio = c["wall"] / s["wall"]
        for r, cr in ((c, "%.3f" % ratio), (s, "1.000")):
            new.append(["newton_%s_PL2EI_%g" % (r["kinematics"].replace(" ", "_"), a), "%.6g" % r["P"],
                        "%.6g" % r["deflection"], "%.6g" % ref[a], "%.4g" % (r["deflection"] / ref[a] - 1.), cr])
    with open(CSV, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(keep + new)

    print()
    print("| PL²/EI | elastica δ/L | Newton corotational | rel. error | steps | iterations (max/step) "
          "| Newton small strain | rel. error | iterations | wall corot / small | evaluations corot / small "
          "| assembly time per evaluation corot / small |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c, s in results:
        a = c["alpha"]
        print("| %g | %.5f | %.5f | %+.3f %% | %d | %d (%d) | %.5f | %+.1f %% | %d | %.2f | %d / %d | %.1f ms / %.2f ms = %.1f |"
              % (a, ref[a], c["deflection"], 100 * (c["deflection"] / ref[a] - 1), c["steps"], c["iterations"],
                 c["max_iterations"], s["deflection"], 100 * (s["deflection"] / ref[a] - 1), s["iterations"],
                 c["wall"] / s["wall"], c["evaluations"], s["evaluations"], 1e3 * c["per_evaluation"],
                 1e3 * s["per_evaluation"], c["per_evaluation"] / s["per_evaluation"]))
    print()
    c5 = results[2][0]
    for n, d, st, it, mx, cb in sorted(steps_study + [(10, c5["deflection"], c5["steps"], c5["iterations"],
                                                       c5["max_iterations"], 0)]):
        print("alpha = 5, %2d load steps: delta/L = %.6f (vs elastica %+.3f %%), %d steps, %d iterations "
              "(max %d), %d cut-backs" % (n, d, 100 * (d / ref[5] - 1), st, it, mx, cb))
    print()
    for c, s in results:
        print("alpha = %g, %d repeats: Newton corotational wall %.2f-%.2f s, small strain %.2f-%.2f s; per evaluation "
              "%.1f-%.1f ms vs %.2f-%.2f ms" % ((c["alpha"], REPEATS) + c["wall_range"] + s["wall_range"] +
                                                tuple(1e3 * x for x in c["per_evaluation_range"] + s["per_evaluation_range"])))
    if dr:
        c = results[0][0]
        print()
        print("alpha = 1: Newton corotational %.2f s vs dynamic relaxation %.1f s (%d steps): "
              "wall-time ratio Newton / DR = %.4f; deflections %.6f vs %.6f (rel. difference %.2e)"
              % (c["wall_total"], dr["wall"], dr["steps"], c["wall_total"] / dr["wall"], c["deflection"], dr["deflection"],
                 abs(c["deflection"] - dr["deflection"]) / dr["deflection"]))


if __name__ == "__main__":
    main()
