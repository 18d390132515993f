#!/bin/bash
# Re-measures the DEM throughput (results/dem_throughput.md, "Re-measurement") with the existing
# benchmark: REPEATS runs of build/source/dem/dem_throughput STEPS 1,2 at 1000 and 4096 grains
# (alternating the order of the two sizes between runs), each run's load average before and after,
# collected into results/dem_throughput_repeat.csv. Run from the repository root after building.
set -euo pipefail
B=${BUILD:-build}
EXE=$(realpath ${EXE:-$B/source/dem/dem_throughput})
export OMP_WAIT_POLICY=passive
mkdir -p out-dem/throughput_repeat
csv=results/dem_throughput_repeat.csv
echo "run,grains,threads,particle_steps_per_s,particle_steps_per_cpu_s,coordination,increment_steps,increment_seconds,load_before,load_after" > $csv
for r in $(seq 1 ${REPEATS:-3}); do
  if [ $((r % 2)) -eq 1 ]; then sizes="1000 4096"; else sizes="4096 1000"; fi
  l0=$(cut -d' ' -f1 /proc/loadavg)
  (cd out-dem/throughput_repeat && $EXE ${STEPS:-4000} 1,2 $sizes) > out-dem/throughput_repeat/run$r.csv
  l1=$(cut -d' ' -f1 /proc/loadavg)
  tail -n +2 out-dem/throughput_repeat/run$r.csv | sed "s/^/$r,/; s/\$/,$l0,$l1/" >> $csv
done
