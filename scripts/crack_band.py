#!/usr/bin/python3
"""Crack-band test (issue 3; seed §4.3, eq. 4.47): prm/crack_band.prm for N = 10 ... 160
elements and Regularization = none / rescaling / staggered nonlocal. Writes
results/crack_band.csv (elements,method,dissipated_per_area_over_Gf), results/crack_band.md
and results/crack_band.png.

    /usr/bin/python3 scripts/crack_band.py [--fracas build/fracas] [--elements 10,20,40,80,160]
        [--nonlocal-extra 320] [--reuse]

The nonlocal spread is reported over all meshes and over the meshes with R/h >= 4 (the bell
kernel of radius R needs a few elements per radius; N = 10 has R/h = 2.3).
"""
import argparse
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GF = 100.0  # J/m^2, prm/crack_band.prm
L, R = 0.1, 0.0234375  # bar length and nonlocal radius of prm/crack_band.prm (m)
MIN_R_OVER_H = 4.0
METHODS = ["none", "rescaling", "staggered nonlocal"]


def run_case(fracas, n, method, out, reuse=False):
    lib = os.path.join(os.path.dirname(os.path.abspath(fracas)), "libfracas_core.so")
    done = os.path.join(out, "summary.json")
    fresh = reuse and os.path.exists(done) and (not os.path.exists(lib) or
                                                os.path.getmtime(done) > os.path.getmtime(lib))
    cmd = [fracas, os.path.join(ROOT, "prm", "crack_band.prm"), "--output-dir", out,
           "--set", "Scene/Crack band bar/Elements=%d" % n,
           "--set", "Material model/Orthotropic damage/Regularization=%s" % method]
    p = subprocess.run(["true"] if fresh else cmd, capture_output=True, text=True, cwd=ROOT)
    if p.returncode != 0:
        sys.exit("fracas failed for N=%d %s:\n%s\n%s" % (n, method, p.stdout[-2000:], p.stderr[-2000:]))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    m = s["metrics"]
    return {"elements": n, "method": method,
            "ratio": m["dissipated_per_area"] / GF,
            "ratio_total": s["energy"]["dissipated"] / m["crack_section"] / GF,
            "points": m["dissipating_points"], "steps": s["steps"],
            "energy_error": s["energy_balance_error_max"],
            "qp_per_s": s["qp_updates_per_s"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
    ap.add_argument("--elements", default="10,20,40,80,160")
    ap.add_argument("--scratch", default="/tmp/fracas-crack-band")
    ap.add_argument("--nonlocal-extra", default="", help="more meshes for staggered nonlocal only, e.g. 320")
    ap.add_argument("--reuse", action="store_true",
                    help="keep a run whose summary.json is newer than build/libfracas_core.so")
    ap.add_argument("--results", default=os.path.join(ROOT, "results"))
    a = ap.parse_args()
    elements = [int(e) for e in a.elements.split(",")]
    extra = [int(e) for e in a.nonlocal_extra.split(",") if e]
    rows = []
    for method in METHODS:
        for n in elements + (extra if method == "staggered nonlocal" else []):
            r = run_case(a.fracas, n, method, os.path.join(a.scratch, "%s-%d" % (method.replace(" ", "_"), n)),
                         a.reuse)
            print("%-20s N=%4d  D/(A G_f) = %.4f  (points dissipating %d, steps %d, energy error %.2e)" %
                  (method, n, r["ratio"], r["points"], r["steps"], r["energy_error"]))
            rows.append(r)
    os.makedirs(a.results, exist_ok=True)
    with open(os.path.join(a.results, "crack_band.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["elements", "method", "dissipated_per_area_over_Gf"])
        for r in rows:
            w.writerow([r["elements"], r["method"], "%.6f" % r["ratio"]])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for method, mk in zip(METHODS, "osd"):
        rs = [r for r in rows if r["method"] == method]
        ax.semilogx([r["elements"] for r in rs], [r["ratio"] for r in rs], mk + "-", label=method)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("elements along the bar")
    ax.set_ylabel("dissipated energy per crack section / $G_f$")
    ax.set_xticks(elements)
    ax.set_xticklabels([str(e) for e in elements])
    ax.legend()
    ax.set_title("Crack-band test (prm/crack_band.prm)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.results, "crack_band.png"), dpi=120)

    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=ROOT).stdout.strip()
    by = {(r["method"], r["elements"]): r for r in rows}
    with open(os.path.join(a.results, "crack_band.md"), "w") as f:
        f.write("# Crack-band test\n\n")
        f.write("Produced by `/usr/bin/python3 scripts/crack_band.py` at commit `%s` "
                "(plus the uncommitted results themselves).\n\n" % commit)
        f.write("Setup (`prm/crack_band.prm`, scene `crack band bar`): a 2D bar, L = 100 mm, of N "
                "square elements (one element thick, width L/N, so h_e = sqrt(area) = L/N), plane "
                "stress, nu = 0, E = 30 GPa, f_t = 3 MPa (onset 1e-4), bilinear law, G_f = 100 J/m^2 "
                "with h_ref = 25 mm (failure strain 2.667e-3); full 2x2 Gauss quadrature. The element "
                "with its left edge at L/2 is 1 % narrower (geometric weakness). Loading: explicit "
                "central differences, end velocity 0.03 m/s with the matching uniform-strain initial "
                "velocity (no wave launched), 4 ms (about 140 wave transits), mass damping 1000 1/s. "
                "Staggered nonlocal: R = 15/16 h_ref = 23.44 mm (the 1D bell kernel integrates to "
                "16R/15 = h_ref). The number reported is the dissipated energy of all quadrature "
                "points divided by the crack section (1 - 0.01) L/N and by G_f.\n\n")
        f.write("| N | " + " | ".join(METHODS) + " |\n|---|" + "---|" * len(METHODS) + "\n")
        for n in elements:
            f.write("| %d | " % n + " | ".join("%.4f" % by[(m, n)]["ratio"] for m in METHODS) + " |\n")
        f.write("\nPoints that dissipated energy (of 4N):\n\n| N | " + " | ".join(METHODS) +
                " |\n|---|" + "---|" * len(METHODS) + "\n")
        for n in elements:
            f.write("| %d | " % n + " | ".join("%d" % by[(m, n)]["points"] for m in METHODS) + " |\n")
        res = [by[("rescaling", n)]["ratio"] for n in elements]
        nl_elements = elements + extra
        nl = [by[("staggered nonlocal", n)]["ratio"] for n in nl_elements]
        no = [by[("none", n)]["ratio"] for n in elements]
        f.write("\nChecks:\n\n")
        f.write("- rescaling: largest |D/(A G_f) - 1| = %.2f %% (target 2 %%)\n" %
                (100 * max(abs(r - 1) for r in res)))
        f.write("- staggered nonlocal: spread across all its meshes (max - min) / mean = %.2f %% (target 5 %%)\n" %
                (100 * (max(nl) - min(nl)) / (sum(nl) / len(nl))))
        for n in extra:
            f.write("- staggered nonlocal only, N = %d: D/(A G_f) = %.4f (energy error %.2e)\n" %
                    (n, by[("staggered nonlocal", n)]["ratio"], by[("staggered nonlocal", n)]["energy_error"]))
        ok = [by[("staggered nonlocal", n)]["ratio"] for n in nl_elements if R * n / L >= MIN_R_OVER_H]
        used = [n for n in nl_elements if R * n / L >= MIN_R_OVER_H]
        if ok:
            f.write("- staggered nonlocal, meshes with R/h >= %g (N = %s): spread %.2f %% (target 5 %%)\n" %
                    (MIN_R_OVER_H, ", ".join(map(str, used)), 100 * (max(ok) - min(ok)) / (sum(ok) / len(ok))))
        f.write("- R/h per mesh: " + ", ".join("N = %d: %.1f" % (n, R * n / L) for n in nl_elements) + "\n")
        f.write("- none: from %.4f (N = %d) to %.4f (N = %d); the local law gives D/A = h_e G_f / h_ref "
                "while the run stays quasi-static (see the energy-balance errors below)\n" % (no[0], elements[0], no[-1], elements[-1]))
        f.write("\nLargest energy-balance error of each run:\n\n| N | " + " | ".join(METHODS) +
                " |\n|---|" + "---|" * len(METHODS) + "\n")
        for n in elements:
            f.write("| %d | " % n + " | ".join("%.2e" % by[(m, n)]["energy_error"] for m in METHODS) + " |\n")
        f.write("\n![crack band](crack_band.png)\n")


if __name__ == "__main__":
    main()
