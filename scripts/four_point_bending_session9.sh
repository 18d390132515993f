#!/bin/bash
# Four-point bending, session 9: the loading plates on a spreader beam (Boundary conditions/Hinged
# plate 'load: ..., spreader b'), against session 8's equal plate displacements. Runs about 3 h
# on one core (the extra fine runs 15-20 min each, the 0.078 um fine runs about 12 min); TABLES_ONLY=1 rebuilds the tables from $OUT.
#   bash scripts/four_point_bending_session9.sh [build/fracas]      (OUT=output/fpb9 by default)
# Writes results/four_point_bending_spreader.csv (every run), results/four_point_bending_spreader.png
# (load-displacement, spreader b = 0.505 solid, equal plate displacements dashed) and the
# convergence table results/four_point_bending_spreader_convergence.{csv,md,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb9}
source scripts/four_point_bending_lib.sh
SP="--plates spreader --spreader-pivot"
if [ -z "$TABLES_ONLY" ]; then
  # the study: both methods, four meshes, pivot 1 % of the spreader off its middle (b = 0.505)
  study s505 coarse,medium,fine rescaling,staggered_nonlocal 0.0003125 $SP 0.505
  study s505_xf_nl extra_fine staggered_nonlocal 0.0003125 $SP 0.505
  study s505_xf_resc extra_fine rescaling 0.0003125 $SP 0.505
  # the over-nonlocal operator m = 2 (not the seed's) with the spreader
  study s505_m2 coarse,medium,fine staggered_nonlocal 0.0003125 $SP 0.505 --set "${M}Over-nonlocal factor=2"
  study s505_m2_xf extra_fine staggered_nonlocal 0.0003125 $SP 0.505 --set "${M}Over-nonlocal factor=2"
  # the step: 0.078 um on the medium mesh
  study s505_78 medium rescaling,staggered_nonlocal 0.000078125 $SP 0.505
  study s505_m2_78 medium staggered_nonlocal 0.000078125 $SP 0.505 --set "${M}Over-nonlocal factor=2"
  study s505_78f fine rescaling 0.000078125 $SP 0.505
  study s505_78fn fine staggered_nonlocal 0.000078125 $SP 0.505
  study s505_78c coarse rescaling,staggered_nonlocal 0.000078125 $SP 0.505
  study s505_m2_78f fine staggered_nonlocal 0.000078125 $SP 0.505 --set "${M}Over-nonlocal factor=2"
  # the pivot: b = 0.5 (round-off picks the crack) and 0.501, medium mesh
  study spr coarse,medium,fine rescaling,staggered_nonlocal 0.0003125 $SP 0.5
  study piv0.501 medium rescaling,staggered_nonlocal 0.0003125 $SP 0.501
  # session 8's leftover: m = 2 with equal plate displacements, extra fine at 0.078 um
  study ow_m2_78_xf extra_fine staggered_nonlocal 0.000078125 --set "$OW" --set "${M}Over-nonlocal factor=2"
fi
runs=()
for m in coarse medium fine; do for x in rescaling staggered_nonlocal; do
  runs+=(--run "$m,${x}_spreader_0.505,0.3125,1:$OUT/s505/$x-$m"); done; done
runs+=(--run "extra_fine,rescaling_spreader_0.505,0.3125,1:$OUT/s505_xf_resc/rescaling-extra_fine")
runs+=(--run "extra_fine,staggered_nonlocal_spreader_0.505,0.3125,1:$OUT/s505_xf_nl/staggered_nonlocal-extra_fine")
for m in coarse medium fine; do runs+=(--run "$m,staggered_nonlocal_spreader_0.505,0.3125,2:$OUT/s505_m2/staggered_nonlocal-$m"); done
runs+=(--run "extra_fine,staggered_nonlocal_spreader_0.505,0.3125,2:$OUT/s505_m2_xf/staggered_nonlocal-extra_fine")
for x in rescaling staggered_nonlocal; do runs+=(--run "medium,${x}_spreader_0.505,0.078125,1:$OUT/s505_78/$x-medium"); done
runs+=(--run "medium,staggered_nonlocal_spreader_0.505,0.078125,2:$OUT/s505_m2_78/staggered_nonlocal-medium")
for x in rescaling staggered_nonlocal; do runs+=(--run "coarse,${x}_spreader_0.505,0.078125,1:$OUT/s505_78c/$x-coarse"); done
runs+=(--run "fine,rescaling_spreader_0.505,0.078125,1:$OUT/s505_78f/rescaling-fine")
runs+=(--run "fine,staggered_nonlocal_spreader_0.505,0.078125,1:$OUT/s505_78fn/staggered_nonlocal-fine")
runs+=(--run "fine,staggered_nonlocal_spreader_0.505,0.078125,2:$OUT/s505_m2_78f/staggered_nonlocal-fine")
for m in coarse medium fine; do for x in rescaling staggered_nonlocal; do
  runs+=(--run "$m,${x}_spreader_0.5,0.3125,1:$OUT/spr/$x-$m"); done; done
