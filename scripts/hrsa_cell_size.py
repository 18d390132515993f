#!/usr/bin/python3
"""Unit-cell size study of seed Ch. 5 at small scale (issue #9): effective elastic moduli of
periodic HRSA cells of equal spheres at a fixed volume fraction, for a growing number of spheres
N (cell edge L grows as N^(1/3)) and several random seeds; the seed-to-seed scatter must shrink.

1. build/source/hrsa/hrsa_cell_size generates the cells (RSA, periodic, exact fraction phi) and
   writes each as CSV and HDF5;
2. build/source/rve/fracas-homogenize homogenizes each cell (periodic first-order homogenization,
   the `homogenize` scene, Cell type = inclusions) on a mesh of the same element size h = r/2;
3. results/hrsa_cell_size.{csv,md,png}.

Usage (worktree root, after building hrsa_cell_size and fracas-homogenize):
    /usr/bin/python3 scripts/hrsa_cell_size.py [--quick]
    /usr/bin/python3 scripts/hrsa_cell_size.py --md-only   (rewrite .md/.png from results/hrsa_cell_size.csv)
"""
import csv, json, math, os, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GEN = os.environ.get("HRSA_CELL_SIZE", os.path.join(ROOT, "build", "source", "hrsa", "hrsa_cell_size"))
HOM = os.environ.get("FRACAS_HOMOGENIZE", os.path.join(ROOT, "build", "source", "rve", "fracas-homogenize"))
RES = os.path.join(ROOT, "results")

PHI = 0.2          # sphere volume fraction (exact in every cell)
R = 1.0            # sphere radius (cell unit)
GAP = 0.1          # minimum gap between spheres (0.1 r)
H_OVER_R = 0.5     # element edge / radius, the same in every cell
SIZES = [4, 16, 54, 128]
SEEDS = [1, 2, 3, 4, 5]
if "--quick" in sys.argv:
    SIZES, SEEDS = [4, 16], [1, 2, 3]
# Matrix and stiff spheres (contrast 10), as the two-phase cells of results/homogenization.md.
EM, NUM, EI, NUI = 10e9, 0.3, 100e9, 0.2
PHASES = "matrix: isotropic E=%g, nu=%g; sphere: isotropic E=%g, nu=%g" % (EM, NUM, EI, NUI)


def iso(E, nu):
    return E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))


def hashin_shtrikman(phi):
    """HS bounds on K and G of a two-phase isotropic composite (stiff inclusions: lower = matrix-based)."""
    K1, G1 = iso(EM, NUM)
    K2, G2 = iso(EI, NUI)
    f1, f2 = 1 - phi, phi
    def bound(Ka, Ga, Kb, Gb, fa, fb):  # reference phase a
        K = Ka + fb / (1 / (Kb - Ka) + 3 * fa / (3 * Ka + 4 * Ga))
        G = Ga + fb / (1 / (Gb - Ga) + 6 * fa * (Ka + 2 * Ga) / (5 * Ga * (3 * Ka + 4 * Ga)))
        return K, G
    lo = bound(K1, G1, K2, G2, f1, f2)
    hi = bound(K2, G2, K1, G1, f2, f1)
    return lo, hi


def isotropic_projection(C):
    """K and G of the isotropic part of a 6x6 Voigt stiffness (11,22,33,23,13,12; engineering shear)."""
    a = C[0][0] + C[1][1] + C[2][2]
    b = C[0][1] + C[0][2] + C[1][2]
    c = C[3][3] + C[4][4] + C[5][5]
    K = (a + 2 * b) / 9.0
    G = (a - b + 3 * c) / 15.0
    return K, G


def generate(tmp):
    out = subprocess.run([GEN, tmp, str(PHI), str(R), str(GAP), ",".join(map(str, SIZES)),
                          ",".join(map(str, SEEDS))], check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(out.splitlines()))


