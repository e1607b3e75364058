"""The controller: ``scale * (Kp c + Ki i + Kd d)`` as the joint's velocity command, in
Python for the runtime loop and as Brian2 code for the compiled one.

``c`` is the decoded error (Eqs. 2-3). The paper's controller is P: ``i`` and ``d`` are
zero (:class:`NoTerms`). A controller with I and D terms comes from an extension
(:mod:`relnet.network.extensions`; the PID terms are :mod:`relnet.pid`), which feeds
them into the same command.
"""
import math


from relnet.control.rotor import PLANT_MODEL


def p_command(c, kp, scale_deg_s):
    """Velocity command (deg/s) for the decoded error ``c``: ``kp * c * scale_deg_s``; a
    silent C (``c`` nan) carries no error, so the joint holds still rather than guess."""
    return kp * c * scale_deg_s if math.isfinite(c) else 0.0


def pid_command(c, i, d, gains, scale_deg_s):
    """``scale * (Kp c + Ki i + Kd d)`` (deg/s); ``gains`` is ``(kp, ki, kd)``. A silent
    C adds no P term; the I and D terms still act."""
    kp, ki, kd = gains
    return p_command(c, kp, scale_deg_s) + scale_deg_s * (ki * i + kd * d)


class NoTerms:
    """The P controller's I and D terms: none."""

    def read(self, t, c):
        """``{"i": 0, "d": 0}`` at any time."""
        return {"i": 0.0, "d": 0.0}


#: The controller: the plant's state plus the decoder's sums and the P command.
CONTROLLER_MODEL = PLANT_MODEL + """
num : 1
den : 1
c : 1
silent : 1
kp : 1 (shared, constant)
ki : 1 (shared, constant)
kd : 1 (shared, constant)
i_term : 1
d_term : 1
scale : Hz (shared, constant)      # rad/s of joint velocity per unit of Kp * c
tau_trace : second (shared, constant)
noise_seed : integer (shared, constant)
"""
#: Paper Eq. 3 and the command; a silent C carries no error (no P term).
DECODE = """
silent = int(den <= 0)
c = (2 * num / (den + silent) / c_span - 1) * (1 - silent)
command = (kp * c + ki * i_term + kd * d_term) * scale
"""
