#!/usr/bin/env bash
# Dafalias-Manzari laboratory tests, integrator convergence table and plots (issue #10).
# Usage: scripts/dm_lab_tests.sh [BUILD_DIR]   (from the repository root, after building)
set -euo pipefail
B=${1:-build}
R=results/dafalias_manzari_lab
mkdir -p $R
for p in dm_undrained_loose_dense dm_drained_loose_dense dm_cyclic_simple_shear dm_other_paths; do
  rm -rf $R/$p
  $B/source/dafalias_manzari/dm_run prm/$p.prm $R/$p
done
$B/source/dafalias_manzari/dm_convergence results/dafalias_manzari_convergence.csv
/usr/bin/python3 scripts/dm_plots.py lab $R
