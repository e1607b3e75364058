"""The calibration's bench as one compiled program (Brian2's cpp_standalone device).

The runtime bench (:mod:`relnet.network.calibration_bench`) builds a simulation of the
copies each configuration touches; here one program holds :attr:`BenchStructure.copies`
copies of the whole chip, every connection of the netlist in each, and every call of the
calibration runs it with new run-time arguments: each synapse's CAM count (0: the
configuration leaves it out), each generator's rate, each copy's joint, the chip's
parameters (mismatch included), the Poisson seed and how long to run. So the program is
built once per network structure and kept with the loop programs
(:mod:`relnet.chip.program_cache`), and a calibration of another chip, or of the same
chip with other settings, compiles nothing.

The bench that runs it, :class:`~relnet.network.compiled_bench.CompiledBench`, is a
:class:`~relnet.network.calibration_bench.Bench`. The copies' loops of the rest phase
(:mod:`relnet.network.calibration_rest`) are Brian2
objects here, the twins of that module's ``_CopyLoop``: a one-row-per-copy group
(:data:`JOINT_MODEL`) whose ``b`` moves every encoder period by the velocity its decoder
set (:data:`JOINT_MOVE`), the loop's decoder read every decoder period from one trace
synapse per C neuron (:data:`relnet.network.encoding.PAPER_TRACE_MODEL`, Eq. 2 read
literally, and Eq. 3: :data:`JOINT_DECODE`), and B's generators encoding ``b`` by Eq. 1
(:data:`BENCH_ENCODE`). A copy that counts spikes leaves its joint still.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np
from brian2 import (Clock, NeuronGroup, Network, StateMonitor, Synapses, linked_var, ms, prefs,
                    second)

from relnet.chip.device import standalone_device, standalone_generation
from relnet.chip.groups import make_neuron_group, make_synapses, parameter_arguments
from relnet.chip.program_build import compile_program
from relnet.chip.program_cache import building, claim_slot, copy_built_program, seed_from_sibling
from relnet.chip.stopwatch import make_stopwatch
from relnet.network.encoding import (PAPER_TRACE_MODEL, PAPER_TRACE_ON_PRE, PAPER_TRACE_READ,
                                     SIGMA)

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.netlist.netlist import Netlist

#: The generators: a fixed rate (a drive, or A's encoded value), plus, for a copy's B,
#: the rate by Eq. 1 of where its joint is.
BENCH_GENERATOR_MODEL = """
rate : Hz
fixed_rate : Hz (constant)
k_in : 1 (constant)
encodes_b : 1 (constant)
b_joint : 1 (linked)
rate_max : Hz (shared, constant)
"""
BENCH_ENCODE = """
rate = fixed_rate + encodes_b * rate_max * exp(-(k_in - b_joint * (n_in - 1))**2 / (2 * sigma**2))
"""
#: One row per copy: where its joint is, the decoder's sums (Eq. 3) and the velocity.
JOINT_MODEL = """
b : 1
velocity : Hz
follows : 1 (constant)
num : 1
den : 1
c : 1
silent : 1
tau_trace : second (shared, constant)
follow_hz : Hz (shared, constant)
noise_seed : integer (shared, constant)
"""
#: Every encoder period, before B encodes: the joint moves by the last command.
JOINT_MOVE = "b = clip(b + velocity * encode_period, 0, 1)"
#: Every decoder period: Eq. 3, and a following joint's velocity (a silent C: none).
JOINT_DECODE = """
silent = int(den <= 0)
c = (2 * num / (den + silent) / c_span - 1) * (1 - silent)
velocity = follow_hz * c * follows
"""
#: Spikes counted per chip neuron from ``count_from`` on.
COUNTER_MODEL = "n : 1\ncount_from : second (shared, constant)"


@dataclass(frozen=True)
class BenchStructure:
    """What the calibration's program depends on: the network's structure (its
    populations and connections, not their CAM counts), the copies, the time step, the
    longest run, the loop's periods, the profile's and the model's contents."""

    netlist: str
    netlist_digest: str
    copies: int
    dt_ms: float
    capacity_s: float
    encode_period_s: float
    decode_period_s: float
    profile: str
    profile_digest: str
    model_digest: str
    program: str = "calibration"

    def key(self) -> str:
        text = json.dumps(asdict(self), sort_keys=True)
        return hashlib.sha1(text.encode()).hexdigest()[:12]


def netlist_digest(netlist: Netlist) -> str:
    """A digest of ``netlist``'s structure: its populations and its connections' ends,
    indices and synapse types (not their CAM counts, run arguments of the program)."""
    h = hashlib.sha256()
    for pop in netlist.populations:
        h.update(f"{pop.name}:{pop.size}:{pop.kind};".encode())
    for proj in netlist.projections:
        h.update(f"{proj.pre}>{proj.post}:{proj.synapse};".encode())
        h.update(np.asarray(proj.pre_idx, dtype=np.int64).tobytes())
        h.update(np.asarray(proj.post_idx, dtype=np.int64).tobytes())
    return h.hexdigest()[:16]


