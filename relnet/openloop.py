"""Open loop: hold a and b fixed, let the network settle, decode c from C's spikes."""
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from brian2 import second
from brian2 import seed as brian_seed
from tqdm import tqdm

from relnet.builder import DEFAULT_DT_MS, build
from relnet.encoding import TraceDecoder, gaussian_rates, neuron_value
from relnet.errors import UsageError
from relnet.quantities import require_positive, require_unit_interval, require_whole_steps
from relnet.netlist import write_json_atomic
from relnet.network import RelationalConfig, relational_netlist
from relnet.placement import place


@dataclass
class OpenLoopSettings:
    """Parameters of an open-loop run (all recorded with its results)."""

    profile: str = "dynapse1"
    mismatch: bool = True
    seed: int = 1                  # Poisson noise (Brian2's seed)
    chip_seed: int = None          # device mismatch; None: same as seed
    hold_s: float = 1.0
    tau_s: float = 0.1             # decoder trace time constant
    decode_period_s: float = 0.06
    encode_period_s: float = 0.02
    dt_ms: float = DEFAULT_DT_MS
    n: int = 16
    without: tuple = ()
    rate_max_hz: float = 250.0
    calibrate: bool = False        # trim the hidden layer's weights first (relnet.calibration)
    #: a calibration file to use (``relnet calibrate --save``); with ``calibrate``, where
    #: the measured calibration is kept and, if there already, read back
    calibration: str = None

    def __post_init__(self):
        for name in ("hold_s", "tau_s", "decode_period_s", "encode_period_s", "dt_ms",
                     "rate_max_hz"):
            require_positive(getattr(self, name), name)
        if self.rate_max_hz > 1000:
            raise UsageError(f"rate_max_hz = {self.rate_max_hz}: at most 1000 Hz")
        if self.chip_seed is None:
            self.chip_seed = self.seed
        # the encoder and decoder run every so many steps of the network's clock
        for name in ("encode_period_s", "decode_period_s"):
            require_whole_steps(getattr(self, name), self.dt_ms, name)


class Encoder:
    """Sets the generators of A_in and B_in from the current (a, b), at each call."""

    def __init__(self, built, n, rate_max_hz):
        self.inputs = built.inputs
        self.a_slice, self.b_slice = built.input_slices["A_in"], built.input_slices["B_in"]
        self.rates = np.zeros(len(built.inputs))
        self.n, self.rate_max = n, rate_max_hz
        self.a = self.b = None

    def set(self, a, b):
        """Encode ``a`` and ``b`` (each in [0, 1], or None for silent generators)."""
        self.a, self.b = a, b
        self.rates[self.a_slice] = 0 if a is None else gaussian_rates(a, self.n, self.rate_max)
        self.rates[self.b_slice] = 0 if b is None else gaussian_rates(b, self.n, self.rate_max)

    def apply(self):
        # rates_ skips the unit check: this runs every 20 ms of simulated time
        self.inputs.rates_ = self.rates


@dataclass
class OpenLoopResult:
    """Decoded values per held input pair, and the time series behind them."""

    settings: dict
    points: list                   # [[a, b, c_decoded], ...]
    rmse: float
    max_abs_err: float
    latency_s: float
    wall_s: float
    sim_s: float
    brian_objects: int
    series: dict = field(default_factory=dict, repr=False)

    def to_json(self):
        return {"rmse": self.rmse, "max_abs_err": self.max_abs_err,
                "latency_s": self.latency_s, "points": self.points,
                "wall_s": self.wall_s, "sim_s": self.sim_s,
                "wall_per_sim_s": self.wall_s / self.sim_s if self.sim_s else None,
                "brian_objects": self.brian_objects, "settings": self.settings}


def grid_points(k, n=16):
    """``k x k`` neuron-centred pairs: values on input neurons ``round(i*(n-1)/(k-1))``."""
    if not isinstance(k, int) or k < 2:
        raise UsageError(f"--grid {k!r}: must be a whole number >= 2")
    values = np.round(np.linspace(0, n - 1, k)) / (n - 1)
    return [(float(a), float(b)) for a in values for b in values]


def random_points(k, seed):
    """``k`` pairs drawn uniformly in [0, 1]^2 with a seeded generator."""
    if not isinstance(k, int) or k < 1:
        raise UsageError(f"--random {k!r}: must be a whole number >= 1")
    rng = np.random.default_rng(seed)
    return [(float(a), float(b)) for a, b in rng.uniform(0, 1, size=(k, 2))]


def progress_report(bar, total):
    """A ``Network.run`` report callback that moves the tqdm ``bar`` to ``total`` (in
    the bar's units) as the run completes; one long run with this is cheaper than many
    short ones, each of which pays ``Network.run``'s preparation."""
    def report(elapsed, completed, start, duration):
        bar.update(completed * total - bar.n)
    return report


def prepare(settings, profile, progress=False):
    """Build the network for ``settings`` (placing it first on a real chip's profile;
    with ``settings.calibrate``, calibrating that chip's hidden layer first; with
    ``settings.calibration``, using that file's calibration).

    Brian2's random state is left as the calibration left it: seed it after this.
    """
    netlist = relational_netlist(RelationalConfig(n=settings.n, without=tuple(settings.without)))
    netlist.placement = place(netlist, profile)
    mismatch_seed = profile.mismatch_seed(settings.chip_seed, settings.mismatch)
    if settings.calibrate or settings.calibration:
        from relnet.calibration import calibrated
        netlist = calibrated(netlist, profile, mismatch_seed, dt_ms=settings.dt_ms,
                             progress=progress, path=settings.calibration,
                             measure=settings.calibrate)
    return build(netlist, profile, seed=mismatch_seed, dt_ms=settings.dt_ms)


