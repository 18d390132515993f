#!/usr/bin/python3
"""Why the Kalthoff crack leaves at ~30 deg with G_f = 2.213e4 J/m^2 (h_ref = 3 mm): a small
parameter study on one structured mesh around prm/kalthoff.prm, plus the near-tip field argument.

    /usr/bin/python3 scripts/kalthoff_sensitivity.py [--fracas build/fracas] [--cells 100]
        [--variants base,href2,href1p5,href1,orthotropic,...] [--reuse]

Each variant is prm/kalthoff.prm with a few --set overrides (listed in the table). Writes
results/kalthoff_sensitivity.{csv,md,png}; the runs are kept under output/kalthoff_sensitivity/.
The 'field' section evaluates the mode-II (K_II) near-tip field (Williams, plane strain, nu = 0.3)
and reports the direction of the largest in-plane principal strain and of the largest hoop
stress and hoop strain, i.e. where a strain-driven damage zone grows first and where the
maximum-hoop-stress criterion sends the crack."""
import argparse
import csv
import json
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
M = "Material model/Orthotropic damage/"
E, EPS0, EPSF = 190e9, 4.44e-3, 0.017489
VARIANTS = {
    # name: (description, overrides)
    "base": ("prm/kalthoff.prm: rescaling, h_ref = 3 mm (G_f = 2.213e4), isotropic damage", []),
    "href2": ("h_ref = 2 mm (G_f x 2/3)", [M + "Reference element size=2e-3"]),
    "href1p5": ("h_ref = 1.5 mm (G_f x 1/2)", [M + "Reference element size=1.5e-3"]),
    "href1": ("h_ref = 1 mm (G_f x 1/3)", [M + "Reference element size=1e-3"]),
    "orthotropic": ("orthotropic damage (Box 4.1 damage tensor in the principal directions), G_f = 2.213e4",
                    [M + "Isotropic damage=false"]),
    "orthotropic_href1": ("orthotropic damage, h_ref = 1 mm (G_f x 1/3)",
                          [M + "Isotropic damage=false", M + "Reference element size=1e-3"]),
    "href2p5": ("h_ref = 2.5 mm (G_f x 5/6)", [M + "Reference element size=2.5e-3"]),
    "ramp1us": ("ramp time 1 us instead of 0.1 us", ["Scene/Kalthoff/Ramp time=1e-6"]),
    "v20": ("impact velocity 20 m/s instead of 16.5 (earlier initiation, same G_f)",
            ["Scene/Kalthoff/Impact velocity=20"]),
    "v25": ("impact velocity 25 m/s (earlier initiation, same G_f)", ["Scene/Kalthoff/Impact velocity=25"]),
    "v12": ("impact velocity 12 m/s (slower loading, same G_f)", ["Scene/Kalthoff/Impact velocity=12"]),
    "erosion99": ("erosion at 99 % instead of 95 %", [M + "Erosion threshold=0.99"]),
}
ap = argparse.ArgumentParser()
ap.add_argument("--fracas", default=os.path.join(ROOT, "build", "fracas"))
ap.add_argument("--cells", type=int, default=100)
ap.add_argument("--variants", default="base,href2,href1p5,href1,orthotropic,orthotropic_href1,ramp1us")
ap.add_argument("--reuse", action="store_true")
ap.add_argument("--out", default=os.path.join(ROOT, "output", "kalthoff_sensitivity"))
args = ap.parse_args()


def field_directions(nu=0.3, n=3600):
    """Directions (deg, from +x; the side where the Kalthoff crack runs, theta > 0) of the maxima
    of the mode-II near-tip fields over |theta| < 100 deg (flank values excluded)."""
    best = {}
    for k in range(n + 1):
        th = math.radians(-100 + 200 * k / n)
        h = th / 2
        # Williams mode-II field (K_II / sqrt(2 pi r) = 1), sign chosen so that the tensile
        # (kinking) side is theta > 0 as in the half model.
        th_, h_ = -th, -h
        sxx = -math.sin(h_) * (2 + math.cos(h_) * math.cos(3 * h_))
        syy = math.sin(h_) * math.cos(h_) * math.cos(3 * h_)
        sxy = math.cos(h_) * (1 - math.sin(h_) * math.sin(3 * h_))
        sxy = -sxy  # mirror y -> -y
        c, s = math.cos(th), math.sin(th)
        srr = sxx * c * c + syy * s * s + 2 * sxy * s * c
        stt = sxx * s * s + syy * c * c - 2 * sxy * s * c
        m, R = 0.5 * (sxx + syy), math.hypot(0.5 * (sxx - syy), sxy)
        s1, s2 = m + R, m - R
        e1 = (1 + nu) * ((1 - nu) * s1 - nu * s2)  # plane strain, E = 1
        ett = (1 + nu) * ((1 - nu) * stt - nu * srr)
        for key, v in (("principal strain", e1), ("hoop stress", stt), ("hoop strain", ett)):
            if key not in best or v > best[key][1]:
                best[key] = (math.degrees(th), v)
    return best


