#!/bin/bash
# Reproduces results/adaptive_fidelity.{csv,md,png}: the footing of prm/fem_dem_adaptive_footing.prm on
# a CELLS mesh (default 8,4,1) in the modes all DEM, all elastic, and adaptive (dem elastic -> DEM by
# the strain-invariant criterion) for each switching threshold of THRESHOLDS, with the elastic phase's
# stiffness probed at 2e-5 (the tangent) and, for the secant variant, at the threshold strain itself;
# one run after the other on one core, then scripts/fem_dem_adaptive_plot.py.
set -euo pipefail
B=${BUILD:-build}
FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
CELLS=${CELLS:-8, 4, 1}
THRESHOLDS=${THRESHOLDS:-2e-4 5e-4 1e-3}
O=out-fem-dem/adaptive
mkdir -p $O results
# $1 name, $2 initial slot, $3 criterion, $4 threshold, $5 probe strain of the elastic slot
run() {
  mkdir -p $O/$1
  {
    sed -e "s/@INITIAL@/$2/" -e "s/@CRITERION@/$3/" prm/fem_dem_adaptive_footing.prm
    printf 'subsection Scene\n  subsection Fem dem\n    set Cells = %s\n    set Adaptive threshold = %s\n  end\nend\n' "$CELLS" "$4"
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
/usr/bin/python3 scripts/fem_dem_adaptive_plot.py $O results "$CELLS"
