"""The closed loop on Brian2's runtime device: target and encoder -> relational network ->
decoded error -> P command -> plant -> encoder.

Every ``encode_period_s`` (20 ms) the plant advances under the current command, its
encoder is read (b) and the target schedule gives a; both set the generators' rates.
Every ``decode_period_s`` (60 ms) the traces of C are decoded into ``c`` and the joint
is commanded ``Kp * c * scale_deg_s`` deg/s (:mod:`relnet.control.controller`). Both run
as Brian2 ``network_operation`` callbacks.
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING, Any

import numpy as np
from brian2 import second
from brian2 import seed as brian_seed
from tqdm import tqdm

from relnet.chip.device import require_runtime
from relnet.control.controller import NoTerms, command
from relnet.control.pacing import Pacer
from relnet.control.progress import progress_report
from relnet.errors import SimulationError
from relnet.network.encoding import Encoder, TraceDecoder
from relnet.network.extensions import extension
from relnet.network.prepare import build_chip

if TYPE_CHECKING:  # the names of annotations only
    from brian2 import NetworkOperation
    from relnet.control.plant import Plant
    from relnet.control.schedules import Schedule
    from relnet.control.settings import LoopSettings
    from relnet.network.builder import Built
    from relnet.network.run_chip import RunChip


def _plant_of(schedule: Schedule, settings: LoopSettings) -> Plant:
    """The settings' plant at ``settings.start`` (or the first target)."""
    start = settings.start if settings.start is not None else schedule(0.0)
    return settings.plant.make(start, schedule)


class _Loop:
    """The two callbacks of one trial and what they record."""

    def __init__(self, built: Built, schedule: Schedule, settings: LoopSettings,
                 plant: Plant | None = None) -> None:
        self.built, self.schedule, self.settings = built, schedule, settings
        self.plant = plant or _plant_of(schedule, settings)
        self.plant.attach(built)
        self.encoder = Encoder(built, settings.n, settings.rate_max_hz)
        self.decoder = TraceDecoder(built.spikes, built.neuron_slices["C"], settings.tau_s,
                                    rule=settings.trace_rule)
        provider = extension(settings.controller)
        self.terms = (NoTerms() if provider is None
                      else provider.runtime_terms(settings, built))
        #: each term the command adds, and its gain (none for P)
        self.gains = settings.term_gains()
        #: with --realtime, what holds each event until its wall time
        self.pacer = Pacer() if settings.realtime else None
        self.rec = {"t": [], "target": [], "position": [], "t_dec": [], "c": [],
                    "command": [], **{term: [] for term in self.gains}}
        self.plant_t = 0.0

    def now(self) -> float:
        return float(self.built.network.t / second)

    def sense(self) -> None:
        t = self.now()
        if self.pacer is not None:
            self.pacer.wait(t, self.settings.encode_period_s)
        self.plant.advance(t - self.plant_t)
        self.plant_t = t
        a, b = self.schedule(t), self.plant.position()
        if not math.isfinite(b):
            raise SimulationError(f"at t = {t:.3f} s the plant reported position {b!r}: "
                                  f"its state is not finite")
        # the encoder reads within the joint's range; a plant overshooting its own
        # limits by a rounding error is read at the limit
        self.encoder.set(self.built.trim.encode(a), min(1.0, max(0.0, b)))
        self.encoder.apply()
        for key, value in (("t", t), ("target", a), ("position", b)):
            self.rec[key].append(value)

    def act(self) -> None:
        t = self.now()
        if self.pacer is not None:
            self.pacer.wait(t, self.settings.decode_period_s)
        c = self.decoder.read(t)
        terms = self.terms.read(t, c)
        velocity = command(c, self.settings.kp, terms, self.gains,
                           self.settings.scale_deg_s * self.built.trim.gain)
        self.plant.command(velocity)
        for key, value in (("t_dec", t), ("c", c), ("command", velocity),
                           *((term, terms[term]) for term in self.gains)):
            self.rec[key].append(value)

    def operations(self) -> list[NetworkOperation]:
        s = self.settings
        return [self.built.every(s.encode_period_s, self.sense, when="start",
                                 name="loop_sense"),
                self.built.every(s.decode_period_s, self.act, when="end", name="loop_act")]


class TrialStopped(SimulationError):
    """A trial that had to stop (a plant that diverged or stopped answering), with the
    series it recorded until then (``partial``), for the caller to keep."""

    def __init__(self, message: str, partial: dict[str, np.ndarray]) -> None:
        super().__init__(message)
        self.partial = partial


def run_runtime(schedule: Schedule, settings: LoopSettings, chip: RunChip | None,
                plant: Plant | None = None, progress: bool = True,
                built: Built | None = None) -> tuple[dict[str, Any], dict[str, Any], float]:
    """Run one closed-loop trial on the runtime device, on ``chip`` (a
    :class:`~relnet.network.run_chip.RunChip`) or on the network ``built`` from one (see
    :func:`relnet.control.closed_loop.run_closed_loop`); return its series, the
    engine's own measures and the seconds spent in ``Network.run``."""
    require_runtime("the closed loop")
    if built is None:
        assert chip is not None, "a trial runs on a chip or on the network built from one"
        built = build_chip(chip)
    # after the build: a calibration there draws Poisson spikes of its own
    brian_seed(settings.seed)
    made = plant is None                  # a plant the loop makes, the loop lets go
    plant = plant or _plant_of(schedule, settings)
    try:
        return _run(_Loop(built, schedule, settings, plant), schedule, progress)
    finally:
        if made:
            plant.close()


def _run(loop: _Loop, schedule: Schedule, progress: bool
         ) -> tuple[dict[str, Any], dict[str, Any], float]:
    """:func:`run_runtime`'s run of ``loop``: its series, measures and run seconds."""
    built, settings = loop.built, loop.settings
    ops = loop.operations()
    built.network.add(*ops)
    total = settings.duration_s
    bar = tqdm(total=total, desc=f"{schedule.kind} Kp={settings.kp:g} tau={settings.tau_s:g}",
               unit="sim s", disable=not progress, leave=False,
               bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} sim s [{elapsed}<{remaining}]")
    tick = time.perf_counter()
    try:
        # one run, with a progress callback: running in one-second chunks for the bar
        # paid Network.run's before_run (code objects, spike queues) every second
        built.network.run(total * second, report_period=1 * second,
                          report=progress_report(bar, total) if progress else None)
    except SimulationError as err:
        raise TrialStopped(str(err), {k: np.asarray(v, dtype=float)
                                      for k, v in loop.rec.items()}) from None
    finally:
        bar.close()
        built.network.remove(*ops)
    run_wall = time.perf_counter() - tick
    series: dict[str, Any] = {k: np.asarray(v, dtype=float) for k, v in loop.rec.items()}
    series["built"] = built
    # read once, as the compiled engine's are: the series holds the run's spikes
    series["spike_t"], series["spike_i"] = np.asarray(built.spikes.t_), np.asarray(built.spikes.i_)
    paced = loop.pacer.measures() if loop.pacer is not None else {}
    return series, {"saturated_fraction": loop.plant.saturated_fraction(), **paced}, run_wall