rows = []
for v in [x for x in args.variants.split(",") if x]:
    desc, sets = VARIANTS[v]
    out = os.path.join(args.out, "%s_%d" % (v, args.cells))
    cmd = [args.fracas, os.path.join(ROOT, "prm", "kalthoff.prm"), "--output-dir", out,
           "--set", "Output/VTU frames=0", "--set", "Scene/Kalthoff/Cells=%d" % args.cells,
           # the study is of the rescaled law (the prm's default is staggered nonlocal)
           "--set", "Material model/Orthotropic damage/Regularization=rescaling"]
    # The model this study was made with (results/kalthoff_sensitivity.md, before session 14 made
    # the orthotropic, stress-driven model the prm's default): isotropic, strain-driven.
    for s in [M + "Effective strain=principal strains", M + "Isotropic damage=true"]:
        cmd += ["--set", s]
    for s in sets:
        cmd += ["--set", s]
    stamp = os.path.join(out, "command.txt")
    have = (args.reuse and os.path.exists(os.path.join(out, "summary.json")) and
            os.path.exists(stamp) and open(stamp).read() == " ".join(cmd))
    if not have:
        print(" ".join(cmd), flush=True)
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if p.returncode != 0:
            print(p.stdout[-1500:], p.stderr[-1500:])
            rows.append(dict(variant=v, description=desc, status="failed rc=%d" % p.returncode))
            continue
        with open(stamp, "w") as f:
            f.write(" ".join(cmd))
    s = json.load(open(os.path.join(out, "summary.json")))
    m = s["metrics"]
    path = [(float(a), float(b)) for a, b in list(csv.reader(open(os.path.join(out, "crack_path.csv"))))[1:]]
    href = 3e-3
    for x in sets:
        if x.startswith(M + "Reference element size="):
            href = float(x.split("=")[1])
    gf = 0.5 * E * EPS0 * EPSF * href
    rows.append(dict(variant=v, description=desc, G_f=gf,
                     crack_angle_near_deg=m.get("crack_angle_near_deg", float("nan")),
                     crack_angle_initial_deg=m["crack_angle_initial_deg"],
                     crack_angle_chord_deg=m["crack_angle_chord_deg"],
                     initiation_time_us=m["crack_initiation_time"] * 1e6,
                     peak_speed_smoothed_over_cR=m.get("peak_crack_speed_smoothed_over_cR", float("nan")),
                     dissipated_J_per_m=m["dissipated_energy"], eroded_cells=m["eroded_cells"],
                     crack_cells=m["crack_cells"], wall_s=m["wall_time"], status="ok", path=path))
    r = rows[-1]
    print("  %s: near %.1f initial %.1f chord %.1f t_i %.2f us" % (v, r["crack_angle_near_deg"],
          r["crack_angle_initial_deg"], r["crack_angle_chord_deg"], r["initiation_time_us"]), flush=True)

cols = ["variant", "G_f", "crack_angle_near_deg", "crack_angle_initial_deg", "crack_angle_chord_deg",
        "initiation_time_us", "peak_speed_smoothed_over_cR", "dissipated_J_per_m", "eroded_cells",
        "crack_cells", "wall_s", "status"]
os.makedirs(os.path.join(ROOT, "results"), exist_ok=True)
with open(os.path.join(ROOT, "results", "kalthoff_sensitivity.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for r in rows:
        w.writerow([("%.4g" % r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in cols])
fig, ax = plt.subplots(figsize=(5.5, 5.5))
ax.plot([0, 0.05], [0.025, 0.025], "k-", lw=2, label="notch")
ax.plot([0.05, 0.05 + 0.075 / math.tan(math.radians(70))], [0.025, 0.1], "k:", lw=1, label="70 deg")
for r in rows:
    if r["status"] == "ok" and r["path"]:
        xs, ys = zip(*r["path"])
        ax.plot(xs, ys, "-o", ms=2, label=r["variant"])
ax.set_xlim(0.03, 0.1)
ax.set_ylim(0.0, 0.1)
ax.set_aspect("equal")
ax.legend(fontsize=7)
ax.set_title("Kalthoff %dx%d: crack paths of the sensitivity runs" % (args.cells, args.cells))
fig.savefig(os.path.join(ROOT, "results", "kalthoff_sensitivity.png"), dpi=120)
plt.close(fig)

commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                        cwd=ROOT).stdout.strip()
dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                       text=True, cwd=ROOT).stdout.strip()
md = os.path.join(ROOT, "results", "kalthoff_sensitivity.md")
MARKER = "## Findings"
findings = ""
if os.path.exists(md):
    old = open(md).read()
    if MARKER in old:
        findings = old[old.index(MARKER):]
fd = field_directions()
with open(md, "w") as f:
    f.write("# Kalthoff: sensitivity of the crack angle (%dx%d)\n\n" % (args.cells, args.cells))
    f.write("Produced by `/usr/bin/python3 scripts/kalthoff_sensitivity.py --cells %d --variants %s` at "
            "commit `%s`%s (shared 2-core machine; wall times indicative).\n\n"
            % (args.cells, args.variants, commit, " (with uncommitted changes)" if dirty else ""))
    f.write("G_f = E eps0 eps_f h_ref / 2 with eps0 = 4.44e-3, eps_f = 0.017489 (rescaling keeps "
            "G_f on every mesh; changing h_ref with eps_f fixed changes G_f). Angles as in "
            "results/kalthoff.md (near: 10 mm fit, initial: 20 mm fit).\n\n")
    f.write("| variant | overrides | " + " | ".join(cols[1:]) + " |\n|" + "---|" * (len(cols) + 1) + "\n")
    for r in rows:
        f.write("| %s | %s | " % (r["variant"], "; ".join(VARIANTS[r["variant"]][1]) or "-") +
                " | ".join(("%.4g" % r[c]) if isinstance(r.get(c), float) else str(r.get(c, ""))
                           for c in cols[1:]) + " |\n")
    f.write("\nMode-II near-tip field (plane strain, nu = 0.3), direction of the maximum over "
            "|theta| < 100 deg, measured from the notch axis towards the side where the crack runs:\n\n")
    for k, (th, val) in fd.items():
        f.write("- %s: %.1f deg\n" % (k, th))
    f.write("\nFigure: `kalthoff_sensitivity.png`\n\n")
    f.write(findings if findings else MARKER + " (hand-written)\n\n(to be written)\n")
print("wrote results/kalthoff_sensitivity.{csv,md,png}")
