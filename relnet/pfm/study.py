"""What the pointers and the pulse-driven loop do, measured (experiments/pfm_loop.py runs
these; docs/pfm.md gives the numbers).

- :func:`pointer_trim`: the pointers' entries fitted to a calibrated chip
  (:mod:`relnet.pfm.pointer_trim`), as a trial whose stored JSON is the trim file.
- :func:`pointer_transfer`: open loop on a chip with the pointers, the error held at
  each of ``errors`` in turn; each side's rate, their difference, its straight-line fit
  and the largest departure from it (as a fraction of the difference's range); and the
  difference's t50 and t90 after a step of the error from 0.
- :func:`loop_latency`: in a closed-loop trial, from C's switch (its centre of mass,
  read from spikes, past half the step) to what drives the head past half of its
  first swing: the motor's velocity (PFM) or the decoded command (P).
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any, Optional

import numpy as np
from brian2 import second, seed

from relnet.control.closed_loop import loop_network, run_closed_loop
from relnet.control.schedules import Step, experiment, make_schedule
from relnet.control.settings import LoopSettings
from relnet.network.calibration_record import Calibration
from relnet.network.encoding import Encoder
from relnet.pfm.motor import MATCHED_GAINS, DCMotor, PulsedMotor
from relnet.pfm.pointer_trim import TRIM_ERRORS, TRIM_WINDOW_S, trim_record
from relnet.pfm.pointers import PointerConfig, pointer_slices, side_rates
from relnet.pfm.settings import PFMSettings
from relnet.storage import file_digest
from relnet.study.experiments import calibrated

if TYPE_CHECKING:  # the names of annotations only
    from relnet.network.builder import Built

#: Simulated seconds of a step trial: the rise and the first overshoot, 7 s after the step.
STEP_DURATION_S = 8.0
#: What a loop trial keeps of the run's measures.
KEPT = ("rise_time_s", "overshoot", "rmse", "final_position", "chip_spikes", "cam_events",
        "core_broadcasts", "core_routes", "chip_routes", "chip_power_w")
#: The held errors of the open-loop transfer (a - b), and the step of its latency.
ERRORS = tuple(np.round(np.linspace(-0.8, 0.8, 9), 2))
#: Seconds each held error is read (after 0.3 s to settle): C's spikes in 1 s left the
#: pointers' rates 5-7 % of their range apart between runs at the largest errors.
TRANSFER_WINDOW_S = 6.0
STEP_ERROR = 0.5


def _hold(built: Built, encoder: Encoder, error: float, duration_s: float) -> float:
    """Hold ``a - b = error`` about the middle for ``duration_s``; return its start."""
    encoder.set(0.5 + error / 2, 0.5 - error / 2)
    encoder.apply()
    start = float(built.network.t / second)
    built.network.run(duration_s * second)
    return start


def held_rates(built: Built, encoder: Encoder, errors: tuple[float, ...],
               settle_s: float = 0.3, window_s: float = 1.0) -> np.ndarray:
    """C's rates (Hz, one row per error, one column per C neuron) with ``a - b`` held at
    each of ``errors`` about the middle, counted over ``window_s`` after ``settle_s``."""
    c = built.neuron_slices["C"]
    rows = []
    for e in errors:
        encoder.set(0.5 + e / 2, 0.5 - e / 2)
        encoder.apply()
        start = float(built.network.t / second)
        built.network.run((settle_s + window_s) * second)
        t, i = np.asarray(built.spikes.t_), np.asarray(built.spikes.i_)
        mine = (t >= start + settle_s) & (i >= c.start) & (i < c.stop)
        rows.append(np.bincount(i[mine] - c.start, minlength=c.stop - c.start) / window_s)
    return np.asarray(rows, dtype=float)


def _open_loop(profile: str, chip_seed: int, control: PFMSettings,
               store: Optional[str]) -> LoopSettings:
    """The settings of an open-loop measure of the pointers on calibrated chip
    ``chip_seed``, its calibration (:func:`calibrated`) named."""
    return calibrated(LoopSettings(profile=profile, chip_seed=chip_seed, controller="pfm",
                                   control=control, plant=DCMotor()), store)


def pointer_trim(profile: str, chip_seed: int, store: Optional[str] = None) -> dict[str, Any]:
    """The pointers' entries fitted to calibrated chip ``chip_seed`` of ``profile``
    (:func:`relnet.pfm.pointer_trim.trim_record`), from C's rates held at each of
    :data:`~relnet.pfm.pointer_trim.TRIM_ERRORS` (a seed of its own)."""
    settings = _open_loop(profile, chip_seed, PFMSettings(), store)
    built = loop_network(settings)
    seed(1000 * chip_seed + 11)
    encoder = Encoder(built, settings.n, settings.rate_max_hz)
    rates = held_rates(built, encoder, TRIM_ERRORS, window_s=TRIM_WINDOW_S)
    named = settings.calibration_file()
    followed = Calibration.file(named) if named else None
    return trim_record(np.asarray(TRIM_ERRORS), rates, PointerConfig().reach,
                       profile=profile, chip_seed=chip_seed,
                       calibration=followed and str(followed),
                       calibration_sha256=followed and file_digest(followed))


def pointer_transfer(profile: str, chip_seed: int, errors: tuple = ERRORS,
                     settle_s: float = 0.3, window_s: float = TRANSFER_WINDOW_S,
                     weight_pa: float = PFMSettings().pointer_weight_pa,
                     trim: Optional[str] = None, trim_sha256: Optional[str] = None,
                     store: Optional[str] = None) -> dict[str, Any]:
    """The pointers' open-loop transfer and step latency on calibrated chip
    ``chip_seed`` of ``profile`` (see the module's docstring), their entries graded by
    ``|d|`` or (``trim``) as that trim file fitted them (``trim_sha256``, its contents'
    digest, is recorded: a stored transfer of another trim's contents is another
    trial's)."""
    settings = _open_loop(profile, chip_seed, PFMSettings(pointer_weight_pa=weight_pa,
                                                          pointer_trim=trim), store)
    built = loop_network(settings)
    seed(1000 * chip_seed + 7)
    encoder = Encoder(built, settings.n, settings.rate_max_hz)
    slices = pointer_slices(built.netlist)
    rows = []
    for e in errors:
        start = _hold(built, encoder, float(e), settle_s + window_s)
        r = side_rates(built.spikes.t_, built.spikes.i_, slices, start + settle_s,
                       start + settle_s + window_s)
        rows.append((float(e), r["P_pos"], r["P_neg"]))
    e, pos, neg = (np.asarray(c) for c in zip(*rows))
    diff = pos - neg
    gain, offset = np.polyfit(e, diff, 1)
    departure = float(np.max(np.abs(diff - (gain * e + offset))) / np.ptp(diff))
    return {"profile": profile, "chip_seed": chip_seed, "trimmed": bool(trim),
            "trim_sha256": trim_sha256,
            "errors": e.tolist(),
            "pos_hz": pos.tolist(), "neg_hz": neg.tolist(), "gain_hz": float(gain),
            "offset_hz": float(offset), "departure": departure,
            **_step_latency(built, encoder, slices)}


def _step_latency(built: Built, encoder: Encoder, slices: dict) -> dict[str, float]:
    """The rate difference's t50 and t90 (s) after the error steps from 0 to
    :data:`STEP_ERROR` (5 ms bins smoothed over 20 ms, against its last 0.5 s), and C's
    own t50 (its centre of mass past half the step), the network's part of them."""
    _hold(built, encoder, 0.0, 1.0)
    onset = _hold(built, encoder, STEP_ERROR, 1.0)
    t, i = np.asarray(built.spikes.t_), np.asarray(built.spikes.i_)
    edges = np.arange(onset - 0.2, onset + 1.0 + 1e-9, 0.005)
    diff = np.zeros(len(edges) - 1)
    for name, sign in (("P_pos", 1), ("P_neg", -1)):
        s = slices[name]
        mine = (i >= s.start) & (i < s.stop)
        diff += sign * np.histogram(t[mine], edges)[0] / 0.005
    smooth = np.convolve(diff, np.ones(4) / 4, mode="same")
    centres = edges[:-1] + 0.0025 - onset
    before, after = smooth[centres < 0].mean(), smooth[centres >= 0.5].mean()
    out = {}
    for name, level in (("t50_s", 0.5), ("t90_s", 0.9)):
        past = np.flatnonzero((centres >= 0) & (
            (smooth - before) >= level * (after - before)))
        out[name] = float(centres[past[0]]) if past.size else float("nan")
    series = {"built": built, "spike_t": t, "spike_i": i}
    out["c_t50_s"] = c_switch_time(series, onset, STEP_ERROR, bin_s=0.005)
    return out


def c_switch_time(series: dict[str, Any], onset_s: float, step: float,
                  bin_s: float = 0.02) -> float:
    """When C's centre of mass (its neurons' spikes in ``bin_s`` bins) first passes half
    of ``step`` after ``onset_s`` (s after the onset; NaN if it never does)."""
    built = series["built"]
    n = built.netlist.meta["n"]
    c = built.neuron_slices["C"]
    t, i = np.asarray(series["spike_t"]), np.asarray(series["spike_i"])
    mine = (i >= c.start) & (i < c.stop) & (t >= onset_s)
    edges = np.arange(onset_s, t.max() + bin_s, bin_s) if t.size else np.array([onset_s])
    d = (i[mine] - c.start - (n - 1)) / (n - 1)
    total = np.histogram(t[mine], edges)[0]
    moment = np.histogram(t[mine], edges, weights=d)[0]
    com = np.divide(moment, total, out=np.zeros_like(moment, dtype=float), where=total > 0)
    past = np.flatnonzero(np.sign(step) * com >= abs(step) / 2)
    return float(edges[past[0]] + bin_s - onset_s) if past.size else float("nan")


def first_past_half(t: np.ndarray, values: np.ndarray, onset_s: float,
                    within_s: float = 1.5) -> float:
    """When ``values`` first pass half of their largest magnitude within ``within_s``
    after ``onset_s`` (s after the onset; NaN if they never move)."""
    t, values = np.asarray(t), np.asarray(values)
    inside = (t >= onset_s) & (t <= onset_s + within_s)
    if not inside.any() or not np.any(values[inside]):
        return float("nan")
    peak = np.max(np.abs(values[inside]))
    past = np.flatnonzero(inside & (np.abs(values) >= peak / 2))
    return float(t[past[0]] - onset_s)


def _loop(kind: str, kp: float, pulse_ms: float, start: float, store: Optional[str],
          **common: Any) -> tuple[LoopSettings, Optional[PulsedMotor]]:
    """The settings of a P (``kind`` "p") or PFM ("pfm") trial on the runtime engine, on
    its chip's calibration (:func:`calibrated`), and the PFM trial's motor, which starts
    at ``start``."""
    if kind != "pfm":
        return calibrated(LoopSettings(kp=kp, engine="runtime", **common), store), None
    plant = DCMotor(pulse_ms=pulse_ms)
    settings = LoopSettings(controller="pfm", control=PFMSettings(), plant=plant, kp=kp,
                            engine="runtime", **common)
    return calibrated(settings, store), PulsedMotor(start, plant)


def pursuit_trial(kind: str, schedule: str, kp: float, pulse_ms: float, profile: str,
                  chip_seed: int, seed: int, store: Optional[str] = None) -> dict[str, Any]:
    """One trial of experiment ``schedule`` (``dtp`` or ``sine``, the paper's length) under
    P at ``kp`` or PFM at ``pulse_ms``: its RMSE and its chip's power."""
    target = make_schedule(schedule)
    settings, motor = _loop(kind, kp, pulse_ms, target(0.0), store, profile=profile,
                            chip_seed=chip_seed, seed=seed,
                            duration_s=experiment(schedule).duration_s)
    m = run_closed_loop(target, settings, progress=False, plant=motor).measures
    return {"kind": kind, "schedule": schedule, "kp": kp, "pulse_ms": pulse_ms,
            "chip_seed": chip_seed, "seed": seed, "rmse": m["rmse"],
            "chip_power_w": m["chip_power_w"]}


def loop_trial(kind: str, kp: float, pulse_ms: float, profile: str, chip_seed: int,
               seed: int, store: Optional[str] = None) -> dict[str, Any]:
    """One step trial of the P loop at ``kp`` (``kind`` "p") or of the PFM loop at
    ``pulse_ms`` ("pfm") on calibrated chip ``chip_seed``: its measures, its chip's events
    and power, and the latency from C's switch to what drives the head past half of its
    first swing (the motor's velocity, or the host's command)."""
    step = Step()
    settings, motor = _loop(kind, kp, pulse_ms, step(0.0), store, profile=profile,
                            chip_seed=chip_seed, seed=seed, duration_s=STEP_DURATION_S)
    result = run_closed_loop(step, settings, progress=False, plant=motor)
    s, m = result.series, result.measures
    switch = c_switch_time(s, step.onset_s, step.end - step.start)
    if motor is not None:
        t, v = np.asarray(motor.trace).T
        drive = first_past_half(t, v, step.onset_s)
    else:
        drive = first_past_half(s["t_dec"], s["command"], step.onset_s)
    return {"kind": kind, "kp": kp, "pulse_ms": pulse_ms, "chip_seed": chip_seed,
            "seed": seed, "c_switch_s": switch, "drive_s": drive,
            "latency_s": drive - switch, "max_position": float(np.max(s["position"])),
            **{k: m[k] for k in KEPT},
            # the trajectory, for the figure beside the paper's step (every 20 ms read)
            "t": np.round(s["t"], 4).tolist(), "position": np.round(s["position"], 5).tolist()}
