#!/usr/bin/env bash
# Calibration of Dafalias-Manzari constants on the DEM virtual tests of the EDD
# (results/dafalias_manzari_edd/, written by scripts/dm_dem_edd.sh) and forward prediction of its
# verification tests (issue #10, seed §3.4). Outputs in results/dafalias_manzari_dem_calibration/:
#   all_a, all_b: training = dense and loose at 100 and 400 kPa, verification = both at 200 kPa;
#                 free G0, M, e0_c, lambda_c (step 1), h0, n_b, A0, n_d (step 2), all eight
#                 (step 3); two hand-made starts (a, b) from the DEM curves.
# Held in all: xi = 0.7 (DM2004's Toyoura value), c, m, nu, c_h, z_max, c_z at Case 12b (see
# results/dafalias_manzari.md for why). Initial trust region 1 so that the first LM steps stay near
# the start. Then the mixed EDD (synthetic Case 12b + DEM, scripts/dm_edd_mixed.py) is evaluated at
# the Case 12b constants (per-test f only: the z_max column is zero under monotonic loading).
# Usage: scripts/dm_dem_calibrate.sh [BUILD_DIR]
set -euo pipefail
B=${1:-build}
CAL=$B/source/dafalias_manzari/dm_calibrate_edd
O=results/dafalias_manzari_dem_calibration
rm -rf $O
BOUNDS="--bound G0=20:1500 --bound M=0.3:1.8 --bound e0_c=0.5:1.2 --bound lambda_c=0.0005:0.5 --bound h0=0.1:30 --bound A0=0.1:5"
COMMON="--stol 1e-6 --max-iterations 100 --radius 1 $BOUNDS"
START_A="--start G0=150 --start M=0.8 --start e0_c=0.61 --start lambda_c=0.005 --start xi=0.7 --start h0=3 --start A0=1.5 --start n_b=1.5 --start n_d=1.5"
START_B="--start G0=150 --start M=0.8 --start e0_c=0.60 --start lambda_c=0.005 --start xi=0.7 --start h0=2 --start A0=3 --start n_b=2 --start n_d=3"
STEPS="--step G0,M,e0_c,lambda_c --step h0,n_b,A0,n_d --step G0,M,e0_c,lambda_c,h0,n_b,A0,n_d"
$CAL results/dafalias_manzari_edd $O/all_a $COMMON $START_A $STEPS
$CAL results/dafalias_manzari_edd $O/all_b $COMMON $START_B $STEPS
# csl_b: start b with the CSL as e_c(100 kPa) and the drop to 400 kPa (calibration.h
# CriticalStateLineMap), steps {M, CSL} -> {G0, h0, n_b, A0, n_d} -> all eight, ending on Ceres's
# relative tolerances 1e-6.
$CAL results/dafalias_manzari_edd $O/csl_b $COMMON --tolerance 1e-6 --csl 100,400 $START_B \
  --step M,e0_c,lambda_c --step G0,h0,n_b,A0,n_d --step G0,M,e0_c,lambda_c,h0,n_b,A0,n_d
/usr/bin/python3 scripts/dm_edd_mixed.py
$CAL results/dafalias_manzari_edd_mixed $O/mixed_case12b --stol 1e-6 --step z_max --max-iterations 1
/usr/bin/python3 scripts/dm_plots.py fits $O/all_b results/dafalias_manzari_dem_fits.png "DEM, 1000 grains"
/usr/bin/python3 scripts/dm_plots.py fits $O/csl_b results/dafalias_manzari_dem_fits_csl.png "DEM, 1000 grains"
/usr/bin/python3 scripts/dm_plots.py edd results/dafalias_manzari_edd
