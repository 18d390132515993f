#!/usr/bin/python3
"""Converts a DEM virtual triaxial test (the `dem laboratory` scene's dem_triaxial.csv) into one
test of the Dafalias-Manzari extended digital database (EDD, include/fracas/dafalias_manzari/
calibration.h) and adds or replaces its row in DB_DIR/manifest.csv (source = dem).

  dm_dem_to_edd.py DEM_TRIAXIAL_CSV DB_DIR NAME SET [--every N]

DEM conventions (source/dem/dem_laboratory_scene.cc): Cauchy stress in Pa, tension positive;
F the deformation gradient of the cell (F_ii - 1 in the CSV), volumetric_strain = ln det F;
triaxial compression is axial along y with sigma_xx = sigma_zz servo-controlled.
EDD / lab-test conventions (lab_test.h): compression positive, kPa, axial axis 1:
  eps_a = -ln F_yy, eps_v = -ln det F (logarithmic strains; small-strain in the DM model),
  p = -(s_xx + s_yy + s_zz)/3, q = sigma'_a - sigma'_r = (s_xx + s_zz)/2 - s_yy,
  e = n / (1 - n) with n the porosity of the cell.
The manifest row takes e0 and p0 from the first (isotropic, relaxed) DEM row, max_strain from the
last eps_a and n_steps = the number of DEM increments (the DM model then runs the same strain
increments)."""
import csv, math, os, sys

MANIFEST = "name,file,source,set,test,e0,p0,b,max_strain,n_steps,weight"

def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__)
    src, db, name, tset = argv[1:5]
    every = int(argv[argv.index("--every") + 1]) if "--every" in argv else 1
    if tset not in ("training", "verification"):
        sys.exit("SET must be training or verification")
    with open(src) as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 2:
        sys.exit("%s: no increments" % src)
    out = []
    bad = 0
    for r in rows:
        Fyy = 1.0 + float(r["F_yy"])
        sxx, syy, szz = (float(r[k]) for k in ("sigma_xx", "sigma_yy", "sigma_zz"))
        n = float(r["porosity"])
        p = -(sxx + syy + szz) / 3e3
        q = ((sxx + szz) / 2 - syy) / 1e3
        rec = {"eps_a": -math.log(Fyy), "eps_v": -float(r["volumetric_strain"]), "gamma": 0.0,
               "p": p, "q": q, "eta": q / p, "e": n / (1 - n),
               "sigma_r": -(sxx + szz) / 2e3, "coordination": float(r["coordination"]),
               "converged": int(float(r["converged"])) if int(r["increment"]) > 0 else 1}
        for v in rec.values():
            if not math.isfinite(v):
                sys.exit("%s: non-finite value in increment %s" % (src, r["increment"]))
        bad += 1 - rec["converged"]
        out.append(rec)
    os.makedirs(db, exist_ok=True)
    keep = [o for k, o in enumerate(out) if k % every == 0 or k == len(out) - 1]
    cols = list(keep[0].keys())
    with open(os.path.join(db, name + ".csv"), "w") as f:
        f.write(",".join(cols) + "\n")
        for o in keep:
            f.write(",".join("%.10g" % o[c] for c in cols) + "\n")
    row = "%s,%s.csv,dem,%s,drained triaxial compression,%.6f,%.4f,0.5,%.6f,%d,1" % (
        name, name, tset, out[0]["e"], out[0]["p"], out[-1]["eps_a"], len(out) - 1)
    mpath = os.path.join(db, "manifest.csv")
    lines = [MANIFEST]
    if os.path.exists(mpath):
        with open(mpath) as f:
            old = [l.rstrip("\n") for l in f if l.strip()]
        if old[0] != MANIFEST:
            sys.exit("%s: manifest header is not %s" % (mpath, MANIFEST))
        lines += [l for l in old[1:] if l.split(",")[0] != name]
    lines.append(row)
    with open(mpath, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("%s: e0 = %.4f, p0 = %.1f kPa, %d increments (%d not converged), eps_a to %.4f, peak q/p = %.3f"
          % (name, out[0]["e"], out[0]["p"], len(out) - 1, bad, out[-1]["eps_a"], max(o["eta"] for o in out)))

if __name__ == "__main__":
    main(sys.argv)
