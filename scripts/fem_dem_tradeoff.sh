#!/bin/bash
# Reproduces results/fem_dem_tradeoff.{csv,md,png}: grain count x I_uf threshold of the DEM RVE.
# Runs the 9 cases of prm/fem_dem_tradeoff.prm two at a time. SKIP_PACKING=1 reuses existing packings
# (out-fem-dem/tradeoff/packingN.state).
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
O=out-fem-dem/tradeoff
mkdir -p $O results
LAB=$B/source/dem/fracas-dem-lab
for n in 200 400 800; do  # the packings (the same for every I_uf), with the dem laboratory
  mkdir -p $O/packing$n
  sed -e "s/Number of grains = 400/Number of grains = $n/" -e "s|out-fem-dem/packing.state|$O/packing$n.state|" \
    prm/fem_dem_packing.prm > $O/packing$n/run.prm
  if [ -z "${SKIP_PACKING:-}" ] || [ ! -f $O/packing$n.state ]; then
    $LAB $O/packing$n/run.prm $O/packing$n > $O/packing$n/log &
  fi
done
wait
for n in 200 400 800; do
  for iuf in 0.05 0.01 0.002; do
    d=$O/n${n}_iuf${iuf}
    mkdir -p $d
    sed -e "s/@N@/$n/" -e "s/@IUF@/$iuf/" -e "s|@PACKING@|$O/packing$n.state|" prm/fem_dem_tradeoff.prm > $d/run.prm
    $FD $d/run.prm $d > $d/log &
    while [ "$(jobs -r | wc -l)" -ge 2 ]; do sleep 1; done
  done
done
wait
/usr/bin/python3 scripts/fem_dem_tradeoff_plot.py $O results
