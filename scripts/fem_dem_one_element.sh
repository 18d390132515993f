#!/bin/bash
# Reproduces results/fem_dem.md (example a): packs the 400-grain cell, runs the pure-DEM biaxial and
# simple-shear tests (fracas-dem-lab) and the same tests on one FEM x DEM element (fracas-fem-dem),
# then writes results/fem_dem_one_element.csv and the plots. The biaxial pair takes increments of 1e-5
# with the element's lateral face flat (results/fem_dem.md); scripts/fem_dem_one_element_paths.sh is the
# study that led there. Run from the repository root after
# building (cmake --build build). SKIP_PACKING=1 reuses out-fem-dem/packing.state.
set -euo pipefail
B=${BUILD:-build}
LAB=$B/source/dem/fracas-dem-lab
FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
O=out-fem-dem
mkdir -p $O/packing $O/lab_biaxial $O/lab_simple_shear $O/fe_biaxial $O/fe_simple_shear results
if [ -z "${SKIP_PACKING:-}" ]; then
  $LAB prm/fem_dem_packing.prm $O/packing > $O/packing/log
fi
# one run after the other (the machine is shared): wall times are comparable within a pair only
for t in biaxial simple_shear; do
  /usr/bin/time -f "%e" -o $O/lab_$t/time $LAB prm/fem_dem_lab_$t.prm $O/lab_$t > $O/lab_$t/log
  /usr/bin/time -f "%e" -o $O/fe_$t/time $FD prm/fem_dem_one_element_$t.prm $O/fe_$t > $O/fe_$t/log
done
# the pure-DEM biaxial once more with increments of 2e-5: how far the pure-DEM test differs from itself
# (the noise floor of the comparison, above all after the peak)
mkdir -p $O/lab_biaxial_2e-5
{ cat prm/fem_dem_lab_biaxial.prm; printf 'subsection Scene\n subsection Dem laboratory\n  set Strain increment = 2e-5\n end\nend\n'; } \
  > $O/lab_biaxial_2e-5/run.prm
/usr/bin/time -f "%e" -o $O/lab_biaxial_2e-5/time $LAB $O/lab_biaxial_2e-5/run.prm $O/lab_biaxial_2e-5 > $O/lab_biaxial_2e-5/log
/usr/bin/python3 scripts/fem_dem_plot.py $O results