def run_openloop(points, settings, profile, progress=True, built=None):
    """Hold each (a, b) of ``points`` for ``hold_s`` and decode C.

    Parameters
    ----------
    points : list of (a, b)
        Values in [0, 1]; ``(None, None)`` holds every generator silent.
    settings : OpenLoopSettings
    profile : Profile
    progress : bool
        Show a progress bar.
    built : Built, optional
        A network from :func:`prepare` to reuse (it is run on from where it is).

    Returns
    -------
    OpenLoopResult
        ``c_decoded`` of a point is the mean decoded value over the second half of its
        hold; ``latency_s`` the median time after a change until the decoded value stays
        within one C-neuron spacing of that settled value.
    """
    for a, b in points:
        for name, v in (("a", a), ("b", b)):
            if v is not None:
                require_unit_interval(v, name)
    from relnet.loop import require_runtime
    require_runtime("the open-loop run")
    t_build = time.perf_counter()
    built = built or prepare(settings, profile, progress=progress)
    # after the build: a calibration there draws Poisson spikes of its own
    brian_seed(settings.seed)
    encoder = Encoder(built, settings.n, settings.rate_max_hz)
    decoder = TraceDecoder(built.spikes, built.neuron_slices["C"], settings.tau_s)
    decoded_t, decoded_c = [], []

    def decode():
        t = float(built.network.t / second)
        decoded_t.append(t)
        decoded_c.append(decoder.read(t))

    start = float(built.network.t / second)
    held = [-1]                    # index of the pair the generators encode

    def encode():
        # the pair held now: the run is one Network.run, each pair held for hold_s
        k = int((float(built.network.t / second) - start) / settings.hold_s + 1e-9)
        if k != held[0] and k < len(points):
            held[0] = k
            encoder.set(*points[k])
        encoder.apply()

    ops = [built.every(settings.encode_period_s, encode, when="start", name="encoder"),
           built.every(settings.decode_period_s, decode, when="end", name="decoder")]
    built.network.add(*ops)
    bar = tqdm(total=len(points), desc="open loop", unit="point", disable=not progress,
               leave=False,
               bar_format="{l_bar}{bar}| {n:.0f}/{total} points [{elapsed}<{remaining}]")
    try:
        built.network.run(len(points) * settings.hold_s * second,
                          report=progress_report(bar, len(points)) if progress else None,
                          report_period=1 * second)
    finally:
        bar.close()
        built.network.remove(*ops)
    wall = time.perf_counter() - t_build
    t, c = np.asarray(decoded_t), np.asarray(decoded_c)
    rows, latencies = [], []
    spacing = neuron_value(1, settings.n) - neuron_value(0, settings.n)
    for k, (a, b) in enumerate(points):
        t0 = start + k * settings.hold_s
        t1 = t0 + settings.hold_s
        inside = (t > t0 + 1e-9) & (t <= t1 + 1e-9)
        late = inside & (t > t0 + settings.hold_s / 2)
        settled = float(np.nanmean(c[late])) if np.any(np.isfinite(c[late])) else float("nan")
        rows.append([a, b, settled])
        if np.isfinite(settled):
            ts, cs = t[inside], c[inside]
            bad = np.flatnonzero(~(np.abs(cs - settled) <= spacing))
            first_ok = 0 if bad.size == 0 else int(bad[-1]) + 1
            latencies.append(float(ts[first_ok] - t0) if first_ok < len(ts) else float("nan"))
    errors = np.asarray([r[2] - (r[0] - r[1]) for r in rows if r[0] is not None])
    finite = errors[np.isfinite(errors)] if errors.size else errors
    rmse = float(np.sqrt(np.mean(errors ** 2))) if errors.size else float("nan")
    lat = np.asarray(latencies, dtype=float)
    return OpenLoopResult(
        settings=_settings_json(settings), points=rows, rmse=rmse,
        max_abs_err=float(np.max(np.abs(finite))) if finite.size else float("nan"),
        latency_s=float(np.nanmedian(lat)) if np.any(np.isfinite(lat)) else float("nan"),
        wall_s=wall, sim_s=len(points) * settings.hold_s,
        brian_objects=built.brian_objects() + len(ops),
        series={"t_s": t, "c_decoded": c, "built": built})


def _settings_json(settings):
    data = asdict(settings)
    data["without"] = list(settings.without)
    return data


def save(result, directory):
    """Write ``spikes.npz``, ``decoded.npz`` and ``openloop.json`` (with the parameters)
    into ``directory``, each atomically."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    built = result.series["built"]
    names = [p.name for p in built.netlist.populations if p.kind != "input"]
    owner = np.empty(built.netlist.neurons, dtype=np.int16)
    for k, name in enumerate(names):
        owner[built.neuron_slices[name]] = k
    idx = np.asarray(built.spikes.i_)
    local = idx - np.asarray([built.neuron_slices[names[o]].start for o in owner[idx]],
                             dtype=int) if idx.size else idx
    save_npz_atomic(directory / "spikes.npz", t_s=np.asarray(built.spikes.t_), index=local,
                    population=owner[idx], population_names=np.asarray(names))
    pts = np.asarray([[np.nan if v is None else v for v in p] for p in result.points], float)
    save_npz_atomic(directory / "decoded.npz", t_s=result.series["t_s"],
                    c_decoded=result.series["c_decoded"], points=pts)
    write_json_atomic(directory / "openloop.json", result.to_json())


def save_npz_atomic(path, **arrays):
    """``numpy.savez_compressed`` to a temporary name, then rename."""
    import os
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp.npz")
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)
