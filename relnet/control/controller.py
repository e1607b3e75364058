"""The controller: ``scale * (Kp c + sum of gain * term)`` as the joint's velocity
command, in Python for the runtime loop and as Brian2 code for the compiled one.

``c`` is the decoded error (Eqs. 2-3). The paper's controller is P: no terms
(:class:`NoTerms`). A controller with terms comes from an extension
(:mod:`relnet.network.extensions`; the I and D terms are :mod:`relnet.pid`), whose
settings name the terms and their gains; they enter the same command, and the core names
none of them.
"""
import math
from typing import Dict, Iterable

from relnet.control.rotor import PLANT_MODEL


def p_command(c: float, kp: float, scale_deg_s: float) -> float:
    """Velocity command (deg/s) for the decoded error ``c``: ``kp * c * scale_deg_s``; a
    silent C (``c`` nan) carries no error, so the joint holds still rather than guess."""
    return kp * c * scale_deg_s if math.isfinite(c) else 0.0


def command(c: float, kp: float, terms: Dict[str, float], gains: Dict[str, float],
            scale_deg_s: float) -> float:
    """``scale * (Kp c + sum of gain * term)`` (deg/s) over the terms of ``gains``, in
    their order. A silent C adds no P term; the other terms still act."""
    return p_command(c, kp, scale_deg_s) + scale_deg_s * sum(
        gain * terms[name] for name, gain in gains.items())


class NoTerms:
    """The P controller's terms: none."""

    def read(self, t: float, c: float) -> Dict[str, float]:
        """``{}`` at any time."""
        return {}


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
#: Paper Eq. 3 and the command; a silent C carries no error (no P term). ``{terms}``:
#: each term's ``+ k<term> * <term>_term`` (:func:`decode`).
DECODE = """
silent = int(den <= 0)
c = (2 * num / (den + silent) / c_span - 1) * (1 - silent)
command = (kp * c{terms}) * scale
"""


def controller_model(terms: Iterable[str]) -> str:
    """:data:`CONTROLLER_MODEL` with each term's value and gain."""
    return CONTROLLER_MODEL + "".join(f"{t}_term : 1\nk{t} : 1 (shared, constant)\n"
                                      for t in terms)


def decode(terms: Iterable[str]) -> str:
    """:data:`DECODE` with each term added to the command."""
    return DECODE.format(terms="".join(f" + k{t} * {t}_term" for t in terms))
