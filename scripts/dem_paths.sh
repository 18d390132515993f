#!/bin/bash
# Reproduces results/dem_paths.md: packs a 1000-grain cell at 416 kPa, then runs the triaxial and
# the cyclic constant-volume simple-shear paths of the `dem laboratory` scene, and plots.
# Run from the repository root after building fracas-dem-lab.
#   SKIP_COMPACTION=1 scripts/dem_paths.sh   # reuse out-dem/paths/compaction/cell.state
set -euo pipefail
B=${BUILD:-build}
LAB=$B/source/dem/fracas-dem-lab
export OMP_WAIT_POLICY=passive
mkdir -p results out-dem/paths/compaction out-dem/paths/triaxial out-dem/paths/cyclic
if [ -z "${SKIP_COMPACTION:-}" ]; then
  $LAB prm/dem_paths_compaction.prm out-dem/paths/compaction > out-dem/paths/compaction/log
fi
$LAB prm/dem_paths_triaxial.prm out-dem/paths/triaxial > out-dem/paths/triaxial/log &
$LAB prm/dem_paths_cyclic.prm out-dem/paths/cyclic > out-dem/paths/cyclic/log &
wait
/usr/bin/python3 scripts/dem_paths_plot.py out-dem/paths results
