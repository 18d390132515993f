#!/usr/bin/python3
"""The four-point beam's material law (Table 4.2 three-segment law, E = 8.5 GPa, h_ref = R = 2.6 mm,
IMPL-EX) with Residual stiffness 1e-4 (the prm's) and 0 on the 1D crack-band bar of prm/crack_band.prm (one weakened
element, quasi-static Newton, pulled to 0.4 mm): the dissipated energy per crack section for
rescaling and staggered nonlocal on N = 20 / 40 / 80 / 160 elements (h = 5 / 2.5 / 1.25 / 0.625 mm),
and the force left at 75 % of the end displacement (the tail; the bar's section is 0.1 / N m wide).

    /usr/bin/python3 scripts/four_point_bending_bar_law.py [--fracas build/fracas] [--step 0.00025]
        [--out output/fpb_bar] [--csv results/four_point_bending_bar_law.csv]
"""
import argparse
import csv
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAT = "Material model/Orthotropic damage/"
LAW = [MAT + "Young's moduli=8.5e9, 8.49e9, 8.49e9", MAT + "Shear moduli=3.54e9, 3.54e9, 3.54e9",
       MAT + "Onset effective strains=7.6470588235294e-4, 7.6470588235294e-4, 7.6470588235294e-4",
       MAT + "Failure effective strains=0.144, 0.144, 0.144", MAT + "Damage law=piecewise linear",
       MAT + "Piecewise linear law=7.6470588235294e-4:6.5e6, 0.0109:2.15e6, 0.144:0",
       MAT + "Reference element size=2.6e-3", MAT + "Nonlocal radius=2.6e-3", MAT + "Stress integration=impl-ex"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
    ap.add_argument("--step", type=float, default=0.00025, help="load step, fraction of the run")
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "fpb_bar"))
    ap.add_argument("--csv", default="")
    a = ap.parse_args()
    QN = "Time integrator/Quasi-static newton/"
    lines = ["elements,h_mm,method,residual_stiffness,dissipated_per_area_J_m2,force_at_75pct_N_per_m,rc"]
    for method, res in (("rescaling", 1e-4), ("staggered nonlocal", 1e-4), ("rescaling", 0.), ("staggered nonlocal", 0.)):
        for n in (20, 40, 80, 160):
            out = os.path.join(a.out, "%s-%g-%d" % (method.replace(" ", "_"), res, n))
            sets = ["Time integrator/Model name=quasi-static newton", QN + "End time=0.0133",
                    QN + "Initial step=%g" % a.step, QN + "Maximum step=%g" % a.step, QN + "Minimum step=1e-6",
                    "Scene/Crack band bar/Elements=%d" % n, MAT + "Regularization=" + method,
                    MAT + "Residual stiffness=%g" % res] + LAW
            cmd = [a.fracas, os.path.join(ROOT, "prm", "crack_band.prm"), "--output-dir", out]
            for s in sets:
                cmd += ["--set", s]
            rc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT).returncode
            s = json.load(open(os.path.join(out, "summary.json")))
            rows = list(csv.DictReader(open(os.path.join(out, "history.csv"))))
            F = [float(r["reaction_right_x"]) for r in rows]
            g = s.get("metrics", {}).get("dissipated_per_area", float("nan"))
            f75 = F[int(0.75 * (len(F) - 1))]
            print("%-18s residual stiffness %g, N = %3d (h = %.3f mm): %.1f J/m^2, force at 75 %% %.4g N/m, rc %d"
                  % (method, res, n, 100.0 / n, g, f75, rc), flush=True)
            lines.append("%d,%.4f,%s,%g,%.3f,%.5g,%d" % (n, 100.0 / n, method.replace(" ", "_"), res, g, f75, rc))
    if a.csv:
        open(a.csv, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
