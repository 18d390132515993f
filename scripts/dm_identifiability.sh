#!/usr/bin/env bash
# Identifiability study (issue #10): synthetic Case 12b EDD with 2 % noise, perturbed start,
# multi-step bounded LM (Ceres), standard errors and correlations. Writes results/dafalias_manzari.csv
# and plots.
# Usage: scripts/dm_identifiability.sh [BUILD_DIR] [--quick]
# (--quick: 3 training tests + 1 verification, M and h0 only.) The full run: 8 training + 3
# verification tests of 40 strain steps (a data point every 2nd), STOL 1e-6 (dm_identifiability
# --check-fd: J columns within ~5e-4 of STOL 1e-7 at a tenth of the cost of the true triaxial
# test), at most 12 LM iterations per step; progress in results/dafalias_manzari_identifiability/progress.log.
set -euo pipefail
B=${1:-build}
O=results/dafalias_manzari_identifiability
rm -rf $O
$B/source/dafalias_manzari/dm_identifiability $O ${2:-} --stol 1e-6 --max-iterations 12 --steps 40 --every 2
cp $O/dafalias_manzari.csv results/dafalias_manzari.csv
/usr/bin/python3 scripts/dm_plots.py fits $O
