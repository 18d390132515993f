"""The 'nonlocal strain increment' decorator (seed eq. 2.58) on the explicit path: prm/wave_bar.prm
with a linear-elastic base and R = 5 mm (2 cells of 2.5 mm). With the default Gaussian kernel the
average of the current step's increments is stable at 0.9 of the critical step, the front still
arrives at x / c (long waves are not changed), a sharp front stays stable, the energy stays bounded, and 2 ranks give the same probe history as one.
With the bell kernel of eq. 4.41 the same run grows and stops as a numerical failure (exit 3, the
last good output kept): its weight matrix is not positive definite. An R below the point spacing
is refused."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

prm = prm_path("prm", "wave_bar.prm")
N = "Material model/Nonlocal strain increment/"
nonlocal_sets = ["Output/VTU frames=0", "Material model/Model name=nonlocal strain increment",
                 N + "Base model=linear elastic", N + "Nonlocal radius=5e-3"]


def rise(out):
    h, c = history(out)
    t, v = c["time"], c["probe_vx"]

    def crossing(level):
        return next(t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1])
                    for i in range(1, len(t)) if v[i - 1] < level <= v[i])
    return crossing(0.5), crossing(0.9) - crossing(0.1), c


rc, so, se, local = run(prm, sets=["Output/VTU frames=0"], out=os.path.join(SCRATCH, "local"))
check(rc == 0, "local wave bar runs (rc=%d)" % rc)
t_local, rise_local, c_local = rise(local)

rc, so, se, out = run(prm, sets=nonlocal_sets, out=os.path.join(SCRATCH, "nonlocal"))
check(rc == 0, "nonlocal-increment wave bar runs at 0.9 of the critical step (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    s = summary(out)
    t_nl, rise_nl, c_nl = rise(out)
    c_local = c_local
    check(abs(t_nl - t_local) / t_local < 0.02, "arrival %.4e s vs local %.4e s" % (t_nl, t_local))
    check(max(abs(a - b) for a, b in zip(c_nl["probe_vx"], c_local["probe_vx"])) > 1e-6,
          "the average acts: the probe history differs from the local run's")
    total = [k + w for k, w in zip(c_nl["kinetic"], c_nl["internal"])]
    check(max(total) <= 1.05 * max(c_nl["external"]) + 1e-12,
          "energy bounded: max kinetic + internal %.4e J, external work %.4e J" % (max(total), max(c_nl["external"])))
    plateau = [v for t, v in zip(c_nl["time"], c_nl["probe_vx"]) if t_nl + 4e-5 <= t <= 2.2e-4]
    check(plateau and abs(sum(plateau) / len(plateau) - 1.0) < 0.02, "plateau velocity %.4f m/s" % (sum(plateau) / max(1, len(plateau))))

    rc2, so2, se2, out2 = run(prm, sets=nonlocal_sets, out=os.path.join(SCRATCH, "nonlocal-np2"), ranks=2)
    check(rc2 == 0, "2 ranks run (rc=%d) %s" % (rc2, se2[-200:]))
    if rc2 == 0:
        h1, a = history(out)
        h2, b = history(out2)
        diff = max(abs(x - y) for x, y in zip(a["probe_vx"], b["probe_vx"]))
        check(len(a["probe_vx"]) == len(b["probe_vx"]) and diff < 1e-10, "1 vs 2 ranks: probe velocity differs by %.2e m/s" % diff)

# A sharp front (0.5 us ramp) excites the shortest waves the mesh carries: the average stays
# stable there too (energy bounded). It does not damp the ringing behind the front: the averaged
# strain is softer for short waves, which then travel slower (the overshoot is printed).
SHARP = ["Scene/Wave bar/Ramp time=5e-7", "Time integrator/Explicit central difference/End time=1.3e-4"]
rc, so, se, sl = run(prm, sets=["Output/VTU frames=0"] + SHARP, out=os.path.join(SCRATCH, "sharp-local"))
rc2, so, se, sn = run(prm, sets=nonlocal_sets + SHARP, out=os.path.join(SCRATCH, "sharp-nonlocal"))
check(rc == 0 and rc2 == 0, "sharp-front runs (rc=%d, %d)" % (rc, rc2))
if rc == 0 and rc2 == 0:
    cs = history(sn)[1]
    total = [k + w for k, w in zip(cs["kinetic"], cs["internal"])]
    check(max(total) <= 1.05 * max(cs["external"]) + 1e-12,
          "sharp front, energy bounded: %.4e J against external work %.4e J (overshoot %.3f m/s, local %.3f)"
          % (max(total), max(cs["external"]), max(cs["probe_vx"]) - 1.0, max(history(sl)[1]["probe_vx"]) - 1.0))

rc, so, se, out = run(prm, sets=nonlocal_sets + [N + "Kernel=bell"], out=os.path.join(SCRATCH, "bell"))
check(rc == 3 and "numerical failure" in se and os.path.exists(os.path.join(out, "history.csv")),
      "bell kernel: the growth is caught, exit 3, history kept (rc=%d): %s" % (rc, se.strip()[:160]))

rc, so, se, out = run(prm, sets=nonlocal_sets[:-1] + [N + "Nonlocal radius=1e-5"], out=os.path.join(SCRATCH, "tiny"))
check(rc == 2 and "Nonlocal strain increment/Nonlocal radius" in se and not os.path.exists(out),
      "R below the point spacing refused (rc=%d): %s" % (rc, se.strip()[:200]))
finish()
