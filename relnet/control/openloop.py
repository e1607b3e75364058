"""Open loop: hold a and b fixed, let the network settle, decode c from C's spikes."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TYPE_CHECKING
from collections.abc import Sequence

import numpy as np
from brian2 import second
from brian2 import seed as brian_seed
from tqdm import tqdm

from relnet.chip.device import require_runtime
from relnet.control.compiled.runner import run_compiled
from relnet.control.progress import progress_report
from relnet.control.results import calibration_note
from relnet.control.schedules import HeldPairs
from relnet.control.settings import OPEN_LOOP_TRACE_RULE
from relnet.errors import UsageError
from relnet.network.prepare import build_chip, recorded, resolve_chip
from relnet.network.encoding import Encoder, TraceDecoder, neuron_value
from relnet.storage import save_npz_atomic, write_json_atomic

if TYPE_CHECKING:  # the names of annotations only
    from relnet.network.run_chip import RunChip
    from relnet.chip.profiles import Profile
    from relnet.control.settings import OpenLoopSettings
    from relnet.network.builder import Built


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
    #: the chip's rest trim (:meth:`relnet.network.rest_trim.RestTrim.recorded`): the
    #: closed loop's; the open loop does not apply it (``trim_applied``)
    trim: dict = field(default_factory=lambda: {"trim_gain": 1.0, "trim_worst_shift": 0.0})

    def to_json(self) -> dict[str, Any]:
        return {**self.trim, "trim_applied": False, "rmse": self.rmse, "max_abs_err": self.max_abs_err,
                "latency_s": self.latency_s, "points": self.points,
                "wall_s": self.wall_s, "sim_s": self.sim_s,
                "wall_per_sim_s": self.wall_s / self.sim_s if self.sim_s else None,
                "brian_objects": self.brian_objects, "settings": self.settings}

    def table(self, profile_name: str) -> str:
        """The readable report of ``relnet run openloop``."""
        s = self.settings
        lines = [f"open loop on {profile_name} (mismatch {'on' if s['mismatch'] else 'off'}, "
                 f"seed {s['seed']}, chip seed {s['chip_seed']}), hold {s['hold_s']} s, "
                 f"trace tau {s['tau_s']} s, {s['engine']} engine"
                 + (f", without {', '.join(s['without'])}" if s["without"] else "")
                 + calibration_note(s),
                 "", f"  {'a':>6} {'b':>6} {'a-b':>7} {'decoded':>8} {'error':>7}"]
        if self.trim["trim_worst_shift"]:
            lines[1:1] = [f"  A encodes each target itself: the calibration's rest trim "
                          f"(a shift of at most {self.trim['trim_worst_shift']:.3f}) puts a "
                          f"closed loop's rest on target, and is not applied here"]
        lines += [f"  {a:6.3f} {b:6.3f} {a - b:7.3f} {c:8.3f} {c - (a - b):7.3f}"
                  for a, b, c in self.points]
        lines += ["", f"  RMSE {self.rmse:.4f}, max |error| {self.max_abs_err:.4f}, median "
                      f"latency {self.latency_s:.3f} s",
                  f"  {self.brian_objects} Brian2 objects; {self.wall_s:.1f} s wall for "
                  f"{self.sim_s:.1f} s simulated ({self.wall_s / self.sim_s:.2f} s per s)"]
        return "\n".join(lines)


def grid_points(k: int, n: int = 16) -> list[tuple[float, float]]:
    """``k x k`` neuron-centred pairs: values on input neurons ``round(i*(n-1)/(k-1))``."""
    if not isinstance(k, int) or k < 2:
        raise UsageError(f"--grid {k!r}: must be a whole number >= 2")
    values = np.round(np.linspace(0, n - 1, k)) / (n - 1)
    return [(float(a), float(b)) for a in values for b in values]


def random_points(k: int, seed: int) -> list[tuple[float, float]]:
    """``k`` pairs drawn uniformly in [0, 1]^2 with a seeded generator."""
    if not isinstance(k, int) or k < 1:
        raise UsageError(f"--random {k!r}: must be a whole number >= 1")
    rng = np.random.default_rng(seed)
    return [(float(a), float(b)) for a, b in rng.uniform(0, 1, size=(k, 2))]


def run_openloop(points: Sequence[tuple[float | None, float | None]],
                 settings: "OpenLoopSettings", profile: "Profile | None" = None,
                 progress: bool = True, built: "Built | None" = None) -> "OpenLoopResult":
    """Hold each (a, b) of ``points`` for ``hold_s`` and decode C.

    Parameters
    ----------
    points : list of (a, b)
        Values in [0, 1]; ``(None, None)`` holds every generator silent.
    settings : OpenLoopSettings
    profile : Profile, optional
        The chip (default: ``settings.profile``, loaded).
    progress : bool
        Show a progress bar.
    built : Built, optional
        A network from :func:`relnet.network.prepare.prepare` to reuse (it is run
        on from where it is). Runtime engine only.

    Returns
    -------
    OpenLoopResult
        ``c_decoded`` of a point is the mean decoded value over the second half of its
        hold; ``latency_s`` the median time after a change until the decoded value stays
        within one C-neuron spacing of that settled value.

    Notes
    -----
    With ``settings.engine == "standalone"`` the pairs run as the compiled closed loop's
    program with B fed the held pairs instead of the plant
    (:func:`relnet.control.compiled.runner.run_compiled`); C is decoded there by the same
    exponential trace.
    """
    settings = settings.resolved()
    schedule = HeldPairs(points, settings.hold_s)
    compiled = _check(schedule, settings, built)
    chip = None
    if built is None:
        chip = resolve_chip(settings, profile, progress, fresh_process=compiled)
        settings = recorded(settings, chip)
    t_build = time.perf_counter()
    if compiled:
        assert chip is not None, "the compiled engine builds its own network"
        start, (t, c, objects, built, spikes) = 0.0, _compiled(schedule, settings, chip,
                                                               progress)
    else:
        if built is None:
            assert chip is not None          # resolved above when none was given
            built = build_chip(chip)
        # after the build: a calibration there draws Poisson spikes of its own
        brian_seed(settings.seed)
        start = float(built.network.t / second)
        t, c, objects = _hold_and_decode(built, schedule, settings, progress)
        spikes = np.asarray(built.spikes.t_), np.asarray(built.spikes.i_)
    rows, latencies = _settled(t, c, points, start, settings)
    errors = np.asarray([got - (a - b) for a, b, got in rows
                         if a is not None and b is not None and got is not None])
    finite = errors[np.isfinite(errors)] if errors.size else errors
    rmse = float(np.sqrt(np.mean(errors ** 2))) if errors.size else float("nan")
    lat = np.asarray(latencies, dtype=float)
    return OpenLoopResult(
        settings=settings.to_json(), points=rows, rmse=rmse,
        max_abs_err=float(np.max(np.abs(finite))) if finite.size else float("nan"),
        latency_s=float(np.nanmedian(lat)) if np.any(np.isfinite(lat)) else float("nan"),
        wall_s=time.perf_counter() - t_build, sim_s=len(points) * settings.hold_s,
        trim=(chip.trim if chip is not None else built.trim).recorded(),
        brian_objects=objects, series={"t_s": t, "c_decoded": c, "built": built,
                                       "spike_t": spikes[0], "spike_i": spikes[1]})


def _check(schedule: HeldPairs, settings: OpenLoopSettings, built: Built | None) -> bool:
    """Refuse what the run cannot do, before any work (the values were checked by the
    ``schedule``); True for the compiled engine."""
    if settings.engine != "standalone":
        require_runtime("the open-loop run")
        return False
    flag = settings.flag("engine")
    if built is not None:
        raise UsageError(f"{flag} standalone compiles its own network; a prebuilt one "
                         f"needs {flag} runtime")
    if schedule.silent():
        raise UsageError(f"silent generators (a pair of None) need {flag} runtime")
    return True


def _compiled(schedule: HeldPairs, settings: OpenLoopSettings, chip: RunChip,
              progress: bool) -> tuple[Any, Any, int, Any, tuple[Any, Any]]:
    """The held pairs as a compiled program on ``chip``: its read times, decoded values,
    objects, network and spikes (times, indices)."""
    series, _, _ = run_compiled(schedule, settings.compiled_loop(schedule.duration_s), chip,
                                progress=progress)
    built = series["built"]
    return (series["t_dec"], series["c"], built.brian_objects(), built,
            (series["spike_t"], series["spike_i"]))


def _hold_and_decode(built: Built, schedule: HeldPairs, settings: OpenLoopSettings,
                     progress: bool) -> tuple[np.ndarray, np.ndarray, int]:
    """Run the network through ``schedule``'s pairs in one Network.run; return the read
    times, the decoded values and the objects scheduled."""
    encoder = Encoder(built, settings.n, settings.rate_max_hz)
    decoder = TraceDecoder(built.spikes, built.neuron_slices["C"], settings.tau_s,
                           rule=OPEN_LOOP_TRACE_RULE)
    decoded_t, decoded_c = [], []
    start = float(built.network.t / second)
    held = [-1]                    # index of the pair the generators encode

    def decode() -> None:
        t = float(built.network.t / second)
        decoded_t.append(t)
        decoded_c.append(decoder.read(t))

    def encode() -> None:
        k = schedule.index(float(built.network.t / second) - start)
        if k != held[0]:
            held[0] = k
            a, b = schedule.points[k]
            # no rest trim: it moves c's zero where a loop rests, and off a - b elsewhere
            encoder.set(a, b)
        encoder.apply()

    ops = [built.every(settings.encode_period_s, encode, when="start", name="encoder"),
           built.every(settings.decode_period_s, decode, when="end", name="decoder")]
    built.network.add(*ops)
    objects = built.brian_objects()
    pairs = len(schedule.points)
    bar = tqdm(total=pairs, desc="open loop", unit="point", disable=not progress,
               leave=False,
               bar_format="{l_bar}{bar}| {n:.0f}/{total} points [{elapsed}<{remaining}]")
    try:
        built.network.run(schedule.duration_s * second,
                          report=progress_report(bar, pairs) if progress else None,
                          report_period=1 * second)
    finally:
        bar.close()
        built.network.remove(*ops)
    return np.asarray(decoded_t), np.asarray(decoded_c), objects


def _settled(t: np.ndarray, c: np.ndarray, points: Sequence[tuple[float | None, float | None]],
             start: float,
             settings: OpenLoopSettings) -> tuple[list[list[float | None]], list[float]]:
    """Each point's settled decoded value (``[a, b, c]``) and how long it took to settle."""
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
    return rows, latencies


def save(result: OpenLoopResult, directory: str | Path) -> None:
    """Write ``spikes.npz``, ``decoded.npz`` and ``openloop.json`` (with the parameters)
    into ``directory``, each atomically."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    built = result.series["built"]
    names = [p.name for p in built.netlist.populations if p.kind != "input"]
    owner = np.empty(built.netlist.neurons, dtype=np.int16)
    for k, name in enumerate(names):
        owner[built.neuron_slices[name]] = k
    idx = np.asarray(result.series["spike_i"], dtype=int)
    local = idx - np.asarray([built.neuron_slices[names[o]].start for o in owner[idx]],
                             dtype=int) if idx.size else idx
    save_npz_atomic(directory / "spikes.npz", t_s=result.series["spike_t"], index=local,
                    population=owner[idx], population_names=np.asarray(names))
    pts = np.asarray([[np.nan if v is None else v for v in p] for p in result.points], float)
    save_npz_atomic(directory / "decoded.npz", t_s=result.series["t_s"],
                    c_decoded=result.series["c_decoded"], points=pts)
    write_json_atomic(directory / "openloop.json", result.to_json())