for x in rescaling staggered_nonlocal; do runs+=(--run "medium,${x}_spreader_0.501,0.3125,1:$OUT/piv0.501/$x-medium"); done
runs+=(--run "extra_fine,staggered_nonlocal_ow,0.078125,2:$OUT/ow_m2_78_xf/staggered_nonlocal-extra_fine")
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv results/four_point_bending_spreader.csv "${runs[@]}"
# Where the dissipation sits (the halves x < 55 mm and x > 55 mm of damage_cells.csv), the plates'
# displacements at the end, the width of the band of cells with damage > 0.9 at three heights
# (the widest run of such cells in the cell row nearest y = 2.5, 7.5 and 12.5 mm), and the load-displacement curves of the b = 0.505 study beside session
# 8's equal plate displacements (OUT8, output/fpb8 by default: its ow_nl and ow_resc runs).
OUT8=${OUT8:-output/fpb8} /usr/bin/python3 - "$OUT" <<'PY'
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out, B, END = sys.argv[1], 0.015, 0.5
out8 = os.environ["OUT8"]
meshes = ("coarse", "medium", "fine", "extra_fine")
def run_dir(series, method, mesh):
    if series == "s505" and mesh == "extra_fine":
        series = "s505_xf_resc" if method == "rescaling" else "s505_xf_nl"
    elif series == "s505_m2" and mesh == "extra_fine":
        series = "s505_m2_xf"
    return os.path.join(out, series, "%s-%s" % (method, mesh))
def cells(d):  # damage_cells.csv once per run: (x, y, damage, dissipated J)
    return [(float(r["x"]), float(r["y"]), float(r["damage"]), float(r["dissipated"]) * B)
            for r in csv.DictReader(open(os.path.join(d, "damage_cells.csv")))]
def halves(c):
    return sum(e[3] for e in c if e[0] < 0.055), sum(e[3] for e in c if e[0] >= 0.055)
def band_mm(cs, y_target, thr=0.9):
    """Width (mm) of the widest run of cells with damage > thr in the cell row nearest y_target."""
    ys = sorted(set(e[1] for e in cs))
    y = min(ys, key=lambda v: abs(v - y_target))
    row = sorted((x, w) for x, yy, w, _ in cs if abs(yy - y) < 0.25 * (ys[1] - ys[0]))
    best = cur = 0
    for x, w in row:
        cur = cur + 1 if w > thr else 0
        best = max(best, cur)
    return "%.2f" % (best * (row[1][0] - row[0][0]) * 1e3)
def plate_end(h, k):  # the spreader 0.5 runs of this session predate the displacement columns (in 561ea69)
    v = h[-1].get("hinge_load_%d_displacement" % k)
    return "%.4f" % (-float(v) * 1e3) if v else ""
rows, curves = [], []
for series, plates, m in (("s505", "spreader 0.505", 1), ("s505_m2", "spreader 0.505", 2),
                          ("spr", "spreader 0.5", 1), ("piv0.501", "spreader 0.501", 1)):
    for method in (("rescaling", "staggered_nonlocal") if m == 1 else ("staggered_nonlocal",)):
        for mesh in meshes:
            d = run_dir(series, method, mesh)
            if not os.path.exists(os.path.join(d, "damage_cells.csv")):
                continue
            h = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
            c = cells(d)
            L, R = halves(c)
            rows.append(dict(mesh=mesh, method=method, over_nonlocal_m=m, plates=plates, dissipated_left_J="%.5g" % L,
                             dissipated_right_J="%.5g" % R, crack_side_share="%.4f" % (max(L, R) / (L + R)),
                             plate_1_end_mm=plate_end(h, 1), plate_2_end_mm=plate_end(h, 2),
                             band_mm_y2_5=band_mm(c, 0.0025), band_mm_y7_5=band_mm(c, 0.0075),
                             band_mm_y12_5=band_mm(c, 0.0125)))
            if series.startswith("s505"):
                for r in h[::4] + h[-1:]:  # every 4th step (1.25 um): the plot needs no more
                    curves.append(dict(mesh=mesh, method=method, over_nonlocal_m=m, plates=plates,
                                       disp_mm="%.6g" % (float(r["load_factor"]) * END),
                                       load_N="%.6g" % (-float(r["reaction_load_y"]) * B)))
