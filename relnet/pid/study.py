"""The PI, PD and PID study (experiments/pid.py, docs/pid.md): each controller, spiking
and reference, under each disturbance, on calibrated chips; and the integrator's drift
with zero error.

Every trial is a :func:`relnet.study.experiments.trial` stored under
``OUT/pid/<key>.json`` (resumable); the drift trials hold the target still
(:class:`~relnet.control.schedules.Hold`) and are measured from the head's trajectory.
"""
import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from relnet.pid.settings import TERM_GAINS
from relnet.pid.terms import TermsConfig
from relnet.chip.profiles import load_profile
from relnet.study.experiments import calibration_file, measure_calibrations, task
from relnet.study.specs import TrialSpec
from relnet.study.sweep import run_trials

#: The plant's disturbances, as LoopSettings fields (each from the step's onset).
DISTURBANCES = {"none": {}, "offset": {"disturbance_deg_s": 10.0},
                "load": {"load_torque_n_m": 0.1}, "friction": {"friction_n_m": 0.05}}
#: The controllers, as (name, terms); P has no terms to choose.
CONTROLLERS = (("p", "spiking"), ("pi", "spiking"), ("pd", "spiking"), ("pid", "spiking"),
               ("pi", "reference"), ("pd", "reference"), ("pid", "reference"))
#: The gains of each source of terms: the settings' defaults (TERM_GAINS).
GAINS = TERM_GAINS
KP = 100.0
#: The PD target: P and PD at this Kp, without a disturbance; the spiking D
#: there with :data:`KD_PD` (the best of 45 / 60 / 90 on chips 1-3, notes/pid-rebuild.md).
KP_PD = 150.0
KD_PD = 45.0
DURATION_S = 20.0
#: The drift trial: the target held at 0.5 for this long, after a settling second.
DRIFT_S = 30.0


def _settings(name, terms, kp, chip, seed, profile, disturbance):
    gains = {k: v for k, v in GAINS[terms].items() if k[1] in name}
    if terms == "spiking" and kp == KP_PD and "kd" in gains:
        gains["kd"] = KD_PD
    return {"kp": kp, "profile": profile, "seed": 1000 * chip + seed, "chip_seed": chip,
            "controller": name, "terms": terms, "duration_s": DURATION_S, **gains,
            "rmse_window_s": DURATION_S - 1.0, **DISTURBANCES[disturbance]}


#: The trials the study's headline lines read: P and spiking PI at Kp 100 with and
#: without the velocity offset, P and spiking PD at Kp 150, and the held target.
CORE_TRIALS = {("step", "p", "spiking", "none", KP), ("step", "p", "spiking", "offset", KP),
              ("step", "pi", "spiking", "none", KP), ("step", "pi", "spiking", "offset", KP),
              ("step", "p", "spiking", "none", KP_PD), ("step", "pd", "spiking", "none", KP_PD),
              ("hold", "p", "spiking", "none", KP), ("hold", "pi", "spiking", "none", KP)}


def protocol(chips=3, trials=1, profile="dynapse1_mm10", core_only=False):
    """Every trial (:class:`~relnet.study.specs.TrialSpec`): the step under each
    disturbance at Kp 100, the step at Kp 150 without one (P and PD), and the held
    target (P and PI); with ``core_only``, the :data:`CORE_TRIALS` ones."""
    specs = _all_trials(chips, trials, profile)
    if not core_only:
        return specs
    return [spec for spec in specs if _what(spec.kind, spec.settings) in CORE_TRIALS]


def _what(kind, settings):
    dist = next((d for d, f in DISTURBANCES.items() if f and all(
        settings.get(k) == v for k, v in f.items())), "none")
    # a P run records no terms (older records do: spiking)
    return kind, settings["controller"], settings.get("terms", "spiking"), dist, settings["kp"]


