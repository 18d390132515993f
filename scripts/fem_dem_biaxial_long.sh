#!/bin/bash
# FEM x DEM example (d) carried past 3.5 %: the six runs of prm/fem_dem_biaxial.prm (coarse / medium /
# fine x local / nonlocal) at the same rate and time step to a larger axial strain (default 10 %, where
# the pure-DEM 200-grain cell has softened by about a quarter: results/dem_cell_size_softening.md), two at a time,
# then the analysis of scripts/fem_dem_biaxial.py with its post-peak strains extended.
#   bash scripts/fem_dem_biaxial_long.sh            # FINAL=0.10 JOBS=2 OUT=out-fem-dem/biaxial_long TAG=_long
#   ANALYSE_ONLY=1 bash scripts/fem_dem_biaxial_long.sh
#   SLOW=9: the loading time x9 (a ninth of the prm's rate, same mass scaling and time step; the output
#   intervals x9 too); MESHES="coarse": only these meshes (the others are left out of the tables).
#   REPEAT="coarse:local:0.655e-3": a repeat of that run with this coarse time step (s), in
#   $OUT/repeat_coarse_local; the analysis compares its q by strain window with the original's (the scatter
#   of one run, against which the spreads across meshes are read).
#   SET="Section/Param=value; ...": extra --set arguments for every run (';'-separated), e.g.
#   SET="Material model/Rve-driven/RVE 1/DEM/Packing variants=8" (session 20: each point starts from one of 8 packings).
#   REGS=local: only these regularizations (default "local nonlocal").
#   DEM_REF=out-dem/cell_size: add the pure-DEM 200-grain cells of scripts/dem_cell_size_softening.sh (seed 3 is the
#   prm's cell) to the plot and the window table.
# The committed sets (session 18): MESHES=coarse (the prm's rate), and MESHES="coarse medium" SLOW=9
# OUT=out-fem-dem/biaxial_long_slow9 TAG=_long_slow9 (about 26 min for the coarse pair and 65 min for the medium
# pair, two runs at a time on a shared machine). Session 19 added the fine pair (94 / 79 min) and the repeats:
# MESHES="coarse medium fine" SLOW=9 OUT=out-fem-dem/biaxial_long_slow9 TAG=_long_slow9
# REPEAT="coarse:local:0.655e-3 coarse:nonlocal:0.655e-3" DEM_REF="out-dem/cell_size out-dem/cell_size_d_increment"
# (DEM_REF's second directory: the command in scripts/dem_cell_size_softening.sh).
set -euo pipefail
source scripts/fem_dem_biaxial_lib.sh
FINAL=${FINAL:-0.10}
JOBS=${JOBS:-2}
OUT=${OUT:-out-fem-dem/biaxial_long}
TAG=${TAG:-_long}
SLOW=${SLOW:-1}
MESHES=${MESHES:-coarse medium fine}
REGS_SET=${REGS:-}
REGS=${REGS:-local nonlocal}
REPEAT=${REPEAT:-}
SET=${SET:-}
EXTRA=()
IFS=';' read -ra sets <<< "$SET"
for s in "${sets[@]}"; do
  s="${s#"${s%%[![:space:]]*}"}"
  [ -n "$s" ] && EXTRA+=(--set "$s")
done
mkdir -p "$OUT"
if [ -z "${ANALYSE_ONLY:-}" ]; then
  for mesh in $MESHES; do for reg in $REGS; do
    biaxial_spawn "$mesh $reg" "$OUT/${mesh}_${reg}" "$mesh" "$reg" "$FINAL" "$SLOW" ${EXTRA[@]+"${EXTRA[@]}"}
  done; done
  for rep in $REPEAT; do
    IFS=: read -r mesh reg dt <<< "$rep"
    biaxial_spawn "repeat $mesh $reg" "$OUT/repeat_${mesh}_${reg}" "$mesh" "$reg" "$FINAL" "$SLOW" \
      --set "Scene/Fem dem biaxial/Time step=$dt" ${EXTRA[@]+"${EXTRA[@]}"}
  done
  wait
fi
PRODUCER="MESHES=\"$MESHES\"${REGS_SET:+ REGS=\"$REGS\"} SLOW=$SLOW FINAL=$FINAL OUT=$OUT TAG=$TAG${REPEAT:+ REPEAT=\"$REPEAT\"}${SET:+ SET=\"$SET\"}${DEM_REF:+ DEM_REF=\"$DEM_REF\"} bash scripts/fem_dem_biaxial_long.sh"
MESHES="$MESHES" OUT="$OUT" TAG="$TAG" FINAL="$FINAL" REPEAT="$REPEAT" DEM_REF="${DEM_REF:-}" PRODUCER="$PRODUCER" \
  /usr/bin/python3 scripts/fem_dem_biaxial.py --analyse
