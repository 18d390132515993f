#!/bin/bash
# DEM virtual tests into the Dafalias-Manzari extended digital database (issue #10, seed §3.3-3.4).
# Packs periodic 1000-grain cells (prm/dm_dem_compaction.prm) at three confining pressures and two
# densities (compaction friction 0 = dense, 0.5 = loose), runs drained triaxial compression at
# constant sigma3 to 10 % axial strain on each (prm/dm_dem_triaxial.prm), converts every test with
# scripts/dm_dem_to_edd.py and appends it (source = dem) to results/dafalias_manzari_edd/.
# Training: dense and loose at 100 and 400 kPa; verification: dense and loose at 200 kPa.
# Run from the repository root after building fracas-dem-lab:
#   scripts/dm_dem_edd.sh [BUILD_DIR]        (outputs of the DEM runs in out-dem/dm_edd/)
#   ONLY="dense_100" scripts/dm_dem_edd.sh   (a subset)
set -euo pipefail
B=${1:-build}
LAB=$B/source/dem/fracas-dem-lab
O=out-dem/dm_edd
DB=results/dafalias_manzari_edd
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
mkdir -p $O $DB
LOG=$O/progress.log
# name friction pressure(Pa) set
TESTS="dense_100 0.0 100e3 training
dense_400 0.0 400e3 training
loose_100 0.5 100e3 training
loose_400 0.5 400e3 training
dense_200 0.0 200e3 verification
loose_200 0.5 200e3 verification"
echo "$TESTS" | while read -r name mu p set; do
  if [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $name "* ]]; then continue; fi
  d=$O/$name
  mkdir -p $d/compaction $d/triaxial
  sed -e "s|set Compaction friction = .*|set Compaction friction = $mu|" \
      -e "s|set Target pressure = .*|set Target pressure = $p|" \
      -e "s|set Save state = .*|set Save state = $d/cell.state|" prm/dm_dem_compaction.prm > $d/compaction.prm
  sed -e "s|set Initial state = .*|set Initial state = $d/cell.state|" \
      -e "s|set Target pressure = .*|set Target pressure = $p|" prm/dm_dem_triaxial.prm > $d/triaxial.prm
  echo "$(date -u +%H:%M:%S) $name: compaction (friction $mu, $p Pa)" >> $LOG
  /usr/bin/time -f "%U" -o $d/compaction/cpu $LAB $d/compaction.prm $d/compaction > $d/compaction/log
  echo "$(date -u +%H:%M:%S) $name: triaxial ($(cat $d/compaction/cpu) CPU-s compaction)" >> $LOG
  /usr/bin/time -f "%U" -o $d/triaxial/cpu $LAB $d/triaxial.prm $d/triaxial > $d/triaxial/log
  /usr/bin/python3 scripts/dm_dem_to_edd.py $d/triaxial/dem_triaxial.csv $DB dem_$name $set --every 2 >> $LOG
  echo "$(date -u +%H:%M:%S) $name: done ($(cat $d/triaxial/cpu) CPU-s triaxial)" >> $LOG
  cp $d/compaction/dem_compaction.csv $DB/dem_${name}_compaction.csv
done
cat $LOG
