"""Target schedules a(t) of the paper's closed-loop experiments (its Sec. III), the
open loop's held pairs (a, b), and the registry of closed-loop experiments.

An experiment (:class:`Experiment`) is its schedule class (whose declared fields are its
options), its duration, its help, whether the protocol sweeps tau for it, and its
script. ``relnet run KIND``, :func:`make_schedule`, the protocol
(:mod:`relnet.study.experiments`) and the figures read it; a new experiment is its
schedule and one :func:`register_experiment` call.
"""
import math
from dataclasses import dataclass, fields
from typing import Any, Dict, Optional, Sequence, Tuple

import numpy as np

from relnet.chip.quantities import require_unit_interval
from relnet.errors import UsageError
from relnet.params import check_declared, flag_of, param

#: The latest onset (and the longest period) a schedule may have: a trial's longest run.
MAX_ONSET_S = 3600.0


@dataclass
class Step:
    """``start`` until ``onset_s``, then ``end``."""

    start: float = param(0.3, "--from", "target before the step (the paper's 0.3)",
                         low=0.0, high=1.0, metavar="A0")
    end: float = param(0.85, "--to", "target after the step (the paper's 0.85)",
                       low=0.0, high=1.0, metavar="A1")
    onset_s: float = param(1.0, "--onset", "when the target steps", unit="s", low=0.0,
                           high=MAX_ONSET_S, metavar="S")
    kind: str = "step"

    def __post_init__(self):
        check_declared(self)
        if self.start == self.end:
            raise UsageError(f"{flag_of(self, 'start')} and {flag_of(self, 'end')} are both "
                             f"{self.start}: no step")

    def __call__(self, t):
        return self.end if t >= self.onset_s else self.start

    def step(self) -> Tuple[float, float, float]:
        """``(start, end, until)``: the step the rise, overshoot and settling are
        measured on, over the times before ``until``."""
        return self.start, self.end, math.inf


@dataclass
class Hold:
    """A constant target: the loop held at zero error (the integrator's drift)."""

    level: float = 0.5
    onset_s: float = 0.0
    kind: str = "hold"

    def __post_init__(self):
        require_unit_interval(self.level, "hold level")

    def __call__(self, t):
        return self.level


@dataclass
class DiscretePursuit:
    """The paper's discrete target pursuit: 0.3, 0.85 at 10 s, back to 0.3 at 16 s."""

    levels: tuple = (0.3, 0.85, 0.3)
    switch_s: tuple = (10.0, 16.0)
    kind: str = "dtp"

    def __post_init__(self):
        for k, v in enumerate(self.levels):
            require_unit_interval(v, f"level {k}")
        if len(self.switch_s) != len(self.levels) - 1 or list(self.switch_s) != sorted(self.switch_s):
            raise UsageError(f"switch times {self.switch_s}: need one increasing time per "
                             f"change of level")

    @property
    def onset_s(self):
        return self.switch_s[0]

    def step(self) -> Tuple[float, float, float]:
        """The first change of level, measured until the second."""
        return self.levels[0], self.levels[1], self.switch_s[1]

    def __call__(self, t):
        return self.levels[int(np.searchsorted(self.switch_s, t, side="right"))]


@dataclass
class Sine:
    """``centre + amplitude * sin(2 pi t / period)``."""

    period_s: float = param(12.0, "--period", "period of the target", unit="s",
                            low=0.0, low_open=True, high=MAX_ONSET_S, metavar="S")
    centre: float = 0.5
    amplitude: float = 0.3
    onset_s: float = 0.0
    kind: str = "sine"

    def __post_init__(self):
        check_declared(self)
        require_unit_interval(self.centre - self.amplitude, "sine minimum")
        require_unit_interval(self.centre + self.amplitude, "sine maximum")

    def __call__(self, t):
        return self.centre + self.amplitude * math.sin(2 * math.pi * t / self.period_s)


