#!/bin/bash
# Reproduces results/adaptive_fidelity.{csv,md,png}: the footing of prm/fem_dem_adaptive_footing.prm in
# three sizes, four cases (CASES, default "small large wide wide_tight"), all with 5 mm elements and a 10 mm
# footing:
#   small: the prm as it is, a 40 x 20 mm layer on 8 x 4 x 1 elements, settlement 0.5 % of the height;
#   large: an 80 x 40 mm layer on 16 x 8 x 1 elements, the same 10 mm footing (width 0.125),
#          settlement 0.25 % of the height (0.1 mm, as in small): DEM is needed only near the footing;
#   wide:  a 320 x 160 mm layer on 64 x 32 x 1 elements (2048 points), the same footing (width
#          0.03125) and the same 0.1 mm settlement (0.0625 % of the height); equilibrium to 1 % of
#          p x face area (small and large: 2 %), at most 40 iterations, 3 levels of cutbacks;
#   wide_tight: the same with equilibrium to 0.5 %, at most 60 iterations (a tighter all-DEM
#          reference for the wide case);
# each in the modes all DEM, all elastic, and adaptive (dem elastic -> DEM by the strain-invariant
# criterion) for each switching threshold of THRESHOLDS (per case: THRESHOLDS_small, ...; default
# 2e-4 5e-4 1e-3, on the wide cases 1e-4 2e-4 5e-4), with the
# elastic phase's stiffness probed at 2e-5 (the tangent) and, for the secant variant, at the
# threshold strain itself. RESIDUAL / ITERATIONS / CUTBACKS (per case: RESIDUAL_wide, ...) override
# the prm's equilibrium tolerance, iteration cap and Maximum cutbacks (suffixes of the output
# folder: CASE_tol..._it..._cb...). JOBS runs that many at once (each
# on one thread); SKIP_EXISTING=1 keeps runs that have a summary.json. Then
# scripts/fem_dem_adaptive_plot.py over the cases.
set -euo pipefail
B=${BUILD:-build}
export FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
CASES=${CASES:-small large wide wide_tight}
JOBS=${JOBS:-1}
export SKIP_EXISTING=${SKIP_EXISTING:-0}
mkdir -p results
dirs=()
WIDE='    set Lengths = 0.32, 0.16, 0.01\n    set Cells = 64, 32, 1\n    set Footing width = 0.03125\n    set Strain increment = 6.25e-5\n    set Final strain = 6.25e-4\n'
for c in $CASES; do
  case $c in
    small) GEOM='    set Cells = 8, 4, 1\n' ;;
    large) GEOM='    set Lengths = 0.08, 0.04, 0.01\n    set Cells = 16, 8, 1\n    set Footing width = 0.125\n    set Strain increment = 2.5e-4\n    set Final strain = 2.5e-3\n' ;;
    wide)  GEOM="$WIDE    set Residual tolerance = 1e-2\n    set Maximum iterations = 40\n    set Maximum cutbacks = 3\n" ;;
    wide_tight) GEOM="$WIDE    set Residual tolerance = 5e-3\n    set Maximum iterations = 60\n    set Maximum cutbacks = 3\n" ;;
    *) echo "unknown case $c"; exit 1 ;;
  esac
  O=out-fem-dem/adaptive/$c
  rv=RESIDUAL_$c; res=${!rv:-${RESIDUAL:-}}
  iv=ITERATIONS_$c; its=${!iv:-${ITERATIONS:-}}
  cv=CUTBACKS_$c; cbs=${!cv:-${CUTBACKS:-}}
  if [ -n "$res" ]; then
    O=${O}_tol$res
    GEOM="$GEOM    set Residual tolerance = $res\n"
  fi
  if [ -n "$its" ]; then
    O=${O}_it$its
    GEOM="$GEOM    set Maximum iterations = $its\n"
  fi
  if [ -n "$cbs" ]; then
    O=${O}_cb$cbs
    GEOM="$GEOM    set Maximum cutbacks = $cbs\n"
  fi
  mkdir -p $O
  dirs+=($O)
  tv=THRESHOLDS_$c
  dth="2e-4 5e-4 1e-3"; [[ $c == wide* ]] && dth="1e-4 2e-4 5e-4"
  ths=${!tv:-${THRESHOLDS:-$dth}}
  # one line per run: name, initial slot, criterion, threshold, probe strain of the elastic slot
  {
    echo "all_dem 2 none 1e300 2e-5"
    echo "all_elastic 1 none 1e300 2e-5"
    for t in $ths; do
      echo "adaptive_$t 1 strain_invariant $t 2e-5"
      echo "adaptive_secant_$t 1 strain_invariant $t $t"
    done
  } > $O/jobs
  awk '{m=$1; sub(/_[0-9.e+-]+$/,"",m); if ($1=="all_dem"||$1=="all_elastic") m=$1; print $1, m, ($4=="1e300"?0:$4), $5}' $O/jobs > $O/modes
  printf "%s" "$GEOM" > $O/geom
done
run() {  # $1 output folder, then the job line
  local O=$1 name=$2 initial=$3 crit=${4//_/ } thr=$5 probe=$6
  if [ "$SKIP_EXISTING" = 1 ] && [ -f $O/$name/summary.json ]; then return; fi
  mkdir -p $O/$name
  {
    sed -e "s/@INITIAL@/$initial/" -e "s/@CRITERION@/$crit/" prm/fem_dem_adaptive_footing.prm
    printf "subsection Scene\n  subsection Fem dem\n$(cat $O/geom)\n    set Adaptive threshold = %s\n  end\nend\n" "$thr"
    printf 'subsection Material model\n  subsection Rve-driven\n    subsection RVE 1\n      subsection Dem elastic\n'
    printf '        set Probe strain = %s\n      end\n    end\n  end\nend\n' "$probe"
  } > $O/$name/run.prm
  $FD $O/$name/run.prm $O/$name > $O/$name/log
}
export -f run
for O in "${dirs[@]}"; do sed "s|^|$O |" $O/jobs; done | xargs -P $JOBS -L 1 bash -c 'run "$@"' _
/usr/bin/python3 scripts/fem_dem_adaptive_plot.py results "${dirs[@]}"
