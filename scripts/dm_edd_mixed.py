#!/usr/bin/python3
"""Writes results/dafalias_manzari_edd_mixed/manifest.csv: one extended digital database that holds
the synthetic Case 12b tests of the identifiability study (source = synthetic, the stand-in for
laboratory tests: no experimental Nevada sand curves are in shared/reference) and the DEM virtual
tests (source = dem) side by side, by reference to their CSV files (paths relative to the manifest).
Run after scripts/dm_identifiability.sh and scripts/dm_dem_edd.sh."""
import os
HEADER = "name,file,source,set,test,e0,p0,b,max_strain,n_steps,weight"
out = [HEADER]
for sub, prefix in (("dafalias_manzari_identifiability/edd", "synthetic_"), ("dafalias_manzari_edd", "")):
    with open(os.path.join("results", sub, "manifest.csv")) as f:
        lines = [l.rstrip("\n") for l in f if l.strip()]
    assert lines[0] == HEADER, sub
    for l in lines[1:]:
        v = l.split(",")
        v[0] = prefix + v[0]
        v[1] = "../" + sub + "/" + v[1]
        out.append(",".join(v))
os.makedirs("results/dafalias_manzari_edd_mixed", exist_ok=True)
with open("results/dafalias_manzari_edd_mixed/manifest.csv", "w") as f:
    f.write("\n".join(out) + "\n")
print("%d tests" % (len(out) - 1))
