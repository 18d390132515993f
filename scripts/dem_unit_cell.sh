#!/bin/bash
# Reproduces results/dem_unit_cell.md: packs the Ch. 2 unit cell (4096 grains) at 416 kPa, measures
# the small-strain moduli, runs plane-strain biaxial compression and constant-volume simple shear
# to 20 %, and plots. Run from the repository root after building (cmake --build build).
#   scripts/dem_unit_cell.sh            # everything
#   SKIP_COMPACTION=1 scripts/dem_unit_cell.sh   # reuse out-dem/compaction/cell.state
set -euo pipefail
B=${BUILD:-build}
LAB=$B/source/dem/fracas-dem-lab
export OMP_WAIT_POLICY=passive
mkdir -p results out-dem/compaction out-dem/moduli out-dem/biaxial out-dem/simple_shear
if [ -z "${SKIP_COMPACTION:-}" ]; then
  $LAB prm/dem_unit_cell_compaction.prm out-dem/compaction > out-dem/compaction/log
fi
$LAB prm/dem_unit_cell_moduli.prm out-dem/moduli > out-dem/moduli/log
$LAB prm/dem_unit_cell_biaxial.prm out-dem/biaxial > out-dem/biaxial/log &
$LAB prm/dem_unit_cell_simple_shear.prm out-dem/simple_shear > out-dem/simple_shear/log &
wait
/usr/bin/python3 scripts/dem_unit_cell_plot.py out-dem results
