#!/usr/bin/env python3
"""Adaptive fidelity table and plot (scripts/fem_dem_adaptive.sh): footing stress against settlement for
all DEM, all elastic and the adaptive runs (one per switching threshold and elastic-phase probe) listed
in OUT/modes (one OUT per case). response_rel_diff = max over increments of |p_mode - p_all_dem| /
max |p_all_dem - p0| (response_rel_diff_final: the same at the final settlement only) (p0
the initial footing stress, so the measure is relative to the load carried beyond the initial state).
wall_s: the loading phase (the packing and the stiffness probes are excluded and reported separately).
cost ratios: all DEM / this mode, in wall time and in DEM steps (adoptions included).
response_rel_diff(_final)_vs_tightest: the same against the all-DEM run of the case with the same mesh
and the tightest equilibrium tolerance (the case's own reference when it is the tightest)."""
import csv, json, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

res, case_dirs = sys.argv[1], sys.argv[2:]


def load_case(out):
    runs = [l.split() for l in open(f"{out}/modes") if l.strip()]
    data = {}
    for name, mode, thr, probe in runs:
        with open(f"{out}/{name}/history.csv") as fh:
            r = list(csv.DictReader(fh))
        s = json.load(open(f"{out}/{name}/summary.json"))
        m = s["metrics"]
        data[name] = dict(mode=mode, thr=float(thr), probe=float(probe),
                          e=np.array([float(x["strain"]) for x in r]), p=np.array([float(x["response"]) for x in r]),
                          share=np.array([float(x["dem_share"]) for x in r]), npts=int(r[-1]["dem_points"]),
                          n=int(m["elements"]), wall=s["timers"]["wall_seconds"] - s["timers"]["preparation_seconds"],
                          prep=s["timers"]["preparation_seconds"], steps=m["dem_steps"], adoptions=m["dem_adoptions"],
                          adoption_steps=m.get("dem_adoption_steps", -1),
                          qn=m["quasi_newton_iterations"], unconv=m["increments_not_converged"],
                          cutbacks=m.get("increment_cutbacks", 0))
    prm = open(f"{out}/all_dem/run.prm").read()
    def last(key):  # the last value of 'set key' in the run's prm (the script appends overrides)
        return [l.split("=")[1].strip() for l in prm.splitlines() if l.strip().startswith(f"set {key} ")][-1]
    cells, tol, max_it = last("Cells"), float(last("Residual tolerance")), int(last("Maximum iterations"))
    for d in data.values():  # the same settings for every mode of a case
        d["tol"], d["max_it"] = tol, max_it
    return "footing " + "x".join(c.strip() for c in cells.split(",")), data


fig, axes = plt.subplots(len(case_dirs), 3, figsize=(16, 4.4 * len(case_dirs)), squeeze=False)
# rows of other cases (scripts/fem_dem_adaptive_shear.py: the simple-shear case) are kept, after the footing's
try:
    with open(f"{res}/adaptive_fidelity.csv") as old:
        other_rows = [l for l in old.readlines()[1:] if l.strip() and not l.startswith("footing ")]
except FileNotFoundError:
    other_rows = []
fh = open(f"{res}/adaptive_fidelity.csv", "w")
fh.write("case,mode,dem_points_final,wall_s,response_rel_diff,threshold,probe_strain,dem_steps,adoptions,"
         "adoption_steps,quasi_newton_iterations,increments_not_converged,cost_ratio_wall,cost_ratio_dem_steps,"
         "response_rel_diff_final,residual_tolerance,max_iterations,increment_cutbacks,response_rel_diff_vs_tightest,"
         "response_rel_diff_final_vs_tightest\n")
cases = [load_case(out) for out in case_dirs]
# the all-DEM run of the tightest equilibrium tolerance among the cases of the same mesh: a check of
# each case's own all-DEM reference (the *_vs_tightest columns)
tightest = {}
for case, data in cases:
    if case not in tightest or data["all_dem"]["tol"] < tightest[case]["tol"]:
        tightest[case] = data["all_dem"]
