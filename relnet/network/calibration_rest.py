"""The calibration's last phase: where the loop rests, and the trim that puts it on target.

A P loop on a joint commanded in velocity rests where the decoded c is zero. C is a
winner-take-all, so c(a, b) is not a straight line through b = a: it sticks to a C
neuron and then jumps (on chip 7 of dynapse1_mm10 c(0.6, 0.6) = +0.046 but c(0.55, 0.6)
= -0.081). So c(a, a) does not say where the loop rests; the zero crossing does. This
phase measures it directly. Each copy of the calibrated chip (side by side, as the rest of
the calibration: :mod:`relnet.network.calibration_bench`) closes its own loop, as the
closed loop does but around a joint without inertia: every decoder period the loop's
decoder (its trace, its rule) reads the copy's C and sets the joint's velocity
(``db/dt = FOLLOW_HZ * c``); every encoder period B encodes where the joint is. The
mean of ``b`` over the window is where a loop with target ``a`` rests.

1. The rests ``r(e)`` of the chip with A encoding ``e`` at each of ``rest_points``
   targets in [0.1, 0.9], and the slope of c across the diagonal, from pairs held 0.2
   apart on either side of it.
2. The trim (:class:`~relnet.network.rest_trim.RestTrim`): for each target ``a`` the
   value ``e`` with ``r(e) = a`` (the inverse of the measured rests), and a gain that
   makes the slope 1 (the slope of c = a - b).
3. The rests again, with the trim. A target where the trimmed rest is further from it
   than the untrimmed one keeps its own value (the chip's raw setting): the trim never
   moves a rest away from its target on the calibration's own measures.
"""
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Dict, List, Sequence

import numpy as np
from brian2 import Network, SpikeMonitor, second
from brian2 import seed as brian_seed

from relnet.chip.codegen import code_object_class
from relnet.network.builder import every
from relnet.network.calibration_bench import SIMULATIONS, Bench, side_by_side
from relnet.network.compiled_bench import CompiledBench
from relnet.network.chip_settings import ChipSettings
from relnet.network.encoding import (LOOP_TAU_S, LOOP_TRACE_RULE, SIGMA, TraceDecoder,
                                     gaussian_rates)
from relnet.network.rest_trim import RestTrim
from relnet.params import default_of

if TYPE_CHECKING:  # the names of annotations only
    from relnet.network.calibration_bench import Copies
    from tqdm import tqdm

#: The copies' joint: db/dt = FOLLOW_HZ * c, the paper's loop at Kp 100 rounded (100 x
#: 2.25 deg/s per unit of c over the head's 110 deg is 2.05 /s; the loop's scale and
#: range are declared above this room, in relnet.control, and a test holds this
#: within 5 % of them: tests/network/test_rest_trim.py).
FOLLOW_HZ = 2.0
#: The copies read C and encode b as the loop does: every decoder period its decoder
#: (the loop's trace and rule: the rest is where that decoder's c averages zero, and
#: another trace rests elsewhere by up to 0.01) sets the joint's velocity; every encoder
#: period the joint moves and B encodes where it is.
DECODE_PERIOD_S = default_of(ChipSettings, "decode_period_s")
ENCODE_PERIOD_S = default_of(ChipSettings, "encode_period_s")
#: The held pairs the slope is read from: b, and a - b on either side of the diagonal.
SLOPE_PAIRS = ((0.3, 0.2), (0.3, -0.2), (0.7, 0.2), (0.7, -0.2))
#: The slope of c across the diagonal on a chip without mismatch: c = a - b.
NOMINAL_SLOPE = 1.0
#: Bench simulations the phase runs (the progress bar's share): the rests, then again.
REST_PASSES = 2
#: A rest's window is cut into this many parts to measure its noise (:func:`window_mean`).
NOISE_BATCHES = 4
#: The gain the trim may set, at most this far from 1 either way.
GAIN_RANGE = (0.75, 1.33)


@dataclass
class Rests:
    """Where the loop rests for each target, and the slope of c across the diagonal."""

    targets: np.ndarray    #: the targets, increasing
    encoded: np.ndarray    #: what A encoded for each
    rests: np.ndarray      #: the mean b over the window (nan: C silent)
    slope: float           #: mean dc / d(a - b) over :data:`SLOPE_PAIRS` (nan: none)
    noise: np.ndarray      #: each rest's standard error (:func:`window_mean`)

    def offsets(self) -> np.ndarray:
        """rest - target, per target."""
        return self.rests - self.targets

    def worst(self) -> float:
        """The largest distance of a rest from its target (inf where C was silent)."""
        off = np.abs(self.offsets())
        return float(np.max(np.where(np.isfinite(off), off, np.inf)))


def rest_targets(points: int) -> np.ndarray:
    """The targets the rests are measured at: ``points`` of them over [0.1, 0.9]."""
    return np.linspace(0.1, 0.9, points)


