#!/bin/bash
# Reproduces results/fem_dem_simple_shear.{csv,png,md numbers} (FEM x DEM example c, the simple-shear shear
# band, seed §2.3.4): packs the 300-grain cell (prm/fem_dem_simple_shear_packing.prm), runs
# prm/fem_dem_simple_shear.prm on one rank (niced), then plots and writes the band / cost numbers
# (scripts/fem_dem_simple_shear_plot.py). Run from the repository root after building
# (cmake --build build --target fracas-femdem). SKIP_PACKING=1 reuses out-fem-dem/simple_shear/packing.state;
# NO_RUN=1 only re-plots; VARIANTS=1 also runs the one-element imperfection at two loading rates (below).
# Extra arguments go to the driver (e.g. --set "Scene/Fem dem simple shear/Loading time=0.2").
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-femdem
OUT=${OUT:-out-fem-dem/simple_shear/run}
RES=${RES:-results}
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
V1=out-fem-dem/simple_shear/run_one_element; V2=out-fem-dem/simple_shear/run_one_element_slow
V3=out-fem-dem/simple_shear/run_one_element_third
if [ -n "${VARIANTS:-}" ]; then
  mkdir -p $V1 $V2 $V3
  /usr/bin/time -f "%e" -o $V1/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V1 \
    --set "$S/Imperfect column=3" "$@" > $V1/log
  /usr/bin/time -f "%e" -o $V2/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V2 \
    --set "$S/Imperfect column=3" --set "$S/Final shear strain=0.06" --set "$S/Ramp time=1.0" "$@" > $V2/log
  /usr/bin/time -f "%e" -o $V3/time nice -n 10 $FD prm/fem_dem_simple_shear.prm --output-dir $V3 \
    --set "$S/Imperfect column=3" --set "$S/Final shear strain=0.04" --set "$S/Ramp time=1.0" "$@" > $V3/log
fi
if [ -z "${NO_PLOT:-}" ]; then
  /usr/bin/python3 scripts/fem_dem_simple_shear_plot.py $OUT $RES
  cp $OUT/summary.json $RES/fem_dem_simple_shear_summary.json
  for v in $V1:one_element $V2:one_element_slow $V3:one_element_third; do
    if [ -f ${v%%:*}/summary.json ]; then
      /usr/bin/python3 scripts/fem_dem_simple_shear_plot.py ${v%%:*} $RES - fem_dem_simple_shear_${v##*:}
      cp ${v%%:*}/summary.json $RES/fem_dem_simple_shear_${v##*:}_summary.json
    fi
  done
fi