for (case, data), ax in zip(cases, axes):
    print(case)
    ref = data["all_dem"]
    p0 = -416e3
    scale = np.max(np.abs(ref["p"] - p0))
    if True:
        for name, d in data.items():
            rel = np.max(np.abs(d["p"] - ref["p"])) / scale
            rel_end = abs(d["p"][-1] - ref["p"][-1]) / scale  # at the final settlement only
            d["rel"] = rel
            tr = tightest[case]
            tscale = np.max(np.abs(tr["p"] - p0))
            rel_t, rel_t_end = np.max(np.abs(d["p"] - tr["p"])) / tscale, abs(d["p"][-1] - tr["p"][-1]) / tscale
            rw = ref["wall"] / d["wall"] if d["wall"] > 0 else float("inf")
            rs = ref["steps"] / d["steps"] if d["steps"] > 0 else float("inf")
            thr = "" if d["mode"] in ("all_dem", "all_elastic") else f"{d['thr']:g}"
            fh.write(f"{case},{name},{d['npts']},{d['wall']:.2f},{rel:.5f},{thr},{d['probe']:g},{d['steps']},"
                     f"{d['adoptions']},{d['adoption_steps']},{d['qn']},{d['unconv']},{rw:.2f},{rs:.2f},{rel_end:.5f},"
                     f"{d['tol']:g},{d['max_it']},{d['cutbacks']},{rel_t:.5f},{rel_t_end:.5f}\n")
            print(f"{name}: DEM points final {d['npts']}/{d['n']} (adoptions {d['adoptions']}, their steps "
                  f"{d['adoption_steps']}), loading wall "
                  f"{d['wall']:.1f} s (prep {d['prep']:.1f} s), DEM steps {d['steps']}, quasi-Newton iterations {d['qn']} "
                  f"(increments not converged {d['unconv']}), response rel diff {rel:.4f} (at the end {rel_end:.4f}), cost ratio all_dem/this: wall "
                  f"{rw:.2f}, DEM steps {rs:.2f}")
    styles = ["k-", "b:", "r--", "m--", "g--", "r-.", "m-.", "g-.", "c--", "c-."]
    for (name, d), st in zip(data.items(), styles):
        ax[0].plot(d["e"] * 100, -d["p"] / 1e3, st, label=name)
        ax[1].plot(d["e"] * 100, d["share"], st, label=name)
    for name, d in data.items():
        if d["mode"].startswith("adaptive"):
            c = "r" if d["mode"] == "adaptive" else "m"
            ax[2].plot(ref["steps"] / max(d["steps"], 1), d["rel"] * 100, c + "o")
            ax[2].annotate(f"{d['thr']:g}", (ref["steps"] / max(d["steps"], 1), d["rel"] * 100), fontsize=8)
    ax[2].plot([], [], "ro", label="adaptive, tangent probe 2e-5")
    ax[2].plot([], [], "mo", label="adaptive, secant probe at the threshold")
    ax[2].axhline(2, color="gray", ls=":"); ax[2].axvline(5, color="gray", ls=":")
    ax[0].set_xlabel("footing settlement / height (%)"); ax[0].set_ylabel("mean footing pressure (kPa)")
    ax[1].set_xlabel("footing settlement / height (%)"); ax[1].set_ylabel("share of DEM points")
    ax[2].set_xlabel("cost ratio all DEM / adaptive (DEM steps)"); ax[2].set_ylabel("response rel diff (%)")
    ax[2].set_xscale("log")
    ax[2].set_title("labels: switching threshold")
    for a in ax:
        a.grid(alpha=0.3); a.legend(fontsize=7)
    ax[0].set_title(f"{case}, equilibrium {ref['tol']:g} p A, at most {ref['max_it']} iterations")
fh.writelines(other_rows)
fh.close()
fig.tight_layout()
fig.savefig(f"{res}/adaptive_fidelity.png", dpi=120)