def calibrate_rests(bench: Bench, progress: "tqdm") -> Dict[str, object]:
    """The phase on ``bench``, whose netlist is the chip as calibrated so far: measure the
    rests, choose the trim, measure again, and keep the raw setting wherever the trim
    did not bring a rest closer. Returns the record :attr:`Calibration.rest
    <relnet.network.calibration_record.Calibration.rest>` holds (``slope_after`` is the
    measured slope times the gain: the gain acts on the host, not on the chip)."""
    targets = rest_targets(bench.cfg.rest_points)
    # the held pairs are half in each pass (they encode a and b as given, trim or not),
    # so that a pass's copies are fewer
    half = len(SLOPE_PAIRS) // 2
    before = measure_rests(bench, targets, targets, SLOPE_PAIRS[:half])
    progress.update(1)
    encoded = _inverse(before)
    after = measure_rests(bench, targets, encoded, SLOPE_PAIRS[half:])
    progress.update(1)
    slopes = [x for x in (before.slope, after.slope) if np.isfinite(x)]
    before.slope = float(np.mean(slopes)) if slopes else float("nan")
    worse = ~(np.abs(after.offsets()) < np.abs(before.offsets()))
    encoded = np.where(worse, targets, encoded)
    after.rests = np.where(worse, before.rests, after.rests)
    gain = 1.0
    if np.isfinite(before.slope) and before.slope > 0:
        gain = float(np.clip(NOMINAL_SLOPE / before.slope, *GAIN_RANGE))
    RestTrim(tuple(targets.tolist()), tuple(encoded.tolist()), gain)   # checks it
    return {"targets": targets, "encoded": encoded, "before": before.rests,
            "after": after.rests, "gain": gain, "slope_before": before.slope,
            "slope_after": before.slope * gain, "noise_before": before.noise,
            "noise_after": np.where(worse, before.noise, after.noise)}


def _inverse(rests: Rests) -> np.ndarray:
    """For each target ``a``, the encoded value at which the loop rested on ``a``: the
    measured rests, made non-decreasing, inverted (a plateau, where the winner-take-all
    sticks, to the middle of its run); beyond the rests measured, the offset at that end
    is kept. Without two finite rests, every target keeps its own value."""
    ok = np.isfinite(rests.rests)
    if ok.sum() < 2:
        return rests.targets.copy()
    r = np.maximum.accumulate(rests.rests[ok])
    e = rests.encoded[ok]
    r_unique, first = np.unique(r, return_index=True)
    if len(r_unique) < 2:
        return rests.targets.copy()
    last = np.r_[first[1:] - 1, len(r) - 1]
    e_mid = (e[first] + e[last]) / 2
    a = rests.targets
    inverse = np.interp(a, r_unique, e_mid)
    inverse = np.where(a < r_unique[0], a + e_mid[0] - r_unique[0], inverse)
    inverse = np.where(a > r_unique[-1], a + e_mid[-1] - r_unique[-1], inverse)
    return np.clip(inverse, 0.0, 1.0)


def measure_rests(bench: Bench, targets: np.ndarray, encoded: np.ndarray,
                  slope_pairs: Sequence[tuple[float, float]] = ()) -> Rests:
    """The rests of the loop with A encoding ``encoded[k]`` for target ``targets[k]``
    (and the slope of c from ``slope_pairs``, some of :data:`SLOPE_PAIRS`), on copies of
    ``bench``'s chip side by side, compiled (a CompiledBench) or not."""
    held = [(b + d, b) for b, d in slope_pairs]
    drives = [(float(e), float(a), True) for e, a in zip(encoded, targets)]
    drives += [(a, b, False) for a, b in held]
    cfg = bench.cfg
    if isinstance(bench, CompiledBench):
        weights = loop_weights(bench)
        samples = bench.follow([(weights, (a, b), f) for a, b, f in drives],
                               cfg.settle_s + cfg.rest_settle_s,
                               cfg.settle_s + cfg.rest_settle_s + cfg.rest_s)
    else:
        samples = _runtime_samples(bench, drives)
    means, noise = np.array([window_mean(list(x)) for x in samples]).T
    rests = means[:len(targets)]
    slopes = [c / (a - b) for (a, b), c in zip(held, means[len(targets):]) if np.isfinite(c)]
    return Rests(np.asarray(targets, float), np.asarray(encoded, float), rests,
                 float(np.mean(slopes)) if slopes else float("nan"),
                 noise[:len(targets)])


def window_mean(samples: Sequence[float]) -> tuple[float, float]:
    """The mean of one copy's samples over the window, and its noise: the standard
    error of the means of :data:`NOISE_BATCHES` consecutive parts of the window (the
    loop's samples are correlated over about its 0.5 s time constant, so the samples'
    own spread would understate it). nan where there are no samples (C silent)."""
    x = np.asarray(samples, float)
    if len(x) == 0:
        return float("nan"), float("nan")
    if len(x) < 2 * NOISE_BATCHES:
        return float(x.mean()), float("nan")
    parts = [part.mean() for part in np.array_split(x, NOISE_BATCHES)]
    return float(x.mean()), float(np.std(parts, ddof=1) / np.sqrt(NOISE_BATCHES))


