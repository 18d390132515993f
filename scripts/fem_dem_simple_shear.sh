#!/bin/bash
# Reproduces results/fem_dem_simple_shear.{csv,png,md numbers} (FEM x DEM example c, the simple-shear shear
# band, seed §2.3.4): packs the 300-grain cell (prm/fem_dem_simple_shear_packing.prm), runs
# prm/fem_dem_simple_shear.prm on one rank (niced), then plots and writes the band / cost numbers
# (scripts/fem_dem_simple_shear_plot.py). Run from the repository root after building
# (cmake --build build --target fracas-femdem). SKIP_PACKING=1 reuses out-fem-dem/simple_shear/packing.state;
# NO_RUN=1 only re-plots; VARIANTS=1 also runs the one-element imperfection at three loading rates (below).
# REMOVED=N sets the imperfect cell's Grains removed (the prm: 6); TAG=_x suffixes the run directories and
# the result names. Session 13's set, 25 grains removed: REMOVED=25 TAG=_removed25 VARIANTS=1.
# NONLOCAL=1 also runs the one-element imperfection at the prm's rate with the cells driven by the nonlocal
# strain increment (eq. 2.58; R = 12 mm, the smallest that reaches the neighbouring points, Gaussian l = R/2).
# Extra arguments go to the driver (e.g. --set "Scene/Fem dem simple shear/Loading time=0.2") and into the figures'
# titles. Session 23's damped runs: SKIP_PACKING=1 TAG=_damped100 (and _damped30) with
#   --set "Scene/Fem dem simple shear/Mass damping=100" --set "Scene/Fem dem simple shear/Damping reference=affine"
# (NO_RUN=1 with the same arguments re-plots them).
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-femdem
TAG=${TAG:-}
OUT=${OUT:-out-fem-dem/simple_shear/run$TAG}
RES=${RES:-results}
EXTRA=""; for a in "$@"; do [ "$a" = --set ] || EXTRA="$EXTRA --set '${a#Scene/Fem dem simple shear/}'"; done
if [ -n "${REMOVED:-}" ]; then set -- --set "Material model/Rve-driven/RVE 2/DEM/Grains removed=$REMOVED" "$@"; fi
# the figures' title: the command (extra --set arguments with the scene's section left out) and the build
export FIG_TITLE="${FIG_TITLE:-${REMOVED:+REMOVED=$REMOVED }${TAG:+TAG=$TAG }scripts/fem_dem_simple_shear.sh$EXTRA, build of $(git rev-parse --short HEAD)}"
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
mkdir -p out-fem-dem/simple_shear/packing $OUT $RES
if [ -z "${SKIP_PACKING:-}" ] || [ ! -f out-fem-dem/simple_shear/packing.state ]; then
  /usr/bin/time -f "%e" -o out-fem-dem/simple_shear/packing/time \
    $FD prm/fem_dem_simple_shear_packing.prm --output-dir out-fem-dem/simple_shear/packing > out-fem-dem/simple_shear/packing/log
fi
if [ -z "${NO_RUN:-}" ]; then
  /usr/bin/time -f "%e" -o $OUT/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $OUT "$@" > $OUT/log
fi
# VARIANTS=1: the imperfect cell in one element only (row 9, column 3), at the prm's loading rate, and at
# half of it to 6 % and a third of it to 4 % (the same 3600 steps, the velocity ramp over 1 s instead of 0.5 s)
S="Scene/Fem dem simple shear"
V1=out-fem-dem/simple_shear/run${TAG}_one_element; V2=out-fem-dem/simple_shear/run${TAG}_one_element_slow
V3=out-fem-dem/simple_shear/run${TAG}_one_element_third
V4=out-fem-dem/simple_shear/run${TAG}_one_element_nonlocal
if [ -n "${VARIANTS:-}" ]; then
  mkdir -p $V1 $V2 $V3
  /usr/bin/time -f "%e" -o $V1/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V1 \
    --set "$S/Imperfect column=3" "$@" > $V1/log
  /usr/bin/time -f "%e" -o $V2/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V2 \
    --set "$S/Imperfect column=3" --set "$S/Final shear strain=0.06" --set "$S/Ramp time=1.0" "$@" > $V2/log
  /usr/bin/time -f "%e" -o $V3/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V3 \
    --set "$S/Imperfect column=3" --set "$S/Final shear strain=0.04" --set "$S/Ramp time=1.0" "$@" > $V3/log
fi
if [ -n "${NONLOCAL:-}" ]; then
  N="Material model/Nonlocal strain increment"
  mkdir -p $V4
  /usr/bin/time -f "%e" -o $V4/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V4 \
    --set "$S/Imperfect column=3" --set "Material model/Model name=nonlocal strain increment" \
    --set "$N/Base model=rve-driven" --set "$N/Nonlocal radius=12e-3" --set "$N/Gaussian length=6e-3" "$@" > $V4/log
fi
if [ -z "${NO_PLOT:-}" ]; then
  /usr/bin/python3 scripts/fem_dem_simple_shear_plot.py $OUT $RES - fem_dem_simple_shear$TAG
  cp $OUT/summary.json $RES/fem_dem_simple_shear${TAG}_summary.json
  for v in $V1:one_element $V2:one_element_slow $V3:one_element_third $V4:one_element_nonlocal; do
    if [ -f ${v%%:*}/summary.json ]; then
      /usr/bin/python3 scripts/fem_dem_simple_shear_plot.py ${v%%:*} $RES - fem_dem_simple_shear${TAG}_${v##*:}
      cp ${v%%:*}/summary.json $RES/fem_dem_simple_shear${TAG}_${v##*:}_summary.json
    fi
  done
fi
