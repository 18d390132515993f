#!/usr/bin/python3
"""Convergence of the homogenized elastic RVE with unit-cell mesh refinement, and the steel-wire
reinforced cement cell beside the seed's Table 4.1.

Runs build/source/rve/fracas-homogenize on generated .prm files and writes
results/homogenization.csv (cell,refinement,dofs,E1,E2,G12,nu12,wall_s), results/homogenization.png
and results/homogenization.md.  Usage (from the worktree root, after building):
    /usr/bin/python3 scripts/homogenization_study.py [--quick]
    /usr/bin/python3 scripts/homogenization_study.py --md-only   (rewrite .md/.png from the saved runs)
"""
import json, math, os, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, "build", "source", "rve", "fracas-homogenize")
QUICK = "--quick" in sys.argv

TWO = "matrix: isotropic E=10e9, nu=0.3; stiff: isotropic E=100e9, nu=0.2"
CEMENT = ("cement: isotropic E=7.6e9, nu=0.2, rho=2100; steel: isotropic E=200e9, nu=0.3, rho=7850")
R_WIRE = math.sqrt(0.005 / math.pi)

CELLS = [
    # name, dim, entries, base elements, refinements
    ("laminate_2d", 2, {"Cell type": "laminate", "Layer fractions": "0.5, 0.5", "Layer phases": "0, 1",
                        "Phases": TWO}, 4, [0, 1, 2, 3]),
    ("circle_f0.3_2d", 2, {"Cell type": "inclusion", "Inclusion volume fraction": "0.3", "Phases": TWO}, 8,
     [0, 1, 2, 3]),
    ("gmsh_circle_2d", 2, {"Cell type": "gmsh", "Mesh file": os.path.join(ROOT, "tests/rve/data/inclusion_periodic.msh"),
                           "Physical groups": "1: 0, 2: 1", "Phases": TWO}, 1, [0, 1, 2, 3]),
    ("sphere_f0.2_3d", 3, {"Cell type": "inclusion", "Inclusion volume fraction": "0.2", "Phases": TWO,
                           "Quadrature subdivisions": "2"}, 4, [0, 1, 2, 3]),
    ("wire_cement_3d", 3, {"Cell type": "fibres",
                           "Fibres": "0, 0.5, 0.25, %.16g, 1; 1, 0.5, 0.75, %.16g, 1" % (R_WIRE, R_WIRE),
                           "Phases": CEMENT, "Quadrature subdivisions": "3"}, 8, [0, 1, 2]),
]
if QUICK:
    CELLS = [(n, d, e, b, r[:2]) for (n, d, e, b, r) in CELLS]


def run(name, dim, entries, base, ref, tmp):
    lines = ["subsection Scene", "  set Model name = homogenize", "  subsection Homogenize",
             "    set Dimension = %d" % dim, "    set Elements per side = %d" % base,
             "    set Global refinements = %d" % ref]
    lines += ["    set %s = %s" % kv for kv in entries.items()]
    lines += ["  end", "end", ""]
    prm = os.path.join(tmp, "%s_%d.prm" % (name, ref))
    open(prm, "w").write("\n".join(lines))
    out = os.path.join(tmp, "%s_%d" % (name, ref))
    subprocess.run([EXE, prm, out], check=True, stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    m, t = s["metrics"], s["timers"]
    return dict(cell=name, refinement=ref, dofs=m["dofs"], E1=m["E1"], E2=m["E2"], G12=m["G12"],
                nu12=m["nu12"], wall_s=t["homogenize_wall_s"], f=m["volume_fractions"],
                report=open(os.path.join(out, "homogenization.txt")).read())


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for (name, dim, entries, base, refs) in CELLS:
            for ref in refs:
                r = run(name, dim, entries, base, ref, tmp)
                print("%-16s ref %d dofs %7d E1 %.6g E2 %.6g G12 %.6g nu12 %.5f  %.2f s" %
                      (name, ref, r["dofs"], r["E1"], r["E2"], r["G12"], r["nu12"], r["wall_s"]), flush=True)
                rows.append(r)
    res = os.path.join(ROOT, "results")
    with open(os.path.join(res, "homogenization.csv"), "w") as f:
        f.write("cell,refinement,dofs,E1,E2,G12,nu12,wall_s\n")
        for r in rows:
            f.write("%s,%d,%d,%.10g,%.10g,%.10g,%.10g,%.4g\n" %
                    (r["cell"], r["refinement"], r["dofs"], r["E1"], r["E2"], r["G12"], r["nu12"], r["wall_s"]))
    json.dump(rows, open(os.path.join(res, "homogenization_runs.json"), "w"), indent=1)
    plot(rows, res)
    write_md(rows, res)


def plot(rows, res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name in dict.fromkeys(r["cell"] for r in rows):
        rs = [r for r in rows if r["cell"] == name]
        fin = rs[-1]
        if len(rs) > 1:
            ax[0].loglog([r["dofs"] for r in rs[:-1]],
                         [max(abs(r["E2"] / fin["E2"] - 1), 1e-16) for r in rs[:-1]], "o-", label=name)
        ax[1].loglog([r["dofs"] for r in rs], [r["wall_s"] for r in rs], "o-", label=name)
    ax[0].set_xlabel("dofs"); ax[0].set_ylabel("|E2 / E2(finest) - 1|"); ax[0].set_title("accuracy")
    ax[1].set_xlabel("dofs"); ax[1].set_ylabel("wall time of the cell [s]"); ax[1].set_title("cost")
    for a in ax:
        a.grid(True, which="both", alpha=0.3); a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(res, "homogenization.png"), dpi=120)


def git_head():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                              text=True).stdout.strip()
    except Exception:
        return "?"


