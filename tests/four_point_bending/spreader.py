"""Spreader-beam loading (Boundary conditions/Hinged plate 'load: y = ..., spreader [b]', issue 5):
the two hinged loading plates hang from a rigid beam pinned at x_1 + b (x_2 - x_1), so the pivot's
displacement (1 - b) a_1 + b a_2 is prescribed and the plates carry F_1 / F_2 = (1 - b) / b, as in
a four-point fixture, instead of being driven down by equal displacements.

(i)   Elastic step on the coarse mesh, b = 0.5: the beam is symmetric, so the spreader gives the
      hinged plates' answer (stiffness to 1e-9), equal plate forces (1e-9), no plate moment, and
      the plates' displacements equal the pivot's.
(ii)  Elastic step, b = 0.6: F_1 / F_2 = 0.4 / 0.6 and (1 - b) a_1 + b a_2 = the prescribed value
      (1e-9); the more loaded plate moves down more.
(iii) Coarse beam through the cracking to 0.5 mm (rescaling, 1.25 um steps), b = 0.5: the plate
      forces stay equal at every step (1e-8 of the peak); after the peak one crack takes the
      deformation (its half of the beam dissipates over 3x the other half, the plates' displacements
      differ by more than 0.05 mm at the end), while equal plate displacements keep both cracks
      (halves within 2 %); the peak is the same (1e-6: the beam is symmetric up to it).
(iv)  Refusals (exit 2, naming the parameter, nothing written): 'spreader' on a boundary of one
      piece; a pivot fraction outside (0, 1).
(v)   With the pivot off the middle (b = 0.51) the crack at the more loaded plate takes over, and two
      ranks give the one-rank answer (load curve to 1e-8 of the peak). With b = 0.5 they do not:
      there round-off decides when the symmetric beam leaves its symmetric path."""
import csv
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import B, DELTA, ONE_STEP, PRM, hinged_plates as plates  # noqa: E402


def last(c, k):
    return c[k][-1]


# (i) elastic, b = 0.5
runs = {}
for tag, extra in (("hinged", ""), ("spreader", ", spreader")):
    rc, so, se, out = run(PRM, plates(DELTA, extra) + ONE_STEP, out=os.path.join(SCRATCH, "spreader_el_" + tag))
    check(rc == 0, "elastic step, %s plates (rc=%d) %s" % (tag, rc, se[-300:]))
    runs[tag] = history(out)[1] if rc == 0 else None
if None not in runs.values():
    kh = -last(runs["hinged"], "reaction_load_y")
    c = runs["spreader"]
    ks = -last(c, "reaction_load_y")
    F1, F2 = last(c, "hinge_load_1_force"), last(c, "hinge_load_2_force")
    a1, a2 = last(c, "hinge_load_1_displacement"), last(c, "hinge_load_2_displacement")
    check(abs(ks / kh - 1) < 1e-9, "symmetric beam, b = 0.5: spreader load %.10g = hinged %.10g N/m (1e-9)" % (ks, kh))
    check(abs(F1 - F2) <= 1e-9 * abs(F1) and abs(F1 + F2 + ks) <= 1e-9 * ks,
          "equal plate forces %.10g / %.10g N/m summing to the load reaction (1e-9)" % (F1, F2))
    check(abs(a1 + DELTA) <= 1e-9 * DELTA and abs(a2 + DELTA) <= 1e-9 * DELTA,
          "the plates move with the pivot: %.10g / %.10g m (pivot %g)" % (a1, a2, -DELTA))
    M = max(abs(last(c, "hinge_load_%d_moment" % i)) for i in (1, 2))
    check(M <= 1e-8 * abs(F1) * 1.25e-3, "no moment on the loading plates (%.2e N m/m)" % M)