def _all_trials(chips, trials, profile):
    out = []
    for chip in range(1, chips + 1):
        for seed in range(1, trials + 1):
            tag = f"chip{chip}_trial{seed}"
            for name, terms in CONTROLLERS:
                for dist in DISTURBANCES:
                    out.append(TrialSpec(f"step_{name}_{terms}_{dist}_kp{KP:g}_{tag}", "step",
                                         _settings(name, terms, KP, chip, seed, profile, dist)))
                if name in ("p", "pd"):
                    out.append(TrialSpec(f"step_{name}_{terms}_none_kp{KP_PD:g}_{tag}", "step",
                                         _settings(name, terms, KP_PD, chip, seed, profile,
                                                   "none")))
            for name in ("p", "pi"):
                s = _settings(name, "spiking", KP, chip, seed, profile, "none")
                s.update(duration_s=DRIFT_S + 1.0, rmse_window_s=DRIFT_S)
                out.append(TrialSpec(f"hold_{name}_spiking_kp{KP:g}_{tag}", "hold", s,
                                     {"level": 0.5}))
    return out


def run_study(out_dir, chips=3, trials=1, profile="dynapse1_mm10", workers=1,
              executor=None, progress=True, core_only=False):
    """Run (or resume) every trial of :func:`protocol`, each chip calibrated first into
    ``out_dir/calibrations`` (as the experiments keep theirs: the D trims go beside);
    return ``{key: summary}``."""
    directory = Path(out_dir) / "pid"
    specs = [_calibrated(spec, out_dir) for spec in protocol(chips, trials, profile,
                                                            core_only)]
    measure_calibrations(load_profile(profile), {
        (s.settings["calibration"], s.settings["chip_seed"], None) for s in specs},
        progress=progress)
    tasks = [task(spec, directory, save_spikes=False, **_made_with(spec.settings))
             for spec in specs]
    return run_trials(tasks, directory, workers=workers, desc="pid", progress=progress,
                      executor=executor)


def _calibrated(spec, out_dir):
    """``spec`` on its chip's calibration kept under ``out_dir``."""
    path = calibration_file(out_dir, spec.settings["profile"], spec.settings["chip_seed"])
    return replace(spec, settings={**spec.settings, "calibration": str(path)})


def _made_with(settings):
    """A spiking term's trial depends on its populations' shape and biases, which its
    settings do not hold: it records their digest, and is run again when they change."""
    if settings["terms"] != "spiking" or settings["controller"] == "p":
        return {}
    return {"made_with": {"terms": TermsConfig(settings["controller"]).digest()}}


def drift(directory, key, settle_s=1.0, window_s=5.0):
    """From ``<key>.npz`` of a held-target trial: the head's largest excursion from where
    it was at ``settle_s`` (s); how far its mean over the last ``window_s`` moved from its
    mean over the first ``window_s`` after settling (the slow drift, without the P
    loop's own jitter); and the I term's range."""
    data = np.load(f"{directory}/{key}.npz")
    t, b = data["t"], data["position"]
    after = t >= settle_s
    moved = float(np.max(np.abs(b[after] - b[after][0])))
    first = b[after & (t < settle_s + window_s)].mean()
    last = b[t >= t[-1] - window_s].mean()
    i = data["i"][data["t_dec"] >= settle_s] if "i" in data else np.zeros(1)
    return moved, float(abs(last - first)), float(np.ptp(i))


def signed_error(directory, key, window_s=5.0):
    """From ``<key>.npz``: the mean of the signed error (target - position) over the last
    ``window_s``: where the head rests, on which side (the steady-state error is its
    mean absolute value)."""
    data = np.load(f"{directory}/{key}.npz")
    t = data["t"]
    last = t >= t[-1] - window_s
    return float(np.mean(data["target"][last] - data["position"][last]))


def rows(results, out_dir):
    """One row per (controller, terms, disturbance, Kp) and chip: the measures, the
    signed error at rest, and for the held target the drift."""
    out = {}
    for key, r in results.items():
        s = r["settings"]
        group = (*_what(r["experiment"], s), s["chip_seed"])
        row = {"sse": r["steady_state_error"], "overshoot": r["overshoot"],
               "rise": r["rise_time_s"], "rmse": r["rmse"],
               "signed": signed_error(f"{out_dir}/pid", key)}
        if r["experiment"] == "hold":
            row["drift"], row["shift"], row["i_range"] = drift(f"{out_dir}/pid", key)
        out.setdefault(group, []).append(row)
    return {g: {m: _mean([x[m] for x in v]) for m in v[0]} for g, v in out.items()}


def _mean(values):
    ok = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(ok)) if ok else math.nan
