"""A compiled closed loop: built once per :class:`~relnet.control.compiled.cache.Structure`,
run many times with new run-time arguments.

Every run parameter (Kp, tau, the scale, the duration, both seeds: Poisson noise and
chip mismatch, the starting position; :mod:`relnet.control.compiled.run_args`), the
target schedule, the plant's parameters and a calibration's CAM counts are run-time
arguments of the program (Brian2's ``run_args``; the chip as its parameter arrays and
the constants derived from them), so a trial that changes only those does not
recompile.
"""

from __future__ import annotations

import os
import shutil
import time
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any
from collections.abc import Callable

import numpy as np
from brian2 import prefs, second

from relnet.chip.device import standalone_device, standalone_generation
from relnet.chip.groups import neuron_parameters, parameter_arguments
from relnet.chip.program_build import compile_program
from relnet.chip.program_cache import (building, claim_slot, copy_built_program,
                                       seed_from_sibling)
from relnet.chip.stopwatch import make_stopwatch, steps_of
from relnet.control.compiled.cache import Structure
from relnet.control.compiled.models import (make_controller, make_generators, make_monitors,
                                            make_schedule, make_traces)
from relnet.control.compiled.run_args import Trial, run_values
from relnet.control.yaw import YawParameters
from relnet.errors import SimulationError, UsageError
from relnet.network.builder import build, core_parameters
from relnet.network.calibration import applied
from relnet.network.extensions import extension
from relnet.network.relational import RelationalConfig
from relnet.network.run_chip import placed_netlist

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.control.schedules import HeldPairs, Schedule
    from relnet.control.settings import LoopSettings
    from relnet.network.calibration_record import Calibration
    from relnet.network.run_chip import RunChip


