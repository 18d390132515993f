#!/usr/bin/python3
"""Dynamic relaxation versus quasi-static Newton on one case (issue 5 item 3): the coarse
four-point bending beam with rescaling, loading plates moved down by 0.3 mm (through the peak
into softening).

Dynamic relaxation = the explicit central-difference integrator with mass damping (alpha = 1e4
1/s, about the first bending frequency 2 pi 1.4 kHz), mass scaling to a 5 us step and the
displacement ramped over 10 ms (about 14 periods of the first bending mode), then held until the
out-of-balance force on the free dofs is below 1e-3 of the reactions (Residual stop tolerance).
Newton: prm/four_point_bending.prm as is (IMPL-EX since issue 5 session 3; the committed
results/four_point_bending_dr.* predate that and were made with the implicit update). Both run
in this script, one after the other.

Writes results/four_point_bending_dr.csv (one row per solver) and
results/four_point_bending_dr.png (load-displacement of both).
    /usr/bin/python3 scripts/four_point_bending_dr.py [--fracas build/fracas]
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
B = 0.015
END = 3e-4
COMMON = ["Scene/Four point bending/Mesh=coarse", "Material model/Orthotropic damage/Regularization=rescaling",
          "Boundary conditions/Prescribed displacement=load: y = %g" % -END, "Output/VTU frames=0"]
SOLVERS = {
    "newton": [],
    # The explicit integrator with the implicit (Box 4.1) stress update: the prm's IMPL-EX
    # default is meant for Newton (each load step linear), not for explicit time steps.
    "dynamic relaxation": ["Time integrator/Model name=explicit central difference",
                           "Material model/Orthotropic damage/Stress integration=implicit",
                           "Boundary conditions/Ramp time=0.01",
                           "Time integrator/Explicit central difference/End time=0.02",
                           "Time integrator/Explicit central difference/Mass damping=1e4",
                           "Finite elements/Mass scaling time step=5e-6",
                           "Time integrator/Explicit central difference/Residual stop tolerance=1e-3",
                           "Time integrator/Explicit central difference/Residual stop time=0.01",
                           "Output/History interval=20"],
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "four_point_bending_dr"))
    a = ap.parse_args()
    rows, curves = [], {}
    for name, sets in SOLVERS.items():
        out = os.path.join(a.out, name.replace(" ", "_"))
        if os.path.exists(out):
            shutil.rmtree(out)
        cmd = [a.fracas, os.path.join(ROOT, "prm", "four_point_bending.prm"), "--output-dir", out]
        for s in COMMON + sets:
            cmd += ["--set", s]
        t0 = time.time()
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        wall = time.time() - t0
        s = json.load(open(os.path.join(out, "summary.json")))
        with open(os.path.join(out, "history.csv")) as f:
            r = list(csv.DictReader(f))
        d = np.array([-float(x["load_point_uy"]) * 1e3 for x in r])
        P = np.array([-float(x["reaction_load_y"]) * B for x in r])
        curves[name] = (d, P)
        rows.append(dict(solver=name, rc=p.returncode, peak_load_N=P.max(), disp_at_peak_mm=d[np.argmax(P)],
                         final_load_N=P[-1], final_disp_mm=d[-1], dissipated_J=s["energy"]["dissipated"] * B,
                         steps=s["steps"], iterations=s.get("newton_iterations", s["steps"]), wall_s=wall,
                         residual=s.get("relaxation_residual", ""), added_mass=s.get("added_mass_fraction", "")))
        print(rows[-1], flush=True)
    with open(os.path.join(ROOT, "results", "four_point_bending_dr.csv"), "w") as f:
        keys = list(rows[0].keys())
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(("%.6g" % r[k]) if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    plt.figure(figsize=(6, 4))
    for name, (d, P) in curves.items():
        plt.plot(d, P, "-" if name == "newton" else "--", label=name)
    plt.xlabel("load-point displacement (mm)")
    plt.ylabel("total load P (N)")
    plt.title("coarse beam, rescaling: Newton vs dynamic relaxation")
    plt.legend()
    plt.grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig(os.path.join(ROOT, "results", "four_point_bending_dr.png"), dpi=120)


if __name__ == "__main__":
    main()
