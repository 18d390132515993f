#!/bin/bash
# Reproduces results/fem_dem_rod.{csv,png,md} (FEM x DEM example b, the granular rod, seed §2.3.3):
# packs the 300-grain cell (prm/fem_dem_rod_packing.prm), runs prm/fem_dem_rod.prm on one rank
# (NP=2 for two MPI ranks), then plots. Run from the repository root after building
# (cmake --build build --target fracas-femdem). SKIP_PACKING=1 reuses out-fem-dem/rod/packing.state.
# Extra arguments go to the driver (e.g. --set "Scene/Fem dem rod/End time=1e-4"). The results:
#   scripts/fem_dem_rod.sh                                   (one rank: out-fem-dem/rod/run)
#   NP=2 OUT=out-fem-dem/rod/run_np2 NO_PLOT=1 SKIP_PACKING=1 scripts/fem_dem_rod.sh
#   /usr/bin/python3 scripts/fem_dem_rod_plot.py out-fem-dem/rod/run results out-fem-dem/rod/run_np2
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-femdem
NP=${NP:-1}
OUT=${OUT:-out-fem-dem/rod/run}
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
mkdir -p out-fem-dem/rod/packing $OUT results
if [ -z "${SKIP_PACKING:-}" ] || [ ! -f out-fem-dem/rod/packing.state ]; then
  $FD prm/fem_dem_rod_packing.prm --output-dir out-fem-dem/rod/packing > out-fem-dem/rod/packing/log
fi
if [ "$NP" = 1 ]; then
  /usr/bin/time -f "%e" -o $OUT/time $FD prm/fem_dem_rod.prm --output-dir $OUT "$@" > $OUT/log
else
  /usr/bin/time -f "%e" -o $OUT/time mpirun --allow-run-as-root --oversubscribe -np $NP $FD prm/fem_dem_rod.prm --output-dir $OUT "$@" > $OUT/log
fi
if [ -z "${NO_PLOT:-}" ]; then
  /usr/bin/python3 scripts/fem_dem_rod_plot.py $OUT results ${COMPARE:+$COMPARE}
fi
