"""Shared by the hinged-plate tests of the four-point beam (hinged.py, spreader.py, error_control.py,
imperfection.py): the prm, the thickness, the elastic test displacement, one load step, the
hinged-plate lines, the fixed base step and opening + error control, and one run's load."""
import numpy as np

from fracas_test import check, history, prm_path, run, summary

B = 0.015  # thickness (m): forces in history.csv are per unit thickness
DELTA = 2e-5  # elastic test displacement (m): the first damage needs about 80 N, this is about 45 N
PRM = prm_path("prm", "four_point_bending.prm")
QS = "Time integrator/Quasi-static newton/"
STEP = 0.000625  # of the 0.5 mm range: 0.3125 um
FIXED_STEP = [QS + "Initial step=%g" % STEP, QS + "Maximum step=%g" % STEP, QS + "Minimum step=1e-7"]
OPENING_ERROR_CONTROL = [QS + "Control=opening", QS + "Opening probes=opening_left, opening_right",
                         QS + "Opening end=1e-3", QS + "IMPL-EX error tolerance=0.05"]
ONE_STEP = ["Time integrator/Quasi-static newton/Initial step=1",
            "Time integrator/Quasi-static newton/Maximum step=1",
            "Time integrator/Quasi-static newton/Minimum step=1", "Output/VTU frames=0"]


def hinged_plates(delta, load_extra=""):
    """The bonded plates replaced by hinged ones: the loading plates' mean (or, with load_extra
    ', spreader b', the pivot) down by delta, support_left pinned in x."""
    return ["Boundary conditions/Fixed=", "Boundary conditions/Prescribed displacement=",
            "Boundary conditions/Hinged plate=load: y = %g%s; support_left: y = 0, pin x; support_right: y = 0"
            % (-delta, load_extra)]


def run_load(name, sets, out):
    """Runs the beam with sets into out; checks the exit status. Returns (summary, history
    columns, load P in N at every step), or None when the run failed."""
    rc, so, se, out = run(PRM, sets, out=out)
    check(rc == 0, "%s runs (rc=%d) %s" % (name, rc, se[-300:]))
    if rc:
        return None
    h, c = history(out)
    return summary(out), c, -np.asarray(c["reaction_load_y"]) * B

