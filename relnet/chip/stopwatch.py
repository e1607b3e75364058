"""A compiled program that stops at a run argument's time step: one program runs
simulations of every length up to the one it was built for (Brian2's cpp_standalone
device; :mod:`relnet.chip.program_build`)."""

from __future__ import annotations

from typing import Any

import numpy as np
from brian2 import NeuronGroup, check_units, implementation, ms


#: Ends the program's run after the time step ``last`` (Brian2's stop flag, which its
#: own Ctrl-C handler sets): a trial ends at its own duration, a run argument, so trials
#: of every length up to the program's capacity share one program.
STOP_CODE = """
static inline double stop_after(const int64_t step, const int64_t last)
{
    if (step >= last)
        Network::_globally_stopped = true;
    return step >= last;
}
"""


@implementation("cpp", STOP_CODE)
@check_units(step=1, last=1, result=1)
def stop_after(step: Any, last: Any) -> Any:
    raise NotImplementedError("stop_after runs in a compiled program only")


def make_stopwatch(dt_ms: float) -> NeuronGroup:
    """A one-row group that stops the run after its time step ``last_step`` (a run
    argument), at the end of that step, after every other object of it."""
    watch = NeuronGroup(1, "last_step : integer (constant)\nstopped : 1",
                        dt=dt_ms * ms, name="stopwatch",
                        namespace={"stop_after": stop_after})
    watch.run_regularly("stopped = stop_after(t_in_timesteps, last_step)", when="end",
                        order=100, name="stop")
    return watch


def steps_of(duration_s: float, dt_s: float) -> int:
    """The time steps Brian2's ``run(duration_s)`` takes at ``dt_s``
    (:meth:`brian2.Clock._calc_timestep`: rounded if within 1e-4 of a step, else up)."""
    steps = int(np.round(duration_s / dt_s))
    if abs(steps * dt_s - duration_s) <= 1e-4 * dt_s:
        return steps
    return int(np.ceil(duration_s / dt_s))
