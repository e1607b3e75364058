"""The closed loop as one compiled program (Brian2's cpp_standalone device).

The runtime loop (:mod:`relnet.loop`) runs plant, encoder and decoder as Python
``network_operation`` callbacks, which cpp_standalone cannot run. Here they are Brian2
code too, so the whole loop is one C++ program:

* the plant is a one-row group (:data:`relnet.plant.PLANT_MODEL`), stepped every 10 ms
  by :data:`relnet.plant.PLANT_STEP`, the update pymunk performs;
* the generators are a NeuronGroup that fires with probability ``rate * dt`` per step,
  as a PoissonGroup does; every 20 ms :data:`ENCODE` sets their rates by the paper's
  Eq. 1 from the target (a TimedArray of the schedule) and from the plant's angle (a
  linked variable);
* each C neuron's trace (Eq. 2) lives on a synapse from it to the controller
  (:data:`TRACE_MODEL`), which sums the traces (Eq. 3) and every 60 ms commands the
  plant ``Kp * c * scale`` (:data:`DECODE`).

Within a time step the order is the runtime loop's: at ``start`` the encoder reads the
plant (advanced to this time) and sets the rates; at ``end`` the decoder reads C and
commands the plant, which then moves for the next 10 ms. (The traces are summed in
Brian2's ``groups`` slot, so a read misses the C spikes of its own 0.1 ms step, which
the runtime decoder sees; they count at the next read.)

The program is compiled once per *structure* (network size, ablation, dt, duration,
periods, profile); Kp, tau, the scale, both seeds (Poisson noise and chip mismatch), the
starting position and the target schedule are run-time arguments of the program
(Brian2's ``run_args``; the chip as its parameter arrays and the constants derived
from them), so a trial that changes only those does not recompile. Each
process compiles into its own slot of the cache directory (:func:`cache_dir`), so
parallel workers never write into a program another one is running.
"""
import fcntl
import hashlib
import json
import math
import os
import re
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from brian2 import (Hz, NeuronGroup, StateMonitor, Synapses, TimedArray, amp, farad,
                    get_unit, ms, second)

from relnet import equations
from relnet.builder import build, core_parameters
from relnet.encoding import SIGMA
from relnet.errors import SimulationError, UsageError
from relnet.network import RelationalConfig, relational_netlist
from relnet.neuron import derived_values, neuron_parameters
from relnet.placement import place
from relnet.plant import PLANT_MODEL, PLANT_STEP, YawParameters, plant_namespace

#: Environment variable naming the folder of compiled programs (default: the user cache).
CACHE_ENV = "RELNET_STANDALONE_DIR"

#: The generators: Poisson spike sources whose rate the encoder sets every 20 ms.
GENERATOR_MODEL = """
rate : Hz
k_in : 1 (constant)          # index of the generator in its population, 0..n-1
reads_plant : 1 (constant)   # 1: encodes the plant's position (B_in); 0: the target (A_in)
encodes : 1 (constant)       # 0 for a generator outside A_in and B_in (kept silent)
theta_plant : 1 (linked)     # the plant's angle (rad)
rate_max : Hz (shared, constant)
"""
GENERATOR_THRESHOLD = "rand() < rate * dt"

#: Paper Eq. 1, with the plant's angle read as the encoder does (normalised, within the
#: joint's range) and the target from the schedule's TimedArray.
ENCODE = """
value = reads_plant * clip((theta_plant * 180 / pi + limit_deg) / (2 * limit_deg), 0, 1) + (1 - reads_plant) * target_schedule(t)
rate = encodes * rate_max * exp(-(k_in - value * (n_in - 1))**2 / (2 * sigma**2))
"""

#: One synapse per C neuron onto the controller: the neuron's trace (Eq. 2), kept as
#: its value ``E`` at its last spike ``tE`` and summed, decayed to now, into the
#: controller's centre-of-mass numerator and denominator (Eq. 3).
TRACE_MODEL = """
k_c : 1 (constant)
E : 1
tE : second
num_post = k_c * E * exp(-(t - tE) / tau_trace_post) : 1 (summed)
den_post = E * exp(-(t - tE) / tau_trace_post) : 1 (summed)
"""
TRACE_ON_PRE = """
E = E * exp(-(t - tE) / tau_trace_post) + 1
tE = t
"""