for method, series8, m in (("rescaling", "ow_resc", 1), ("staggered_nonlocal", "ow_nl", 1),
                          ("staggered_nonlocal", "ow_m2", 2)):
    for mesh in meshes:
        d = os.path.join(out8, series8, "%s-%s" % (method, mesh))
        if os.path.exists(os.path.join(d, "damage_cells.csv")):
            c = cells(d)
            L, R = halves(c)
            rows.append(dict(mesh=mesh, method=method, over_nonlocal_m=m, plates="equal displacements (session 8)",
                             dissipated_left_J="%.5g" % L, dissipated_right_J="%.5g" % R,
                             crack_side_share="%.4f" % (max(L, R) / (L + R)), plate_1_end_mm="0.5000",
                             plate_2_end_mm="0.5000", band_mm_y2_5=band_mm(c, 0.0025),
                             band_mm_y7_5=band_mm(c, 0.0075), band_mm_y12_5=band_mm(c, 0.0125)))
            h = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
            for r in h[::4] + h[-1:]:
                curves.append(dict(mesh=mesh, method=method, over_nonlocal_m=m, plates="equal displacements",
                                   disp_mm="%.6g" % (float(r["load_factor"]) * END),
                                   load_N="%.6g" % (-float(r["reaction_load_y"]) * B)))
for name, data in (("results/four_point_bending_spreader_split.csv", rows),
                   ("results/four_point_bending_spreader_curves.csv", curves)):
    with open(name, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(data[0].keys()))
        w.writeheader()
        w.writerows(data)
fig, axes = plt.subplots(1, 3, figsize=(16, 4.8), sharey=True)
col = dict(coarse="C0", medium="C1", fine="C2", extra_fine="C3")
for ax, (method, m) in zip(axes, (("rescaling", 1), ("staggered_nonlocal", 1), ("staggered_nonlocal", 2))):
    for plates, ls in (("spreader 0.505", "-"), ("equal displacements", "--")):
        for mesh in meshes:
            c = [r for r in curves if r["method"] == method and r["plates"] == plates and r["mesh"] == mesh
                 and r["over_nonlocal_m"] == m]
            if c:
                ax.plot([float(r["disp_mm"]) for r in c], [float(r["load_N"]) for r in c], ls, color=col[mesh],
                        lw=1.2, label="%s, %s" % (mesh, plates))
    ax.set_title(method.replace("_", " ") + ("" if method == "rescaling" else ", m = %d" % m) +
                 " (impl-ex, 0.3125 um)", fontsize=9)
    ax.set_xlabel("load-point (pivot) displacement (mm)")
    ax.grid(alpha=0.3)
axes[0].set_ylabel("load (N)")
axes[2].legend(fontsize=7)
fig.text(0.01, 0.005, "bash scripts/four_point_bending_session9.sh (results/four_point_bending_spreader_curves.csv); "
         "runs with the build of 561ea69 (the b = 0.5 runs: an uncommitted build before it, same constraints at b = 0.5)", fontsize=7)
fig.tight_layout(rect=(0, 0.03, 1, 1))
fig.savefig("results/four_point_bending_spreader.png", dpi=120)
for r in rows:
    print(r)
PY
/usr/bin/python3 scripts/four_point_bending_convergence.py --rows results/four_point_bending_spreader.csv \
  --csv results/four_point_bending_spreader_convergence.csv --md results/four_point_bending_spreader_convergence.md \
  --png results/four_point_bending_spreader_convergence.png \
  --note "Four-point bending, hinged plates on a spreader beam, impl-ex: mesh convergence per series (sizes 2.5 / 1.25 / 0.625 / 0.3125 mm, R = h_ref = 2.6 mm). Made by \`bash scripts/four_point_bending_session9.sh\` (runs with the build of 561ea69). Discussion: results/four_point_bending.md, session 9."
