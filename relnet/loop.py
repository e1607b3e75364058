"""The closed loop: target and encoder -> relational network -> decoded error -> P command
-> plant -> encoder.

Every ``encode_period_s`` (20 ms) the plant advances under the current command, its
encoder is read (b) and the target schedule gives a; both set the generators' rates.
Every ``decode_period_s`` (60 ms) the traces of C are decoded into ``c`` and the joint
is commanded ``Kp * c * SCALE_DEG_S`` deg/s. Both run as Brian2 ``network_operation``
callbacks, in runtime mode.

``SCALE_DEG_S`` is the one free scale of the reproduction: the paper multiplies the
decoded error by Kp without units. It was calibrated once, on the dynapse1_mm10 chip
(seed 1), so that Kp = 50 at tau = 0.75 s gives the paper's rise time of 1.92 s
(2.64 deg/s gave 1.74 s, 1.8 deg/s gave 2.36 s), and is left alone for every other
setting (see the README).
"""
import math
import time
from dataclasses import asdict, dataclass, field

import numpy as np
from brian2 import second
from brian2 import seed as brian_seed
from tqdm import tqdm

from relnet import metrics
from relnet.builder import DEFAULT_DT_MS
from relnet.encoding import TraceDecoder, check_trace_rule
from relnet.errors import SimulationError, UsageError
from relnet.quantities import require_positive, require_unit_interval, require_whole_steps
from relnet.openloop import Encoder, prepare, progress_report
from relnet.plant import PymunkYaw

#: deg/s of joint velocity per unit of Kp * c (calibrated once; see module docstring).
SCALE_DEG_S = 2.3

#: How a loop runs: ``runtime`` (network_operations with the pymunk plant, the
#: reference) or ``standalone`` (plant, encoder and decoder as Brian2 code, compiled
#: with the network into one program; see :mod:`relnet.standalone`).
ENGINES = ("runtime", "standalone")


@dataclass
class Step:
    """``start`` until ``onset_s``, then ``end``."""

    start: float = 0.3
    end: float = 0.85
    onset_s: float = 1.0
    kind: str = "step"

    def __post_init__(self):
        require_unit_interval(self.start, "--from")
        require_unit_interval(self.end, "--to")
        if self.start == self.end:
            raise UsageError(f"--from and --to are both {self.start}: no step")

    def __call__(self, t):
        return self.end if t >= self.onset_s else self.start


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

    def __call__(self, t):
        return self.levels[int(np.searchsorted(self.switch_s, t, side="right"))]


@dataclass
class Sine:
    """``centre + amplitude * sin(2 pi t / period)``."""

    period_s: float = 12.0
    centre: float = 0.5
    amplitude: float = 0.3
    onset_s: float = 0.0
    kind: str = "sine"

    def __post_init__(self):
        if not (math.isfinite(self.period_s) and self.period_s > 0):
            raise UsageError(f"--period {self.period_s!r}: must be a finite number > 0")
        require_unit_interval(self.centre - self.amplitude, "sine minimum")
        require_unit_interval(self.centre + self.amplitude, "sine maximum")

    def __call__(self, t):
        return self.centre + self.amplitude * math.sin(2 * math.pi * t / self.period_s)


@dataclass
class LoopSettings:
    """Parameters of one closed-loop trial (all recorded with its results)."""

    kp: float = 100.0
    tau_s: float = 0.75
    duration_s: float = 41.0
    profile: str = "dynapse1"
    mismatch: bool = True
    seed: int = 1                    # Poisson noise: trials differ in it
    chip_seed: int = 1               # device mismatch: fixed per chip
    scale_deg_s: float = SCALE_DEG_S
    start: float = None              # initial plant position (default: the first target)
    dt_ms: float = DEFAULT_DT_MS
    encode_period_s: float = 0.02
    decode_period_s: float = 0.06
    n: int = 16
    without: tuple = ()
    rate_max_hz: float = 250.0
    engine: str = "runtime"          # or "standalone": the loop as one compiled program
    trace_rule: str = "exponential"  # or "paper": Eq. 2 read literally (encoding.TRACE_RULES)
    calibrate: bool = False          # trim the hidden layer's weights first (relnet.calibration)
    calibration: str = None          # a calibration file (as in OpenLoopSettings)

    def __post_init__(self):
        if self.engine not in ENGINES:
            raise UsageError(f"--engine {self.engine!r}: one of {', '.join(ENGINES)}")
        if self.calibrate and self.engine != "runtime" and not self.calibration:
            raise UsageError("--calibrate needs --engine runtime: the calibration runs "
                             "Brian2's runtime device; for the compiled loop calibrate "
                             "first (relnet calibrate --save FILE) and give --calibration "
                             "FILE")
        check_trace_rule(self.trace_rule)
        flags = {"kp": "--kp", "tau_s": "--tau", "duration_s": "--duration"}
        for name in ("kp", "tau_s", "duration_s", "scale_deg_s", "dt_ms", "encode_period_s",
                     "decode_period_s", "rate_max_hz"):
            require_positive(getattr(self, name), flags.get(name, name))
        if self.start is not None:
            require_unit_interval(self.start, "start")
        # the encoder and decoder run every so many steps of the network's clock
        for name in ("encode_period_s", "decode_period_s"):
            require_whole_steps(getattr(self, name), self.dt_ms, name)


@dataclass
class LoopResult:
    """Trajectories of one trial and its measures."""

    settings: dict
    schedule: dict
    measures: dict
    series: dict = field(repr=False, default_factory=dict)
    wall_s: float = 0.0
    run_wall_s: float = 0.0          # time inside Network.run (no build, no compile)

    def to_json(self):
        return {**self.measures, "wall_s": self.wall_s,
                "wall_per_sim_s": self.wall_s / self.settings["duration_s"],
                "settings": self.settings, "schedule": self.schedule}