#: Eq. 2 read literally (``--trace-rule paper``; :data:`relnet.encoding.TRACE_RULES`): a
#: spike only counts and marks the time; at each read (:data:`PAPER_TRACE_READ`, every
#: 60 ms, before the sums) the trace takes in the new spikes and decays by the time since
#: the neuron's last spike, and the sums read it as it was left.
PAPER_TRACE_MODEL = """
k_c : 1 (constant)
E : 1
tE : second
n_new : 1
num_post = k_c * E : 1 (summed)
den_post = E : 1 (summed)
"""
PAPER_TRACE_ON_PRE = """
n_new += 1
tE = t
"""
PAPER_TRACE_READ = """
E = (E + n_new) * exp(-(t - tE) / tau_trace_post)
n_new = 0
"""

#: The controller: the plant's state plus the decoder's sums and the P command.
CONTROLLER_MODEL = PLANT_MODEL + """
num : 1
den : 1
c : 1
silent : 1
kp : 1 (shared, constant)
scale : Hz (shared, constant)      # rad/s of joint velocity per unit of Kp * c
tau_trace : second (shared, constant)
noise_seed : integer (shared, constant)
"""
#: Paper Eq. 3 and the P command; a silent C carries no error, so the joint holds still.
DECODE = """
silent = int(den <= 0)
c = (2 * num / (den + silent) / c_span - 1) * (1 - silent)
command = kp * c * scale
"""


@dataclass(frozen=True)
class Structure:
    """What the compiled program depends on; everything else is a run-time argument."""

    n: int
    without: tuple
    dt_ms: float
    duration_s: float
    encode_period_s: float
    decode_period_s: float
    profile: str
    trace_rule: str = "exponential"

    @classmethod
    def of(cls, settings):
        return cls(n=settings.n, without=tuple(sorted(settings.without)),
                   dt_ms=float(settings.dt_ms), duration_s=float(settings.duration_s),
                   encode_period_s=float(settings.encode_period_s),
                   decode_period_s=float(settings.decode_period_s), profile=settings.profile,
                   trace_rule=settings.trace_rule)

    def key(self):
        text = json.dumps(self.__dict__, sort_keys=True, default=list)
        return hashlib.sha1(text.encode()).hexdigest()[:12]


def cache_dir():
    """Folder of the compiled programs: ``$RELNET_STANDALONE_DIR``, or
    ``$XDG_CACHE_HOME/relnet/standalone`` (``~/.cache/relnet/standalone``)."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "relnet" / "standalone"


def _claim_slot(folder):
    """Lock the first free slot of ``folder``; return its path and the open lock file,
    which holds the slot until it is closed or this process ends (a program is compiled
    and run in one slot by one process at a time)."""
    folder.mkdir(parents=True, exist_ok=True)
    for k in range(64):
        handle = open(folder / f"slot{k}.lock", "w")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            continue
        return folder / f"slot{k}", handle
    raise SimulationError(f"all 64 slots of {folder} are in use by other processes")


_CURRENT = {}


def activate_device(directory):
    """Select Brian2's cpp_standalone device for a new program in ``directory``."""
    from brian2 import device, get_device, prefs, set_device
    flags = prefs.codegen.cpp.extra_compile_args_gcc
    if "-fopenmp-simd" not in flags:     # honours the "omp simd" of :func:`_vectorised`
        prefs.codegen.cpp.extra_compile_args_gcc = list(flags) + ["-fopenmp-simd"]
    from brian2.devices.cpp_standalone.device import CPPStandaloneDevice
    if isinstance(get_device(), CPPStandaloneDevice):
        device.reinit()
        device.activate(directory=str(directory), build_on_run=False)
    else:
        set_device("cpp_standalone", directory=str(directory), build_on_run=False)


