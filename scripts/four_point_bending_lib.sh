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
