"""The settings of an open-loop and of a closed-loop run: the chip core
(:class:`~relnet.network.chip_settings.ChipSettings`) plus what each experiment adds."""
import math
from dataclasses import dataclass

from relnet.chip.quantities import require_positive, require_unit_interval
from relnet.control.controller import TERM_SOURCES
from relnet.control.plant import YawParameters
from relnet.errors import UsageError
from relnet.network.chip_settings import ChipSettings
from relnet.network.encoding import check_trace_rule
from relnet.network.terms import CONTROLLERS, TermsConfig

#: deg/s of joint velocity per unit of Kp * c: the one free scale of the reproduction.
#: The paper multiplies the decoded error by Kp without units. It was fitted once, on
#: the calibrated dynapse1_mm10 chip 1 with the literal trace (the defaults), so that
#: Kp = 50 at tau = 0.75 s gives the paper's rise time of 1.92 s, and is left alone for
#: every other setting (docs/loop-dynamics.md; 2.3 before, fitted on the uncalibrated
#: chip with the exponential trace).
SCALE_DEG_S = 2.25

#: The I and D gains when --ki / --kd are not given (docs/pid.md: chosen on the
#: calibrated dynapse1_mm10 chips at the default Kp 100, Ki under a 10 deg/s offset;
#: at Kp 150, Kd 45 does better); Ki per unit of the I term, Kd per unit of the D term
#: (relnet.control.controller.TERM_UNIT_HZ).
DEFAULT_KI = 5.0
DEFAULT_KD = 30.0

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
    """A closed-loop trial: the controller's gains, the decoder, the plant's
    disturbances and the run. ``controller`` (of :class:`ChipSettings`) names the
    terms; ``ki`` and ``kd`` default to :data:`DEFAULT_KI` and :data:`DEFAULT_KD` where
    it has them and must be left out where it has not."""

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
    #: a constant torque on the head (N m) from the same time on, and the joint's
    #: Coulomb friction (N m); either makes the motor a finite velocity loop
    #: (relnet.control.plant.PymunkYaw)
    load_torque_n_m: float = 0.0
    friction_n_m: float = 0.0
    ki: float = None
    kd: float = None
    #: the I and D terms from the chip's populations ("spiking") or computed from c
    #: ("reference", runtime engine; relnet.control.controller.TERM_SOURCES)
    terms: str = "spiking"

    def disturbance_onset(self, schedule):
        """When the disturbance (velocity offset, load) starts (s):
        ``disturbance_from_s``, or the schedule's onset; infinity without one."""
        if not (self.disturbance_deg_s or self.load_torque_n_m):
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
        self._check_plant()
        self._resolve_gains()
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

    def _check_plant(self):
        cap = YawParameters().torque_cap_n_m
        for name, flag, low in (("load_torque_n_m", "--load-torque", -cap),
                                ("friction_n_m", "--friction", 0.0)):
            value = getattr(self, name)
            if not (math.isfinite(value) and low <= value <= cap):
                raise UsageError(f"{flag} {value!r}: a torque from {low:g} to {cap:g} N m "
                                 f"(the motor's cap)")

    def _resolve_gains(self):
        for name, term, default in (("ki", "i", DEFAULT_KI), ("kd", "d", DEFAULT_KD)):
            value = getattr(self, name)
            if term not in self.controller:
                if value:
                    having = " or ".join(c for c in CONTROLLERS if term in c)
                    raise UsageError(f"--{name} {value:g}: the {self.controller.upper()} "
                                     f"controller has no {term.upper()} term; give "
                                     f"--controller {having}")
                setattr(self, name, 0.0)
                continue
            value = default if value is None else value
            if not (math.isfinite(value) and value >= 0):
                raise UsageError(f"--{name} {value!r}: a gain >= 0")
            setattr(self, name, float(value))
        if self.terms not in TERM_SOURCES:
            raise UsageError(f"--terms {self.terms!r}: one of {', '.join(TERM_SOURCES)}")
        if self.terms == "reference" and self.engine != "runtime":
            raise UsageError("--terms reference needs --engine runtime: the reference "
                             "terms are computed in Python")

    def terms_config(self):
        """The I and D populations: none where the terms are the reference's."""
        return TermsConfig(controller=self.controller if self.terms == "spiking" else "p")

    def gains(self):
        """``(kp, ki, kd)``."""
        return self.kp, self.ki, self.kd

    def spiking_terms(self):
        """The terms the chip's populations compute: a subset of ``("i", "d")``."""
        if self.terms != "spiking":
            return ()
        return tuple(t for t in ("i", "d") if t in self.controller)
