#!/usr/bin/env python3
"""Example (a), biaxial: compare the runs of scripts/fem_dem_one_element_paths.sh against the laboratory
test `lab` (and against each other), at matched axial strain (the same increment count x size).
Also the increment-size study: q at fixed axial strains for the laboratory and the flat-face element at
increments 5e-4 ... 2e-5 (and 1e-5: the main runs of scripts/fem_dem_one_element.sh, OUT/../lab_biaxial
and OUT/../fe_biaxial, if present), written to results/fem_dem_one_element_increments.csv.

q = sigma_xx - sigma_yy (compression negative, so q > 0). Writes results/fem_dem_one_element_paths.csv
(run,reference,increments,axial_strain_end,pre_peak_max,pre_peak_mean,post_peak_max,post_peak_mean,
q_at_0.15pc,q_ref_at_0.15pc,eps_xx_end,eps_xy_end,sigma_xy_max_kPa) and prints it."""
import csv, math, os, sys
import numpy as np

out, res = sys.argv[1], sys.argv[2]


def load(name):
    d = name if "/" in name else f"{out}/{name}"
    if not os.path.isdir(d):
        return None
    for f, kind in [("dem_biaxial.csv", "lab"), ("dem_strain_path.csv", "lab"), ("history.csv", "fe")]:
        p = f"{d}/{f}"
        if os.path.exists(p):
            rows = list(csv.DictReader(open(p)))
            if kind == "lab":
                rows = rows[1:]
                ea = np.array([-math.log1p(float(r["F_yy"])) for r in rows])
                ex = np.array([math.log1p(float(r["F_xx"])) for r in rows])
                exy = np.array([0.5 * (float(r["F_xy"]) + float(r["F_yx"])) for r in rows])
            else:
                ea = np.array([-float(r["eps_yy"]) for r in rows])
                ex = np.array([float(r["eps_xx"]) for r in rows])
                exy = np.array([float(r["eps_xy"]) for r in rows])
            q = np.array([float(r["sigma_xx"]) - float(r["sigma_yy"]) for r in rows])
            sxy = np.array([float(r["sigma_xy"]) for r in rows])
            t = open(f"{d}/time").read().split()[-1] if os.path.exists(f"{d}/time") else "nan"
            return dict(ea=ea, ex=ex, exy=exy, q=q, sxy=sxy, wall=float(t))
    return None


def compare(a, b):
    """a against reference b at the axial strains of the coarser of the two (matched increments)."""
    qa, qb, ea = a["q"], b["q"], a["ea"]
    # match rows by axial strain (fine runs have 5 rows per coarse row)
    idx_a, idx_b = [], []
    for i, e in enumerate(ea):
        j = int(np.argmin(np.abs(b["ea"] - e)))
        if abs(b["ea"][j] - e) < 1e-6:
            idx_a.append(i), idx_b.append(j)
    idx_a, idx_b = np.array(idx_a), np.array(idx_b)
    qa_m, qb_m, e_m = qa[idx_a], qb[idx_b], ea[idx_a]
    rel = np.abs(qa_m - qb_m) / np.abs(qb_m)
    ipk = int(np.argmax(qb_m))
    pre, post = rel[: ipk + 1], rel[ipk + 1:]
    k15 = int(np.argmin(np.abs(e_m - 0.0015)))
    return dict(n=len(rel), e_end=e_m[-1], pre_max=pre.max(), pre_mean=pre.mean(),
                post_max=post.max() if len(post) else float("nan"), post_mean=post.mean() if len(post) else float("nan"),
                q15=qa_m[k15], qref15=qb_m[k15], e15=e_m[k15])


runs = {n: load(n) for n in ["lab", "lab_replay", "fe_free", "fe_flat", "fe_replay", "lab_fine", "fe_flat_fine"]}
pairs = [("lab_replay", "lab"), ("fe_free", "lab"), ("fe_flat", "lab"), ("fe_replay", "fe_free"),
         ("fe_flat", "lab_replay"), ("lab_fine", "lab"), ("fe_flat_fine", "lab_fine"), ("fe_flat_fine", "fe_flat")]
lines = ["run,reference,increments,axial_strain_end,pre_peak_max,pre_peak_mean,post_peak_max,post_peak_mean,"
         "q_at_0.15pc_kPa,q_ref_at_0.15pc_kPa,eps_xx_end,eps_xy_end,sigma_xy_max_kPa,wall_s"]
for a, b in pairs:
    if runs.get(a) is None or runs.get(b) is None:
        continue
    c = compare(runs[a], runs[b])
    r = runs[a]
    lines.append(f"{a},{b},{c['n']},{c['e_end']:.5f},{c['pre_max']:.4f},{c['pre_mean']:.4f},{c['post_max']:.4f},"
                 f"{c['post_mean']:.4f},{c['q15']/1e3:.1f},{c['qref15']/1e3:.1f},{r['ex'][-1]:.6f},{r['exy'][-1]:.3g},"
                 f"{np.abs(r['sxy']).max()/1e3:.1f},{r['wall']:.1f}")
print("\n".join(lines))
for n, r in runs.items():
    if r is not None:
        ipk = int(np.argmax(r["q"]))
        print(f"{n}: peak q {r['q'][ipk]/1e3:.1f} kPa at {r['ea'][ipk]*100:.2f} %, q(first rows) "
              + " ".join(f"{v/1e3:.0f}" for v in r["q"][:6]) + f"; eps_xx end {r['ex'][-1]:.5f}, |sigma_xy| max "
              f"{np.abs(r['sxy']).max()/1e3:.1f} kPa, |eps_xy| max {np.abs(r['exy']).max():.2e}")
with open(f"{res}/fem_dem_one_element_paths.csv", "w") as fh:
    fh.write("\n".join(lines) + "\n")

# ---- increment-size study
pts = [0.0005, 0.001, 0.0015, 0.002, 0.003, 0.004, 0.006, 0.008, 0.010, 0.012]
study = [("laboratory", "5e-4", "lab"), ("laboratory", "1e-4", "lab_fine"), ("laboratory", "5e-5", "lab_5e-5"),
         ("laboratory", "2e-5", "lab_2e-5"), ("laboratory", "1e-5", f"{out}/../lab_biaxial"),
         ("element, flat face", "5e-4", "fe_flat"), ("element, flat face", "1e-4", "fe_flat_fine"),
         ("element, flat face", "5e-5", "fe_flat_5e-5"), ("element, flat face", "2e-5", "fe_flat_2e-5"),
         ("element, flat face", "1e-5", f"{out}/../fe_biaxial")]
lines = ["run,increment," + ",".join(f"q_kPa_at_{p*100:g}pc" for p in pts)]
for who, inc, name in study:
    r = load(name)
    if r is None:
        continue
    v = []
    for p in pts:
        j = int(np.argmin(np.abs(r["ea"] - p)))
        v.append(f"{r['q'][j]/1e3:.1f}" if abs(r["ea"][j] - p) < 1e-6 else "")
    lines.append(f"{who},{inc}," + ",".join(v))
print("\n".join(lines))
with open(f"{res}/fem_dem_one_element_increments.csv", "w") as fh:
    fh.write("\n".join(lines) + "\n")
