#!/usr/bin/python3
"""Pictures for results/hrsa.md: one PNG per unit cell (3D view + voxel slice), the sieve
curve, the hierarchy-vs-SAT timing and the generation-time scaling.

    /usr/bin/python3 scripts/hrsa_plot.py STUDY_OUT RESULTS_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def read_inclusions(path):
    with open(path) as f:
        head = f.readline().split()
        L = float(head[2])
        rows = list(csv.DictReader(f))
    return L, rows


def surface(row, nu, nv):
    a, b, c = (float(row[k]) for k in "abc")
    R = np.array([[float(row["r%d%d" % (i, j)]) for j in range(3)] for i in range(3)])
    x0 = np.array([float(row[k]) for k in "xyz"])
    u = np.linspace(0, 2 * np.pi, nu + 1)
    if row["shape"] in ("cylinder", "spherocylinder"):
        w = np.linspace(-1, 1, 2)
        U, W = np.meshgrid(u, w)
        P = np.stack([a * W, b * np.cos(U), c * np.sin(U)])
    else:
        t = np.linspace(0, np.pi, nv + 1)
        U, T = np.meshgrid(u, t)
        P = np.stack([a * np.cos(T), b * np.sin(T) * np.cos(U), c * np.sin(T) * np.sin(U)])
    X = np.einsum("ij,jkl->ikl", R, P) + x0[:, None, None]
    quads = []
    for i in range(X.shape[1] - 1):
        for j in range(X.shape[2] - 1):
            quads.append([X[:, i, j], X[:, i, j + 1], X[:, i + 1, j + 1], X[:, i + 1, j]])
    return quads


def cell_picture(case_dir, png, title):
    L, rows = read_inclusions(os.path.join(case_dir, "inclusions.csv"))
    n = len(rows)
    nu, nv = (12, 6) if n < 800 else (7, 4)
    fig = plt.figure(figsize=(11, 5.2))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    polys, colors = [], []
    cmap = {"1": (0.85, 0.45, 0.2), "2": (0.2, 0.45, 0.85)}
    light = np.array([0.4, -0.5, 0.77])
    for r in rows:
        q = surface(r, nu, nv)
        base = np.array(cmap.get(r["phase"], (0.5, 0.5, 0.5)))
        for quad in q:
            nrm = np.cross(quad[1] - quad[0], quad[3] - quad[0])
            nn = np.linalg.norm(nrm)
            shade = 0.35 + 0.65 * (abs(nrm @ light) / nn if nn > 0 else 1.0)
            colors.append(tuple(base * shade))
        polys += q
    pc = Poly3DCollection(polys, facecolors=colors, edgecolors="none", linewidths=0, alpha=1.0)
    pc.set_facecolor(colors)
    ax.add_collection3d(pc)
    for e in [(0, 0), (0, L), (L, 0), (L, L)]:
        ax.plot([e[0]] * 2, [e[1]] * 2, [0, L], "k-", lw=0.6)
        ax.plot([e[0]] * 2, [0, L], [e[1]] * 2, "k-", lw=0.6)
        ax.plot([0, L], [e[0]] * 2, [e[1]] * 2, "k-", lw=0.6)
    ax.set_xlim(0, L), ax.set_ylim(0, L), ax.set_zlim(0, L)
    ax.set_box_aspect((1, 1, 1))
    ax.set_title("%d inclusions (centres in the cell; images not drawn)" % n, fontsize=9)
    ax2 = fig.add_subplot(1, 2, 2)
    S = np.loadtxt(os.path.join(case_dir, "slice.csv"), delimiter=",")
    ax2.imshow(S.T, origin="lower", extent=[0, L, 0, L], cmap="copper_r", vmin=0, vmax=2, interpolation="nearest")
    ax2.set_title("voxel phase map, slice x = L/2 (periodic wrap)", fontsize=9)
    ax2.set_xlabel("y"), ax2.set_ylabel("z")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def forced_breakdown(out, res):
    """Volume fraction carried by each stage (size a,b,c) of the forced and semi-random cells."""
    table = os.path.join(out, "hrsa.csv")
    lines = ["case,shape,a,b,c,aspect_ratio,count,fraction"]
    for r in csv.DictReader(open(table)):
        if r["strategy"] not in ("forced", "semi-random"):
            continue
        L, rows = read_inclusions(os.path.join(out, "cases", r["case"], "inclusions.csv"))
        groups = {}
        for q in rows:
            key = tuple(round(float(q[k]), 4) for k in "abc")
            g = groups.setdefault(key, [0, 0.0])
            g[0] += 1
            g[1] += float(q["volume"]) / L ** 3
        for key in sorted(groups, reverse=True):
            a, b, c = key
            ar = a / b if r["shape"] in ("cylinder", "spherocylinder") else max(key) / min(key)
            lines.append("%s,%s,%g,%g,%g,%.3f,%d,%.4f" % (r["case"], r["shape"], a, b, c, ar, groups[key][0],
                                                         groups[key][1]))
    open(os.path.join(res, "hrsa_forced_breakdown.csv"), "w").write("\n".join(lines) + "\n")


def main():
    out, res = sys.argv[1], sys.argv[2]
    table = os.path.join(out, "hrsa.csv")
    if os.path.exists(table):
        forced_breakdown(out, res)
        for r in csv.DictReader(open(table)):
            d = os.path.join(out, "cases", r["case"])
            title = "%s, %s: target %.3f, achieved %.4f, %s inclusions, %.1f s" % (
                r["shape"], r["strategy"], float(r["target_fraction"]), float(r["achieved_fraction"]),
                r["inclusions"], float(r["wall_s"]))
            cell_picture(d, os.path.join(res, "hrsa_%s.png" % r["case"]), title)
    sieve = os.path.join(out, "hrsa_sieve.csv")
    if os.path.exists(sieve):
        s = np.genfromtxt(sieve, delimiter=",", names=True)
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.semilogx(s["size_mm"], 100 * s["target_passing"], "k-", label="target (Nevada-sand-like, D50 0.165 mm, Cu 2)")
        ax.semilogx(s["size_mm"], 100 * s["generated_passing"], "o", mfc="none", label="generated sphere pack")
        ax.set_xlabel("grain diameter (mm)"), ax.set_ylabel("percent passing (by volume)")
        ax.grid(True, which="both", alpha=0.3), ax.legend(fontsize=8)
        fig.tight_layout(), fig.savefig(os.path.join(res, "hrsa_sieve.png"), dpi=100)
        plt.close(fig)
    speed = os.path.join(out, "hrsa_speed.csv")
    if os.path.exists(speed):
        rows = list(csv.DictReader(open(speed)))
        fig, ax = plt.subplots(figsize=(6, 4))
        for m in ("hierarchy", "grid+SAT", "SAT alone"):
            rr = [r for r in rows if r["method"] == m]
            ax.loglog([int(r["inclusions"]) for r in rr], [float(r["wall_s"]) for r in rr], "o-", label=m)
        ax.set_xlabel("ellipsoids in the cell"), ax.set_ylabel("generation time (s)")
        ax.set_title("same cells, same decisions (cf. seed Fig. 5.8)", fontsize=9)
        ax.grid(True, which="both", alpha=0.3), ax.legend()
        fig.tight_layout(), fig.savefig(os.path.join(res, "hrsa_speed.png"), dpi=100)
        plt.close(fig)
    scaling = os.path.join(out, "hrsa_scaling.csv")
    if os.path.exists(scaling):
        rows = list(csv.DictReader(open(scaling)))
        fig, ax = plt.subplots(figsize=(6, 4))
        for sh in ("sphere", "ellipsoid"):
            rr = [r for r in rows if r["shape"] == sh]
            N = np.array([int(r["inclusions"]) for r in rr], float)
            t = np.array([float(r["wall_s"]) for r in rr])
            k = np.polyfit(np.log(N), np.log(t), 1)[0]
            ax.loglog(N, t, "o-", label="%s (slope %.2f)" % (sh, k))
        N0 = np.array([10, 1e5])
        ax.loglog(N0, 1e-5 * N0, "k:", lw=0.8, label="slope 1")
        ax.set_xlabel("inclusions"), ax.set_ylabel("generation time (s)")
        ax.grid(True, which="both", alpha=0.3), ax.legend(fontsize=8)
        fig.tight_layout(), fig.savefig(os.path.join(res, "hrsa_scaling.png"), dpi=100)
        plt.close(fig)


if __name__ == "__main__":
    main()