class CompiledLoop:
    """The closed loop of one :class:`Structure`, compiled once, run many times.

    Parameters
    ----------
    settings : relnet.loop.LoopSettings
        Its structural fields fix the program; the others are defaults of :meth:`run`.
    profile : Profile
    directory : path, optional
        Where to compile (default: a slot of :func:`cache_dir`).
    """

    def __init__(self, settings, profile, directory=None):
        self.structure = Structure.of(settings)
        self.profile = profile
        self.lock = None
        if directory:
            self.directory = Path(directory)
        else:
            self.directory, self.lock = _claim_slot(cache_dir() / self.structure.key())
        self.directory.mkdir(parents=True, exist_ok=True)
        self.runs = 0
        tick = time.perf_counter()
        activate_device(self.directory)
        self._create(settings)
        compile_program(self.directory, self.built.neurons.name)
        self.build_s = time.perf_counter() - tick

    def _create(self, settings):
        s = self.structure
        netlist = relational_netlist(RelationalConfig(n=s.n, without=s.without))
        netlist.placement = place(netlist, self.profile)
        self.netlist = netlist
        dt = s.dt_ms * ms
        yaw = YawParameters()
        offsets = netlist.offsets()
        n_inputs = max(netlist.inputs, 1)

        controller = NeuronGroup(1, CONTROLLER_MODEL, dt=yaw.physics_dt_s * second,
                                 namespace={**plant_namespace(yaw), "c_span": 2 * s.n - 2},
                                 name="controller")
        steps = int(round(s.duration_s / s.encode_period_s)) + 1
        self.target_schedule = TimedArray(np.zeros(steps), dt=s.encode_period_s * second,
                                          name="target_schedule")
        generators = NeuronGroup(n_inputs, GENERATOR_MODEL, threshold=GENERATOR_THRESHOLD,
                                 dt=dt, name="generators",
                                 namespace={"limit_deg": yaw.limit_deg, "n_in": s.n,
                                            "sigma": SIGMA,
                                            "target_schedule": self.target_schedule})
        k_in, reads, encodes = (np.zeros(n_inputs) for _ in range(3))
        for name, is_b in (("A_in", 0), ("B_in", 1)):
            sl = slice(offsets[name], offsets[name] + s.n)
            k_in[sl], reads[sl], encodes[sl] = np.arange(s.n), is_b, 1
        generators.k_in, generators.reads_plant, generators.encodes = k_in, reads, encodes
        generators.theta_plant = _linked(controller, n_inputs)
        generators.run_regularly(ENCODE, dt=s.encode_period_s * second, when="start",
                                 name="encoder")

        built = build(netlist, self.profile, seed=None, dt_ms=s.dt_ms, inputs=generators)
        c_view = built.views["C"]
        literal = s.trace_rule == "paper"
        traces = Synapses(c_view, controller,
                          model=PAPER_TRACE_MODEL if literal else TRACE_MODEL,
                          on_pre=PAPER_TRACE_ON_PRE if literal else TRACE_ON_PRE,
                          dt=dt, name="traces")
        traces.connect(j="0")
        traces.k_c = "i"
        if literal:
            # before Brian2 sums the traces into the controller (groups slot, order -1)
            traces.run_regularly(PAPER_TRACE_READ, dt=s.decode_period_s * second,
                                 when="groups", order=-2, name="trace_read")
        controller.run_regularly(DECODE, dt=s.decode_period_s * second, when="end",
                                 order=0, name="decoder")
        controller.run_regularly(PLANT_STEP, dt=yaw.physics_dt_s * second, when="end",
                                 order=2, name="plant_step")
        # sampled as the runtime loop samples: the plant before the encoder reads it,
        # the decoder right after it decides
        self.sensed = StateMonitor(controller, "theta", record=0,
                                   dt=s.encode_period_s * second, when="start", order=-5,
                                   name="sensed")
        self.acted = StateMonitor(controller, ["c", "silent", "command"], record=0,
                                  dt=s.decode_period_s * second, when="end", order=1,
                                  name="acted")
        built.network.add(controller, traces, self.sensed, self.acted)
        self.built, self.controller, self.generators = built, controller, generators

        from brian2 import device
        # values given on the command line replace the build's from here on
        device.apply_run_args()
        seed_name = device.get_array_name(controller.variables["noise_seed"])
        device.insert_code("main", f"for (int _i = 0; _i < {_threads()}; _i++) "
                                   f"brian::_random_generators[_i].seed("
                                   f"(unsigned long) brian::{seed_name}[0] + _i);")
        # every constant comes from a group's namespace, none from this function's locals
        built.network.run(s.duration_s * second, namespace={})

    def run_args(self, schedule, settings):
        """The program's arguments for one trial (see :meth:`run`)."""
        s = self.structure
        if Structure.of(settings) != s:
            raise UsageError(f"settings {Structure.of(settings)} do not match the compiled "
                             f"program's {s}")
        mismatch_seed = self.profile.mismatch_seed(settings.chip_seed, settings.mismatch)
        values = neuron_parameters(self.built.netlist.neurons, self.profile,
                                   core_parameters(self.built.netlist, self.profile),
                                   seed=mismatch_seed)
        neurons = self.built.neurons
        args = {getattr(neurons, key): value * (amp if key in equations.PARAMETERS["currents"]
                                                 else farad)
                for key, value in values.items()}
        for key, value in derived_values(values, self.profile).items():
            view = getattr(neurons, key)
            args[view] = value * get_unit(view.dim)
        times = np.arange(len(self.target_schedule.values)) * s.encode_period_s
        start = settings.start if settings.start is not None else schedule(0.0)
        yaw = YawParameters()
        ctl = self.controller
        args.update({
            self.target_schedule: np.array([schedule(t) for t in times], dtype=float),
            ctl.theta: math.radians(yaw.angle(start)),
            ctl.kp: float(settings.kp),
            ctl.scale: math.radians(settings.scale_deg_s) * Hz,
            ctl.tau_trace: settings.tau_s * second,
            ctl.noise_seed: int(settings.seed),
            self.generators.rate_max: settings.rate_max_hz * Hz,
        })
        if settings.calibration:
            args.update(self.calibrated_weights(settings.calibration, mismatch_seed))
        return args

    def calibrated_weights(self, path, chip_seed):
        """Run arguments that give every synapse the CAM count the calibration file
        ``path`` sets for the chip ``chip_seed`` (a calibration changes weights only, so
        the program is the nominal network's)."""
        from relnet.calibration import calibrated
        netlist = calibrated(self.netlist, self.profile, chip_seed, path=path, measure=False)
        where = self.built.projection_synapses
        sizes = {}
        for syn, sl in where.values():
            sizes[syn] = max(sizes.get(syn, 0), sl.stop)
        counts = {syn: np.zeros(size) for syn, size in sizes.items()}
        for k, proj in enumerate(netlist.projections):
            syn, sl = where[k]
            counts[syn][sl] = proj.multiplicity
        return {syn.multiplicity: values for syn, values in counts.items()}

    def run(self, schedule, settings):
        """Run one trial; return the runtime loop's series (``t``, ``target``,
        ``position``, ``t_dec``, ``c``, ``command``) and the run's wall time."""
        from brian2 import device
        args = self.run_args(schedule, settings)
        results = f"results_{os.getpid()}_{self.runs}"
        self.runs += 1
        tick = time.perf_counter()
        device.run(directory=str(self.directory), results_directory=results,
                   with_output=False, run_args=args)
        #: seconds the program spent in its simulation loop (the rest of ``wall`` is
        #: starting it, loading its arrays and reading its results)
        self.last_loop_s = device._last_run_time
        wall = time.perf_counter() - tick
        yaw = YawParameters()
        t = np.asarray(self.sensed.t_)
        theta = np.asarray(self.sensed.theta[0])
        position = yaw.normalise(np.degrees(theta))
        t_dec = np.asarray(self.acted.t_)
        silent = np.asarray(self.acted.silent[0]) > 0.5
        c = np.where(silent, np.nan, np.asarray(self.acted.c[0]))
        command = np.degrees(np.asarray(self.acted.command_[0]))
        target = np.asarray(args[self.target_schedule])
        series = {"t": t, "target": target[:len(t)],
                  "position": position, "t_dec": t_dec, "c": c, "command": command,
                  "spike_i": np.asarray(self.built.spikes.i_),
                  "spike_t": np.asarray(self.built.spikes.t_)}
        shutil.rmtree(self.directory / results, ignore_errors=True)
        bad = ~np.isfinite(position)
        if bad.any():
            raise SimulationError(f"at t = {t[bad][0]:.3f} s the compiled plant's angle is "
                                  f"not finite: the loop diverged")
        return series, wall