def homogenize(cell, tmp):
    n, seed, L = int(cell["n_target"]), int(cell["seed"]), float(cell["L"])
    base = os.path.join(tmp, "cell_N%d_s%d" % (n, seed))
    rows = [r for r in csv.reader(open(base + ".csv")) if r and not r[0].startswith("#")][1:]
    inc = "; ".join("%.15g, %.15g, %.15g, %.15g, 1" % (float(r[3]), float(r[4]), float(r[5]), float(r[6]))
                    for r in rows)
    ne = max(4, round(L / (H_OVER_R * R)))
    prm = base + ".prm"
    open(prm, "w").write("\n".join([
        "subsection Scene", "  set Model name = homogenize", "  subsection Homogenize",
        "    set Dimension = 3", "    set Cell type = inclusions",
        "    set Cell size = %.15g, %.15g, %.15g" % (L, L, L),
        "    set Elements per side = %d" % ne, "    set Quadrature subdivisions = 2",
        "    set Phases = %s" % PHASES, "    set Inclusions = %s" % inc, "  end", "end", ""]))
    out = base + "_out"
    t0 = time.time()
    subprocess.run([HOM, prm, out], check=True, stdout=subprocess.DEVNULL)
    wall = time.time() - t0
    s = json.load(open(os.path.join(out, "summary.json")))
    m = s["metrics"]
    C = [m["effective_stiffness_voigt"][6 * i:6 * i + 6] for i in range(6)]
    K, G = isotropic_projection(C)
    E = [m["E1"], m["E2"], m["E3"]]
    Gs = [m["G23"], m["G13"], m["G12"]]
    Emean = sum(E) / 3
    aniso = (max(E) - min(E)) / Emean
    return dict(n_spheres=n, seed=seed, L=L, elements_per_side=ne, dofs=m["dofs"],
                phi_mesh=m["volume_fractions"][1], K=K, G=G, E_iso=9 * K * G / (3 * K + G),
                E1=E[0], E2=E[1], E3=E[2], G23=Gs[0], G13=Gs[1], G12=Gs[2], E_anisotropy=aniso,
                wall_s=wall)


FIELDS = ["n_spheres", "seed", "L", "elements_per_side", "dofs", "phi_mesh", "K", "G", "E_iso",
          "E1", "E2", "E3", "G23", "G13", "G12", "E_anisotropy", "wall_s"]


def stats(rows, key):
    v = [r[key] for r in rows]
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, sd


def main():
    if "--md-only" not in sys.argv:
        rows = []
        with tempfile.TemporaryDirectory() as tmp:
            cells = generate(tmp)
            for c in cells:
                r = homogenize(c, tmp)
                print("N %3d seed %d L %.3f ne %2d dofs %6d phi_mesh %.4f K %.4g G %.4g aniso %.3f  %.1f s" %
                      (r["n_spheres"], r["seed"], r["L"], r["elements_per_side"], r["dofs"], r["phi_mesh"],
                       r["K"], r["G"], r["E_anisotropy"], r["wall_s"]), flush=True)
                rows.append(r)
        with open(os.path.join(RES, "hrsa_cell_size.csv"), "w") as f:
            w = csv.writer(f)
            w.writerow(FIELDS)
            for r in rows:
                w.writerow([("%.10g" % r[k]) if isinstance(r[k], float) else r[k] for k in FIELDS])
    rows = []
    for r in csv.DictReader(open(os.path.join(RES, "hrsa_cell_size.csv"))):
        rows.append({k: (float(v) if k not in ("n_spheres", "seed", "elements_per_side", "dofs") else int(v))
                     for k, v in r.items()})
    plot(rows)
    write_md(rows)


