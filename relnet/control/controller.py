"""The P controller: the decoded error times Kp times the one free scale, as the joint's
velocity command; in Python for the runtime loop and as Brian2 code for the compiled one.
"""
import math

from relnet.control.plant import PLANT_MODEL


def p_command(c, kp, scale_deg_s):
    """Velocity command (deg/s) for the decoded error ``c``: ``kp * c * scale_deg_s``; a
    silent C (``c`` nan) carries no error, so the joint holds still rather than guess."""
    return kp * c * scale_deg_s if math.isfinite(c) else 0.0


#: The controller: the plant's state plus the decoder's sums and the P command.
CONTROLLER_MODEL = PLANT_MODEL + """
num : 1
den : 1
c : 1
silent : 1
kp : 1 (shared, constant)
scale : Hz (shared, constant)      # rad/s of joint velocity per unit of Kp * c
tau_trace : second (shared, constant)
noise_seed : integer (shared, constant)
"""
#: Paper Eq. 3 and the P command; a silent C carries no error, so the joint holds still.
DECODE = """
silent = int(den <= 0)
c = (2 * num / (den + silent) / c_span - 1) * (1 - silent)
command = kp * c * scale
"""
