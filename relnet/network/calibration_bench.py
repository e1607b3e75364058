"""The calibration's bench: many weight configurations of one chip, measured side by side
in one simulation.

A calibration asks how each hidden neuron answers A alone, B alone and both, at every
pair of CAM counts: 24 configurations of the same chip, then 7 more for the twins. They
are independent (each configuration empties every connection between chip neurons but
the few it sets), so the bench simulates them as copies of the chip's neurons, side by
side: copy k carries configuration k, each neuron of it with exactly its chip's
parameters (mismatch included), its own generators and its own Poisson noise. Two
simulations of 2.2 s, side by side on two cores (:func:`side_by_side`), then measure
what took 24 runs one after another: Brian2's cost per time step is paid twice, not 24
times, and only the populations a configuration touches are simulated.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from dataclasses import dataclass, field
from typing import Any, Dict, List, Sequence, TYPE_CHECKING, Tuple
from collections.abc import Callable

import numpy as np
from brian2 import Clock, Hz, Network, PoissonGroup, SpikeMonitor, ms, second
from brian2 import seed as brian_seed

from relnet.chip.codegen import code_object_class
from relnet.chip.groups import make_neuron_group, make_synapses, neuron_parameters
from relnet.errors import SimulationError
from relnet.network.builder import core_parameters, refuse_biases
from relnet.network.encoding import gaussian_rates

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.netlist.netlist import Netlist, Projection
    from relnet.network.calibration_record import CalibrationSettings

#: The configurations of one call are split among this many simulations, whatever the
#: number of cores (so the same seed gives the same rates on any machine); on Linux
#: with a core free, the second runs in a forked process beside the first.
SIMULATIONS = 2

#: A configuration: ([(projection, m)], drive), where m is a CAM count (or one per
#: synapse of the projection) and drive names the generators on ("A", "B" or "AB"), or
#: is a pair of values (a, b) for A and B to encode.
Config = Tuple[list, Any]


@dataclass
class _Layout:
    """Where one copy's neurons and generators sit: the chip populations the
    configurations touch (``chip``) and the input populations feeding them
    (``inputs``), each ``{name: (full-netlist offset, copy offset, size)}``."""

    chip: Dict[str, Tuple[int, int, int]] = field(default_factory=dict)
    inputs: Dict[str, Tuple[int, int, int]] = field(default_factory=dict)

    @property
    def neurons(self) -> int:
        return sum(size for _, _, size in self.chip.values())

    @property
    def generators(self) -> int:
        return sum(size for _, _, size in self.inputs.values())


@dataclass
class Copies:
    """One simulation's copies of the chip: copy k's neurons are rows
    ``k * layout.neurons`` on of ``neurons``, in the order of ``layout.chip``."""

    layout: _Layout
    neurons: Any
    generators: Any
    synapses: list


class Bench:
    """The chip ``(profile, mismatch_seed)`` of ``netlist`` with every connection between
    its neurons emptied; :meth:`count` measures configurations side by side. The
    generators' projections keep their CAM counts unless :meth:`keep` sets others."""

    def __init__(self, netlist: Netlist, profile: Profile, mismatch_seed: int | None,
                 cfg: CalibrationSettings, dt_ms: float, model: NeuronModel | None,
                 bar: Any) -> None:
        refuse_biases(netlist, profile)
        self.netlist, self.profile, self.cfg, self.model = netlist, profile, cfg, model
        self.mismatch_seed = mismatch_seed
        self.dt_ms, self.bar = dt_ms, bar
        self.values = neuron_parameters(netlist.neurons, profile,
                                        core_parameters(netlist, profile), seed=mismatch_seed,
                                        blocks=netlist.mismatch_blocks())
        self.kinds = {p.name: p.kind for p in netlist.populations}
        self.kept: Dict[int, np.ndarray] = {}
        self.calls = 0

    def on(self, netlist: Netlist) -> Bench:
        """This bench with ``netlist``'s CAM counts (the same chip), its calls counted on."""
        other = Bench(netlist, self.profile, self.mismatch_seed, self.cfg, self.dt_ms,
                      self.model, self.bar)
        other.calls = self.calls
        return other

    def rates_of(self, pop: str, hz: np.ndarray) -> np.ndarray:
        """The entries of ``hz`` (one per chip neuron) that belong to ``pop``."""
        start = self.netlist.offsets()[pop]
        size = next(p.size for p in self.netlist.populations if p.name == pop)
        return hz[start:start + size]

    def keep(self, weights: list) -> None:
        """Give each projection of ``weights`` ([(projection, m)]) CAM count m in every
        later configuration that does not set it."""
        for proj, m in weights:
            self.kept[id(proj)] = _per_synapse(proj, m)

    def count(self, configs: Sequence[Config]) -> List[np.ndarray]:
        """Spike rate of every chip neuron (Hz, zero where a configuration leaves it
        out) in each configuration: in :data:`SIMULATIONS` simulations side by side, each
        with its own Poisson seed, one per process where a core is free."""
        parts = [list(configs[k::SIMULATIONS]) for k in range(SIMULATIONS)]
        parts = [part for part in parts if part]
        counted = side_by_side(self._simulate, list(zip(parts, self.seeds(len(parts)))))
        self.bar.update(len(configs))
        out: List[Any] = [None] * len(configs)
        for k, rates in enumerate(counted):
            out[k::SIMULATIONS] = rates
        return out

    def seeds(self, parts: int) -> List[int]:
        """Poisson seeds for the ``parts`` simulations of one more call: from the
        calibration's seed, the call's number and the part, so the same on any machine."""
        self.calls += 1
        return [_seed(self.cfg.seed, self.calls, k) for k in range(parts)]

    def _simulate(self, configs: Sequence[Config], seed: int) -> list[np.ndarray]:
        """The rates of ``configs``, measured in one simulation with Poisson seed ``seed``."""
        cfg, copies = self.cfg, self.copies(configs)
        brian_seed(seed)
        spikes = SpikeMonitor(copies.neurons, name="calibration_spikes",
                              codeobj_class=code_object_class())
        network = Network(copies.neurons, copies.generators, spikes, *copies.synapses)
        network.run(cfg.settle_s * second, namespace={})
        first = spikes.num_spikes
        network.run(cfg.duration_s * second, namespace={})
        size = copies.layout.neurons
        counts = np.bincount(np.asarray(spikes.i_[first:]), minlength=size * len(configs))
        per_copy = counts.reshape(len(configs), size) / cfg.duration_s
        return [self._on_chip(copies.layout, row) for row in per_copy]

    def copies(self, configs: Sequence[Config]) -> "Copies":
        """The Brian2 groups of ``configs``, one copy of the chip's neurons each."""
        weights = [self._weights(w) for w, _ in configs]
        projections = self._projections(weights)
        layout = self._layout(projections)
        return Copies(layout, *self._copies(layout, projections, weights, configs))

    def _weights(self, weights: list) -> dict[int, np.ndarray]:
        """{projection index: CAM counts per synapse} of one configuration: the kept
        and nominal counts of the generators' projections, then the configuration's."""
        out = {}
        for k, proj in enumerate(self.netlist.projections):
            if self.kinds[proj.pre] == "input":
                out[k] = self.kept.get(id(proj), np.asarray(proj.multiplicity, dtype=float))
            elif id(proj) in self.kept:
                out[k] = self.kept[id(proj)]
        index = {id(p): k for k, p in enumerate(self.netlist.projections)}
        for proj, m in weights:
            out[index[id(proj)]] = _per_synapse(proj, m)
        return out

    def _projections(self, weights: Sequence[dict]) -> list[int]:
        """The projections with a synapse on in some configuration, in netlist order."""
        used = set().union(*[{k for k, m in w.items() if np.any(m)} for w in weights])
        return [k for k in range(len(self.netlist.projections)) if k in used]

    def _layout(self, projections: list[int]) -> _Layout:
        offsets, layout = self.netlist.offsets(), _Layout()
        touched = {end for k in projections
                   for end in (self.netlist.projections[k].pre, self.netlist.projections[k].post)}
        for pop in self.netlist.populations:
            if pop.name in touched:
                where = layout.inputs if pop.kind == "input" else layout.chip
                size = sum(s for _, _, s in where.values())
                where[pop.name] = (offsets[pop.name], size, pop.size)
        return layout

    def _copies(self, layout: _Layout, projections: list[int], weights: Sequence[dict],
                configs: Sequence[Config]) -> tuple[Any, Any, Any]:
        """The neurons, generators and synapses of every configuration's copy."""
        copies, clock = len(configs), Clock(dt=self.dt_ms * ms, name="calibration_clock")
        rows = np.concatenate([np.arange(full, full + size)
                               for full, _, size in layout.chip.values()])
        neurons = make_neuron_group(
            layout.neurons * copies, self.profile,
            {key: np.tile(value[rows], copies) for key, value in self.values.items()},
            seed=None, name="calibration_chip", model=self.model, clock=clock)
        generators = PoissonGroup(max(layout.generators * copies, 1), rates=0 * Hz,
                                  name="calibration_generators",
                                  clock=clock, codeobj_class=code_object_class())
        generators.rates = self._drive(layout, configs) * Hz
        groups = {"input": [], "chip": []}
        for c, w in enumerate(weights):
            for k in projections:
                groups["input" if self.kinds[self.netlist.projections[k].pre] == "input"
                       else "chip"].append(self._synapses_of(layout, k, c, w))
        columns = {side: [np.concatenate([p[j] for p in parts]) for j in range(4)]
                   for side, parts in groups.items() if parts}
        synapses = [make_synapses(generators if side == "input" else neurons, neurons,
                                  types, pre, post, m, name=f"calibration_{side}_synapses",
                                  clock=clock)
                    for side, (types, pre, post, m) in columns.items()]
        return neurons, generators, synapses

    def _synapses_of(self, layout: _Layout, k: int, copy: int,
                     weights: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(types, pre, post, CAM counts) of projection ``k`` in copy ``copy``."""
        proj = self.netlist.projections[k]
        source = layout.inputs if self.kinds[proj.pre] == "input" else layout.chip
        size = layout.generators if source is layout.inputs else layout.neurons
        pre = proj.pre_idx + source[proj.pre][1] + copy * size
        post = proj.post_idx + layout.chip[proj.post][1] + copy * layout.neurons
        m = weights.get(k, np.zeros(len(pre)))
        return np.full(len(pre), proj.synapse, dtype=object), pre, post, m

    def _drive(self, layout: _Layout, configs: Sequence[Config]) -> np.ndarray:
        """The generators' rates: a drive of population names sets theirs at the
        calibration's rate; a drive of values ``(a, b)`` has A and B encode them (Eq. 1)."""
        rates = np.zeros((len(configs), layout.generators))
        for c, (_, drive) in enumerate(configs):
            for k, x in enumerate(("A", "B") if not isinstance(drive, str) else drive):
                if f"{x}_in" in layout.inputs:
                    _, start, size = layout.inputs[f"{x}_in"]
                    rates[c, start:start + size] = (
                        self.cfg.rate_hz if isinstance(drive, str)
                        else gaussian_rates(drive[k], size, self.cfg.rate_hz))
        return rates.ravel()

    def _on_chip(self, layout: _Layout, row: np.ndarray) -> np.ndarray:
        hz = np.zeros(self.netlist.neurons)
        for full, start, size in layout.chip.values():
            hz[full:full + size] = row[start:start + size]
        return hz


def _seed(*entropy: int) -> int:
    """A Poisson seed for one simulation, from the calibration's seed, the call and the
    part: the same on any machine."""
    return int(np.random.SeedSequence(list(entropy)).generate_state(1)[0])


def _per_synapse(proj: Projection, m: Any) -> np.ndarray:
    return np.broadcast_to(np.asarray(m, dtype=float), (len(proj.pre_idx),)).copy()


def side_by_side(function: Callable[..., Any], calls: Sequence[tuple]) -> list[Any]:
    """``[function(*args) for args in calls]``, the calls after the first in forked
    processes while this one runs the first, where that can be done safely (Linux, more
    than one core, not inside a daemonic pool worker); one after another otherwise."""
    if len(calls) == 1 or not _can_fork():
        return [function(*args) for args in calls]
    context = multiprocessing.get_context("fork")
    children = []
    for args in calls[1:]:
        reader, writer = context.Pipe(duplex=False)
        child = context.Process(target=_child, args=(function, args, writer), daemon=True)
        child.start()
        writer.close()
        children.append((child, reader))
    results = [function(*calls[0])]
    for child, reader in children:
        try:
            status, value = reader.recv()
        except EOFError:
            child.join()
            status, value = "error", f"exit code {child.exitcode}"
        child.join()
        if status != "ok":
            raise SimulationError(f"a calibration simulation in process {child.pid} "
                                  f"failed: {value}")
        results.append(value)
    return results


def _child(function: Callable[..., Any], args: tuple, writer: Any) -> None:
    try:
        writer.send(("ok", function(*args)))
    except BaseException as err:            # reported by the parent, with its cause
        writer.send(("error", f"{type(err).__name__}: {err}"))
    finally:
        writer.close()


def _can_fork() -> bool:
    return (sys.platform.startswith("linux") and (os.cpu_count() or 1) > 1
            and not multiprocessing.current_process().daemon)