def laminate_exact():
    """Voigt-Reuss of a 50/50 laminate normal to axis 2, isotropic layers (generalized plane strain)."""
    import numpy as np
    def C(E, nu):
        l, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
        c = np.full((6, 6), 0.0); c[:3, :3] = l
        for i in range(3): c[i, i] += 2 * mu; c[i + 3, i + 3] = mu
        return c
    Cs, f = [C(10e9, 0.3), C(100e9, 0.2)], [0.5, 0.5]
    I, P = [1, 3, 5], [0, 2, 4]   # normal 1 (y): sigma_22, sigma_23, sigma_12 continuous
    A = sum(fi * np.linalg.inv(c[np.ix_(I, I)]) for c, fi in zip(Cs, f))
    B = sum(fi * np.linalg.inv(c[np.ix_(I, I)]) @ c[np.ix_(I, P)] for c, fi in zip(Cs, f))
    D = sum(fi * c[np.ix_(P, I)] @ np.linalg.inv(c[np.ix_(I, I)]) for c, fi in zip(Cs, f))
    E = sum(fi * (c[np.ix_(P, P)] - c[np.ix_(P, I)] @ np.linalg.inv(c[np.ix_(I, I)]) @ c[np.ix_(I, P)])
            for c, fi in zip(Cs, f))
    Ai = np.linalg.inv(A); out = np.zeros((6, 6))
    out[np.ix_(I, I)] = Ai; out[np.ix_(I, P)] = Ai @ B; out[np.ix_(P, I)] = D @ Ai; out[np.ix_(P, P)] = D @ Ai @ B + E
    S = np.linalg.inv(out)
    return 1 / S[0, 0], 1 / S[1, 1], 1 / S[5, 5], -S[1, 0] / S[0, 0]