class BenchProgram:
    """The compiled bench of one :class:`BenchStructure`, built in a slot of the cache of
    compiled programs; :meth:`run` runs one simulation of up to ``copies`` configurations."""

    def __init__(self, structure: BenchStructure, netlist: Netlist, profile: Profile,
                 model: NeuronModel, values: dict) -> None:
        self.structure, self.netlist, self.profile, self.model = (structure, netlist,
                                                                  profile, model)
        self.values = values
        self.lock: IO[str] | None = None
        self.directory: Path | None = None
        self.device: Any = None
        self.runs, self.generation = 0, -1

    def compile(self) -> BenchProgram:
        """Claim a slot of the structure's folder and build the program there."""
        self.directory, self.lock = claim_slot(self.structure)
        with building(self.directory):
            (copy_built_program(self.directory)
             or seed_from_sibling(self.directory, self.structure))
            self.directory.mkdir(parents=True, exist_ok=True)
            with standalone_device(self.directory) as device:
                self.device, self.generation = device, standalone_generation()
                self._create()
                compile_program(device, self.directory, self.neurons.name)
        return self

    def close(self) -> None:
        """Free the program's cache slot."""
        if self.lock is not None:
            self.lock.close()
            self.lock = None

    def _create(self) -> None:
        s, net = self.structure, self.netlist
        k, n = s.copies, net.neurons
        clock = Clock(dt=s.dt_ms * ms, name="calibration_clock")
        self.neurons = make_neuron_group(
            n * k, self.profile, {key: np.tile(v, k) for key, v in self.values.items()},
            seed=None, name="calibration_chip", model=self.model, clock=clock)
        self.joints = NeuronGroup(k, JOINT_MODEL, clock=clock, name="calibration_joints",
                                  namespace={"encode_period": s.encode_period_s * second,
                                             "c_span": _c_size(net) - 1})
        self.joints.run_regularly(JOINT_MOVE, dt=s.encode_period_s * second, when="start",
                                  order=0, name="calibration_move")
        self.joints.run_regularly(JOINT_DECODE, dt=s.decode_period_s * second, when="end",
                                  order=0, name="calibration_decode")
        self.generators = self._generators(clock)
        self.synapses = self._synapses(clock)
        self.traces = self._traces(clock)
        self.counter, counting = self._counter(clock)
        self.moved = StateMonitor(self.joints, "b", record=True, when="start", order=5,
                                  dt=s.encode_period_s * second, name="calibration_moved")
        self.decoded = StateMonitor(self.joints, ["c", "silent"], record=True, when="end",
                                    order=1, dt=s.decode_period_s * second,
                                    name="calibration_decoded")
        self.stopwatch = make_stopwatch(s.dt_ms)
        network = Network(self.neurons, self.joints, self.generators, *self.synapses.values(),
                          self.traces, self.counter, counting, self.moved, self.decoded,
                          self.stopwatch)
        self.device.apply_run_args()
        seed_name = self.device.get_array_name(self.joints.variables["noise_seed"])
        threads = max(1, prefs.devices.cpp_standalone.openmp_threads)
        self.device.insert_code("main", f"for (int _i = 0; _i < {threads}; _i++) "
                                        f"brian::_random_generators[_i].seed("
                                        f"(unsigned long) brian::{seed_name}[0] + _i);")
        network.run(s.capacity_s * second, namespace={})

    def _generators(self, clock: Clock) -> NeuronGroup:
        """Every copy's generators, ``b_joint`` linked to its own joint."""
        s, net = self.structure, self.netlist
        g = max(net.inputs, 1)
        group = NeuronGroup(g * s.copies, BENCH_GENERATOR_MODEL, threshold="rand() < rate * dt",
                            clock=clock, name="calibration_generators",
                            namespace={"n_in": _input_size(net), "sigma": SIGMA})
        group.k_in = np.tile(_k_in(net), s.copies)
        group.b_joint = linked_var(self.joints, "b", index=np.repeat(np.arange(s.copies), g))
        group.run_regularly(BENCH_ENCODE, dt=s.encode_period_s * second, when="start",
                            order=1, name="calibration_encode")
        return group

    def _synapses(self, clock: Clock) -> dict[str, Synapses]:
        """Every connection of the netlist in every copy: one Synapses object from the
        generators, one between chip neurons; ``self.slices[(copy, k)]`` is where
        projection ``k`` of copy ``copy`` sits in its side's object."""
        net, k = self.netlist, self.structure.copies
        kinds = {p.name: p.kind for p in net.populations}
        offsets, g = net.offsets(), max(net.inputs, 1)
        columns: dict[str, list] = {"input": [], "chip": []}
        self.slices: dict[tuple[int, int], tuple[str, slice]] = {}
        for copy in range(k):
            for j, proj in enumerate(net.projections):
                side = "input" if kinds[proj.pre] == "input" else "chip"
                pre = (proj.pre_idx + offsets[proj.pre]
                       + copy * (g if side == "input" else net.neurons))
                post = proj.post_idx + offsets[proj.post] + copy * net.neurons
                start = sum(len(c[1]) for c in columns[side])
                self.slices[(copy, j)] = (side, slice(start, start + len(pre)))
                columns[side].append((np.full(len(pre), proj.synapse, dtype=object), pre, post))
        out = {}
        self.sizes = {side: sum(len(p[1]) for p in parts) for side, parts in columns.items()}
        for side, parts in columns.items():
            types, pre, post = (np.concatenate([p[i] for p in parts]) for i in range(3))
            out[side] = make_synapses(self.generators if side == "input" else self.neurons,
                                      self.neurons, types, pre, post, np.zeros(len(pre)),
                                      name=f"calibration_{side}_synapses", clock=clock)
        return out

    def _traces(self, clock: Clock) -> Synapses:
        """One trace synapse per C neuron of each copy onto its joint (Eq. 2 read
        literally, before Brian2 sums the traces into the joints)."""
        net, k = self.netlist, self.structure.copies
        first, size = net.offsets()["C"], _c_size(net)
        traces = Synapses(self.neurons, self.joints, model=PAPER_TRACE_MODEL,
                          on_pre=PAPER_TRACE_ON_PRE, clock=clock, name="calibration_traces")
        i = (np.arange(size)[None, :] + first + net.neurons * np.arange(k)[:, None]).ravel()
        traces.connect(i=i, j=np.repeat(np.arange(k), size))
        traces.k_c = np.tile(np.arange(size), k)
        traces.run_regularly(PAPER_TRACE_READ, dt=self.structure.decode_period_s * second,
                             when="groups", order=-2, name="calibration_trace_read")
        return traces

    def _counter(self, clock: Clock) -> tuple[NeuronGroup, Synapses]:
        """A count of each chip neuron's spikes from ``count_from`` on."""
        size = len(self.neurons)
        counter = NeuronGroup(size, COUNTER_MODEL, clock=clock, name="calibration_counter")
        counting = Synapses(self.neurons, counter, on_pre="n_post += int(t >= count_from_post)",
                            clock=clock, name="calibration_counting")
        counting.connect(j="i")
        return counter, counting

    def run(self, args: dict, seed: int) -> dict[str, np.ndarray]:
        """Run once with ``args`` (run-time arguments) and Poisson ``seed``; return the
        spike counts, the joints' b at every encoder period and c at every decoder period."""
        assert self.directory is not None, "run() needs a compiled program"
        results = f"results_{os.getpid()}_{self.runs}"
        self.runs += 1
        self.device.run(directory=str(self.directory), results_directory=results,
                        with_output=False,
                        run_args={**args, self.joints.noise_seed: seed % 2**31})
        out = {"counts": np.asarray(self.counter.n_),
               "t_b": np.asarray(self.moved.t_), "b": np.asarray(self.moved.b),
               "t_c": np.asarray(self.decoded.t_), "c": np.asarray(self.decoded.c),
               "silent": np.asarray(self.decoded.silent)}
        for monitor in (self.moved, self.decoded):
            for var in monitor.variables.values():
                if isinstance(getattr(var, "size", None), tuple) and len(var.size) == 2:
                    var.size = (0, var.size[1])
        shutil.rmtree(self.directory / results, ignore_errors=True)
        return out

    def chip_arguments(self, values: dict) -> dict:
        """The run arguments that give every copy the chip's parameters ``values``."""
        k = self.structure.copies
        return parameter_arguments(self.neurons, {key: np.tile(v, k) for key, v in values.items()},
                                   self.profile, self.model)


def _input_size(netlist: Netlist) -> int:
    return next(p.size for p in netlist.populations if p.name == "A_in")


def _c_size(netlist: Netlist) -> int:
    return next(p.size for p in netlist.populations if p.name == "C")


def _k_in(netlist: Netlist) -> np.ndarray:
    """Each generator's index within its input population."""
    k = np.zeros(max(netlist.inputs, 1))
    offsets = netlist.offsets()
    for pop in netlist.populations:
        if pop.kind == "input":
            k[offsets[pop.name]:offsets[pop.name] + pop.size] = np.arange(pop.size)
    return k
