#!/bin/bash
# Example (a), biaxial: which of the two differences between the one-element FEM x DEM test and the
# pure-DEM laboratory test makes their pre-peak curves differ (results/fem_dem.md, "Isolating the
# difference")? All runs start from the 400-grain packing of scripts/fem_dem_one_element.sh
# (out-fem-dem/packing.state; made there); with increments of 5e-4 to EPS (default 2 % axial strain):
#   lab          the laboratory biaxial (axial increment over 20 steps, lateral servo, eps_xy = 0)
#   lab_replay   the laboratory cell driven, fully strain controlled, along lab's own converged
#                strain path (axial and lateral increments together, proportionally): difference (i)
#   fe_free      the element as in results/fem_dem.md (lateral face free in shear, sigma_xy -> 0)
#   fe_flat      the element with a flat lateral face (eps_xy = eps_xz = 0): difference (ii)
#   fe_replay    the laboratory cell driven along fe_free's strain path (must reproduce fe_free)
#   lab_fine, fe_flat_fine: increments of 1e-4 instead of 5e-4 on both sides, to EPS
#   lab_5e-5, fe_flat_5e-5, lab_2e-5, fe_flat_2e-5: increments of 5e-5 and 2e-5, to 1.2 %
# (the 1e-5 pair is the main comparison of scripts/fem_dem_one_element.sh)
# then scripts/fem_dem_paths_table.py prints the comparison and writes
# results/fem_dem_one_element_paths.csv. Run from the repository root after building.
set -euo pipefail
B=${BUILD:-build}
LAB=$B/source/dem/fracas-dem-lab
FD=$B/source/femdem/fracas-fem-dem
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
EPS=${EPS:-0.02}
O=out-fem-dem/paths
mkdir -p $O
test -f out-fem-dem/packing.state || { echo "run scripts/fem_dem_one_element.sh first (packing)"; exit 1; }
# $1 base prm, $2 scene subsection, $3 output name, rest: "Parameter = value" overrides
variant() {
  local base=$1 sub=$2 name=$3
  shift 3
  mkdir -p $O/$name
  {
    cat $base
    echo "subsection Scene"
    echo "  subsection $sub"
    echo "    set Final strain = $EPS"
    echo "    set Strain increment = 5e-4"
    for kv in "$@"; do echo "    set $kv"; done
    echo "  end"
    echo "end"
  } > $O/$name/run.prm
}
run() { # $1 runner, $2 name
  /usr/bin/time -f "%e" -o $O/$2/time $1 $O/$2/run.prm $O/$2 > $O/$2/log 2>&1
}
# strain path of a run: lab (log of the cell's stretches) or FE (the point's strain)
path_of() { # $1 csv, $2 kind, $3 output
  /usr/bin/python3 - "$1" "$2" "$3" <<'EOF'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[3], "w") as o:
    o.write("eps_xx,eps_yy,eps_zz,eps_xy,eps_yz,eps_xz\n")
    if sys.argv[2] == "lab":
        for r in rows[1:]:
            e = [math.log1p(float(r["F_xx"])), math.log1p(float(r["F_yy"])), math.log1p(float(r["F_zz"])),
                 0.5 * (float(r["F_xy"]) + float(r["F_yx"])), 0., 0.]
            o.write(",".join(f"{v:.17g}" for v in e) + "\n")
    else:
        for r in rows:
            o.write(",".join(r[k] for k in ["eps_xx", "eps_yy", "eps_zz", "eps_xy", "eps_yz", "eps_xz"]) + "\n")
EOF
}
variant prm/fem_dem_lab_biaxial.prm "Dem laboratory" lab
run $LAB lab
path_of $O/lab/dem_biaxial.csv lab $O/lab/strain_path.csv
variant prm/fem_dem_lab_biaxial.prm "Dem laboratory" lab_replay "Test = strain path" \
  "Strain path file = $O/lab/strain_path.csv"
run $LAB lab_replay
variant prm/fem_dem_one_element_biaxial.prm "Fem dem" fe_free "Lateral face = free"
run $FD fe_free
variant prm/fem_dem_one_element_biaxial.prm "Fem dem" fe_flat "Lateral face = flat"
run $FD fe_flat
path_of $O/fe_free/history.csv fe $O/fe_free/strain_path.csv
variant prm/fem_dem_lab_biaxial.prm "Dem laboratory" fe_replay "Test = strain path" \
  "Strain path file = $O/fe_free/strain_path.csv"
run $LAB fe_replay
if [ -z "${SKIP_FINE:-}" ]; then
  variant prm/fem_dem_lab_biaxial.prm "Dem laboratory" lab_fine "Strain increment = 1e-4"
  run $LAB lab_fine
  variant prm/fem_dem_one_element_biaxial.prm "Fem dem" fe_flat_fine "Lateral face = flat" "Strain increment = 1e-4"
  run $FD fe_flat_fine
  for inc in 5e-5 2e-5; do
    EPS=0.012 variant prm/fem_dem_lab_biaxial.prm "Dem laboratory" lab_$inc "Strain increment = $inc"
    run $LAB lab_$inc
    EPS=0.012 variant prm/fem_dem_one_element_biaxial.prm "Fem dem" fe_flat_$inc "Lateral face = flat" \
      "Strain increment = $inc"
    run $FD fe_flat_$inc
  done
fi
/usr/bin/python3 scripts/fem_dem_paths_table.py $O results