def require_runtime(what):
    """Raise if Brian2's device is a standalone one: it would skip ``network_operation``
    callbacks silently, and the loop (plant, encoder, decoder) would not run at all."""
    from brian2 import get_device
    from brian2.devices.device import RuntimeDevice
    if not isinstance(get_device(), RuntimeDevice):
        raise UsageError(f"{what} runs its plant, encoder and decoder in network_operation "
                         f"callbacks, which Brian2's {type(get_device()).__name__} skips "
                         f"silently; use the runtime device (the default)")


def run_closed_loop(schedule, settings, profile, plant=None, progress=True, built=None):
    """Run one closed-loop trial.

    Parameters
    ----------
    schedule : Step, DiscretePursuit or Sine
        The target a(t).
    settings : LoopSettings
    profile : Profile
    plant : Plant, optional
        Default: a :class:`~relnet.plant.PymunkYaw` starting at ``settings.start`` (or at
        the first target).
    built : Built, optional
        A network from :func:`relnet.openloop.prepare`, used fresh (it must not have run
        yet).

    With ``settings.engine == "standalone"`` the loop runs as a compiled program
    (:func:`relnet.standalone.run_compiled`), which brings its own plant and network.

    Returns
    -------
    LoopResult

    Raises
    ------
    SimulationError
        The plant state or the command became non-finite (says when).
    """
    if settings.engine == "standalone":
        if plant is not None or built is not None:
            raise UsageError("the standalone engine compiles its own plant and network; "
                             "a Python plant or a prebuilt network needs --engine runtime")
        from relnet.standalone import run_compiled
        return run_compiled(schedule, settings, profile, progress=progress)
    require_runtime("the closed loop")
    wall0 = time.perf_counter()
    built = built or prepare(settings, profile, progress=progress)
    # after the build: a calibration there draws Poisson spikes of its own
    brian_seed(settings.seed)
    start = settings.start if settings.start is not None else schedule(0.0)
    plant = plant or PymunkYaw(start=start)
    encoder = Encoder(built, settings.n, settings.rate_max_hz)
    decoder = TraceDecoder(built.spikes, built.neuron_slices["C"], settings.tau_s,
                           rule=settings.trace_rule)
    rec = {"t": [], "target": [], "position": [], "t_dec": [], "c": [], "command": []}
    clock = {"plant_t": 0.0}

    def sense():
        t = float(built.network.t / second)
        plant.advance(t - clock["plant_t"])
        clock["plant_t"] = t
        a, b = schedule(t), plant.position()
        if not math.isfinite(b):
            raise SimulationError(f"at t = {t:.3f} s the plant reported position {b!r}: "
                                  f"its state is not finite")
        # the encoder reads within the joint's range; a plant overshooting its own
        # limits by a rounding error is read at the limit
        encoder.set(a, min(1.0, max(0.0, b)))
        encoder.apply()
        rec["t"].append(t)
        rec["target"].append(a)
        rec["position"].append(b)

    def act():
        t = float(built.network.t / second)
        c = decoder.read(t)
        # a silent C carries no error: the joint holds still rather than guess
        command = settings.kp * c * settings.scale_deg_s if math.isfinite(c) else 0.0
        plant.command(command)
        rec["t_dec"].append(t)
        rec["c"].append(c)
        rec["command"].append(command)

    ops = [built.every(settings.encode_period_s, sense, when="start", name="loop_sense"),
           built.every(settings.decode_period_s, act, when="end", name="loop_act")]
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
    finally:
        bar.close()
        built.network.remove(*ops)
    run_wall = time.perf_counter() - tick
    wall = time.perf_counter() - wall0
    series = {k: np.asarray(v, dtype=float) for k, v in rec.items()}
    series["built"] = built
    measures = measure(schedule, series)
    measures["saturated_fraction"] = plant.saturated_steps / max(1, plant.steps)
    return LoopResult(settings=_json(settings), schedule=_json(schedule), measures=measures,
                      series=series, wall_s=wall, run_wall_s=run_wall)


def measure(schedule, series):
    """The paper's measures (and overshoot, steady-state error) of a trajectory."""
    t, a, b = series["t"], series["target"], series["position"]
    onset = schedule.onset_s
    out = {"rmse": metrics.rmse(t, a, b, t0=onset, window_s=40.0),
           "final_position": float(b[-1]),
           "steady_state_error": metrics.steady_state_error(t, a, b, last_s=min(5.0, t[-1] / 4))}
    if schedule.kind in ("step", "dtp"):
        start = schedule.start if schedule.kind == "step" else schedule.levels[0]
        end = schedule.end if schedule.kind == "step" else schedule.levels[1]
        window = t < (schedule.switch_s[1] if schedule.kind == "dtp" else np.inf)
        out["rise_time_s"] = metrics.rise_time(t[window], b[window], onset, start, end)
        out["overshoot"] = metrics.overshoot(t[window], b[window], onset, start, end)
        out["settling_time_s"] = metrics.settling_time(t[window], b[window], onset, start, end)
    else:
        out["rise_time_s"] = out["overshoot"] = out["settling_time_s"] = float("nan")
    c, t_dec = series["c"], series["t_dec"]
    expected = np.interp(t_dec, t, a - b)
    ok = np.isfinite(c) & (t_dec > 0.5)
    out["decode_rmse"] = float(np.sqrt(np.mean((c[ok] - expected[ok]) ** 2))) if ok.any() else float("nan")
    return out


def _json(obj):
    data = asdict(obj)
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in data.items()}
