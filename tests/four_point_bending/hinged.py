"""Hinged rigid plates (Boundary conditions/Hinged plate, issue 5) on the elastic four-point beam
of prm/four_point_bending.prm: the plates down by 0.02 mm in one load step (purely elastic: the
first damage needs about 80 N, this load is about 45 N).

(i)  On the coarse mesh with the loading plates and both supports hinged: every plate rotates
     (|b| well above zero, mirror-symmetric), the moment sum_j f_j (x_j - x_c) of every plate is
     zero to 1e-8 of its reaction times the plate's half width, and the load reaction equals the
     sum of the support reactions to 1e-8.
(ii) The elastic stiffness P / delta on the coarse, medium and fine meshes with hinged plates and
     with the rigid bonded plates of the prm: the rigid plates converge at first order (coarse
     17 % too stiff, results/four_point_bending.md); the hinged plates must spread far less over
     the three meshes and lie closer to beam theory with shear (point loads and supports).
(iii) Refusals: the explicit integrator, a hinged boundary that is also prescribed.
(iv) Opening control through the cracking with hinged plates: no plate moment at any step.
(v)  Several MPI ranks give the one-rank answer (a plate split between ranks included)."""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from fracas_test import *  # noqa: E402,F401

from fpb import B, DELTA, ONE_STEP, PRM, hinged_plates  # noqa: E402

HINGED = hinged_plates(DELTA)
RIGID = ["Boundary conditions/Prescribed displacement=load: y = %g" % -DELTA]
# Beam theory with shear deformation, point loads P/2 at the third points and point supports:
# the load-point deflection delta = P a^2 (3 L - 4 a) / (12 E I) + P a / (2 kappa G A), a = L/3,
# kappa = 5/6: 2195 N/mm (results/four_point_bending.md).
E, G, L, d = 8.5e9, 3.54e9, 0.1, 0.015
a_ = L / 3
I_, A_ = B * d ** 3 / 12, B * d
k_theory = 1e-3 / (a_ ** 2 * (3 * L - 4 * a_) / (12 * E * I_) + a_ / (2 * 5. / 6. * G * A_))


def stiffness(mesh, bcs, tag):
    rc, so, se, out = run(PRM, ["Scene/Four point bending/Mesh=" + mesh] + bcs + ONE_STEP,
                          out=os.path.join(SCRATCH, "hinged_" + tag + "_" + mesh))
    check(rc == 0, "%s %s elastic run (rc=%d) %s" % (tag, mesh, rc, se[-300:]))
    if rc != 0:
        return None, None
    h, c = history(out)
    s = summary(out)
    check(s["energy"]["dissipated"] == 0., "%s %s: elastic (no dissipation)" % (tag, mesh))
    P = -c["reaction_load_y"][-1] * B
    return P / (DELTA * 1e3), c


# (i) the hinges on the coarse mesh
k_c, c = stiffness("coarse", HINGED, "hinged")
if c is not None:
    R_load = -c["reaction_load_y"][-1]
    R_sup = c["reaction_support_left_y"][-1] + c["reaction_support_right_y"][-1]
    check(R_load > 0 and abs(R_load - R_sup) <= 1e-8 * R_load,
          "load reaction %.9g N/m = sum of the support reactions %.9g N/m (1e-8)" % (R_load, R_sup))
    half = 1.25e-3
    for name, R in (("load_1", R_load / 2), ("load_2", R_load / 2),
                    ("support_left", c["reaction_support_left_y"][-1]),
                    ("support_right", c["reaction_support_right_y"][-1])):
        b = c["hinge_%s_rotation" % name][-1]
        M = c["hinge_%s_moment" % name][-1]
        check(abs(b) > 0.1 * DELTA / L, "plate %s rotates: b = %.4g (> %.2g)" % (name, b, 0.1 * DELTA / L))
        check(abs(M) <= 1e-8 * abs(R) * half,
              "plate %s carries no moment: %.3g N m/m against R w/2 = %.3g (1e-8)" % (name, M, abs(R) * half))
    bl, br = c["hinge_load_1_rotation"][-1], c["hinge_load_2_rotation"][-1]
    sl, sr = c["hinge_support_left_rotation"][-1], c["hinge_support_right_rotation"][-1]
    check(abs(bl + br) <= 1e-6 * abs(bl) and abs(sl + sr) <= 1e-6 * abs(sl),
          "rotations mirror-symmetric: loads %.6g / %.6g, supports %.6g / %.6g" % (bl, br, sl, sr))
    # Beam theory: the slope at a support over the slope at a loading point is (L - a) / (L - 2 a)
    # = 2 for loads at the third points; both negative on the left half (deflection downwards).
    check(bl < 0 and sl < 0 and abs(sl / bl / 2 - 1) < 0.05,
          "the plates follow the beam slope: support / load rotation %.4f (beam theory 2, 5 %%)" % (sl / bl))

