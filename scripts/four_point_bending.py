#!/usr/bin/python3
"""Four-point bending study (issue 5, seed §4.4.2): prm/four_point_bending.prm on the three meshes
(coarse 2.5 mm, medium 1.25 mm, fine 0.625 mm) with Regularization = none, rescaling and staggered
nonlocal, quasi-static Newton under displacement control.

Writes results/four_point_bending.csv (mesh,method,peak_load_N,disp_at_peak_mm,dissipated_J,
newton_iterations,wall_s), results/four_point_bending_curves.csv (every load step of every run),
results/four_point_bending_<method>.png (load-displacement, the three meshes overlaid),
results/four_point_bending_damage.png (damage contours) and results/four_point_bending.md.

    /usr/bin/python3 scripts/four_point_bending.py [--fracas build/fracas] [--meshes coarse,medium,fine] (or extra_fine, 0.3125 mm)
        [--methods none,rescaling,staggered_nonlocal] [--end-displacement 5e-4] [--step-mm 0.0003125]
        [--out output/fpb] [--plates rigid|hinged|spreader] [--set "Section/Param=value" ...]

--plates hinged replaces the prm's rigid, bonded plates (Fixed support_left x y, support_right y,
Prescribed displacement load y) by hinged rigid plates (Boundary conditions/Hinged plate: each
plate's vertical displacement affine along it, the mean prescribed, the rotation free; support_left
pinned in x at its centre node); the load-point displacement is then the plates' prescribed mean
(load factor times the end displacement), not the left plate's centre-probe node.
--plates spreader: hinged plates whose loading pair hangs from a rigid spreader beam pinned at
x_1 + b (x_2 - x_1), b = --spreader-pivot (Hinged plate 'load: ..., spreader b'): the pivot's
displacement is prescribed, the plates carry F_1 / F_2 = (1 - b) / b and may move apart, as in a
four-point fixture; the displacement is the pivot's.

The load step is --step-mm (absolute, the same on every mesh and end displacement); the stress
integration is the prm's (impl-ex) unless a --set changes it. The spreads across the meshes
(peak load and dissipated energy, (max - min) / mean per method, over the runs that reached the
end displacement) are printed and written to <out>/spreads.json.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
B = 0.015  # thickness (m)
P_BEAM = 6.5e6 * B * 0.015 ** 2 / 0.1  # first-cracking load of elastic beam theory, sigma0 b d^2 / L


def plate_sets(plates, end_disp, pivot=0.5):
    if plates in ("hinged", "spreader"):
        return ["Boundary conditions/Fixed=", "Boundary conditions/Prescribed displacement=",
                "Boundary conditions/Hinged plate=load: y = %g%s; support_left: y = 0, pin x; "
                "support_right: y = 0" % (-end_disp, (", spreader %.17g" % pivot) if plates == "spreader" else "")]
    return ["Boundary conditions/Prescribed displacement=load: y = %g" % (-end_disp)]


def run_case(fracas, mesh, method, end_disp, step_mm, out, extra, plates="rigid", pivot=0.5):
    if os.path.exists(out):
        shutil.rmtree(out)
    frac = "%.10g" % (step_mm * 1e-3 / end_disp)
    sets = ["Scene/Four point bending/Mesh=" + mesh.replace("_", " "),
            "Material model/Orthotropic damage/Regularization=" + method.replace("_", " ")] + \
        plate_sets(plates, end_disp, pivot) + [
            "Time integrator/Quasi-static newton/Initial step=" + frac,
            "Time integrator/Quasi-static newton/Maximum step=" + frac,
            "Time integrator/Quasi-static newton/Minimum step=" + "%.10g" % min(1e-4, float(frac))] + extra
    cmd = [fracas, os.path.join(ROOT, "prm", "four_point_bending.prm"), "--output-dir", out]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    wall = time.time() - t0
    with open(os.path.join(out, "fracas.log"), "w") as f:
        f.write(p.stdout + p.stderr)
    return p.returncode, wall


def read_history(out):
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.reader(f))
    h = rows[0]
    return {k: np.array([float(r[i]) for r in rows[1:]]) for i, k in enumerate(h)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
    ap.add_argument("--meshes", default="coarse,medium,fine")
    ap.add_argument("--methods", default="none,rescaling,staggered_nonlocal")
    ap.add_argument("--end-displacement", type=float, default=5e-4, help="m")
    ap.add_argument("--step-mm", type=float, default=0.0003125,
                    help="load step (mm); 0.0003125: the step of results/four_point_bending.md (IMPL-EX is step-converged to about 1 %% there except the fine rescaling peak)")
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "four_point_bending_study"))
    ap.add_argument("--results", default=os.path.join(ROOT, "results"))
    ap.add_argument("--set", action="append", default=[], help="extra --set for every run")
    ap.add_argument("--plot-only", action="store_true", help="reuse the outputs under --out")
    ap.add_argument("--plates", default="rigid", choices=["rigid", "hinged", "spreader"],
                    help="rigid bonded plates (the prm's) or hinged plates (Boundary conditions/Hinged plate)")
    ap.add_argument("--spreader-pivot", type=float, default=0.5,
                    help="--plates spreader: the pivot at x_1 + b (x_2 - x_1); b != 0.5 is an imperfection of the rig")
    a = ap.parse_args()
    meshes, methods = a.meshes.split(","), a.methods.split(",")
    os.makedirs(a.results, exist_ok=True)
    table, curves = [], []
    runs = {}
    for method in methods:
        for mesh in meshes:
            out = os.path.join(a.out, "%s-%s" % (method, mesh))
            print("running %s %s ..." % (method, mesh), flush=True)
            if a.plot_only:
                prev = {(r[0], r[1]): r for r in csv.reader(open(os.path.join(a.results, "four_point_bending.csv")))}
                rc, wall = (0 if os.path.exists(os.path.join(out, "damage_cells.csv")) else 3), float(prev[(mesh, method)][6])
            else:
                rc, wall = run_case(a.fracas, mesh, method, a.end_displacement, a.step_mm, out, a.set, a.plates, a.spreader_pivot)
            h = read_history(out) if os.path.exists(os.path.join(out, "history.csv")) else None
            s = json.load(open(os.path.join(out, "summary.json"))) if os.path.exists(os.path.join(out, "summary.json")) else {}
            if h is None or len(h["time"]) < 2:
                print("  failed (rc %d), no history" % rc)
                continue
            # mm: the plate's displacement (hinged: the prescribed mean of the plates)
            d = h["load_factor"] * a.end_displacement * 1e3 if a.plates in ("hinged", "spreader") else -h["load_point_uy"] * 1e3
            P = -h["reaction_load_y"] * B  # N
            i = int(np.argmax(P))
            diss = h["dissipated"][-1] * B
            reached = d[-1]
            nit = int(s.get("newton_iterations", np.sum(h["newton_iterations"])))
            runs[(method, mesh)] = dict(d=d, P=P, D=h["dissipated"] * B, rc=rc, out=out, s=s, reached=reached)
            table.append(dict(mesh=mesh, method=method, peak_load_N=P[i], disp_at_peak_mm=d[i],
                              dissipated_J=diss, newton_iterations=nit, wall_s=wall, rc=rc, reached_mm=reached,
                              steps=int(s.get("steps", len(d) - 1)), cutbacks=int(s.get("cutbacks", 0)),
                              lin=s.get("linear_iterations_per_solve", 0),
                              crack=(s.get("metrics", {}).get("crack_zone_x_min"), s.get("metrics", {}).get("crack_zone_x_max")),
                              wmax_x=s.get("metrics", {}).get("max_damage_x")))
            for k in range(len(d)):
                curves.append((mesh, method, d[k], P[k], h["dissipated"][k] * B, int(h["newton_iterations"][k])))
            print("  rc %d, peak %.2f N at %.3f mm, dissipated %.4g J to %.3f mm, %d Newton iterations, %.1f s"
                  % (rc, P[i], d[i], diss, reached, nit, wall), flush=True)

    with open(os.path.join(a.results, "four_point_bending.csv"), "w") as f:
        f.write("mesh,method,peak_load_N,disp_at_peak_mm,dissipated_J,newton_iterations,wall_s\n")
        for r in table:
            f.write("%s,%s,%.4f,%.5f,%.6g,%d,%.2f\n" % (r["mesh"], r["method"], r["peak_load_N"],
                                                        r["disp_at_peak_mm"], r["dissipated_J"],
                                                        r["newton_iterations"], r["wall_s"]))
    with open(os.path.join(a.results, "four_point_bending_curves.csv"), "w") as f:
        f.write("mesh,method,disp_mm,load_N,dissipated_J,newton_iterations\n")
        for c in curves:
            f.write("%s,%s,%.6f,%.5f,%.6g,%d\n" % c)

    for method in methods:
        plt.figure(figsize=(6, 4))
        for mesh in meshes:
            if (method, mesh) in runs:
                r = runs[(method, mesh)]
                plt.plot(r["d"], r["P"], label=mesh)
        plt.axhline(P_BEAM, color="grey", ls=":", label="beam theory first cracking (219 N)")
        plt.xlabel("load-point displacement (mm)")
        plt.ylabel("total load P (N)")
        plt.title("four-point bending, %s" % method.replace("_", " "))
        plt.legend()
        plt.grid(alpha=0.3)
        plt.tight_layout()
        plt.savefig(os.path.join(a.results, "four_point_bending_%s.png" % method), dpi=120)
        plt.close()

    # Damage contours of the finest mesh run of each method.
    fig, axes = plt.subplots(len(methods), 1, figsize=(8, 1.6 * len(methods) + 0.6), squeeze=False)
    for k, method in enumerate(methods):
        ax = axes[k][0]
        # The finest mesh whose run completed (postprocess writes damage_cells.csv only then).
        mesh = [m for m in meshes if (method, m) in runs and
                os.path.exists(os.path.join(runs[(method, m)]["out"], "damage_cells.csv"))]
        if not mesh:
            ax.set_title("%s: no completed run" % method.replace("_", " "), fontsize=8)
            continue
        mesh = mesh[-1]
        f = os.path.join(runs[(method, mesh)]["out"], "damage_cells.csv")
        data = np.loadtxt(f, delimiter=",", skiprows=1, ndmin=2)
        x, y, w = data[:, 0] * 1e3, data[:, 1] * 1e3, np.minimum(data[:, 2], 0.999)  # 1.0 would fall outside the top level
        sc = ax.tricontourf(x, y, w, levels=np.linspace(0, 1, 11), cmap="inferno_r")
        for xl in (38.333, 71.667):
            ax.axvline(xl, color="c", lw=0.8)
        for xs in (5, 105):
            ax.axvline(xs, color="g", lw=0.8)
        ax.set_aspect("equal")
        ax.set_title("%s, %s mesh: largest damage variable at %.2f mm (cyan: loading points, green: supports)"
                     % (method.replace("_", " "), mesh, runs[(method, mesh)]["reached"]), fontsize=8)
        fig.colorbar(sc, ax=ax, fraction=0.02)
    axes[-1][0].set_xlabel("x (mm)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.results, "four_point_bending_damage.png"), dpi=120)
    plt.close(fig)

    json.dump(table, open(os.path.join(a.out, "table.json"), "w"), indent=1, default=str)
    spreads = {}
    for method in methods:
        done = [r for r in table if r["method"] == method and r["rc"] == 0]
        if len(done) < 2:
            continue
        pk = [r["peak_load_N"] for r in done]
        ds = [r["dissipated_J"] for r in done]
        # dissipation and load at 0.3 mm, interpolated in the curves (the runs' own steps)
        d3 = [float(np.interp(0.3, runs[(method, r["mesh"])]["d"], runs[(method, r["mesh"])]["D"])) for r in done]
        p3 = [float(np.interp(0.3, runs[(method, r["mesh"])]["d"], runs[(method, r["mesh"])]["P"])) for r in done]
        spr = lambda v: (max(v) - min(v)) / np.mean(v)
        spreads[method] = dict(meshes=[r["mesh"] for r in done], peak_spread=spr(pk),
                               dissipation_spread=spr(ds), dissipated_J_at_0_3mm=d3,
                               dissipation_spread_at_0_3mm=spr(d3), load_N_at_0_3mm=p3)
        print("%s over %s: peak spread %.2f %%, dissipation spread %.2f %% (to the end), %.2f %% (to 0.3 mm: %s J); "
              "load at 0.3 mm %s N"
              % (method, ",".join(spreads[method]["meshes"]), 100 * spr(pk), 100 * spr(ds), 100 * spr(d3),
                 " / ".join("%.4f" % x for x in d3), " / ".join("%.1f" % x for x in p3)))
    json.dump(spreads, open(os.path.join(a.out, "spreads.json"), "w"), indent=1)
    print("wrote results/four_point_bending.csv and PNGs; table:")
    for r in table:
        print(r)


if __name__ == "__main__":
    main()