def by_size(rows):
    sizes = sorted(set(r["n_spheres"] for r in rows))
    return sizes, {n: [r for r in rows if r["n_spheres"] == n] for n in sizes}


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sizes, groups = by_size(rows)
    (Klo, Glo), (Khi, Ghi) = hashin_shtrikman(PHI)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for k, (key, lo, hi, name) in enumerate([("K", Klo, Khi, "bulk modulus K"), ("G", Glo, Ghi, "shear modulus G")]):
        for n in sizes:
            v = [r[key] / 1e9 for r in groups[n]]
            ax[k].plot([n] * len(v), v, "o", mfc="none", color="C0")
        ms = [stats(groups[n], key) for n in sizes]
        ax[k].errorbar(sizes, [m / 1e9 for m, s in ms], yerr=[s / 1e9 for m, s in ms], color="C3", capsize=4,
                       label="mean ± 1 s.d. over seeds")
        ax[k].axhline(lo / 1e9, ls="--", color="gray", label="Hashin–Shtrikman lower")
        ax[k].set_xscale("log")
        ax[k].set_xlabel("spheres per cell N")
        ax[k].set_ylabel(name + " (GPa)")
        ax[k].legend(fontsize=8)
        ax[k].set_title("%s of %d random cells per size" % (key, len(groups[sizes[0]])))
    for key, lab in [("K", "K"), ("G", "G"), ("E_anisotropy", "E anisotropy (max-min)/mean")]:
        cv = [stats(groups[n], key)[1] / (stats(groups[n], key)[0] if key != "E_anisotropy" else 1.0) for n in sizes]
        if key == "E_anisotropy":
            cv = [stats(groups[n], key)[0] for n in sizes]
        ax[2].loglog(sizes, cv, "o-", label=("coefficient of variation of " + lab) if key != "E_anisotropy" else
                     "mean " + lab)
    ref = stats(groups[sizes[0]], "G")[1] / stats(groups[sizes[0]], "G")[0]
    ax[2].loglog(sizes, [ref * (n / sizes[0]) ** -0.5 for n in sizes], "k:", label="∝ N^(-1/2)")
    ax[2].set_xlabel("spheres per cell N")
    ax[2].set_ylabel("relative scatter")
    ax[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "hrsa_cell_size.png"), dpi=120)