def loop_weights(bench: Bench) -> list:
    """The copies' connections between chip neurons: all of the chip's, as calibrated."""
    return [(p, p.multiplicity) for p in bench.netlist.projections
            if bench.kinds[p.pre] != "input"]


def _runtime_samples(bench: Bench, drives: Sequence[tuple]) -> List[Any]:
    """Each drive's samples over the window, on the runtime engine: the drives split
    among :data:`SIMULATIONS` simulations, side by side."""
    parts = [part for part in (drives[k::SIMULATIONS] for k in range(SIMULATIONS)) if part]
    measured = side_by_side(lambda part, seed: _follow(bench, part, seed),
                            list(zip(parts, bench.seeds(len(parts)))))
    out: List[Any] = [None] * len(drives)
    for k, values in enumerate(measured):
        out[k::SIMULATIONS] = values
    return out


def _follow(bench: Bench, drives: Sequence[tuple], seed: int) -> List[List[float]]:
    """One simulation of ``drives`` ([(a encoded, b start, follows)]): for a copy that
    follows, its b at every encoder period of the window; for one held, its c at every
    decoder period of the window at which C spoke."""
    cfg = bench.cfg
    copies = bench.copies([(loop_weights(bench), (a, b)) for a, b, _ in drives])
    loop = _CopyLoop(copies, np.array([[a, b] for a, b, _ in drives], float),
                     np.array([f for _, _, f in drives]), cfg.rate_hz)
    brian_seed(seed)
    spikes = SpikeMonitor(copies.neurons, name="calibration_spikes",
                          codeobj_class=code_object_class())
    loop.decoders(spikes)
    clock = copies.neurons.clock
    operations = [every(clock, ENCODE_PERIOD_S, loop.encode, "start", "calibration_encode"),
                  every(clock, DECODE_PERIOD_S, loop.decode, "end", "calibration_decode")]
    network = Network(copies.neurons, copies.generators, spikes, *operations,
                      *copies.synapses)
    loop.network = network
    network.run((cfg.settle_s + cfg.rest_settle_s) * second, namespace={})
    loop.start_averaging()
    network.run(cfg.rest_s * second, namespace={})
    return loop.samples


class _CopyLoop:
    """The copies' encoders, decoders and joints (:data:`FOLLOW_HZ`)."""

    def __init__(self, copies: "Copies", values: np.ndarray, follows: np.ndarray,
                 rate_hz: float) -> None:
        layout = copies.layout
        self.copies, self.values, self.follows, self.rate_hz = copies, values, follows, rate_hz
        self.per, (_, self.c_first, self.c_size) = layout.neurons, layout.chip["C"]
        self.blocks = [layout.inputs[x][1:] for x in ("A_in", "B_in")]
        self.velocity, self.c = np.zeros(len(values)), np.full(len(values), np.nan)
        self.samples: List[List[float]] = [[] for _ in range(len(values))]
        self.averaging = False
        self.network: Any = None
        self.readers: List[Any] = []
        # A encodes a fixed value per copy: its rates are made once, B's every period
        self.rates = np.zeros((len(values), layout.generators))
        start, size = self.blocks[0]
        for k, value in enumerate(values[:, 0]):
            self.rates[k, start:start + size] = gaussian_rates(value, size, rate_hz, SIGMA)

    def decoders(self, spikes: SpikeMonitor) -> None:
        """One decoder per copy, on the copy's C neurons."""
        first = [k * self.per + self.c_first for k in range(len(self.values))]
        self.readers = [TraceDecoder(spikes, slice(f, f + self.c_size), LOOP_TAU_S,
                                     rule=LOOP_TRACE_RULE) for f in first]

    def start_averaging(self) -> None:
        self.averaging = True

    def decode(self) -> None:
        """Each copy's c, and its joint's velocity from it."""
        t = float(self.network.t / second)
        self.c = np.array([reader.read(t) for reader in self.readers])
        self.velocity = np.where(self.follows, FOLLOW_HZ * np.nan_to_num(self.c), 0.0)
        if self.averaging:
            self._add(np.where(self.follows, np.nan, self.c))

    def encode(self) -> None:
        """Each joint moved, and A and B encoding their values."""
        self.values[:, 1] = np.clip(self.values[:, 1] + self.velocity * ENCODE_PERIOD_S,
                                    0.0, 1.0)
        if self.averaging:
            self._add(np.where(self.follows, self.values[:, 1], np.nan))
        start, size = self.blocks[1]
        for k, value in enumerate(self.values[:, 1]):
            self.rates[k, start:start + size] = gaussian_rates(value, size, self.rate_hz, SIGMA)
        self.copies.generators.rates_ = self.rates.ravel()

    def _add(self, value: np.ndarray) -> None:
        for k in np.flatnonzero(np.isfinite(value)):
            self.samples[k].append(float(value[k]))