def write_md(rows, res):
    head = git_head()
    L = ["# Homogenized elastic RVE: convergence, cost, and the steel-wire cement cell", "",
         "Produced by `/usr/bin/python3 scripts/homogenization_study.py` (after `cmake --build build -j1`)"
         " at commit `%s`%s. Each row is one run of the `homogenize` scene (`build/source/rve/fracas-homogenize`)"
         " on one core of the shared 2-core machine; `wall_s` is the whole cell (mesh, periodicity constraints,"
         " assembly, solve of all load cases, averages), so the ratios between rows are what to read, not the"
         " absolute seconds." % (head, " (quick run)" if QUICK else ""), "",
         "Phases of the test cells: matrix E = 10 GPa, nu = 0.3; stiff phase E = 100 GPa, nu = 0.2. 2D cells are"
         " cross-sections in generalized plane strain, so E1, E2 are the 3D Young's moduli of the prismatic"
         " composite (for the circle: transverse moduli of aligned fibres). Solvers: UMFPACK in 2D, CG+SSOR in 3D.",
         "", "![convergence and cost](homogenization.png)", "",
         "| cell | refinement | dofs | E1 [GPa] | E2 [GPa] | G12 [GPa] | nu12 | wall [s] |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append("| %s | %d | %d | %.5f | %.5f | %.5f | %.5f | %.3g |" %
                 (r["cell"], r["refinement"], r["dofs"], r["E1"] / 1e9, r["E2"] / 1e9, r["G12"] / 1e9, r["nu12"], r["wall_s"]))
    e1, e2, g12, nu12 = laminate_exact()
    L += ["", "## Reading", "",
          "- **laminate_2d** is exact on every mesh (layers on element boundaries): exact E1 = %.5f, E2 = %.5f,"
          " G12 = %.5f GPa, nu12 = %.5f (closed form in the script and in `tests/rve/homogenization.cc`)." %
          (e1 / 1e9, e2 / 1e9, g12 / 1e9, nu12),
          "- **circle_f0.3_2d, sphere_f0.2_3d** (parametric cells on a structured mesh, the phase evaluated at"
          " each point of a QIterated Gauss rule) converge from above at about first order in h: an element the"
          " interface cuts is too stiff (its linear field cannot kink). This is the speed-accuracy trade: see"
          " the relative change of the moduli per refinement and the cost that grows with the dofs (x4 per"
          " refinement in 2D, x8 in 3D).",
          "- **gmsh_circle_2d** (a conforming, periodic quad mesh from gmsh, `tests/rve/data/inclusion_periodic.geo`)"
          " is within about 0.1 % of its finest value at its first level: a mesh that follows the interface is far"
          " cheaper per digit than the voxel-like cells. The gmsh polygon has straight edges, so its volume fraction is"
          " 0.1955 instead of pi/16 = 0.1963."]
    sph = [r for r in rows if r["cell"] == "sphere_f0.2_3d"]
    if sph:
        Km, Gm, Ki, Gi = 10e9 / 1.2, 10e9 / 2.6, 100e9 / 1.8, 100e9 / 2.4
        f = sph[-1]["f"][1]
        K = 1 / ((1 - f) / (Km + 4 / 3 * Gm) + f / (Ki + 4 / 3 * Gm)) - 4 / 3 * Gm
        z = Gm * (9 * Km + 8 * Gm) / (6 * (Km + 2 * Gm))
        G = 1 / ((1 - f) / (Gm + z) + f / (Gi + z)) - z
        E = 9 * K * G / (3 * K + G)
        L += ["- For the sphere cell, Mori-Tanaka at the meshed fraction %.4f gives an isotropic E = %.4f GPa,"
              " G = %.4f GPa; the periodic (cubic) cell is not isotropic and is still converging from above"
              " (E1 = %.4f GPa, G12 = %.4f GPa on the finest mesh). Four levels are not enough to extrapolate"
              " reliably in 3D with this cell type: use a conforming gmsh cell where accuracy matters." %
              (f, E / 1e9, G / 1e9, sph[-1]["E1"] / 1e9, sph[-1]["G12"] / 1e9)]
    wire = [r for r in rows if r["cell"] == "wire_cement_3d"]
    if wire:
        w = wire[-1]
        L += ["", "## Steel-wire reinforced cement beside the seed's Table 4.1", "",
              "The seed (§4.4.2, Table 4.1) gives only the homogenized constants of the steel-wire reinforced cement"
              " of the four-point bending beam; it gives neither the phase properties nor the wire arrangement."
              " Assumptions here (all ours, `prm/homogenize_fibre_cement.prm`):", "",
              "- a periodic wire mesh: straight steel wires along x1 and along x2 (x1 the beam axis, x2 across),"
              " one of each per cubic cell, at different heights x3 so that they do not touch;",
              "- steel volume fraction 0.5 %% per direction, 1 %% in all (the meshed fraction is %.3f %%);" % (100 * w["f"][1]),
              "- steel E = 200 GPa, nu = 0.3; cement matrix E = 7.6 GPa, nu = 0.2. The matrix modulus is low for"
              " cement paste (15-25 GPa); it was chosen by hand, in one trial, so that E11 lands near the seed's"
              " 8.5 GPa. So E11 is calibrated, not predicted; E22 = E11 follows from the two-direction symmetry;"
              " nu12 and G12 are predictions of the cell.", "",
              "| | E11 [GPa] | E22 [GPa] | nu12 | G12 [GPa] |", "|---|---|---|---|---|",
              "| seed Table 4.1 | 8.5 | 8.49 | 0.199 | 3.54 |",
              "| this cell (finest mesh, %d dofs) | %.3f | %.3f | %.3f | %.3f |" % (w["dofs"], w["E1"] / 1e9, w["E2"] / 1e9, w["nu12"], w["G12"] / 1e9), "",
              "The seed's constants are those of an isotropic solid (G12 = E/(2(1+nu)) = 3.545 GPa); the wire cell"
              " is orthotropic: the wires stiffen E11 and E22 by about 1 GPa over the matrix but hardly add to the"
              " in-plane shear, so G12 stays near the matrix value E_m/(2(1+nu_m)) = 3.17 GPa, and nu12 drops below"
              " the matrix's 0.2. A cell with aligned steel cannot reproduce E11 = E22, G12 = E/(2(1+nu)) together"
              " unless the wires are randomly oriented; the seed's cell is not documented, so the gap is stated,"
              " not fitted. The wire (radius 0.04 of the cell) is thinner than an element on the coarser meshes;"
              " E11 is governed by the wire fraction and converges with it.", "",
              "Report of the finest run:", "", "```", w["report"].rstrip(), "```"]
    open(os.path.join(res, "homogenization.md"), "w").write("\n".join(L) + "\n")


if __name__ == "__main__":
    if "--md-only" in sys.argv:  # rewrite the .md and .png from results/homogenization_runs.json
        rows = json.load(open(os.path.join(ROOT, "results", "homogenization_runs.json")))
        plot(rows, os.path.join(ROOT, "results"))
        write_md(rows, os.path.join(ROOT, "results"))
    else:
        main()
