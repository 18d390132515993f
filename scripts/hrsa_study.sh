#!/usr/bin/env bash
# Reproduces results/hrsa*.csv and results/hrsa_*.png (issue #9).
#   scripts/hrsa_study.sh [BUILD_DIR]      (after building target hrsa_study)
set -euo pipefail
B=${1:-build}
OUT=$B/hrsa_study_out
rm -rf "$OUT"
mkdir -p "$OUT" results
"$B/source/hrsa/hrsa_study" "$OUT" all | tee "$OUT/log.txt"
cp "$OUT/hrsa.csv" "$OUT/hrsa_speed.csv" "$OUT/hrsa_scaling.csv" "$OUT/hrsa_sieve.csv" "$OUT/log.txt" results/
mv results/log.txt results/hrsa_log.txt
/usr/bin/python3 scripts/hrsa_plot.py "$OUT" results
