#!/bin/bash
# Reproduces results/dem_throughput.csv: particle-steps per second of dense 416 kPa cells (μ = 0.5)
# for 1000, 2000 and 4096 grains on 1 and 2 threads, and the cost of one quasi-static simple-shear
# increment. Run from the repository root after building.
set -euo pipefail
B=${BUILD:-build}
export OMP_WAIT_POLICY=passive
mkdir -p out-dem/throughput results
(cd out-dem/throughput && ../../$B/source/dem/dem_throughput ${STEPS:-4000} 1,2 1000 2000 4096) > out-dem/throughput/raw.csv
cp out-dem/throughput/raw.csv results/dem_throughput.csv
uptime >> out-dem/throughput/raw.csv
