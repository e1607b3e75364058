"""How a trial's run parameters reach the compiled program.

Every declared field of stage ``run`` (:func:`relnet.params.staged`) of a trial's
settings reaches the program one way: as the run arguments :data:`AS_RUN` gives it, or
through the chip (:data:`THROUGH_CHIP`: its parameter arrays and CAM counts, which
:meth:`~relnet.control.compiled.program.CompiledLoop.run_args` writes). A run parameter
neither names is refused, naming the runtime engine, rather than left out of the
program; a new one is a line here. How a trial is run (its engine, its length's limit,
its pace) is of stage ``study``, none of the program's. The plant's parameters come
from its settings (:meth:`~relnet.control.plant.PlantSettings.compiled_values`), the
terms' gains and readers from the controller's extension.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, NamedTuple

from brian2 import Hz, second

from relnet.chip.stopwatch import steps_of
from relnet.control.yaw import YawParameters
from relnet.errors import UsageError
from relnet.params import RUN, staged

if TYPE_CHECKING:  # the names of annotations only
    from relnet.control.settings import LoopSettings
    from relnet.network.run_chip import RunChip


class Trial(NamedTuple):
    """One trial as its run arguments see it: its settings and chip, where the head
    starts (normalised) and whether B holds a schedule of its own (the open loop)."""

    settings: LoopSettings
    chip: RunChip
    start: float
    open_loop: bool


#: Each run parameter's run arguments: ``(program, trial)`` to ``{variable: value}``
#: (``program`` a :class:`~relnet.control.compiled.program.CompiledLoop`).
AS_RUN: dict[str, Callable[[Any, Trial], dict[Any, Any]]] = {
    "seed": lambda p, t: {p.controller.noise_seed: int(t.settings.seed)},
    "rate_max_hz": lambda p, t: {p.generators.rate_max: t.settings.rate_max_hz * Hz},
    # the open loop commands nothing: the plant stays where it is
    "kp": lambda p, t: {p.controller.kp: 0.0 if t.open_loop else float(t.settings.kp)},
    "tau_s": lambda p, t: {p.controller.tau_trace: t.settings.tau_s * second},
    "duration_s": lambda p, t: {p.stopwatch.last_step: steps_of(
        t.settings.duration_s, p.structure.dt_ms * 1e-3) - 1},
    # the command's gain as the calibration's trim has it
    "scale_deg_s": lambda p, t: {p.controller.scale: math.radians(t.settings.scale_deg_s)
                                 * t.chip.trim.gain * Hz},
    "start": lambda p, t: {p.controller.theta: math.radians(YawParameters().angle(t.start))},
}
#: Run parameters the program takes through the chip it runs on.
THROUGH_CHIP = ("mismatch", "chip_seed", "calibration")


def run_values(program: Any, trial: Trial) -> dict[Any, Any]:
    """The run arguments of ``trial``'s run parameters (see the module's docstring)."""
    values: dict[Any, Any] = {}
    for name in staged(trial.settings, RUN):
        if name in AS_RUN:
            values.update(AS_RUN[name](program, trial))
        elif name not in THROUGH_CHIP:
            raise UsageError(f"{trial.settings.flag(name)}: the compiled program has no "
                             f"run argument for it; use --engine runtime")
    return values