_CLOCK_RESET = re.compile(r"^\s*_array_\w*clock_(timestep\[0\] = 0|t\[0\] = 0\.0);$")
_IDLE_CLOCK = re.compile(r"^\s*\w+\.add\(&\w+, NULL\);$")


def _sorted_sets(text):
    """Put the lines Brian2 writes in a Python set's order (clock resets, idle clocks)
    into sorted order, so that the same model gives the same ``main.cpp`` in every
    process."""
    lines = text.split("\n")
    out, k = [], 0
    while k < len(lines):
        for pattern in (_CLOCK_RESET, _IDLE_CLOCK):
            end = k
            while end < len(lines) and pattern.match(lines[end]):
                end += 1
            if end > k:
                out.extend(sorted(lines[k:end]))
                k = end
                break
        else:
            out.append(lines[k])
            k += 1
    return "\n".join(out)


_NEURON_LOOP = "    for(int _idx=0; _idx<_N; _idx++)\n"


def _vectorised(text):
    """Let gcc vectorise the chip's state update, most of the run time: Brian2 has no
    switch for it. The loop is marked ``omp simd`` (it is one independent update per
    neuron) and ``exp`` is declared to have SIMD versions (glibc's libmvec, within
    4 ulp), which the membrane's feedback sigmoid needs. Measured: the update takes
    0.65 s instead of 1.06 s per 5 simulated s on this machine's AVX2/AVX-512 Xeon."""
    if text.count(_NEURON_LOOP) != 1 or "#include<cmath>\n" not in text:
        return text          # not the template this was written for: leave it alone
    text = text.replace("#include<cmath>\n", '#include<cmath>\n#pragma omp declare simd '
                        'notinbranch\nextern "C" double exp(double) throw();\n', 1)
    return text.replace(_NEURON_LOOP, "    #pragma omp simd\n" + _NEURON_LOOP, 1)


