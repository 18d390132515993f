#!/bin/bash
# Four-point bending, session 23: the beam run past its snap-backs, to a plate displacement of 1.5 mm (three times
# the study's 0.5 mm), where the load is down to a few per cent of the peak. Session 22 found that the nonlocal
# dissipation to 0.5 mm spreads 11.9 % over medium / fine / extra fine because 0.5 mm falls inside the last snap-back,
# at a different stage on each mesh, and that a point inside a snap-back is not reproducible to better than about
# 10 % (round-off changes the path). This asks whether the dissipation converges once the snap-backs are past.
# Session 15's settings (spreader b = 0.505, the 1 % bump, opening + IMPL-EX error control at tolerance 0.02, 0.3125 um
# base steps), with the opening steps kept: Opening end and Minimum step are scaled with the end displacement, so up to
# 0.5 mm every run follows its 0.5 mm run (checked: medium's history is the same to every printed digit).
#   bash scripts/four_point_bending_session23.sh [fracas command]   (OUT=output/fpb23; ONLY="nl_medium ..." runs some;
#     TABLES_ONLY=1 rebuilds the tables). The extra fine nonlocal run factorizes with CHOLMOD and reuses the factors
#     (Direct solver package = cholmod, Reuse factorization, Linear tolerance 1e-12) and ran on two ranks:
#     ONLY=nl_extra_fine bash scripts/four_point_bending_session23.sh scripts/fracas-np2
# Runs: nl_{coarse,medium,h0p8333,fine,h0p5,extra_fine} (staggered nonlocal; h0p8333 and h0p5 are session 15's custom
# meshes of 0.8333 and 0.5 mm), rs_{coarse,medium,h0p8333,fine,h0p5} (rescaling), no_{coarse,medium,fine} (no regularization).
# Writes results/four_point_bending_tail.{csv,md,png}.
set -e
cd "$(dirname "$0")/.."
FRACAS=${1:-build/fracas}
OUT=${OUT:-output/fpb23}
source scripts/four_point_bending_lib.sh
wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }
END_MM=1.5
tail_to_mm $END_MM
declare -A METHOD=([nl]=staggered_nonlocal [nlc]=staggered_nonlocal [rs]=rescaling [no]=none)
# nlc_*: staggered nonlocal with the softening strain a point passes on to its neighbours' averages capped at the
# failure strain (session 6's option, not in the seed). Its extra fine run was started and stopped at 0.06 mm: medium
# and fine already carry 91 and 146 N at 1.5 mm (a plateau the law does not have), so it is not mesh-objective.
CAP=(--set "${M}Averaged softening strain cap=failure strain")
# custom meshes (Mesh = custom): the run name's h0p8333 / h0p5 is the element size in mm (SIZE of the library)
ALL="rs_coarse rs_medium rs_h0p8333 rs_fine rs_h0p5 nl_coarse nl_medium nl_h0p8333 nl_fine nl_h0p5 nl_extra_fine no_coarse no_medium no_fine
     nlc_medium nlc_fine"
if [ -z "$TABLES_ONLY" ]; then
  for run in $ALL; do
    wanted $run || continue
    extra=()
    [ "${run%%_*}" = nlc ] && extra=("${CAP[@]}")
    tail_run $run ${METHOD[${run%%_*}]} "${extra[@]}"
  done
fi
[ -n "$ONLY" ] && exit 0
runs=()
for run in $ALL; do
  meth=${METHOD[${run%%_*}]}
  tab=$meth; [ "${run%%_*}" = nlc ] && tab=staggered_nonlocal_cap
  runs+=(--run "$(label_of $run),$tab:$OUT/$run/$meth-$(mesh_of $run)")
done
require_runs "${runs[@]}"
T="bash scripts/four_point_bending_session23.sh, build of $(git rev-parse --short HEAD); spreader 0.505, opening + error control 0.02, bump 1 % of the depth, to 1.5 mm"
/usr/bin/python3 scripts/four_point_bending_session23.py --end-displacement "$(/usr/bin/python3 -c "print($END_MM * 1e-3)")" \
  --csv results/four_point_bending_tail.csv --md results/four_point_bending_tail.md \
  --png results/four_point_bending_tail.png --title "$T" "${runs[@]}" \
  --group "staggered_nonlocal=medium,fine,extra_fine" --group "staggered_nonlocal=medium,h0.8333,fine" \
  --group "staggered_nonlocal=h0.8333,fine,h0.5" --group "staggered_nonlocal=coarse,medium,fine" \
  --group "rescaling=coarse,medium,fine" --group "rescaling=medium,h0.8333,fine" --group "rescaling=h0.8333,fine,h0.5" --group "none=coarse,medium,fine" \
  --group "staggered_nonlocal_cap=medium,fine"