# (ii) elastic stiffness with the mesh, hinged against rigid plates
kh = {"coarse": k_c}
kr = {}
for mesh in ("coarse", "medium", "fine"):
    if mesh != "coarse":
        kh[mesh] = stiffness(mesh, HINGED, "hinged")[0]
    kr[mesh] = stiffness(mesh, RIGID, "rigid")[0]
if None not in kh.values() and None not in kr.values():
    spread = lambda k: (max(k.values()) - min(k.values())) / (sum(k.values()) / 3)
    print("stiffness P/delta (N/mm), coarse / medium / fine: hinged %s, rigid %s; beam theory with shear %.1f"
          % (" / ".join("%.1f" % kh[m] for m in ("coarse", "medium", "fine")),
             " / ".join("%.1f" % kr[m] for m in ("coarse", "medium", "fine")), k_theory))
    check(spread(kh) < 0.3 * spread(kr),
          "hinged plates: stiffness spread %.2f %% over the meshes, under 0.3x the rigid plates' %.2f %%"
          % (100 * spread(kh), 100 * spread(kr)))
    check(abs(kh["fine"] / k_theory - 1) < abs(kr["fine"] / k_theory - 1),
          "hinged fine mesh closer to beam theory (%.1f vs rigid %.1f, theory %.1f N/mm)"
          % (kh["fine"], kr["fine"], k_theory))

# (iv) opening control (indirect displacement control, IMPL-EX) through the cracking with hinged
# plates, coarse mesh, to 0.5 mm: the constraint holds on that path too (no plate moment at any
# step) and the peak matches plate control (336.5 N at 0.3125 um steps, results/four_point_bending.md)
PLATES_05 = ["Boundary conditions/Fixed=", "Boundary conditions/Prescribed displacement=",
             "Boundary conditions/Hinged plate=load: y = -5e-4; support_left: y = 0, pin x; support_right: y = 0"]
rc, so, se, out = run(PRM, PLATES_05 + [
    "Time integrator/Quasi-static newton/Control=opening",
    "Time integrator/Quasi-static newton/Opening probes=opening_left, opening_right",
    "Time integrator/Quasi-static newton/Opening end=4e-4",
    "Time integrator/Quasi-static newton/Initial step=0.0025",
    "Time integrator/Quasi-static newton/Maximum step=0.0025", "Output/VTU frames=0"],
    out=os.path.join(SCRATCH, "hinged_opening"))
check(rc == 0, "opening control with hinged plates runs (rc=%d) %s" % (rc, se[-300:]))
if rc == 0:
    h, c = history(out)
    P = [-x * B for x in c["reaction_load_y"]]
    lam = c["load_factor"]
    worst = max(abs(c["hinge_%s_moment" % n][k]) / max(1e-300, abs(c["reaction_load_y"][k]) * 1.25e-3 / 2)
                for n in ("load_1", "load_2", "support_left", "support_right") for k in range(1, len(P)))
    check(lam[-1] > 1 - 1e-9, "opening control reaches the plate displacement (load factor %.4f)" % lam[-1])
    check(worst < 1e-8, "no plate moment along the opening-control path (largest %.2e of R w/2)" % worst)
    check(abs(max(P) / 336.5 - 1) < 0.03, "peak %.1f N within 3 %% of plate control (336.5 N)" % max(P))

# (iii) refusals
rc, so, se, out = run(PRM, HINGED + ["Time integrator/Model name=explicit central difference",
                                     "Time integrator/Explicit central difference/End time=1e-6",
                                     "Output/VTU frames=0"], out=os.path.join(SCRATCH, "hinged_explicit"))
