"""The settings of an open-loop and of a closed-loop run: the chip core
(:class:`~relnet.network.chip_settings.ChipSettings`) plus what each experiment adds."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any, Dict, Optional, TYPE_CHECKING, Tuple

from relnet.chip.compiler import compiler_works
from relnet.control.measures import RMSE_WINDOW_S
from relnet.control.plant import PlantSettings, plant_class, plant_names, plant_of
from relnet.control.rotor import Rotor
from relnet.errors import UsageError
from relnet.network.chip_settings import FRESH, ChipSettings
from relnet.network.encoding import LOOP_TAU_S, LOOP_TRACE_RULE, TRACE_RULES
from relnet.network.extensions import (P, ControllerSettings, controllers, extension,
                                      installed_settings, settings_class)
from relnet.params import PLANT, STRUCTURE, STUDY, param
from relnet.storage import fields_json

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.profiles import Profile
    from relnet.netlist.netlist import Netlist

#: deg/s of joint velocity per unit of Kp * c: the one free scale of the reproduction.
#: The paper multiplies the decoded error by Kp without units. It was fitted once, on
#: the calibrated dynapse1_mm10 chip 1 with the literal trace (the defaults), so that
#: Kp = 50 at tau = 0.75 s gives the paper's rise time of 1.92 s, and is left alone for
#: every other setting (docs/loop-dynamics.md).
SCALE_DEG_S = 2.25

#: Simulated seconds a closed-loop trial may run without ``long_run`` (10x the longest
#: experiment of the paper).
MAX_DURATION_S = 3600.0

#: How a closed loop runs: ``runtime`` (network_operations with the pymunk plant, the
#: reference) or ``standalone`` (plant, encoder and decoder as Brian2 code, compiled
#: with the network into one program; :mod:`relnet.control.compiled`).
RUNTIME, STANDALONE = "runtime", "standalone"
ENGINES = (RUNTIME, STANDALONE)
#: ``auto``: the compiled loop where a C++ compiler works and the run allows it (a
#: ``fresh`` calibration and the reference terms need the runtime engine), the runtime
#: engine otherwise; the sweeps' and reproductions' default (:data:`SWEEP_ENGINE`).
AUTO = "auto"
SWEEP_ENGINE = AUTO

_POSITIVE = dict(low=0.0, low_open=True)


def _engine_param(default: str) -> Any:
    """``--engine``, declared once for the open and the closed loop."""
    return param(default, "--engine", "runtime (Brian2's runtime device, with the encoder, "
                 "decoder and pymunk plant in Python: the reference), standalone (network, "
                 "encoder, decoder and plant compiled by Brian2's cpp_standalone; compiles "
                 "once, about 10 s, then runs about 5x faster) or auto (standalone where a "
                 "C++ compiler works and the run allows it, else runtime)", kind=str,
                 choices=ENGINES + (AUTO,), metavar="ENGINE", stage=STUDY)


def picked_engine(settings: "OpenLoopSettings | LoopSettings", runtime_only: bool) -> str:
    """The engine ``settings.engine`` names, ``auto`` made the compiled engine where a
    C++ compiler works (probed now), unless ``runtime_only`` (the run needs Python: a
    ``fresh`` calibration, the reference terms, a plant without equations)."""
    if settings.engine != AUTO:
        return settings.engine
    return STANDALONE if not runtime_only and compiler_works() else RUNTIME


def check_fresh_calibration(settings: "OpenLoopSettings | LoopSettings") -> None:
    """Refuse a ``fresh`` calibration on the compiled engine (named, not ``auto``)."""
    flag = settings.flag
    if settings.calibration == FRESH and settings.engine == STANDALONE:
        raise UsageError(f"{flag('calibration')} fresh needs {flag('engine')} runtime: a "
                         f"fresh calibration is measured inside the run's own process; for "
                         f"the compiled engine use the kept one (auto) or calibrate first "
                         f"(relnet calibrate --save FILE) and give {flag('calibration')} FILE")


#: The trace rule of the open loop's decoder (its TraceDecoder's default).
OPEN_LOOP_TRACE_RULE = "exponential"


@dataclass(frozen=True)
class OpenLoopSettings(ChipSettings):
    """An open-loop run: each (a, b) held for ``hold_s``, C decoded with trace ``tau_s``
    (the :data:`OPEN_LOOP_TRACE_RULE`), on either engine."""

    hold_s: float = param(1.0, "--hold", "seconds each pair is held", unit="s",
                          metavar="S", high=MAX_DURATION_S, **_POSITIVE)
    tau_s: float = param(0.1, "--tau", "decoder trace time constant", unit="s",
                         metavar="S", high=MAX_DURATION_S, **_POSITIVE)
    engine: str = _engine_param(RUNTIME)

    def __post_init__(self) -> None:
        super().__post_init__()
        check_fresh_calibration(self)

    def resolved(self) -> "OpenLoopSettings":
        """These settings with ``auto`` made the engine it picks (a compiler probed)."""
        return replace(self, engine=picked_engine(self, runtime_only=self.calibration == FRESH))

    def compiled_loop(self, duration_s: float) -> "LoopSettings":
        """The settings of the compiled program that runs this open loop for
        ``duration_s``: the closed loop's program, B fed a held schedule instead of the
        plant (:class:`~relnet.control.schedules.HeldPairs`)."""
        chip = {f.name: getattr(self, f.name) for f in fields(ChipSettings)}
        return LoopSettings(**chip, tau_s=self.tau_s, duration_s=duration_s,
                            trace_rule=OPEN_LOOP_TRACE_RULE, engine="standalone",
                            long_run=duration_s > MAX_DURATION_S)


@dataclass(frozen=True)
class LoopSettings(ChipSettings):
    """A closed-loop trial: the controller, the decoder, the plant and the run, each
    declared once (:func:`relnet.params.param`). ``controller`` names the controller:
    the paper's P, or one an extension provides (:mod:`relnet.network.extensions`),
    whose own parameters ``control`` holds (its defaults where not given). Frozen:
    :meth:`resolved` gives the settings a run records, the ``auto`` engine and the
    controller's defaults made what they are."""

    controller: str = param("p", "--controller", "p (the paper's) or one an installed "
                            "extension provides (pi, pd and pid: the I and D terms are "
                            "populations on the chip reading C, docs/pid.md; pfm: pointer "
                            "neurons whose pulses drive --plant motor, docs/pfm.md)",
                            kind=str,
                            metavar="NAME", stage=STRUCTURE)
    kp: float = param(100.0, "--kp", "proportional gain", **_POSITIVE)
    tau_s: float = param(LOOP_TAU_S, "--tau", "decoder trace time constant", unit="s",
                         metavar="S", high=MAX_DURATION_S, **_POSITIVE)
    duration_s: float = param(41.0, "--duration", "simulated seconds", unit="s",
                              metavar="S", **_POSITIVE)
    scale_deg_s: float = param(SCALE_DEG_S, "--scale", "joint velocity per unit of Kp c, "
                               "the reproduction's one free scale", unit="deg/s",
                               metavar="DEG_S", **_POSITIVE)
    start: float = param(None, "--head-start", "initial head position, normalised (default:"
                         " the first target)", low=0.0, high=1.0, optional=True,
                         metavar="B0")
    engine: str = _engine_param(RUNTIME)
    #: "paper" (the default, encoding.LOOP_TRACE_RULE) or "exponential"
    trace_rule: str = param(LOOP_TRACE_RULE, "--trace-rule", "how C's traces decay: paper (Eq. 2 "
                            "read literally: each read decays a trace by the time since "
                            "its neuron's last spike) or exponential (a trace that jumps at "
                            "each spike and decays with tau)", kind=str,
                            choices=TRACE_RULES, metavar="RULE", stage=STRUCTURE)
    #: the RMSE is taken over this long after the schedule's onset (the paper: 40 s
    #: after the step; its numbers fit another reading, docs/loop-dynamics.md)
    rmse_window_s: float = param(RMSE_WINDOW_S, "--rmse-window", "the RMSE is over the S seconds "
                                 "after the onset (the paper's for the step)", unit="s",
                                 metavar="S", **_POSITIVE, stage=STUDY)
    long_run: bool = param(False, "--long-run", f"allow a --duration above "
                           f"{MAX_DURATION_S:g} s simulated", kind=bool, stage=STUDY)
    #: the runtime loop paced to the wall clock, as a robot's joint runs
    realtime: bool = param(False, "--realtime", "pace the loop to the wall clock: each "
                           "read of the plant and each command at its wall time (the "
                           "runtime engine); the trial records how late each was",
                           kind=bool, stage=STUDY)
    #: what the loop drives: a plant's settings (relnet.control.plant), the rotor's by
    #: default; ``--plant NAME`` and that plant's own options on the command line
    plant: PlantSettings = param(Rotor(), "--plant", "the plant the loop drives: "
                                 "rotor (the iCub head's yaw joint as a pymunk rotor) or "
                                 "one an installed package declares", kind=object,
                                 metavar="NAME", stage=PLANT)
    #: the parameters of ``controller`` beyond Kp, its extension's
    #: (relnet.network.extensions.ControllerSettings; None for P); its options beside
    #: the run's on the command line
    control: Optional[ControllerSettings] = None

    def __post_init__(self) -> None:
        super().__post_init__()
        flag = self.flag
        if isinstance(self.plant, str):
            # a plant named takes its defaults (coerced as check_declared coerces)
            object.__setattr__(self, "plant", plant_of(self.plant))
        if not isinstance(self.plant, PlantSettings):
            raise UsageError(f"{flag('plant')} {self.plant!r}: a plant's name or its "
                             f"settings (relnet.control.plant.PlantSettings)")
        shared = {f.name for f in fields(self.plant)} & {f.name for f in fields(self)}
        if shared:
            # the run's JSON holds the plant's fields beside its own
            raise TypeError(f"plant {self.plant.name!r}: its {', '.join(sorted(shared))} "
                            f"would hide the run's; name them for the plant")
        check_fresh_calibration(self)
        if self.realtime and self.engine == STANDALONE:
            raise UsageError(f"{flag('realtime')}: paced by the runtime loop; give "
                             f"{flag('engine')} runtime")
        if not self.plant.equations and self.engine == STANDALONE:
            raise UsageError(f"{flag('plant')} {self.plant.name}: the compiled engine has "
                             f"the {', '.join(compiled_plants())} as equations, not this "
                             f"plant; give {flag('engine')} runtime")
        self._check_control()
        self._check_duration()

    def _check_control(self) -> None:
        cls = settings_class(self.controller)
        if cls is None:
            if self.control is not None:
                raise UsageError(f"the P controller takes no parameters beyond Kp (given "
                                 f"{self.control!r}); give {self.flag('controller')} one "
                                 f"of {', '.join(controllers()[1:]) or '(none installed)'}")
            return
        if self.control is None:
            # a controller named takes its defaults (coerced as check_declared coerces)
            object.__setattr__(self, "control", cls())
        if not isinstance(self.control, cls):
            raise UsageError(f"{self.flag('controller')} {self.controller}: its parameters "
                             f"are a {cls.__name__}, not {self.control!r}")
        self.control.check(self)
        if self.control.runtime_only() and self.engine == STANDALONE:
            raise UsageError(f"{self.flag('controller')} {self.controller}: its terms are "
                             f"computed in Python, which the compiled engine cannot run; "
                             f"give {self.flag('engine')} runtime")

    def _check_duration(self) -> None:
        # a trial shorter than one read of the decoder measures nothing; one much longer
        # than any experiment is more likely a slip of the keyboard than a plan
        flag = self.flag("duration_s")
        if self.duration_s < self.decode_period_s:
            raise UsageError(f"{flag} {self.duration_s:g}: at least one decoder period "
                             f"({self.decode_period_s:g} s)")
        if self.duration_s > MAX_DURATION_S and not self.long_run:
            raise UsageError(f"{flag} {self.duration_s:g}: more than {MAX_DURATION_S:g} s "
                             f"simulated (each takes about 0.35 s of wall time); give "
                             f"{self.flag('long_run')} to go beyond")

    def resolved(self) -> "LoopSettings":
        """These settings as a run records them: ``auto`` made the engine it picks (a
        compiler probed), the controller's parameters their defaults."""
        control = self.control
        runtime_only = (self.calibration == FRESH or not self.plant.equations
                        or self.realtime or (control is not None and control.runtime_only()))
        return replace(self, engine=picked_engine(self, runtime_only),
                       control=control and control.resolved(self.controller))

    def chip_controller(self) -> str:
        """The controller whose populations the chip holds (P for P, and where the
        extension computes its terms off the chip)."""
        if self.control is None:
            return P
        return self.control.chip_controller(self.controller)

    def term_gains(self) -> Dict[str, float]:
        """Each term the command adds, and its gain (none for P)."""
        return {} if self.control is None else self.control.gains(self.controller)

    def with_controller(self, netlist: "Netlist", profile: "Profile") -> "Netlist":
        """``netlist`` with the populations of :meth:`chip_controller` (and their
        trim), from the extension that provides it; unchanged for P."""
        provider = extension(self.chip_controller())
        if provider is None:
            return netlist
        return provider.populations(netlist, profile, self.chip_controller(), self.control)

    def with_kept(self, profile: "Profile", say: object = None, fresh_process: bool = False,
                  progress: bool = False) -> "LoopSettings":
        """These settings with what :meth:`chip_controller`'s extension keeps beside
        the chip's calibration (the PID terms: the D readout trim)."""
        provider = extension(self.chip_controller())
        if provider is None:
            return self
        return provider.kept(self, profile, say, fresh_process, progress)

    def to_json(self) -> dict:
        """Every field; the plant as its name, and the plant's and the controller's own
        fields beside the run's (the keys a run's JSON has always had for them)."""
        data = super().to_json()
        del data["control"]
        data.update(plant=self.plant.name, **fields_json(self.plant))
        if self.control is not None:
            data.update(fields_json(self.control))
        return data

    @classmethod
    def from_json(cls, data: Dict[str, Any]) -> "LoopSettings":
        """The settings :meth:`to_json` (or a spec's fields) wrote: the plant's fields
        (by their names, beside the run's) go to the plant ``data["plant"]`` names,
        lists become tuples."""
        values: Dict[str, Any] = {k: tuple(v) if isinstance(v, list) else v
                                  for k, v in data.items()}
        plant = values.pop("plant", None) or Rotor.name
        if not isinstance(plant, PlantSettings):
            own = {f.name for f in fields(plant_class(plant))}
            plant = plant_of(plant, {k: values.pop(k) for k in list(values) if k in own})
        control = _control_of(values)             # takes the controller's fields out
        return cls(**values, plant=plant, control=control)


def _control_of(values: Dict[str, Any]) -> Optional[ControllerSettings]:
    """The controller's parameters among a record's ``values`` (taken out of them);
    an older P record's (inert: they ask for nothing) are dropped."""
    mine = settings_class(values.get("controller", P))
    if "control" in values:
        return values.pop("control")
    classes = installed_settings() if mine is None else (mine,)
    theirs = {}
    for cls in classes:
        own = {f.name for f in fields(cls)}
        theirs[cls] = {k: values.pop(k) for k in list(values) if k in own}
    if mine is None:
        left = [k for part in theirs.values() for k in part]
        if not all(cls.inert(part) for cls, part in theirs.items() if part):
            raise UsageError(f"the P controller takes no {', '.join(sorted(left))}")
        return None
    return mine(**theirs[mine])


def compiled_plants() -> Tuple[str, ...]:
    """The plants the compiled engine has as Brian2 equations."""
    return tuple(name for name in plant_names() if plant_class(name).equations)
