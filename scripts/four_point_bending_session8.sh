#!/bin/bash
# Regenerates the session-8 four-point bending results (results/four_point_bending.md, issue 5):
#   results/four_point_bending_session8.csv      one row per run: the overflow-weighted expansion
#                                                (Damage surface expansion = overflow weighted) with
#                                                both methods, and the load-step checks (0.078 um)
#   results/four_point_bending_convergence.{csv,md,png}
#                                                observed order and Richardson extrapolation per
#                                                series, from these rows and session 7's
#                                                results/four_point_bending_surface_expansion.csv
# Hinged plates, impl-ex (the prm's). The runs take about 2.5 h on one core (two side by side:
# about 1.3 h); with TABLES_ONLY=1 only the tables and the figure are rebuilt from the outputs
# under OUT (default output/fpb8).
#     bash scripts/four_point_bending_session8.sh [build/fracas]
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb8}
source scripts/four_point_bending_lib.sh
if [ -z "$TABLES_ONLY" ]; then
  study ow_nl coarse,medium,fine,extra_fine staggered_nonlocal 0.0003125 --set "$OW"
  study ow_resc coarse,medium,fine,extra_fine rescaling 0.0003125 --set "$OW"
  study ow_nl78 coarse,medium,fine staggered_nonlocal 0.000078125 --set "$OW"
  study mv_nl78 coarse,medium,fine staggered_nonlocal 0.000078125 --set "$MV"
  study mv_m2_78 medium,fine staggered_nonlocal 0.000078125 --set "$MV" --set "${M}Over-nonlocal factor=2"
  study ow_cap fine,extra_fine staggered_nonlocal 0.0003125 --set "$OW" --set "${M}Averaged softening strain cap=failure strain"
  study ow_m2 coarse,medium,fine,extra_fine staggered_nonlocal 0.0003125 --set "$OW" --set "${M}Over-nonlocal factor=2"
  study ow_m2_78 medium,fine staggered_nonlocal 0.000078125 --set "$OW" --set "${M}Over-nonlocal factor=2"
  # indirect (opening) control on fine and extra fine: are the snap-backs jumped by plate control?
  QN="Time integrator/Quasi-static newton/"
  for m in fine extra_fine; do
    "$FRACAS" prm/four_point_bending.prm --output-dir "$OUT/open_$m" --set "Scene/Four point bending/Mesh=${m/_/ }" \
      --set "${M}Regularization=staggered nonlocal" --set "$OW" --set "Boundary conditions/Fixed=" \
      --set "Boundary conditions/Prescribed displacement=" \
      --set "Boundary conditions/Hinged plate=load: y = -0.0005; support_left: y = 0, pin x; support_right: y = 0" \
      --set "${QN}Initial step=0.000625" --set "${QN}Maximum step=0.000625" --set "${QN}Minimum step=0.0001" \
      --set "${QN}Control=opening" --set "${QN}Opening probes=opening_left, opening_right" \
      --set "${QN}Opening end=1e-3" --set "Output/VTU frames=0" > "$OUT/open_$m.log"
  done
fi
/usr/bin/python3 - "$OUT" <<'PY'
import csv, sys
out, B = sys.argv[1], 0.015
rows = []
for m in ("fine", "extra_fine"):
    h = list(csv.DictReader(open("%s/open_%s/history.csv" % (out, m))))
    u = [float(r["load_factor"]) * 0.5 for r in h]
    P = [-float(r["reaction_load_y"]) * B for r in h]
    D = [float(r["dissipated"]) * B for r in h]
    i = max(range(len(P)), key=lambda k: P[k])
    k3 = next(k for k in range(len(u)) if u[k] >= 0.3)
    falls = [k for k in range(1, len(u)) if u[k] < u[k - 1] - 1e-6]
    rows.append(dict(mesh=m, control="opening", peak_load_N="%.2f" % P[i], disp_at_peak_mm="%.4f" % u[i],
                     steps_with_plate_displacement_falling=len(falls),
                     first_fall_mm="%.4f" % (u[falls[0] - 1] if falls else float("nan")),
                     last_fall_mm="%.4f" % (u[falls[-1] - 1] if falls else float("nan")),
                     dissipated_0_3mm_J="%.5g" % D[k3], reached_mm="%.4f" % u[-1], dissipated_end_J="%.5g" % D[-1],
                     load_end_N="%.1f" % P[-1], steps=len(h) - 1))
with open("results/four_point_bending_opening_control.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
print(rows)
PY
runs=()
for m in coarse medium fine extra_fine; do runs+=(--run "$m,staggered_nonlocal_ow,0.3125,1:$OUT/ow_nl/staggered_nonlocal-$m"); done
for m in coarse medium fine extra_fine; do runs+=(--run "$m,rescaling_ow,0.3125,1:$OUT/ow_resc/rescaling-$m"); done
for m in coarse medium fine; do runs+=(--run "$m,staggered_nonlocal_ow,0.078125,1:$OUT/ow_nl78/staggered_nonlocal-$m"); done
for m in coarse medium fine; do runs+=(--run "$m,staggered_nonlocal_mv,0.078125,1:$OUT/mv_nl78/staggered_nonlocal-$m"); done
for m in medium fine; do runs+=(--run "$m,staggered_nonlocal_mv,0.078125,2:$OUT/mv_m2_78/staggered_nonlocal-$m"); done
for m in fine extra_fine; do runs+=(--run "$m,staggered_nonlocal_ow_cap,0.3125,1:$OUT/ow_cap/staggered_nonlocal-$m"); done
for m in coarse medium fine extra_fine; do runs+=(--run "$m,staggered_nonlocal_ow,0.3125,2:$OUT/ow_m2/staggered_nonlocal-$m"); done
for m in medium fine; do runs+=(--run "$m,staggered_nonlocal_ow,0.078125,2:$OUT/ow_m2_78/staggered_nonlocal-$m"); done
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv results/four_point_bending_session8.csv "${runs[@]}"
/usr/bin/python3 scripts/four_point_bending_runs_table.py --csv "$OUT/figure_rows.csv" \
  --png results/four_point_bending_overflow_weighted.png --reference results/four_point_bending_curves.csv \
  --reference-method staggered_nonlocal --reference-label "eq. 4.30 (session 5)" \
  --title "nonlocal m = 1, hinged, 0.3125 um: overflow weighted (solid) vs eq. 4.30 (dashed)" \
  "${runs[@]:0:8}"
# session 7's minimal-volume rows are marked _mv like this session's
sed -e 's/^\([a-z_]*\),staggered_nonlocal,/\1,staggered_nonlocal_mv,/' -e 's/^\([a-z_]*\),rescaling,/\1,rescaling_mv,/' \
  results/four_point_bending_surface_expansion.csv > "$OUT/session7_rows.csv"
/usr/bin/python3 scripts/four_point_bending_convergence.py --rows "$OUT/session7_rows.csv" \
  --rows results/four_point_bending_session8.csv --csv results/four_point_bending_convergence.csv \
  --md results/four_point_bending_convergence.md --png results/four_point_bending_convergence.png \
  --note "Four-point bending, hinged plates, impl-ex: mesh convergence per series (sizes 2.5 / 1.25 / 0.625 / 0.3125 mm, R = h_ref = 2.6 mm). Made by \`bash scripts/four_point_bending_session8.sh\` (runs with the build of 4423252; session 7's rows from results/four_point_bending_surface_expansion.csv, build 7d6ba30); _mv = minimal volume, _ow = overflow weighted. Discussion: results/four_point_bending.md, session 8." 
