# Shared by the four-point bending session scripts (sourced; needs FRACAS and OUT):
#   study OUT_SUBDIR MESHES METHODS STEP_MM [--set "Section/Param=value" ...]
# runs scripts/four_point_bending.py with hinged plates into $OUT/OUT_SUBDIR.
M="Material model/Orthotropic damage/"
# The prm grows the damage surface by 'overflow weighted' since session 8; the runs of earlier
# sessions used eq. 4.30 and name it with this setting.
SEED="${M}Damage surface expansion=seed"
MV="${M}Damage surface expansion=minimal volume"
OW="${M}Damage surface expansion=overflow weighted"
study() {
  local out=$1 meshes=$2 methods=$3 step=$4; shift 4
  mkdir -p "$OUT/$out/results"
  /usr/bin/python3 scripts/four_point_bending.py --fracas "$FRACAS" --plates hinged --meshes "$meshes" \
    --methods "$methods" --step-mm "$step" --out "$OUT/$out" --results "$OUT/$out/results" "$@"
}
# The settings of sessions 12 and 15: the loading plates hang from a spreader with its pivot at
# b = 0.505 (an imperfection of the rig), opening + IMPL-EX error control, and the 1 % bump.
Q="Time integrator/Quasi-static newton/"
SP="--plates spreader --spreader-pivot 0.505"
OC=(--set "${Q}Control=opening" --set "${Q}Opening probes=opening_left, opening_right" --set "${Q}Opening end=1e-3"
    --set "${Q}Minimum step=1e-7")
I="Scene/Four point bending/Imperfection depth fraction=0.01"
# For the benchmarks: session 15's nonlocal beam (spreader, opening + error control 0.02, bump) run
# only to the crack opening $1 (mm), with the full run's load steps (End time = the opening, the
# step fractions scaled by it). Sets the array BEAM of --set arguments.
beam_to_opening() {
  local open=$1
  fr() { /usr/bin/python3 -c "print('%.12g' % ($1 / $open))"; }
  BEAM=(--set "${M}Regularization=staggered nonlocal"
        --set "Boundary conditions/Fixed=" --set "Boundary conditions/Prescribed displacement="
        --set "Boundary conditions/Hinged plate=load: y = -0.0005, spreader 0.505; support_left: y = 0, pin x; support_right: y = 0"
        "${OC[@]}" --set "${Q}End time=$open" --set "${Q}Opening end=${open}e-3"
        --set "${Q}Initial step=$(fr 0.000625)" --set "${Q}Maximum step=$(fr 0.000625)"
        --set "${Q}Minimum step=$(fr 1e-7)" --set "${Q}IMPL-EX error tolerance=0.02" --set "$I"
        --set "Output/VTU frames=0")
}
# Stops (exit 1) unless every run named in the --run arguments of the study tables ("--run LABEL:DIR ...")
# has its summary.json: the session scripts' tables read earlier sessions' runs.
require_runs() {
  local r
  for r in "$@"; do
    [ "$r" = --run ] && continue
    [ -f "${r#*:}/summary.json" ] || { echo "missing run ${r#*:} (see the header)"; exit 1; }
  done
}
# Sessions 23 and 24: session 15's settings run to a plate displacement of $1 mm (opening + error control 0.02, the
# bump), with Opening end and Minimum step scaled by $1 / 0.5 so that the opening steps are those of the 0.5 mm runs.
# Sets the array TAIL of arguments; FAST is the extra fine mesh's direct solver (CHOLMOD with the reuse).
tail_to_mm() {
  local end=$1 k
  k=$(/usr/bin/python3 -c "print('%.10g' % ($end / 0.5))")
  TAIL=(--end-displacement "$(/usr/bin/python3 -c "print($end * 1e-3)")"
        --set "${Q}Control=opening" --set "${Q}Opening probes=opening_left, opening_right"
        --set "${Q}Opening end=$(/usr/bin/python3 -c "print('%.10g' % (1e-3 * $k))")"
        --set "${Q}Minimum step=$(/usr/bin/python3 -c "print('%.10g' % (1e-7 / $k))")"
        --set "${Q}IMPL-EX error tolerance=0.02" --set "$I")
}
FAST=(--set "${Q}Direct solver package=cholmod" --set "${Q}Reuse factorization=true" --set "${Q}Linear tolerance=1e-12")
# Sessions 23-25: the run names PREFIX_MESH, MESH one of the prm's meshes or a custom size in SIZE (h0p8333: 0.8333 mm);
# mesh_of gives the study's --meshes value, label_of the tables' label (h0.8333).
declare -A SIZE=([h0p8333]=8.333333333e-4 [h0p5]=5e-4)
mesh_of() { local m=${1#*_}; [ -n "${SIZE[$m]}" ] && echo custom || echo $m; }
label_of() { local m=${1#*_}; [ -n "${SIZE[$m]}" ] && echo $m | tr p . || echo $m; }
# tail_run RUN METHOD [--set ...]: the run RUN with the session settings of TAIL (tail_to_mm first), the spreader and
# 0.3125 um base steps; a custom mesh gets its Element size, extra fine the direct solver FAST.
tail_run() {
  local run=$1 meth=$2 m=${1#*_} extra=()
  shift 2
  [ "$m" = extra_fine ] && extra=("${FAST[@]}")
  [ -n "${SIZE[$m]}" ] && extra=(--set "Scene/Four point bending/Element size=${SIZE[$m]}")
  study $run "$(mesh_of $run)" $meth 0.0003125 $SP "${TAIL[@]}" "${extra[@]}" "$@"
}
