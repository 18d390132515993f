#!/usr/bin/python3
"""Point-level rescaling study of the orthotropic damage material (seed eqs. 4.47, 4.52-4.53).

Runs build/tests/damage/damage_point_curves, plots the uniaxial-strain stress-strain curves for
several h_e/h_ref and writes results/damage_point_rescaling.{csv,png,md}.
Usage: /usr/bin/python3 scripts/damage_point_rescaling.py [BUILD_DIR]
"""
import csv, os, subprocess, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build")
out = os.path.join(root, "results")
os.makedirs(out, exist_ok=True)
subprocess.run([os.path.join(build, "tests", "damage", "damage_point_curves"), out], check=True)
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                        text=True).stdout.strip()

curves = list(csv.DictReader(open(os.path.join(out, "damage_point_rescaling_curves.csv"))))
energy = list(csv.DictReader(open(os.path.join(out, "damage_point_rescaling.csv"))))
laws = sorted({r["law"] for r in curves})
fig, axes = plt.subplots(1, len(laws), figsize=(6 * len(laws), 4.2))
for ax, law in zip(axes, laws):
    for r in sorted({float(c["h_over_href"]) for c in curves if c["law"] == law}):
        pts = [c for c in curves if c["law"] == law and c["method"] == "rescaling" and float(c["h_over_href"]) == r
               and float(c["strain"]) > 0.]
        ax.plot([float(p["strain"]) for p in pts], [float(p["stress"]) / 1e6 for p in pts],
                label="h_e/h_ref = %g" % r)
    ax.set_xscale("log")
    ax.set_xlabel("strain along material axis 1 (uniaxial strain)")
    ax.set_ylabel("stress (MPa)")
    ax.set_title("%s law, rescaling" % law)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "damage_point_rescaling.png"), dpi=120)

with open(os.path.join(out, "damage_point_rescaling.md"), "w") as f:
    f.write("# Rescaling at one material point (orthotropic damage)\n\n")
    f.write("Produced by `/usr/bin/python3 scripts/damage_point_rescaling.py` (runs "
            "`build/tests/damage/damage_point_curves`) at commit `%s`.\n\n" % commit)
    f.write("Uniaxial strain along material axis 1 (plane strain), 20000 strain steps to past failure. "
            "Energy per unit crack area h_e x (dissipated energy density of the material output) over "
            "G_f = h_ref x (area under the reference law). This is the point-level version of the "
            "crack-band test: the element is assumed to be the band (no mesh, no bar).\n\n")
    f.write("| law | method | h_e/h_ref | h_e (m) | h_e D / G_f |\n|---|---|---|---|---|\n")
    for r in energy:
        f.write("| %s | %s | %s | %s | %s |\n" % (r["law"], r["method"], r["h_over_href"], r["h_e"],
                                                r["dissipated_per_area_over_Gf"]))
    f.write("\nWith `rescaling` h_e D / G_f = 1 for every element size: exactly for the bilinear law, to about "
            "1e-6 for the three-segment law, whose kinks fall between the points of the uniform strain grid "
            "(trapezoidal work; the unit test `rescaling_three_segment_law`, with the kinks on the grid, gets 1e-9). "
            "With `none` "
            "it grows in proportion to h_e. Rescaled laws that would snap back (h_e >= h_ref (1 + E/|E_t|max); "
            "bilinear: h_ref k1/k0 = 10 h_ref) are refused and not listed.\n\n")
    f.write("Stresses are under uniaxial *strain*, so the peak is C_1111 k0 with the constrained modulus "
            "(7.2 MPa for the Table 4.1 constants), not the uniaxial-stress peak sigma0 = 6.5 MPa of Table 4.2; "
            "the unit test `three_segment_law_uniaxial_stress` checks the Table 4.2 points in uniaxial stress. "
            "Log strain axis: the straight segments of the laws look curved.\n\n")
    f.write("![stress-strain](damage_point_rescaling.png)\n")
print("wrote results/damage_point_rescaling.{csv,png,md}")
