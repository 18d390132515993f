#!/usr/bin/python3
"""Issue 6: large-deflection cantilever under a dead tip load, corotational vs the elastica and
vs small strain, with the cost ratio measured side by side (results/corotational.{csv,md,png}).

    /usr/bin/python3 scripts/corotational_cantilever.py [build/fracas] [--quick] [--reuse]

(--reuse tabulates the runs already in output/corotational/ instead of rerunning them.)

Beam L x h = 1 x 0.05 m (prm/corotational_cantilever.prm), E = 1e8 Pa, nu = 0, plane strain,
EI = E h^3/12, load P = alpha EI / L^2 as a uniform traction P/h on the free end. Static
equilibrium by dynamic relaxation (mass damping 2 omega_1, load ramped over ~T_1, held to
3 T_1); the tip deflection is the vertical displacement of the end-face mid node. Reference: the
inextensible elastica (scripts/corotational_elastica.py). Mesh study at alpha = 1 (full Q1 with
2, 4, 8 cells through the thickness, square cells, and one-point + hourglass) to show the
discretization error; the load cases run on the finest full-integration mesh, each with both
kinematics, and the cost ratio is the ratio of the two wall times of the internal-force phase
(and of the whole run) on the same mesh and step count, run one after the other here.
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
QUICK = "--quick" in sys.argv
REUSE = "--reuse" in sys.argv
PRM = os.path.join(ROOT, "prm", "corotational_cantilever.prm")
OUT = os.path.join(ROOT, "output", "corotational")
E, h, L = 1e8, 0.05, 1.0
EI = E * h ** 3 / 12.0


def run_case(tag, alpha, n_thick, kinematics="corotational", quadrature="full"):
    P = alpha * EI / L ** 2
    out = os.path.join(OUT, tag)
    sets = ["Scene/Box/Cells=%d, %d" % (20 * n_thick, n_thick),
            "Boundary conditions/Traction=right: 0, %.12g" % (-P / h),
            "Finite elements/Kinematics=" + kinematics,
            "Finite elements/Quadrature=" + quadrature,
            "Time integrator/Explicit central difference/Energy error limit=1e3"]
    cmd = [FRACAS, PRM, "--output-dir", out]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    if REUSE and os.path.exists(os.path.join(out, "summary.json")):
        pass  # --reuse: tabulate a run this script made before, without rerunning it
    else:
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if p.returncode != 0:
            raise SystemExit("%s failed (%d): %s" % (tag, p.returncode, p.stderr[-1000:]))
    wall = time.time() - t0
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    uy = [float(r["tip_uy"]) for r in rows]
    ke = [float(r["kinetic"]) for r in rows]
    t = [float(r["time"]) for r in rows]
    # Static convergence: change of the tip deflection over the last 10 % of the run.
    i90 = min(range(len(t)), key=lambda i: abs(t[i] - 0.9 * t[-1]))
    drift = abs(uy[-1] - uy[i90]) / abs(uy[-1])
    res = dict(tag=tag, alpha=alpha, P=P, n_thick=n_thick, kinematics=kinematics,
               quadrature=quadrature, deflection=-uy[-1] / L, tip_ux=float(rows[-1]["tip_ux"]),
               drift=drift, ke_ratio=ke[-1] / max(ke), steps=s["steps"],
               force_time=s["timers"].get("internal force", float("nan")),
               wall=s.get("wall_time_s", wall), energy_error=s.get("energy_balance_error_max"))
    print("%-28s delta/L = %.6f  drift %.1e  KE_end/KE_max %.1e  steps %d  f_int %.2f s  wall %.2f s"
          % (tag, res["deflection"], drift, res["ke_ratio"], res["steps"], res["force_time"], res["wall"]),
          flush=True)
    return res


def main():
    os.makedirs(OUT, exist_ok=True)
    ref = {a: elastica(a)[0] for a in (1.0, 2.0, 5.0)}
    mesh = []
    thick = (2, 4) if QUICK else (2, 4, 8)
    for n in thick:
        mesh.append(run_case("mesh_full_n%d" % n, 1.0, n))
    for n in thick[1:]:
        mesh.append(run_case("mesh_onepoint_n%d" % n, 1.0, n, quadrature="one point"))
    n_fine = thick[-1]
    loads = []
    for a in (1.0, 2.0, 5.0):
        c = next((m for m in mesh if m["n_thick"] == n_fine and m["quadrature"] == "full"), None) \
            if a == 1.0 else None
        c = c or run_case("corot_alpha%g" % a, a, n_fine)
        sm = run_case("small_alpha%g" % a, a, n_fine, kinematics="small strain")
        loads.append((a, c, sm))

    with open(os.path.join(ROOT, "results", "corotational.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["case", "tip_load", "tip_deflection", "reference_deflection", "rel_error", "cost_ratio"])
        for a, c, sm in loads:
            ratio = c["force_time"] / sm["force_time"]
            for r in (c, sm):
                d = r["deflection"] * L
                w.writerow(["%s_PL2/EI=%g_n%d" % (r["kinematics"].replace(" ", "_"), a, n_fine),
                            "%.6g" % r["P"], "%.6g" % d, "%.6g" % (ref[a] * L),
                            "%.4g" % ((d - ref[a] * L) / (ref[a] * L)),
                            "%.3f" % (ratio if r is c else 1.0)])
        for m in mesh:
            d = m["deflection"] * L
            w.writerow(["mesh_%s_PL2/EI=1_n%d" % (m["quadrature"].replace(" ", "_"), m["n_thick"]),
                        "%.6g" % m["P"], "%.6g" % d, "%.6g" % (ref[1.0] * L),
                        "%.4g" % ((d - ref[1.0]) / ref[1.0]), ""])
    with open(os.path.join(OUT, "study.json"), "w") as f:
        json.dump(dict(mesh=mesh, loads=[dict(alpha=a, corotational=c, small=sm) for a, c, sm in loads],
                       reference=ref), f, indent=1)
    # Markdown tables for results/corotational.md.
    print("\n| mesh (cells) | quadrature | delta/L | elastica | rel. error | steps | KE_end/KE_max | drift last 10 % |")
    print("|---|---|---|---|---|---|---|---|")
    for m in mesh:
        print("| %d x %d | %s | %.5f | %.5f | %+.3f %% | %d | %.1e | %.1e |" % (
            20 * m["n_thick"], m["n_thick"], m["quadrature"], m["deflection"], ref[1.0],
            100 * (m["deflection"] - ref[1.0]) / ref[1.0], m["steps"], m["ke_ratio"], m["drift"]))
    print("\n| PL^2/EI | elastica delta/L | corotational | rel. error | small strain | rel. error | "
          "f_int time corot / small | wall corot / small |")
    print("|---|---|---|---|---|---|---|---|")
    for a, c, sm in loads:
        print("| %g | %.5f | %.5f | %+.3f %% | %.5f | %+.1f %% | %.2f | %.2f |" % (
            a, ref[a], c["deflection"], 100 * (c["deflection"] - ref[a]) / ref[a], sm["deflection"],
            100 * (sm["deflection"] - ref[a]) / ref[a], c["force_time"] / sm["force_time"],
            c["wall"] / sm["wall"]))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
        al = np.linspace(0.01, 5.5, 23)
        plt.figure(figsize=(5.5, 4))
        plt.plot(al, [elastica(a, 200)[0] for a in al], "k-", label="elastica")  # plot only
        plt.plot(al, al / 3, "k:", label="linear theory PL^3/3EI")
        plt.plot([a for a, _, _ in loads], [c["deflection"] for _, c, _ in loads], "o", label="corotational Q1")
        plt.plot([a for a, _, _ in loads], [s["deflection"] for _, _, s in loads], "s", mfc="none",
                 label="small-strain Q1")
        plt.xlabel("PL^2/EI")
        plt.ylabel("tip deflection / L")
        plt.ylim(0, 1.9)
        plt.legend()
        plt.tight_layout()
        plt.savefig(os.path.join(ROOT, "results", "corotational.png"), dpi=120)
    except ImportError:
        pass


if __name__ == "__main__":
    main()