@dataclass
class HeldPairs:
    """The open loop's schedule: each ``(a, b)`` of ``points`` held for ``hold_s``, one
    after another; ``a(t)`` is the target, :meth:`b` the value B's generators encode in
    place of the plant's position (``None``: that population's generators are silent)."""

    points: Sequence[Tuple[Optional[float], Optional[float]]]
    hold_s: float
    onset_s: float = 0.0
    kind: str = "held"

    def __post_init__(self):
        self.points = tuple(tuple(None if v is None else float(v) for v in pair)
                            for pair in self.points)
        for pair in self.points:
            for name, v in zip("ab", pair):
                if v is not None:
                    require_unit_interval(v, name)

    def silent(self):
        """Whether some pair holds a population's generators silent."""
        return any(v is None for pair in self.points for v in pair)

    @property
    def duration_s(self):
        return len(self.points) * self.hold_s

    def index(self, t):
        """The index of the pair held at ``t`` (s from the schedule's start)."""
        return min(int(t / self.hold_s + 1e-9), len(self.points) - 1)

    def __call__(self, t):
        return self.points[self.index(t)][0]

    def b(self, t):
        return self.points[self.index(t)][1]


@dataclass(frozen=True)
class Experiment:
    """A closed-loop experiment.

    Attributes
    ----------
    kind : str
        Its name: ``relnet run KIND``, the trials' folder and keys.
    schedule : type
        Its target schedule: a dataclass called with ``t`` (s) for the target, with an
        ``onset_s``, whose fields declared with :func:`relnet.params.param` are its
        options; a ``step()`` method, where it has one, gives what the rise, overshoot
        and settling time are measured on (:class:`Step`).
    duration_s : float
        Simulated seconds of a trial by default.
    help : str
        One phrase for ``relnet run --help``.
    sweeps_tau : bool
        Whether the protocol runs the tau sweep at Kp 150 beside the Kp sweep.
    script : str
        The script in ``experiments/`` that runs its protocol (for messages).
    on_command_line : bool
        Whether ``relnet run`` offers it.
    """

    kind: str
    schedule: type
    duration_s: float
    help: str
    sweeps_tau: bool = True
    script: str = ""
    on_command_line: bool = True


EXPERIMENTS: Dict[str, Experiment] = {}


def register_experiment(experiment: Experiment) -> Experiment:
    """Make ``experiment`` one ``relnet run``, the protocol and the figures know."""
    if not isinstance(experiment, Experiment) or not experiment.kind.isidentifier():
        raise TypeError(f"{experiment!r}: an Experiment whose kind is a name")
    EXPERIMENTS[experiment.kind] = experiment
    return experiment


def experiment(kind: str) -> Experiment:
    """The experiment ``kind``, or a UsageError naming those there are."""
    if kind not in EXPERIMENTS:
        raise UsageError(f"unknown experiment {kind!r}: {', '.join(EXPERIMENTS)}")
    return EXPERIMENTS[kind]


for _experiment in (
        Experiment("step", Step, 41.0, "step response", script="step_response"),
        Experiment("dtp", DiscretePursuit, 26.0,
                   "discrete target pursuit (0.3, 0.85 at 10 s, 0.3 at 16 s)",
                   script="discrete_pursuit"),
        Experiment("sine", Sine, 36.0, "sinusoidal pursuit", sweeps_tau=False,
                   script="sine_pursuit"),
        Experiment("hold", Hold, 31.0, "the target held still", on_command_line=False,
                   script="pid")):
    register_experiment(_experiment)

#: Simulated seconds of each of the paper's experiments (the step's RMSE window is the
#: 40 s after onset); an experiment's own is :attr:`Experiment.duration_s`.
DURATIONS = {kind: EXPERIMENTS[kind].duration_s for kind in ("step", "dtp", "sine")}


def make_schedule(kind: str, /, **kw: Any) -> Any:
    """The target schedule of experiment ``kind``, ``kw`` its schedule's fields."""
    cls = experiment(kind).schedule
    unknown = set(kw) - {f.name for f in fields(cls)}
    if unknown:
        raise UsageError(f"experiment {kind!r}: its schedule has no {', '.join(sorted(unknown))}")
    schedule = cls(**kw)
    check_declared(schedule)            # whether or not the schedule checks its own
    return schedule
