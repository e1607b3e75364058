"""The host's share of a chip's calibration: the target encoded so that the loop rests on
it, and the command's gain.

A P loop on a joint commanded in velocity rests where the decoded c is zero. On a
mismatched chip that is not where the head is on target: the zero crossing of c(a, b)
sits a few hundredths off b = a, by an amount that changes along a (it changes sign on
every chip measured, docs/notes/rest-on-target.md). What the chip offers to move it
(a hidden neuron's CAM count towards C, 0, 1 or 2 entries) moves it in steps larger
than the offset, so the zero is set where the target enters the chip: the generators of
A encode, for a target ``a``, the value ``encoded(a)`` at which the calibration measured
the loop to rest on ``a`` (:mod:`relnet.network.calibration_rest`). The gain scales the
command so that the slope of c across the diagonal is the same on every chip.

:data:`NO_TRIM` is the identity: a raw chip, or a calibration that measured none.
"""
from dataclasses import dataclass
from typing import Tuple

import numpy as np

from relnet.errors import UsageError


@dataclass(frozen=True)
class RestTrim:
    """The value A encodes for each target, and the command's gain.

    Attributes
    ----------
    targets : tuple of float
        Increasing targets in [0, 1] at which the trim was measured.
    encoded : tuple of float
        The value encoded for each target (between the targets, interpolated; beyond
        the first and last, the offset at that end is kept).
    gain : float
        What every command is multiplied by (1: none).
    """

    targets: Tuple[float, ...] = (0.0, 1.0)
    encoded: Tuple[float, ...] = (0.0, 1.0)
    gain: float = 1.0

    def __post_init__(self) -> None:
        t, e = np.asarray(self.targets, float), np.asarray(self.encoded, float)
        if t.shape != e.shape or t.ndim != 1 or t.size < 2:
            raise UsageError(f"a rest trim needs as many encoded values as targets, at "
                             f"least 2 (got {t.size} and {e.size})")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(e)) and np.all(np.diff(t) > 0)
                and t[0] >= 0 and t[-1] <= 1 and np.all((e >= 0) & (e <= 1))):
            raise UsageError("a rest trim's targets must increase within [0, 1] and its "
                             "encoded values lie in [0, 1]")
        if not (np.isfinite(self.gain) and 0.5 <= self.gain <= 2.0):
            raise UsageError(f"a rest trim's gain {self.gain!r}: must be in [0.5, 2]")

    @property
    def is_identity(self) -> bool:
        """True when it changes nothing."""
        return self.gain == 1.0 and np.allclose(self.targets, self.encoded, atol=0.0)

    def encode(self, target: float) -> float:
        """The value A encodes for ``target`` (in [0, 1])."""
        t, e = np.asarray(self.targets), np.asarray(self.encoded)
        if target <= t[0]:
            value = target + e[0] - t[0]
        elif target >= t[-1]:
            value = target + e[-1] - t[-1]
        else:
            value = float(np.interp(target, t, e))
        return float(min(1.0, max(0.0, value)))

    def worst_shift(self) -> float:
        """The largest shift of an encoded value from its target, over the targets."""
        return float(np.max(np.abs(np.subtract(self.encoded, self.targets))))

    def recorded(self) -> dict:
        """What a trial records of it: the command's gain and the largest shift of the
        target's encoding (1 and 0 on a raw chip)."""
        return {"trim_gain": float(self.gain), "trim_worst_shift": self.worst_shift()}

    def to_json(self) -> dict:
        return {"targets": [float(x) for x in self.targets],
                "encoded": [float(x) for x in self.encoded], "gain": float(self.gain)}


NO_TRIM = RestTrim()