def _edit_source(path, edit, before):
    """Apply ``edit`` to the source ``path`` just written; if the result is what the
    last build left there, restore that file's time stamp."""
    if not path.exists():
        return
    text = edit(path.read_text())
    path.write_text(text)
    if before is not None and before[0] == text:
        os.utime(path, ns=(before[1].st_atime_ns, before[1].st_mtime_ns))


def compile_program(directory, chip_name):
    """Generate and compile the program of the current cpp_standalone device into
    ``directory`` (from :func:`activate_device`), with the chip's state update
    vectorised and ``main.cpp`` in a stable order; only what changed is recompiled."""
    from brian2 import device
    from brian2.codegen.cpp_prefs import get_compiler_and_args
    directory = Path(directory)
    # Brian2 rewrites its sources on every build; the two edited here get back their
    # old time stamps if nothing else changed, so make finds nothing to do
    edits = {directory / "main.cpp": _sorted_sets,
             directory / "code_objects" / f"{chip_name}_stateupdater_codeobject.cpp":
                 _vectorised}
    before = {path: (path.read_text(), path.stat()) for path in edits if path.exists()}
    device.build(directory=str(directory), compile=False, run=False, with_output=False)
    for path, edit in edits.items():
        _edit_source(path, edit, before.get(path))
    device.compile_source(str(directory), get_compiler_and_args()[0], debug=False,
                          clean=False)


def _linked(group, size):
    from brian2 import linked_var
    return linked_var(group, "theta", index=np.zeros(size, dtype=int))


def _threads():
    from brian2 import prefs
    return max(1, prefs.devices.cpp_standalone.openmp_threads)


def compiled_loop(settings, profile, progress=False):
    """This process's compiled program for ``settings``' structure (building it if this
    is the first trial of that structure here; the compiler only redoes what changed)."""
    structure = Structure.of(settings)
    loop = _CURRENT.get("loop")
    if loop is None or loop.structure != structure or loop.profile.name != profile.name:
        if progress:
            print(f"building the compiled loop for {structure.duration_s:g} s on "
                  f"{structure.profile} (the first build compiles, about 20 s)",
                  file=sys.stderr, flush=True)
        if loop is not None and loop.lock is not None:
            loop.lock.close()            # another structure: free the old slot
        loop = CompiledLoop(settings, profile)
        _CURRENT["loop"] = loop
    return loop


def run_compiled(schedule, settings, profile, progress=True):
    """Run one closed-loop trial as a compiled program; the standalone twin of
    :func:`relnet.loop.run_closed_loop`, with the same measures.

    Returns
    -------
    relnet.loop.LoopResult
        ``series["built"]`` is the program's network; ``build_s`` in the measures is the
        time spent generating and compiling it in this call (0 when it was reused).
    """
    from relnet.loop import LoopResult, _json, measure
    wall0 = time.perf_counter()
    if settings.calibration:
        # a wrong or missing file fails here, not after minutes of compiling
        from relnet.calibration import Calibration
        Calibration.load(settings.calibration).require_chip(
            profile.name, profile.mismatch_seed(settings.chip_seed, settings.mismatch),
            relational_netlist(RelationalConfig(
                n=settings.n, without=tuple(settings.without))).name,
            where=str(Calibration.file(settings.calibration)))
    fresh = _CURRENT.get("loop")
    loop = compiled_loop(settings, profile, progress=progress)
    build_s = loop.build_s if loop is not fresh else 0.0
    series, run_wall = loop.run(schedule, settings)
    series["built"] = loop.built
    measures = measure(schedule, series)
    cap = YawParameters().velocity_limit_deg_s
    measures["saturated_fraction"] = float(np.mean(np.abs(series["command"]) > cap))
    measures["build_s"] = build_s
    measures["program_loop_s"] = loop.last_loop_s
    return LoopResult(settings=_json(settings), schedule=_json(schedule), measures=measures,
                      series=series, wall_s=time.perf_counter() - wall0, run_wall_s=run_wall)
