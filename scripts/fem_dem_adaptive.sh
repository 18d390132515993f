#!/bin/bash
# Reproduces results/adaptive_fidelity.{csv,md,png}: the footing of prm/fem_dem_adaptive_footing.prm in
# two sizes (CASES, default "small large"):
#   small: the prm as it is, a 40 x 20 mm layer on 8 x 4 x 1 elements, settlement 0.5 % of the height;
#   large: an 80 x 40 mm layer on 16 x 8 x 1 elements (the same 5 mm elements), the same 10 mm footing
#          (width 0.125), settlement 0.25 % of the height (0.1 mm, as in small): DEM is needed only
#          near the footing;
# each in the modes all DEM, all elastic, and adaptive (dem elastic -> DEM by the strain-invariant
# criterion) for each switching threshold of THRESHOLDS, with the elastic phase's stiffness probed at
# 2e-5 (the tangent) and, for the secant variant, at the threshold strain itself; one run after the
# other on one core, then scripts/fem_dem_adaptive_plot.py.
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
CASES=${CASES:-small large}
THRESHOLDS=${THRESHOLDS:-2e-4 5e-4 1e-3}
mkdir -p results
for c in $CASES; do
  O=out-fem-dem/adaptive/$c
  mkdir -p $O
  case $c in
    small) GEOM='    set Cells = 8, 4, 1\n' ;;
    large) GEOM='    set Lengths = 0.08, 0.04, 0.01\n    set Cells = 16, 8, 1\n    set Footing width = 0.125\n    set Strain increment = 2.5e-4\n    set Final strain = 2.5e-3\n' ;;
    *) echo "unknown case $c"; exit 1 ;;
  esac
  # $1 name, $2 initial slot, $3 criterion, $4 threshold, $5 probe strain of the elastic slot
  run() {
    mkdir -p $O/$1
    {
      sed -e "s/@INITIAL@/$2/" -e "s/@CRITERION@/$3/" prm/fem_dem_adaptive_footing.prm
      printf "subsection Scene\n  subsection Fem dem\n${GEOM}    set Adaptive threshold = %s\n  end\nend\n" "$4"
      printf 'subsection Material model\n  subsection Rve-driven\n    subsection RVE 1\n      subsection Dem elastic\n'
      printf '        set Probe strain = %s\n      end\n    end\n  end\nend\n' "$5"
    } > $O/$1/run.prm
    $FD $O/$1/run.prm $O/$1 > $O/$1/log
  }
  rm -f $O/modes
  run all_dem 2 none 1e300 2e-5; echo "all_dem all_dem 0 2e-5" >> $O/modes
  run all_elastic 1 none 1e300 2e-5; echo "all_elastic all_elastic 0 2e-5" >> $O/modes
  for t in $THRESHOLDS; do
    run adaptive_$t 1 "strain invariant" $t 2e-5; echo "adaptive_$t adaptive $t 2e-5" >> $O/modes
    run adaptive_secant_$t 1 "strain invariant" $t $t; echo "adaptive_secant_$t adaptive_secant $t $t" >> $O/modes
  done
done
/usr/bin/python3 scripts/fem_dem_adaptive_plot.py results out-fem-dem/adaptive/small out-fem-dem/adaptive/large