check(rc == 2 and "Hinged plate" in so + se and "quasi-static newton" in so + se and not os.path.exists(out),
      "explicit integrator refused with exit 2 naming the parameter, nothing written (rc=%d): %s"
      % (rc, (so + se).strip().splitlines()[-1][:200] if (so + se).strip() else ""))
rc, so, se, out = run(PRM, ["Boundary conditions/Hinged plate=load: y = -1e-5",
                            "Boundary conditions/Prescribed displacement=load: y = -1e-5"] + ONE_STEP,
                      out=os.path.join(SCRATCH, "hinged_conflict"))
check(rc == 2 and "Hinged plate" in so + se and "load" in so + se and not os.path.exists(out),
      "a hinged boundary that is also prescribed is refused, nothing written (rc=%d)" % rc)
if shutil.which("mpirun"):
    # (v) several ranks: the plates are gathered on every rank, so a plate split between ranks is
    # one constraint. Fine mesh, 3 ranks (a loading plate's nodes lie on two ranks there): the
    # elastic step gives the one-rank reactions and rotations; coarse mesh, 2 ranks, through the
    # cracking to 0.25 mm with rescaling: the same load curve and dissipation.
    def last(out, keys):
        h, c = history(out)
        return [c[k][-1] for k in keys]
    keys = ["reaction_load_y", "reaction_support_left_y", "hinge_load_1_rotation", "hinge_support_right_rotation"]
    runs = {}
    for n in (1, 3):
        rc, so, se, out = run(PRM, ["Scene/Four point bending/Mesh=fine"] + HINGED + ONE_STEP, ranks=n,
                              out=os.path.join(SCRATCH, "hinged_fine_np%d" % n))
        check(rc == 0, "fine mesh, hinged, %d rank(s) (rc=%d) %s" % (n, rc, se[-300:]))
        runs[n] = last(out, keys) if rc == 0 else None
    if None not in runs.values():
        worst = max(abs(a - b) / abs(a) for a, b in zip(runs[1], runs[3]))
        check(worst < 1e-9, "fine mesh, 3 ranks = 1 rank: reactions and plate rotations to %.1e (1e-9)" % worst)
    CRACK = ["Boundary conditions/Fixed=", "Boundary conditions/Prescribed displacement=",
                          "Boundary conditions/Hinged plate=load: y = -2.5e-4; support_left: y = 0, pin x; support_right: y = 0",
                          "Material model/Orthotropic damage/Regularization=rescaling",
                          "Time integrator/Quasi-static newton/Initial step=0.01",
                          "Time integrator/Quasi-static newton/Maximum step=0.01", "Output/VTU frames=0"]
    curves = {}
    for n in (1, 2):
        rc, so, se, out = run(PRM, CRACK, ranks=n, out=os.path.join(SCRATCH, "hinged_crack_np%d" % n))
        check(rc == 0, "coarse mesh through the cracking, %d rank(s) (rc=%d) %s" % (n, rc, se[-300:]))
        if rc == 0:
            h, c = history(out)
            curves[n] = (c["reaction_load_y"], c["dissipated"][-1])
    if len(curves) == 2:
        P1, P2 = curves[1][0], curves[2][0]
        peak = max(abs(x) for x in P1)
        dev = max(abs(a - b) for a, b in zip(P1, P2)) / peak
        check(len(P1) == len(P2) and dev < 1e-9 and curves[1][1] > 0 and
              abs(curves[1][1] - curves[2][1]) <= 1e-9 * curves[1][1],
              "coarse, cracked, 2 ranks = 1 rank: load curve to %.1e of the peak, dissipation %.9g / %.9g J/m"
              % (dev, curves[1][1], curves[2][1]))
    rc, so, se, out = run(PRM, ["Boundary conditions/Hinged plate=load: y = -1e-5",
                                "Boundary conditions/Prescribed displacement=load: y = -1e-5"] + ONE_STEP,
                          ranks=2, out=os.path.join(SCRATCH, "hinged_conflict_mpi"))
    check(rc == 2 and "Hinged plate" in so + se and "load" in so + se and not os.path.exists(out),
          "on two ranks too, a hinged boundary that is also prescribed is refused, nothing written (rc=%d)" % rc)
finish()
