"""What a bias current can be on the chip: the one check every bias passes.

A bias is made by the bias generator as ``coarse_max[coarse] * fine / (fine_steps - 1)``,
times the factor of the transistor that makes it where the chip's generator has them
(DYNAP-SE2: a scale per bias, and P-type transistors with their own coarse ranges), and
lives in a circuit that leaks ``I0`` (the profile's leakage floor). So a bias is one
the chip can make when

- it is not negative and at most the generator's largest current (or 1 uA, the top of
  the subthreshold regime these circuits work in, if that is lower);
- it is above ``I0`` where it sets a time constant, a threshold or a gain: at or below
  the floor the circuit's own leakage sets the current, not the bias. Only the weights
  (``Iw_*``: 0 switches a synapse type off) and the reset current may sit below it;
- a code of the generator gives it within :data:`TOLERANCE` (relative).

:func:`problem` says what is wrong with one bias, or nothing; the profile loader, ``--set``
and the netlist checker all ask it (:meth:`relnet.chip.profiles.Profile.bias_problem`).
"""
from dataclasses import dataclass

from relnet.chip.quantities import format_current

#: Relative error allowed between a bias and the nearest code of the bias generator:
#: half the finest step at the floor on DYNAP-SE1 (15 pA / 255 / 2 = 0.029 pA over
#: 0.5 pA is 5.9 %), so every current above the floor within range has a code.
TOLERANCE = 0.06
#: The top of the subthreshold regime the equations describe.
CURRENT_MAX = 1e-6


@dataclass(frozen=True)
class Generator:
    """The bias generator and the floor a bias lives above (SI values).

    ``coarse_max`` empty means a profile without a generator table (``ideal``): a bias is
    then checked against the floor and :data:`CURRENT_MAX` only. ``coarse_max_p`` are the
    P-type transistors' ranges where they differ; ``transistors`` gives, for the model's
    currents a chip bias sets, ``(current, scale, "N" or "P")``
    (:func:`relnet.chip.bias_names.transistors`); any other current is N-type, scale 1.
    ``fixed`` are the currents the chip's circuit makes without a bias: no code is
    asked of them.
    """

    i0: float
    coarse_max: tuple = ()
    fine_steps: int = 0
    coarse_max_p: tuple = ()
    transistors: tuple = ()
    fixed: tuple = ()

    def of(self, key: str) -> "tuple[float, str]":
        """``(scale, kind)`` of the transistor that makes the model's current ``key``."""
        return next(((s, k) for name, s, k in self.transistors if name == key), (1.0, "N"))

    def ranges(self, scale: float = 1.0, kind: str = "N") -> tuple:
        """The largest current of each coarse range of a bias of this scale and kind."""
        base = self.coarse_max_p if kind == "P" and self.coarse_max_p else self.coarse_max
        return tuple(scale * c for c in base)

    def allowed(self, key: str) -> "tuple[float, float, bool]":
        """``(low, high, low_open)`` of bias ``key``: above the floor (open) for a time
        constant, threshold or gain, from 0 for a weight or the reset."""
        top = self.ranges(*self.of(key))[-1] if self.coarse_max else CURRENT_MAX
        high = min(CURRENT_MAX, top)
        if floor_exempt(key):
            return 0.0, high, False
        return self.i0, high, True

    def allowed_text(self, key: str) -> str:
        """The allowed range of ``key`` in words, e.g. ``"above the leakage floor I0 =
        0.5 pA, up to 1 uA"``."""
        low, high, low_open = self.allowed(key)
        where = "above the leakage floor I0 = " if low_open else "from "
        return f"{where}{format_current(low)}, up to {format_current(high)}"

    def nearest(self, current: float, scale: float = 1.0, kind: str = "N"
                ) -> "tuple[int, int, float]":
        """``(coarse, fine, current)`` of the code nearest ``current``, in the smallest
        coarse range that holds it (the finest resolution), for a transistor of this
        scale and kind."""
        if not self.coarse_max:
            raise ValueError("no bias generator table")
        top, ranges = self.fine_steps - 1, self.ranges(scale, kind)
        for coarse, ceiling in enumerate(ranges):
            if current <= ceiling:
                fine = int(round(current / ceiling * top))
                return coarse, fine, ceiling * fine / top
        return len(ranges) - 1, top, ranges[-1]

    def current(self, coarse: int, fine: int, scale: float = 1.0, kind: str = "N") -> float:
        """The current of code ``(coarse, fine)`` on a transistor of this scale and kind."""
        return self.ranges(scale, kind)[coarse] * fine / (self.fine_steps - 1)


def floor_exempt(key: str) -> bool:
    """True for the biases that may sit at or below the floor: the weights and the reset."""
    return key.startswith("Iw_") or key == "Ireset"


def problem(key: str, value: float, generator: Generator) -> "str | None":
    """What keeps the chip from making bias ``key`` at ``value`` (ampere), in one
    sentence that gives the allowed range and the nearest code; ``None`` if it can."""
    low, high, low_open = generator.allowed(key)
    if value != value:
        return f"not a number; allowed {generator.allowed_text(key)}"
    if value < 0:
        return "a current cannot be negative"
    below = value <= low if low_open else value < low
    if below or value > high:
        why = ("at or below the leakage floor: the circuit leaks more than that"
               if below else "above what the bias generator and the circuit make")
        return f"{why}; allowed {generator.allowed_text(key)}"
    if generator.coarse_max and value > 0 and key not in generator.fixed:
        coarse, fine, code = generator.nearest(value, *generator.of(key))
        if abs(code - value) > TOLERANCE * value:
            return (f"no bias code within {TOLERANCE:.0%}: the nearest is coarse {coarse}, "
                    f"fine {fine} = {format_current(code)}")
    return None
