#!/bin/bash
# Reproduces results/adaptive_fidelity.{csv,md,png}: the footing case of prm/fem_dem_adaptive_footing.prm
# in three modes (all DEM, adaptive dem elastic -> DEM, all elastic), one after the other on one core.
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
O=out-fem-dem/adaptive
mkdir -p $O results
for mode in all_dem adaptive all_elastic; do
  case $mode in
    all_dem) init=2; crit=none ;;
    adaptive) init=1; crit="strain invariant" ;;
    all_elastic) init=1; crit=none ;;
  esac
  mkdir -p $O/$mode
  sed -e "s/@INITIAL@/$init/" -e "s/@CRITERION@/$crit/" prm/fem_dem_adaptive_footing.prm > $O/$mode/run.prm
  $FD $O/$mode/run.prm $O/$mode > $O/$mode/log
done
/usr/bin/python3 scripts/fem_dem_adaptive_plot.py $O results
