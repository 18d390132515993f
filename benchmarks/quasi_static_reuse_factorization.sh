#!/usr/bin/env bash
# The direct solves of the quasi-static Newton integrator, side by side on the four-point beam
# (prm/four_point_bending.prm with session 15's settings: staggered nonlocal, spreader, opening +
# IMPL-EX error control 0.02, the 1 % bump, 0.3125 um base steps) up to the crack opening OPEN (mm;
# the full run's load steps, as in benchmarks/quasi_static_linear_solvers.sh), one rank:
#   klu            Amesos KLU, a factorization per tangent (the default)
#   cholmod        SuiteSparse CHOLMOD (Direct solver package = cholmod), a factorization per tangent
#   klu+reuse      KLU, Reuse factorization = true (GMRES preconditioned by an earlier tangent's factors)
#   cholmod+reuse  CHOLMOD with the reuse
# The reuse runs use the Linear tolerance 1e-12 of scripts/four_point_bending_session22.sh.
# Per run: wall time, the 'linear solve' timer, solves, factorizations, GMRES iterations per solve,
# the dissipated energy at the end and the largest difference of the load history from KLU's
# (relative to the largest load, over the common steps; the step sequences can differ once the
# error control's decisions flip on round-off).
# Usage: benchmarks/quasi_static_reuse_factorization.sh [build dir] ["mesh:OPEN ..."]
#   default: build, "fine:0.15 extra_fine:0.068" (both past the first damage; the extra fine beam
#   to 0.068 mm takes about a minute per run).  Writes results/quasi_static_reuse_factorization.{csv,md}.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
MESHES=${2:-fine:0.15 extra_fine:0.068}
OUT=$(mktemp -d)
CSV=results/quasi_static_reuse_factorization.csv
export OMP_NUM_THREADS=1
source scripts/four_point_bending_lib.sh
{
  echo "# bash benchmarks/quasi_static_reuse_factorization.sh $BUILD \"$MESHES\"; build of $(git rev-parse --short HEAD); $(date -u +%Y-%m-%d)"
  echo "mesh,open_mm,solver,dofs,steps,wall_s,linear_solve_s,solves,factorizations,iterations_per_solve,dissipated_J,max_load_diff_rel"
} > $CSV.tmp
for spec in $MESHES; do
  mesh=${spec%%:*} OPEN=${spec#*:}
  beam_to_opening $OPEN
  for solver in klu cholmod klu+reuse cholmod+reuse; do
    s=(--set "${Q}Direct solver package=${solver%+reuse}")
    [[ $solver == *+reuse ]] && s+=(--set "${Q}Reuse factorization=true" --set "${Q}Linear tolerance=1e-12")
    d=$OUT/$mesh-$solver
    $BUILD/fracas prm/four_point_bending.prm --output-dir $d --set "Scene/Four point bending/Mesh=${mesh/_/ }" \
      "${BEAM[@]}" "${s[@]}" > $d.log 2>&1
    /usr/bin/python3 benchmarks/quasi_static_row.py "$d" "$OUT/$mesh-klu" "$mesh,$OPEN" "$solver" --dissipation >> $CSV.tmp
    tail -1 $CSV.tmp
  done
done
mv $CSV.tmp $CSV
/usr/bin/python3 - $CSV <<'PY'
import csv, sys
src = sys.argv[1]
lines = open(src).read().splitlines()
rows = list(csv.DictReader(lines[1:]))
out = [lines[0].lstrip("# ").join(["Produced by `", "`."]), "",
       "| mesh | to opening (mm) | solver | steps | wall (s) | linear solve (s) | factorizations / solves | GMRES it. per solve | dissipated (J) | wall / KLU's | linear / KLU's |",
       "|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    k = next(q for q in rows if q["mesh"] == r["mesh"] and q["solver"] == "klu")
    out.append("| %s | %s | %s | %s | %s | %s | %s / %s | %s | %s | %.2f | %.2f |" % (
        r["mesh"], r["open_mm"], r["solver"], r["steps"], r["wall_s"], r["linear_solve_s"], r["factorizations"],
        r["solves"], r["iterations_per_solve"], r["dissipated_J"], float(r["wall_s"]) / float(k["wall_s"]),
        float(r["linear_solve_s"]) / float(k["linear_solve_s"])))
open(src[:-4] + ".md", "w").write("# Direct solves of the quasi-static integrator: KLU, CHOLMOD, and the reuse of old factors\n\n"
                                  + "\n".join(out) + "\n")
print("\n".join(out))
PY
rm -rf $OUT
