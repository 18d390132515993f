"""Shared by the hinged-plate tests of the four-point beam (hinged.py, spreader.py): the prm, the
thickness, the elastic test displacement, one load step, and the hinged-plate lines."""
from fracas_test import prm_path

B = 0.015  # thickness (m): forces in history.csv are per unit thickness
DELTA = 2e-5  # elastic test displacement (m): the first damage needs about 80 N, this is about 45 N
PRM = prm_path("prm", "four_point_bending.prm")
ONE_STEP = ["Time integrator/Quasi-static newton/Initial step=1",
            "Time integrator/Quasi-static newton/Maximum step=1",
            "Time integrator/Quasi-static newton/Minimum step=1", "Output/VTU frames=0"]


def hinged_plates(delta, load_extra=""):
    """The bonded plates replaced by hinged ones: the loading plates' mean (or, with load_extra
    ', spreader b', the pivot) down by delta, support_left pinned in x."""
    return ["Boundary conditions/Fixed=", "Boundary conditions/Prescribed displacement=",
            "Boundary conditions/Hinged plate=load: y = %g%s; support_left: y = 0, pin x; support_right: y = 0"
            % (-delta, load_extra)]
