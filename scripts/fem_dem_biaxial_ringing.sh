#!/bin/bash
# Example (d), local, at a ninth of the prm's rate to 10 % (session 20): why the specimen carries 15-33 % less than its
# own cell. The same cell at every point, on meshes that take the coarse dynamics apart (1x1: no free dof but the four
# side nodes' x; 8x1: a row, every y prescribed, the x chain free; 1x21: a column; 8x21: the coarse mesh), with the
# bottom smooth (Rough bottom fraction = 0, so the homogeneous field meets every condition) or the prm's rough half,
# undamped (the prm) or with a mass damping (Mass damping c, Damping reference rest or affine). Writes
# RES/fem_dem_biaxial_ringing.{md,csv,png} (RES=results): window means of q against the pure-DEM cell at the same
# increment (DEM_REF), and the lateral-stress scatter of the points (std over the points of sigma_xx / p0, mean over
# the element snapshots from 1 to 3.5 %): in equilibrium every point of a row carries sigma_xx = p0, so the scatter
# is the coarse mesh's ringing.
#   bash scripts/fem_dem_biaxial_ringing.sh          # JOBS=2; runs missing from their directory are run first
#   ANALYSE_ONLY=1 bash scripts/fem_dem_biaxial_ringing.sh
# Each entry: label|directory|mesh|c|reference|bottom (rough or smooth). Directories under out-fem-dem/biaxial_small
# and out-fem-dem/biaxial_long_slow9 are those of scripts/fem_dem_biaxial_small_meshes.sh and _long.sh (same runs).
# About 10 min for the 1- and 8-element runs together, 25-30 min for an 8x21 run (one core each).
set -euo pipefail
source scripts/fem_dem_biaxial_lib.sh
D=out-fem-dem/biaxial_damping
S="Scene/Fem dem biaxial"
RUNS=${RUNS:-"1x1|out-fem-dem/biaxial_small/1x1_local|1x1|0|rest|rough
1x1 affine 100|$D/1x1_affine100_local|1x1|100|affine|rough
8x1 smooth|out-fem-dem/biaxial_small/8x1_smooth_local|8x1|0|rest|smooth
8x1 smooth affine 30|$D/8x1_smooth_affine30_local|8x1|30|affine|smooth
8x1 smooth affine 100|$D/8x1_smooth_affine100_local|8x1|100|affine|smooth
8x1 smooth rest 100|$D/8x1_smooth_c100_local|8x1|100|rest|smooth
8x1 smooth rest 300|$D/8x1_smooth_c300_local|8x1|300|rest|smooth
1x21 smooth|out-fem-dem/biaxial_small/1x21_smooth_local|1x21|0|rest|smooth
8x21 smooth|out-fem-dem/biaxial_small/8x21_smooth_local|8x21|0|rest|smooth
8x21 rough (coarse)|out-fem-dem/biaxial_long_slow9/coarse_local|coarse|0|rest|rough
8x21 rough affine 100|out-fem-dem/biaxial_long_slow9_affine100/coarse_local|coarse|100|affine|rough"}
DEM_REF=${DEM_REF:-out-dem/cell_size_d_increment/n200_s3}
RES=${RES:-results}
JOBS=${JOBS:-2}
if [ -z "${ANALYSE_ONLY:-}" ]; then
  while IFS='|' read -r label dir mesh c ref bottom; do
    [ -z "$label" ] && continue
    args=(--set "$S/Mass damping=$c" --set "$S/Damping reference=$ref")
    [ "$bottom" = smooth ] && args+=(--set "$S/Rough bottom fraction=0")
    # the study meshes keep their own time step; the others take the coarse mesh's (the same increment per step)
    [ "$mesh" = coarse ] || args+=(--set "$S/Time step=0.661e-3")
    biaxial_spawn "$label" "$dir" "$mesh" local 0.10 9 "${args[@]}"
  done <<< "$RUNS"
  wait
fi
RUNS="$RUNS" DEM_REF="$DEM_REF" RES="$RES" /usr/bin/python3 scripts/fem_dem_biaxial_ringing.py
