#!/bin/bash
# Four-point bending, session 24: 'Regularization = staggered nonlocal strain' (not in the seed; integral-type nonlocal
# damage, Pijaudier-Cabot & Bazant 1987, in the seed's staggered form: the damage driven by the bell-kernel average of
# the strain, the point's own current strain and its neighbours' converged ones, with the local law) on the meshes of
# session 23, against the seed's operator (the average of the softening strain) and rescaling, which session 23 ran.
# Session 23's settings to 1.5 mm (spreader b = 0.505, the 1 % bump, opening + IMPL-EX error control at tolerance
# 0.02, 0.3125 um base steps), R = 2.6 mm as for the seed's operator.
#   bash scripts/four_point_bending_session24.sh [fracas command]   (OUT=output/fpb24; ONLY="ns_medium ..." runs some;
#     TABLES_ONLY=1 rebuilds the tables; the tables also read session 23's runs, S23=output/fpb23)
#   R_MM=5.2 OUT=output/fpb24r52 ONLY="ns_coarse ns_medium ns_fine" runs with that Nonlocal radius instead (the
#     prm's 2.6 mm by default; the tables are of the default runs).
#   The extra fine run (CHOLMOD with the reuse, as in session 23) ran on two ranks:
#     ONLY=ns_extra_fine bash scripts/four_point_bending_session24.sh scripts/fracas-np2
# Runs: ns_{coarse,medium,h0p8333,fine,h0p5,extra_fine}. Writes results/four_point_bending_nonlocal_strain.{csv,md,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb24}
S23=${S23:-output/fpb23}
source scripts/four_point_bending_lib.sh
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
END_MM=1.5
tail_to_mm $END_MM
ALL="ns_coarse ns_medium ns_h0p8333 ns_fine ns_h0p5 ns_extra_fine"
if [ -z "$TABLES_ONLY" ]; then
  for run in $ALL; do
    wanted $run || continue
    extra=()
    [ -n "$R_MM" ] && extra=(--set "${M}Nonlocal radius=$(/usr/bin/python3 -c "print($R_MM * 1e-3)")")
    tail_run $run staggered_nonlocal_strain "${extra[@]}"
  done
fi
[ -n "$ONLY" ] && exit 0
runs=()
if [ -n "$R_MM" ]; then
  # The runs with another R (TABLES_ONLY=1 R_MM=5.2 OUT=output/fpb24r52): coarse / medium / 0.8333 / fine, beside the
  # default R's fine and extra fine (DEFAULT_OUT, output/fpb24), into results/four_point_bending_nonlocal_strain_R<R>.*
  name=results/four_point_bending_nonlocal_strain_R$(echo $R_MM | tr . p)
  for run in ns_coarse ns_medium ns_h0p8333 ns_fine; do
    runs+=(--run "$(label_of $run),nonlocal_strain_R$R_MM:$OUT/$run/staggered_nonlocal_strain-$(mesh_of $run)")
  done
  for run in ns_fine ns_extra_fine; do
    runs+=(--run "$(label_of $run),nonlocal_strain_R2.6:${DEFAULT_OUT:-output/fpb24}/$run/staggered_nonlocal_strain-$(mesh_of $run)")
  done
  require_runs "${runs[@]}"
  T="bash scripts/four_point_bending_session24.sh with R_MM=$R_MM, build of $(git rev-parse --short HEAD); spreader 0.505, opening + error control 0.02, bump 1 %, to 1.5 mm"
  /usr/bin/python3 scripts/four_point_bending_session23.py --end-displacement "$(/usr/bin/python3 -c "print($END_MM * 1e-3)")" \
    --csv $name.csv --md $name.md --png $name.png --title "$T" "${runs[@]}" \
    --group "nonlocal_strain_R$R_MM=coarse,medium,fine" --group "nonlocal_strain_R$R_MM=medium,h0.8333,fine" \
    --group "nonlocal_strain_R$R_MM=coarse,medium,h0.8333,fine"
  exit 0
fi
for run in $ALL; do
  runs+=(--run "$(label_of $run),staggered_nonlocal_strain:$OUT/$run/staggered_nonlocal_strain-$(mesh_of $run)")
done
for run in nl_coarse nl_medium nl_h0p8333 nl_fine nl_h0p5 nl_extra_fine rs_coarse rs_medium rs_h0p8333 rs_fine rs_h0p5; do
  meth=staggered_nonlocal; [ "${run%%_*}" = rs ] && meth=rescaling
  runs+=(--run "$(label_of $run),$meth:$S23/$run/$meth-$(mesh_of $run)")
done
require_runs "${runs[@]}"
T="bash scripts/four_point_bending_session24.sh, build of $(git rev-parse --short HEAD); spreader 0.505, opening + error control 0.02, bump 1 % of the depth, to 1.5 mm; R = 2.6 mm"
/usr/bin/python3 scripts/four_point_bending_session23.py --end-displacement "$(/usr/bin/python3 -c "print($END_MM * 1e-3)")" \
  --csv results/four_point_bending_nonlocal_strain.csv --md results/four_point_bending_nonlocal_strain.md \
  --png results/four_point_bending_nonlocal_strain.png --title "$T" "${runs[@]}" \
  --group "staggered_nonlocal_strain=medium,fine,extra_fine" --group "staggered_nonlocal_strain=h0.8333,fine,extra_fine" \
  --group "staggered_nonlocal_strain=fine,h0.5,extra_fine" --group "staggered_nonlocal_strain=h0.8333,h0.5,extra_fine" \
  --group "staggered_nonlocal_strain=h0.8333,fine,h0.5" \
  --group "staggered_nonlocal_strain=coarse,medium,fine" --group "staggered_nonlocal_strain=medium,h0.8333,fine" \
  --group "staggered_nonlocal=medium,fine,extra_fine" --group "staggered_nonlocal=h0.8333,fine,h0.5" \
  --group "rescaling=coarse,medium,fine"