# (ii) elastic, b = 0.6
rc, so, se, out = run(PRM, plates(DELTA, ", spreader 0.6") + ONE_STEP, out=os.path.join(SCRATCH, "spreader_el_06"))
check(rc == 0, "elastic step, spreader 0.6 (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    c = history(out)[1]
    F1, F2 = last(c, "hinge_load_1_force"), last(c, "hinge_load_2_force")
    a1, a2 = last(c, "hinge_load_1_displacement"), last(c, "hinge_load_2_displacement")
    check(abs(F1 / F2 - 0.4 / 0.6) < 1e-9, "b = 0.6: F_1 / F_2 = %.10f (0.4 / 0.6 = %.10f)" % (F1 / F2, 0.4 / 0.6))
    check(abs(0.4 * a1 + 0.6 * a2 + DELTA) <= 1e-9 * DELTA,
          "b = 0.6: 0.4 a_1 + 0.6 a_2 = %.10g m, the prescribed pivot %g" % (0.4 * a1 + 0.6 * a2, -DELTA))
    check(a2 < a1 < 0, "the more loaded plate 2 moves down more: a_1 = %.4g, a_2 = %.4g m" % (a1, a2))


# (iii) through the cracking
CRACK = ["Material model/Orthotropic damage/Regularization=rescaling",
         "Time integrator/Quasi-static newton/Initial step=0.0025",
         "Time integrator/Quasi-static newton/Maximum step=0.0025", "Output/VTU frames=0"]


def halves(out):
    L = R = 0.
    with open(os.path.join(out, "damage_cells.csv")) as f:
        for row in csv.DictReader(f):
            if float(row["x"]) < 0.055:
                L += float(row["dissipated"])
            else:
                R += float(row["dissipated"])
    return L, R


crack = {}
for tag, extra, n in (("hinged", "", 1), ("spreader", ", spreader", 1), ("spreader_051", ", spreader 0.51", 1),
                      ("spreader_051_np2", ", spreader 0.51", 2)):
    if n > 1 and not shutil.which("mpirun"):
        continue
    rc, so, se, out = run(PRM, plates(5e-4, extra) + CRACK, ranks=n, out=os.path.join(SCRATCH, "spreader_crack_" + tag))
    check(rc == 0, "coarse beam to 0.5 mm, %s (rc=%d) %s" % (tag, rc, se[-300:]))
    if rc == 0:
        crack[tag] = (history(out)[1], halves(out))
if "hinged" in crack and "spreader" in crack:
    ch, (hl, hr) = crack["hinged"]
    c, (sl, sr) = crack["spreader"]
    P = [-x for x in c["reaction_load_y"]]
    peak = max(P)
    dF = max(abs(a - b) for a, b in zip(c["hinge_load_1_force"], c["hinge_load_2_force"]))
    check(dF <= 1e-8 * peak, "equal plate forces at every step (largest difference %.2e of the peak)" % (dF / peak))
    check(abs(peak / max(-x for x in ch["reaction_load_y"]) - 1) < 1e-6,
          "the same peak as equal plate displacements: %.6g N" % (peak * B))
    check(abs(hl / hr - 1) < 0.02, "equal plate displacements keep both cracks: halves %.4g / %.4g J/m" % (hl, hr))
    check(max(sl, sr) > 3 * min(sl, sr), "the spreader lets one crack take the deformation: halves %.4g / %.4g J/m"
          % (sl, sr))
    gap = abs(last(c, "hinge_load_1_displacement") - last(c, "hinge_load_2_displacement"))
    check(gap > 5e-5, "the plates' displacements part: %.4f mm at the end" % (gap * 1e3))
    print("dissipated to 0.5 mm: equal plate displacements %.5g J, spreader %.5g J" %
          (last(ch, "dissipated") * B, last(c, "dissipated") * B))
if "spreader_051" in crack:
    # With b = 0.5 the symmetric beam leaves its symmetric path by round-off, so where and when one
    # crack takes over depends on the summation order (1 and 2 ranks differ by 6e-3 of the peak);
    # the pivot's offset b = 0.51 picks the crack deterministically: the right one (F_2 > F_1).
    c1, (l1, r1) = crack["spreader_051"]
    check(r1 > 3 * l1, "b = 0.51: the crack at the more loaded right plate takes the deformation: "
          "halves %.4g / %.4g J/m" % (l1, r1))
    if "spreader_051_np2" in crack:
        P1 = [-x for x in c1["reaction_load_y"]]
        P2 = [-x for x in crack["spreader_051_np2"][0]["reaction_load_y"]]
        dev = max(abs(a - b) for a, b in zip(P1, P2)) / max(P1) if len(P1) == len(P2) else 1.
        check(dev < 1e-8, "b = 0.51: 2 ranks = 1 rank, load curve to %.1e of the peak (1e-8)" % dev)

# (iv) refusals
for tag, entry, words in (
        ("one_piece", "load: y = -1e-5; support_left: y = 0, pin x, spreader; support_right: y = 0",
         ("Hinged plate", "spreader", "support_left")),
        ("pivot", "load: y = -1e-5, spreader 1.2; support_left: y = 0, pin x; support_right: y = 0",
         ("Hinged plate", "pivot"))):
    rc, so, se, out = run(PRM, ["Boundary conditions/Fixed=", "Boundary conditions/Prescribed displacement=",
                                "Boundary conditions/Hinged plate=" + entry] + ONE_STEP,
                          out=os.path.join(SCRATCH, "spreader_refuse_" + tag))
    msg = (so + se).strip().splitlines()[-1][:200] if (so + se).strip() else ""
    check(rc == 2 and all(w in so + se for w in words) and not os.path.exists(out),
          "%s refused with exit 2 naming the parameter, nothing written (rc=%d): %s" % (tag, rc, msg))
finish()
