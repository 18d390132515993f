#!/usr/bin/env bash
# Identifiability study (issue #10): synthetic Case 12b EDD with 2 % noise, perturbed start,
# multi-step bounded LM (Ceres), standard errors and correlations. Writes results/dafalias_manzari.csv
# and plots.
# Usage: scripts/dm_identifiability.sh [BUILD_DIR | path/to/dm_identifiability] [--quick]
# (--quick: 3 training tests + 1 verification, M and h0 only.) The full run: 8 training + 3
# verification tests of 40 strain steps (a data point every 2nd), STOL 1e-6 (dm_identifiability
# --check-fd: J columns within ~5e-4 of STOL 1e-7), the critical-state line optimized in the
# variables e_c(100 kPa), e_c(300 kPa) (xi held until the joint step), a start reflected off the
# bounds, at most 100 LM iterations per step, ending on Ceres's relative cost change / step
# tolerance 1e-6 or the gradient tolerance C2 = 1e-8 of eq. 3.24; progress in
# results/dafalias_manzari_identifiability/progress.log.
set -euo pipefail
B=${1:-build}
if [ -x "$B" ] && [ ! -d "$B" ]; then BIN=$B; else BIN=$B/source/dafalias_manzari/dm_identifiability; fi
O=results/dafalias_manzari_identifiability
rm -rf $O
$BIN $O ${2:-} --stol 1e-6 --max-iterations 100 --steps 40 --every 2 --function-tolerance 1e-6 --parameter-tolerance 1e-6
cp $O/dafalias_manzari.csv results/dafalias_manzari.csv
# Would a cyclic undrained simple-shear test (10 cycles of +-7.4 kPa at p'0 = 80 kPa) make z_max and
# c_z identifiable? Standard errors with and without it, at the calibrated point and at the truth
# (where the residuals are the noise alone).
$BIN $O/cyclic --cyclic-se $O/dafalias_manzari.csv --cyclic-cycles 10 --stol 1e-6 --steps 40 --every 2
$BIN $O/cyclic_truth --cyclic-se truth --cyclic-cycles 10 --stol 1e-6 --steps 40 --every 2
/usr/bin/python3 scripts/dm_plots.py fits $O
