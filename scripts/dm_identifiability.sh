#!/usr/bin/env bash
# Identifiability study (issue #10): synthetic Case 12b EDD with 2 % noise, perturbed start,
# multi-step bounded LM (Ceres), standard errors. Writes results/dafalias_manzari.csv and plots.
# Usage: scripts/dm_identifiability.sh [BUILD_DIR] [--quick]
# (--quick: 3 training tests + 1 verification, M and h0 only; the full 12-constant run takes
#  about 6 CPU-minutes per 100 objective evaluations on this machine)
set -euo pipefail
B=${1:-build}
O=results/dafalias_manzari_identifiability
rm -rf $O
$B/source/dafalias_manzari/dm_identifiability $O ${2:-}
cp $O/dafalias_manzari.csv results/dafalias_manzari.csv
/usr/bin/python3 scripts/dm_plots.py fits $O
