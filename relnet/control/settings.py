"""The settings of an open-loop and of a closed-loop run: the chip core
(:class:`~relnet.network.chip_settings.ChipSettings`) plus what each experiment adds."""
import math
from dataclasses import dataclass

from relnet.chip.quantities import require_positive, require_unit_interval
from relnet.control.plant import YawParameters
from relnet.errors import UsageError
from relnet.network.chip_settings import ChipSettings
from relnet.network.encoding import check_trace_rule

#: deg/s of joint velocity per unit of Kp * c: the one free scale of the reproduction.
#: The paper multiplies the decoded error by Kp without units. It was fitted once, on
#: the calibrated dynapse1_mm10 chip 1 with the literal trace (the defaults), so that
#: Kp = 50 at tau = 0.75 s gives the paper's rise time of 1.92 s, and is left alone for
#: every other setting (docs/loop-dynamics.md; 2.3 before, fitted on the uncalibrated
#: chip with the exponential trace).
SCALE_DEG_S = 2.25

#: Simulated seconds a closed-loop trial may run without ``long_run`` (10x the longest
#: experiment of the paper).
MAX_DURATION_S = 3600.0

#: How a closed loop runs: ``runtime`` (network_operations with the pymunk plant, the
#: reference) or ``standalone`` (plant, encoder and decoder as Brian2 code, compiled
#: with the network into one program; :mod:`relnet.control.compiled`).
ENGINES = ("runtime", "standalone")


@dataclass
class OpenLoopSettings(ChipSettings):
    """An open-loop run: each (a, b) held for ``hold_s``, C decoded with trace ``tau_s``."""

    hold_s: float = 1.0
    tau_s: float = 0.1             # decoder trace time constant

    def __post_init__(self):
        super().__post_init__()
        for name in ("hold_s", "tau_s"):
            require_positive(getattr(self, name), name)


@dataclass
class LoopSettings(ChipSettings):
    """A closed-loop trial: the P controller's gain, the decoder and the run."""

    kp: float = 100.0
    tau_s: float = 0.75
    duration_s: float = 41.0
    scale_deg_s: float = SCALE_DEG_S
    start: float = None              # initial plant position (default: the first target)
    engine: str = "runtime"          # or "standalone": the loop as one compiled program
    #: "paper": Eq. 2 read literally (the default: its lag is 0.3 s where the exponential
    #: trace's is 0.5 s, docs/loop-dynamics.md), or "exponential" (encoding.TRACE_RULES)
    trace_rule: str = "paper"
    #: the RMSE is taken over this long after the schedule's onset (the paper: 40 s
    #: after the step; its numbers fit another reading, docs/loop-dynamics.md)
    rmse_window_s: float = 40.0
    long_run: bool = False           # allow more than MAX_DURATION_S simulated
    #: a velocity offset (deg/s) added to the command from ``disturbance_from_s`` on
    #: (default: the schedule's onset), as a motor offset would (docs/loop.md)
    disturbance_deg_s: float = 0.0
    disturbance_from_s: float = None

    def disturbance_onset(self, schedule):
        """When the disturbance starts (s): ``disturbance_from_s``, or the schedule's
        onset; infinity without a disturbance."""
        if not self.disturbance_deg_s:
            return math.inf
        return schedule.onset_s if self.disturbance_from_s is None else self.disturbance_from_s

    def __post_init__(self):
        super().__post_init__()
        if self.engine not in ENGINES:
            raise UsageError(f"--engine {self.engine!r}: one of {', '.join(ENGINES)}")
        if self.calibrate and self.engine != "runtime" and not self.calibration:
            raise UsageError("--calibrate needs --engine runtime: the calibration runs "
                             "Brian2's runtime device; for the compiled loop calibrate "
                             "first (relnet calibrate --save FILE) and give --calibration "
                             "FILE")
        check_trace_rule(self.trace_rule)
        flags = {"kp": "--kp", "tau_s": "--tau", "duration_s": "--duration",
                 "rmse_window_s": "--rmse-window"}
        for name in ("kp", "tau_s", "duration_s", "scale_deg_s", "rmse_window_s"):
            require_positive(getattr(self, name), flags.get(name, name))
        if self.start is not None:
            require_unit_interval(self.start, "start")
        limit = YawParameters().velocity_limit_deg_s
        if not (math.isfinite(self.disturbance_deg_s) and abs(self.disturbance_deg_s) <= limit):
            raise UsageError(f"--disturbance {self.disturbance_deg_s!r}: a velocity offset "
                             f"from -{limit:g} to {limit:g} deg/s")
        if self.disturbance_from_s is not None and not (
                math.isfinite(self.disturbance_from_s) and self.disturbance_from_s >= 0):
            raise UsageError(f"--disturbance-from {self.disturbance_from_s!r}: a time >= 0 s")
        # a trial shorter than one read of the decoder measures nothing; one much longer
        # than any experiment is more likely a slip of the keyboard than a plan
        if self.duration_s < self.decode_period_s:
            raise UsageError(f"--duration {self.duration_s:g}: at least one decoder period "
                             f"({self.decode_period_s:g} s)")
        if self.duration_s > MAX_DURATION_S and not self.long_run:
            raise UsageError(f"--duration {self.duration_s:g}: more than {MAX_DURATION_S:g} "
                             f"s simulated (each takes about 0.35 s of wall time); give "
                             f"--long-run to go beyond")
