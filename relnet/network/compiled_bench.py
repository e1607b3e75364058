"""The calibration's bench on its compiled program: the measures of
:class:`~relnet.network.calibration_bench.Bench` (spike counts per configuration, and the
copies' loops of the rest phase), each call run as a few runs of the program
(:mod:`relnet.network.calibration_program`) side by side."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, List, Sequence

import numpy as np
from brian2 import Hz, second

from relnet.chip.device import standalone_generation
from relnet.chip.stopwatch import steps_of
from relnet.network.calibration_bench import Bench, side_by_side
from relnet.network.calibration_program import (BenchProgram, BenchStructure,
                                                netlist_digest)
from relnet.network.encoding import LOOP_TAU_S, gaussian_rates

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.netlist.netlist import Netlist
    from relnet.network.calibration_bench import Config
    from relnet.network.calibration_record import CalibrationSettings


#: This process's bench programs, by structure key (each runnable until the next
#: program is begun on the device: :func:`relnet.chip.device.standalone_generation`).
_PROGRAMS: dict[str, BenchProgram] = {}


def bench_program(structure: BenchStructure, netlist: Netlist, profile: Profile,
                  model: NeuronModel, values: dict) -> BenchProgram:
    """This process's program of ``structure``, built (or rebuilt, when another program
    has been begun on the device since) if need be; the compiler redoes only what
    changed."""
    program = _PROGRAMS.get(structure.key())
    if program is None or program.generation != standalone_generation():
        if program is not None:
            program.close()
        program = BenchProgram(structure, netlist, profile, model, values).compile()
        _PROGRAMS[structure.key()] = program
    return program


class CompiledBench(Bench):
    """The bench of :class:`~relnet.network.calibration_bench.Bench`, its simulations
    run by the compiled program: ``copies`` configurations a run, the runs of one call
    side by side where a core is free."""

    def __init__(self, netlist: Netlist, profile: Profile, mismatch_seed: int | None,
                 cfg: CalibrationSettings, dt_ms: float, model: NeuronModel,
                 bar: Any, timing: BenchTiming) -> None:
        super().__init__(netlist, profile, mismatch_seed, cfg, dt_ms, model, bar)
        self.timing = timing
        self.structure = BenchStructure(
            netlist=netlist.name, netlist_digest=netlist_digest(netlist),
            copies=timing.copies, dt_ms=float(dt_ms), capacity_s=timing.capacity_s(cfg),
            encode_period_s=timing.encode_period_s, decode_period_s=timing.decode_period_s,
            profile=profile.name, profile_digest=profile.digest, model_digest=model.digest)
        self.program = bench_program(self.structure, netlist, profile, model, self.values)
        self._chip_args = self.program.chip_arguments(self.values)

    def on(self, netlist: Netlist) -> CompiledBench:
        """This bench with ``netlist``'s CAM counts (the same structure), its calls
        counted on."""
        assert self.model is not None, "a compiled bench has its model"
        other = CompiledBench(netlist, self.profile, self.mismatch_seed, self.cfg,
                              self.dt_ms, self.model, self.bar, self.timing)
        other.calls = self.calls
        return other

    def count(self, configs: Sequence[Config]) -> List[np.ndarray]:
        """As :meth:`Bench.count`, ``copies`` configurations a run."""
        cfg = self.cfg
        counted = self._runs(configs, cfg.settle_s + cfg.duration_s, count_from=cfg.settle_s)
        self.bar.update(len(configs))
        n = self.netlist.neurons
        return [run["counts"][k * n:(k + 1) * n] / cfg.duration_s
                for run, part in counted for k in range(len(part))]

    def follow(self, drives: Sequence[tuple], averaged_from_s: float,
               duration_s: float) -> List[np.ndarray]:
        """For each drive ``(a encoded, b start, follows)``: the samples its copy's loop
        averages from ``averaged_from_s`` on (b at every encoder period for a copy that
        follows, c at every decoder period where C spoke for one held)."""
        counted = self._runs(drives, duration_s, count_from=duration_s + 1.0)
        out = []
        for run, part in counted:
            start = averaged_from_s - 1e-9        # a sample at the window's first step counts
            late_b, late_c = run["t_b"] >= start, run["t_c"] >= start
            for k, (_, _, follows) in enumerate(part):
                if follows:
                    out.append(run["b"][k][late_b])
                else:
                    spoke = run["silent"][k][late_c] < 0.5
                    out.append(run["c"][k][late_c][spoke])
        return out

    def _runs(self, configs: Sequence[Any], duration_s: float,
              count_from: float) -> list[tuple[dict, list]]:
        """Run ``configs`` ``copies`` at a time, side by side; [(results, configs)]."""
        k = self.structure.copies
        parts = [list(configs[i:i + k]) for i in range(0, len(configs), k)]
        args = [self._arguments(part, duration_s, count_from) for part in parts]
        results = side_by_side(self.program.run, list(zip(args, self.seeds(len(parts)))))
        return list(zip(results, parts))

    def _arguments(self, part: Sequence[Any], duration_s: float, count_from: float) -> dict:
        """The run arguments of one run: for copy c, ``part[c]``'s weights and drive
        (a population name, or values ``(a, b)`` with whether the joint follows); the
        copies beyond ``part`` silent."""
        program, net, k = self.program, self.netlist, self.structure.copies
        counts = {side: np.zeros(size) for side, size in program.sizes.items()}
        g = max(net.inputs, 1)
        fixed, encodes_b = np.zeros((k, g)), np.zeros((k, g))
        b0, follows = np.zeros(k), np.zeros(k)
        where = {p.name: (net.offsets()[p.name], p.size) for p in net.populations
                 if p.kind == "input"}
        for c, item in enumerate(part):
            weights, drive = item[0], item[1]
            for j, m in self._weights(weights).items():
                side, sl = program.slices[(c, j)]
                counts[side][sl] = m
            if isinstance(drive, str):
                for x in drive:
                    start, size = where[f"{x}_in"]
                    fixed[c, start:start + size] = self.cfg.rate_hz
            else:
                start, size = where["A_in"]
                fixed[c, start:start + size] = gaussian_rates(drive[0], size, self.cfg.rate_hz)
                start, size = where["B_in"]
                encodes_b[c, start:start + size] = 1.0
                b0[c], follows[c] = drive[1], float(item[2])
        ch = program.counter
        return {**self._chip_args,
                **{program.synapses[side].multiplicity: m for side, m in counts.items()},
                program.generators.fixed_rate: fixed.ravel() * Hz,
                program.generators.encodes_b: encodes_b.ravel(),
                program.generators.rate_max: self.cfg.rate_hz * Hz,
                program.joints.b: b0, program.joints.follows: follows,
                program.joints.tau_trace: self.timing.tau_s * second,
                program.joints.follow_hz: self.timing.follow_hz * Hz,
                ch.count_from: count_from * second,
                program.stopwatch.last_step: steps_of(duration_s, self.dt_ms * 1e-3)}


@dataclass(frozen=True)
class BenchTiming:
    """How the compiled bench's copies run their loops (the rest phase's, declared in
    :mod:`relnet.network.calibration_rest`) and how many it runs at once."""

    copies: int
    encode_period_s: float
    decode_period_s: float
    follow_hz: float
    tau_s: float = LOOP_TAU_S

    def capacity_s(self, cfg: CalibrationSettings) -> float:
        """The length of the program that runs a calibration with settings ``cfg``: its
        longest run or the default settings', whichever is longer, rounded up to
        :data:`CAPACITY_STEP_S` (a run stops at its own length, so shorter calibrations
        share the default's program)."""
        longest = max(_longest_run(cfg), _longest_run(type(cfg)()))
        return float(CAPACITY_STEP_S * np.ceil(longest / CAPACITY_STEP_S))


def _longest_run(cfg: CalibrationSettings) -> float:
    return max(cfg.settle_s + cfg.duration_s, cfg.settle_s + cfg.rest_settle_s + cfg.rest_s)


#: Programs are built for runs of a whole number of these seconds.
CAPACITY_STEP_S = 10.0