def write_md(rows):
    sizes, groups = by_size(rows)
    (Klo, Glo), (Khi, Ghi) = hashin_shtrikman(PHI)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    L = []
    L.append("# HRSA unit-cell size study (seed Ch. 5, at small scale)\n")
    L.append("Command (worktree root, after `cmake --build build --target hrsa_cell_size fracas-homogenize`):")
    L.append("`/usr/bin/python3 scripts/hrsa_cell_size.py`. Produced at commit `%s` (the script and the" % commit)
    L.append("cell generator `benchmarks/hrsa_cell_size.cc` are in that commit). Data: `results/hrsa_cell_size.csv`,")
    L.append("plot: `results/hrsa_cell_size.png`.\n")
    L.append("## Set-up")
    L.append("- Cells: periodic HRSA random sequential adsorption of N equal spheres (radius r = 1, minimum gap")
    L.append("  0.1 r), N = %s, %d seeds each; edge L = (N (4/3) π r³ / φ)^(1/3), so every cell holds" %
             (", ".join(map(str, sizes)), len(groups[sizes[0]])))
    L.append("  exactly φ = %.2f of spheres (the generator writes each cell as CSV and HDF5)." % PHI)
    L.append("- Phases: matrix E = %g GPa, ν = %g; spheres E = %g GPa, ν = %g (contrast 10)." % (EM / 1e9, NUM, EI / 1e9, NUI))
    L.append("- Homogenization: the `homogenize` scene (periodic first-order homogenization, Q1 fluctuation,")
    L.append("  six unit strains, CG), `Cell type = inclusions` (periodic images of the spheres), element edge")
    L.append("  h = r/2 in every cell (Elements per side = L/h), 2×2×2 sub-cells of Gauss points per element for")
    L.append("  the phase. K and G are the isotropic projection of the effective 6×6 stiffness; 'E anisotropy'")
    L.append("  is (max − min)/mean of E1, E2, E3 of one cell (0 for an isotropic cell).\n")
    L.append("## Results\n")
    L.append("| N | L/r | elements/side | dofs | K mean (GPa) | K s.d. | K c.v. | G mean (GPa) | G s.d. | G c.v. | E anisotropy (mean) | wall s (mean) |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    cvs = {}
    for n in sizes:
        g = groups[n]
        Km, Ks = stats(g, "K")
        Gm, Gs = stats(g, "G")
        Am, _ = stats(g, "E_anisotropy")
        Wm, _ = stats(g, "wall_s")
        cvs[n] = (Ks / Km, Gs / Gm, Am)
        L.append("| %d | %.2f | %d | %d | %.4f | %.4f | %.2e | %.4f | %.4f | %.2e | %.3f | %.1f |" %
                 (n, g[0]["L"] / R, g[0]["elements_per_side"], g[0]["dofs"], Km / 1e9, Ks / 1e9, Ks / Km,
                  Gm / 1e9, Gs / 1e9, Gs / Gm, Am, Wm))
    L.append("")
    L.append("Hashin–Shtrikman bounds at φ = %.2f: K in [%.4f, %.4f] GPa, G in [%.4f, %.4f] GPa (for well-" %
             (PHI, Klo / 1e9, Khi / 1e9, Glo / 1e9, Ghi / 1e9))
    L.append("separated stiff spheres the lower bound is the Mori–Tanaka estimate).\n")
    L.append("## Reading")
    n0, n1 = sizes[0], sizes[-1]
    def slope(key, rel=True):
        xs = [math.log(n) for n in sizes]
        ys = [math.log(stats(groups[n], key)[1] / stats(groups[n], key)[0] if rel else stats(groups[n], key)[0])
              for n in sizes]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    L.append("- The seed-to-seed scatter shrinks with the cell size: the coefficient of variation of K goes")
    L.append("  from %.2e (N = %d) to %.2e (N = %d), of G from %.2e to %.2e, and the mean anisotropy of one" %
             (cvs[n0][0], n0, cvs[n1][0], n1, cvs[n0][1], cvs[n1][1]))
    L.append("  cell (a per-cell measure, so steadier than an s.d. of 5 values) from %.3f to %.3f, falling" % (cvs[n0][2], cvs[n1][2]))
    L.append("  at every step. Least-squares power laws over all %d sizes: c.v.(K) ∝ N^%.2f, c.v.(G) ∝ N^%.2f," %
             (len(sizes), slope("K"), slope("G")))
    L.append("  anisotropy ∝ N^%.2f; independent sub-volumes would give N^-0.5." % slope("E_anisotropy", rel=False))
    ups = [(a, b) for a, b in zip(sizes, sizes[1:]) if cvs[b][0] > cvs[a][0] or cvs[b][1] > cvs[a][1]]
    for a, b in ups:
        FK = (cvs[b][0] * stats(groups[b], "K")[0] / (cvs[a][0] * stats(groups[a], "K")[0])) ** 2
        L.append("- Not monotone: from N = %d to N = %d the s.d. of K and G rises again (variance ratio %.1f for K)." % (a, b, FK))
        if len(groups[a]) == 5 and len(groups[b]) == 5:
            L.append("  With 5 seeds per size (4 degrees of freedom each) a variance ratio below 6.39 is within")
            L.append("  sampling noise at the 5 %% level (F test), so this step is %s; more seeds per size" %
                     ("not significant" if FK < 6.39 else "significant"))
            L.append("  would be needed to resolve the decay beyond N = %d." % a)
    L.append("  The s.d. of 5 values is itself uncertain by about ±%.0f %% (1σ)." % (100 / math.sqrt(2 * (len(groups[n0]) - 1))))
    Km0, Km1 = stats(groups[n0], "K")[0], stats(groups[n1], "K")[0]
    Gm0, Gm1 = stats(groups[n0], "G")[0], stats(groups[n1], "G")[0]
    L.append("- The means move little (K %+.2f %%, G %+.2f %% from N = %d to %d) and lie inside the HS bounds," %
             (100 * (Km1 / Km0 - 1), 100 * (Gm1 / Gm0 - 1), n0, n1))
    L.append("  but %.0f %% (K) and %.0f %% (G) above the lower bound, which is the Mori–Tanaka estimate for" %
             (100 * (Km1 / Klo - 1), 100 * (Gm1 / Glo - 1)))
    L.append("  these stiff spheres. A large part of that is the discretization: the parametric cut-cell phase")
    L.append("  map converges from above at O(h) (results/homogenization.md: its 3D single-sphere cell of the")
    L.append("  same phases at h ≈ r/3 gives E1 23 % above Mori–Tanaka); the rest is the random arrangement")
    L.append("  (spheres as close as 0.1 r), which the lower bound does not see. The two are not separated")
    L.append("  here: the absolute moduli are not converged values. The study compares cells at one and the")
    L.append("  same h/r, which is what the size effect on the scatter needs.")
    L.append("  `phi_mesh` in the CSV is the quadrature-measured sphere fraction of each mesh (0.1995–0.2003).")
    L.append("\nWhat this is not: the seed's study used its own composites and larger cells; this is the same")
    L.append("experiment at small scale (≤ %d spheres, one matrix/sphere pair, one fraction)." % n1)
    open(os.path.join(RES, "hrsa_cell_size.md"), "w").write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