class CompiledLoop:
    """The closed loop of one :class:`Structure`: :meth:`compile` builds it once (in a
    slot of the program cache unless given a ``directory``), :meth:`run` runs a trial.

    Parameters
    ----------
    structure : Structure
        What fixes the program (:meth:`Structure.of` a trial's settings); the settings'
        other fields are arguments of :meth:`run`.
    profile : Profile
    model : NeuronModel
        The neuron's equations (:func:`relnet.network.prepare.neuron_model`).
    directory : path, optional
        Where to compile (default: a slot of :func:`relnet.control.compiled.cache.cache_dir`).
    """

    def __init__(self, structure: Structure, profile: Profile, model: NeuronModel,
                 directory: str | Path | None = None) -> None:
        self.structure, self.profile, self.model = structure, profile, model
        self.directory: Path | None = Path(directory) if directory else None
        self.lock: IO[str] | None = None
        self.runs, self.build_s = 0, 0.0
        #: the device's start this program was built on (it runs until the next)
        self.generation = -1
        self.device: Any = None            # Brian2's cpp_standalone device, once built

    def compile(self) -> CompiledLoop:
        """Generate and compile the program; the process's Brian2 device is the caller's
        again afterwards."""
        tick = time.perf_counter()
        if self.directory is None:
            self.directory, self.lock = claim_slot(self.structure)
            with building(self.directory):
                (copy_built_program(self.directory)
                 or seed_from_sibling(self.directory, self.structure))
                self._build()
        else:
            self._build()
        self.build_s = time.perf_counter() - tick
        return self

    def _build(self) -> None:
        assert self.directory is not None, "compile() gives the program its folder"
        self.directory.mkdir(parents=True, exist_ok=True)
        with standalone_device(self.directory) as device:
            self.device, self.generation = device, standalone_generation()
            self._create()
            compile_program(device, self.directory, self.built.neurons.name)

    def close(self) -> None:
        """Free this program's cache slot and its Brian2 objects (those of its
        :class:`~relnet.network.builder.Built` too, which a trial's series may still
        hold), so that the next program built in this process takes their names."""
        if self.lock is not None:
            self.lock.close()
            self.lock = None
        if getattr(self, "built", None) is not None:
            self.built.release()
        for name in ("controller", "generators", "target_schedule", "held_b", "sensed",
                     "acted", "stopwatch", "readers", "terms", "term_names", "device"):
            setattr(self, name, None)

    def _create(self) -> None:
        s, yaw = self.structure, YawParameters()
        self.netlist = placed_netlist(self.profile, _config(s))
        self.terms = extension(s.controller)
        #: the terms the program's command adds (those of its controller's extension)
        self.term_names = (() if self.terms is None
                           else self.terms.settings().term_names(s.controller))
        if self.terms is not None:
            self.netlist = self.terms.populations(self.netlist, self.profile, s.controller)
        self.controller = make_controller(s, self.term_names, yaw)
        self.target_schedule = make_schedule(s, "target_schedule")
        self.held_b = make_schedule(s, "held_b")
        self.generators = make_generators(s, self.netlist, self.controller,
                                          (self.target_schedule, self.held_b), yaw)
        self.built = build(self.netlist, self.profile, seed=None, dt_ms=s.dt_ms,
                           inputs=self.generators, model=self.model)
        traces = make_traces(s, self.built.views["C"], self.controller)
        self.sensed, self.acted = make_monitors(s, self.controller, self.term_names)
        self.stopwatch = make_stopwatch(s.dt_ms)
        self.built.network.add(self.controller, traces, self.sensed, self.acted,
                               self.stopwatch)
        self.readers = (None if self.terms is None
                        else self.terms.compiled_terms(s, self.built, self.controller))
        if self.readers is not None:
            self.built.network.add(self.readers)
        # values given on the command line replace the build's from here on
        self.device.apply_run_args()
        seed_name = self.device.get_array_name(self.controller.variables["noise_seed"])
        self.device.insert_code("main", f"for (int _i = 0; _i < {_threads()}; _i++) "
                                        f"brian::_random_generators[_i].seed("
                                        f"(unsigned long) brian::{seed_name}[0] + _i);")
        # every constant comes from a group's namespace, none from this function's locals
        self.built.network.run(s.capacity_s * second, namespace={})

    def run_args(self, schedule: Schedule | HeldPairs,
                 settings: LoopSettings, chip: RunChip) -> dict[Any, Any]:
        """The program's arguments for one trial (see :meth:`run`). A schedule that
        holds b as well (:class:`~relnet.control.schedules.HeldPairs`) opens the loop:
        B encodes it, and the plant, commanded with Kp 0, stays where it is."""
        s = self.structure
        trial = Structure.of(settings, chip.profile, chip.model)
        if trial != s:
            raise UsageError(f"settings {trial} do not match the compiled program's {s}")
        values = neuron_parameters(self.built.netlist.neurons, self.profile,
                                   core_parameters(self.built.netlist, self.profile),
                                   seed=chip.mismatch_seed,
                                   blocks=self.built.netlist.mismatch_blocks())
        args = parameter_arguments(self.built.neurons, values, self.profile, self.model)
        times = self._read_times(settings)
        held_b = getattr(schedule, "b", None)
        start = settings.start if settings.start is not None else schedule(0.0)
        ctl = self.controller
        targets = self._per_read(schedule, times)
        args.update({
            # A encodes the target as the calibration's trim has it where the loop closes
            # (the trim puts its rest on target; an open loop, which does not rest,
            # encodes the target itself); the series records the target
            self.target_schedule: (targets if held_b is not None
                                   else np.array([chip.trim.encode(a) for a in targets])),
            self.held_b: self._per_read(held_b, times),
            self.generators.holds_b: float(held_b is not None),
        })
        args.update(run_values(self, Trial(settings, chip, start, held_b is not None)))
        args.update({getattr(ctl, f"k{term}"): float(gain)
                     for term, gain in settings.term_gains().items()})
        # the plant's own run arguments, from its settings (the rotor's: the disturbance)
        args.update({getattr(ctl, key): value
                     for key, value in settings.plant.compiled_values(schedule).items()})
        if chip.calibration is not None:
            args.update(self.calibrated_weights(chip.calibration))
        if self.terms is not None:
            args.update(self.terms.compiled_arguments(self.readers, self.netlist, settings))
        return args

    def _read_times(self, settings: LoopSettings) -> np.ndarray:
        """The encoder's read times of a trial of ``settings``."""
        period = self.structure.encode_period_s
        return np.arange(steps_of(settings.duration_s, period) + 1) * period

    def _per_read(self, values: Callable[[float], Any] | None, times: np.ndarray) -> np.ndarray:
        """``values(t)`` at each encoder read of a trial (0 without ``values``), then
        held to the program's end (never reached)."""
        size = len(self.target_schedule.values)
        if values is None:
            return np.zeros(size)
        out = np.full(size, float(values(times[-1])))
        out[:len(times)] = [values(t) for t in times]
        return out

    def calibrated_weights(self, calibration: Calibration) -> dict[Any, np.ndarray]:
        """Run arguments that give every synapse the CAM count ``calibration`` (checked
        against the trial's chip) sets (a calibration changes weights only, so the
        program is the nominal network's)."""
        netlist = applied(calibration, self.netlist, self.profile)
        where = self.built.projection_synapses
        sizes = {}
        for syn, sl in where.values():
            sizes[syn] = max(sizes.get(syn, 0), sl.stop)
        counts = {syn: np.zeros(size) for syn, size in sizes.items()}
        for k, proj in enumerate(netlist.projections):
            syn, sl = where[k]
            counts[syn][sl] = proj.multiplicity
        return {syn.multiplicity: values for syn, values in counts.items()}

    def run(self, schedule: Schedule | HeldPairs, settings: LoopSettings,
            chip: RunChip) -> tuple[dict[str, Any], float]:
        """Run one trial on ``chip`` (its mismatch and calibration); return the
        runtime loop's series (``t``, ``target``, ``position``, ``t_dec``, ``c``,
        ``command``) and the run's wall time."""
        assert self.directory is not None, "run() needs a compiled program"
        args = self.run_args(schedule, settings, chip)
        results = f"results_{os.getpid()}_{self.runs}"
        self.runs += 1
        tick = time.perf_counter()
        self.device.run(directory=str(self.directory), results_directory=results,
                        with_output=False, run_args=args)
        #: seconds the program spent in its simulation loop (the rest of ``wall`` is
        #: starting it, loading its arrays and reading its results)
        self.last_loop_s = self.device._last_run_time
        wall = time.perf_counter() - tick
        _forget_recorded_lengths(self.sensed, self.acted)
        yaw = YawParameters()
        t = np.asarray(self.sensed.t_)
        theta = np.asarray(self.sensed.theta[0])
        position = yaw.normalise(np.degrees(theta))
        t_dec = np.asarray(self.acted.t_)
        silent = np.asarray(self.acted.silent[0]) > 0.5
        c = np.where(silent, np.nan, np.asarray(self.acted.c[0]))
        command = np.degrees(np.asarray(self.acted.command_[0]))
        target = self._per_read(schedule, self._read_times(settings))
        series = {"t": t, "target": target[:len(t)],
                  "position": position, "t_dec": t_dec, "c": c, "command": command,
                  **{term: np.asarray(getattr(self.acted, f"{term}_term")[0])
                     for term in self.term_names},
                  "spike_i": np.asarray(self.built.spikes.i_),
                  "spike_t": np.asarray(self.built.spikes.t_)}
        shutil.rmtree(self.directory / results, ignore_errors=True)
        bad = ~np.isfinite(position)
        if bad.any():
            raise SimulationError(f"at t = {t[bad][0]:.3f} s the compiled plant's angle is "
                                  f"not finite: the loop diverged")
        return series, wall


def _forget_recorded_lengths(*monitors: Any) -> None:
    """Let Brian2 read a run's recordings at their own length: it takes the length of a
    monitor's 2-d record from the last one read, and trials differ in length."""
    for monitor in monitors:
        for var in monitor.variables.values():
            if isinstance(getattr(var, "size", None), tuple) and len(var.size) == 2:
                var.size = (0, var.size[1])


def _config(structure: Structure) -> RelationalConfig:
    return RelationalConfig(n=structure.n, without=structure.without)


def _threads() -> int:
    return max(1, prefs.devices.cpp_standalone.openmp_threads)
