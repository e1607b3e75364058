"""The paper's closed-loop experiments (Sec. III) as trials, sweeps and summaries.

A trial is one run of the loop with one Poisson seed on one chip (mismatch seed).
Each trial stores ``<key>.npz`` (trajectories, decoded error, spikes) and
``<key>.json`` (measures and every parameter) under ``results/<experiment>/``; the JSON
is written last, so its presence marks a finished trial and a rerun skips it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import fields, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional

import numpy as np

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.model import load_model
from relnet.chip.profiles import load_profile
from relnet.control.closed_loop import run_closed_loop
from relnet.control.plant import plant_class, plant_names
from relnet.control.schedules import Step, experiment, make_schedule
from relnet.control.settings import RUNTIME, LoopSettings, OpenLoopSettings
from relnet.network.chip_settings import CALIBRATION_MODES, FRESH, RAW
from relnet.network.extensions import P, installed_settings, settings_class
from relnet.network.calibration_record import Calibration
from relnet.network.kept_calibration import keep_calibration, kept_name, with_kept_calibration
from relnet.network.relational import RelationalConfig
from relnet.params import declared
from relnet.storage import save_npz_atomic
from relnet.study.specs import Protocol, TrialSpec
from relnet.study.sweep import run_trials

if TYPE_CHECKING:  # the names of annotations only
    from relnet.control.results import LoopResult
    from relnet.chip.profiles import Profile

#: Paper values, for the tables.
PAPER: Dict[str, Dict[float, float]] = {
    "step_rmse_kp": {50: 0.0228, 100: 0.0237, 150: 0.0311},
    "rise_kp": {50: 1.92, 100: 0.89, 150: 0.66},
    "dtp_rmse_kp": {50: 0.0494, 100: 0.0407, 150: 0.048},
    "step_rmse_tau": {0.005: 0.0254, 0.75: 0.0311, 5.0: 0.046},
    "rise_tau": {0.005: 0.54, 0.75: 0.66, 5.0: 0.80}}


def trial(spec: TrialSpec, directory: str, save_spikes: bool = True,
          made_with: Optional[dict] = None) -> dict:
    """Run the trial ``spec``, store its npz under ``directory``, return its JSON-able
    summary (module-level, so a process pool or a dask cluster can run it).
    ``made_with`` (JSON-able) is recorded in the summary as given: what the trial
    depends on beyond its settings, so that :func:`relnet.study.sweep.run_trials` runs it
    again when that changes."""
    settings = LoopSettings.from_json(spec.settings)
    sched = make_schedule(spec.kind, **spec.schedule)
    result = run_closed_loop(sched, settings, load_profile(settings.profile), progress=False)
    save_trial_arrays(result, Path(directory) / f"{spec.key}.npz", save_spikes)
    made = {} if made_with is None else {"made_with": made_with}
    return {"key": spec.key, "experiment": spec.kind, **result.to_json(), **made}


def task(spec: TrialSpec, directory: Path, **options: Any) -> tuple:
    """``(key, trial, arguments)``: ``spec`` as :func:`relnet.study.sweep.run_trials`
    runs it."""
    return spec.key, trial, dict(spec=spec, directory=str(directory), **options)


def save_trial_arrays(result: LoopResult, path: str | Path, save_spikes: bool = True) -> None:
    """Write the trajectories (and the spikes of A, B and C) of a trial to ``path``."""
    s = result.series
    arrays = {k: s[k] for k in ("t", "target", "position", "t_dec", "c", "command", "i", "d")
              if k in s}
    if save_spikes:
        built, i, t = s["built"], s["spike_i"], s["spike_t"]
        for name in ("A", "B", "C"):
            sl = built.neuron_slices[name]
            mine = (i >= sl.start) & (i < sl.stop)
            arrays[f"spikes_{name}_t"] = t[mine]
            arrays[f"spikes_{name}_i"] = (i[mine] - sl.start).astype(np.int16)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    save_npz_atomic(path, **arrays)


def resolved(p: Protocol) -> Protocol:
    """``p`` with its engine checked, and ``auto`` made the engine it picks
    (:data:`relnet.control.settings.AUTO`), so that keys and settings name what ran."""
    return replace(p, engine=LoopSettings(engine=p.engine).resolved().engine)


def protocol(p: Protocol, out_dir: Optional[str] = None) -> List[TrialSpec]:
    """Every trial of the experiment ``p``: each of its points (:func:`points`) on each
    chip, ``p.trials`` times, keyed and seeded by the experiment's rule
    (:attr:`~relnet.control.schedules.Experiment.key`, ``seed``). The key names the
    settings the point sets (:func:`point_label`), then what marks another engine
    (``_standalone``), a calibrated chip (``_calibrated``), another reading of the step
    protocol (``_from0.3_to0.5``, ``_rmse10s``) and another controller than P
    (``_pid_ki20_kd10``), so trials of each sit side by side. ``dt_ms`` and
    ``trace_rule`` are recorded in the settings, not in the key: such trials belong in
    another directory. Calibrated trials under ``out_dir`` read their chip's calibration
    from :func:`calibration_file`."""
    p = resolved(p)
    entry = experiment(p.kind)
    calibrate = bool(p.calibrate) and load_profile(p.profile).has_mismatch
    suffix = (("" if p.engine == RUNTIME else f"_{p.engine}")
              + ("_calibrated" if calibrate else "")
              + _reading_suffix(p.step, p.rmse_window_s))
    schedule = {"start": p.step[0], "end": p.step[1]} if p.step else {}
    # each point's controller fields, its own and its label, once for every chip
    labels, prepared = _key_labels(), []
    for point in points(p):
        controller = _controller_fields(_recorded_controller({**(p.controller or {}),
                                                              **point}))
        own = {k: v for k, v in point.items() if k not in controller and k != "controller"}
        prepared.append((controller, own, point_label(own, labels)))
    out = []
    for chip in range(1, p.chips + 1):
        for controller, own, label in prepared:
            for trial in range(1, p.trials + 1):
                key = entry.key.format(kind=p.kind, profile=p.profile, point=label,
                                       chip=chip, trial=trial)
                settings = _settings(p, {**controller, **own}, calibrate, out_dir,
                                     (chip, entry.seed(chip, trial)))
                out.append(TrialSpec(key + suffix + _controller_suffix(controller), p.kind,
                                     settings, schedule))
    return out


def points(p: Protocol) -> List[Dict[str, Any]]:
    """The settings each point of ``p`` sets: ``p.points``, or the points of its
    experiment's sweeps (``p.kp_values`` and ``p.tau_values`` the values of a Kp and a
    tau sweep), a point two sweeps share once."""
    if p.points is not None:
        return [dict(point) for point in p.points]
    out: List[Dict[str, Any]] = []
    given = {"kp": p.kp_values, "tau_s": p.tau_values}
    for sweep in experiment(p.kind).sweeps:
        for value in given.get(sweep.name, sweep.values):
            point = {**sweep.at, sweep.name: value}
            if point not in out:
                out.append(point)
    return out


def point_label(point: Mapping[str, Any], labels: Optional[Dict[str, str]] = None) -> str:
    """What a trial's key says of the settings its point sets: the loop's fields in
    their declared order, then the others as given; a number as its flag and value
    (``kp50_tau0.75``, ``disturbance10``), a name as itself."""
    order = [f.name for f in fields(LoopSettings)]
    names = sorted(point, key=lambda n: order.index(n) if n in order else len(order))
    labels = _key_labels() if labels is None else labels
    return "_".join(point[n] if isinstance(point[n], str) else
                    f"{labels.get(n, n)}{point[n]:g}" if isinstance(point[n], (int, float))
                    else f"{labels.get(n, n)}{point[n]}" for n in names)


def _key_labels() -> Dict[str, str]:
    """Each declared field of the loop, the plants and the controllers by its flag (read
    anew: a plant or controller registered since is named too)."""
    classes = [LoopSettings, *(plant_class(name) for name in plant_names()),
               *installed_settings()]
    return {name: p.flag.lstrip("-").replace("-", "_")
            for cls in classes for name, p, _ in declared(cls)}


def _settings(p: Protocol, point: Dict[str, Any], calibrate: bool, out_dir: str | None,
              where: tuple[int, int]) -> dict[str, Any]:
    """One trial's settings: the protocol's, and those the point sets; ``where`` is
    (chip, Poisson seed)."""
    chip, seed = where
    settings = {"duration_s": p.duration_s or experiment(p.kind).duration_s,
                "profile": p.profile, "seed": seed, "chip_seed": chip,
                "engine": p.engine, "calibration": FRESH if calibrate else RAW,
                "trace_rule": p.trace_rule or LoopSettings.trace_rule,
                "scale_deg_s": LoopSettings.scale_deg_s, **point}
    if p.dt_ms is not None:
        settings["dt_ms"] = float(p.dt_ms)
    if calibrate and out_dir is not None:
        settings["calibration"] = str(calibration_file(out_dir, p.profile, chip, p.dt_ms))
    if p.rmse_window_s is not None:
        settings["rmse_window_s"] = float(p.rmse_window_s)
    return settings


def _controller_fields(controller: dict[str, Any] | None) -> dict[str, Any]:
    """The controller's settings as a trial records them (its parameters' defaults
    filled in, those left unset out); none for P (whose record takes none)."""
    s = LoopSettings.from_json(controller or {}).resolved()
    if s.control is None:
        return {}
    return {"controller": s.controller,
            **{k: v for k, v in s.control.values().items() if v is not None}}


def _controller_suffix(recorded: dict[str, Any]) -> str:
    """What a trial's key adds for a controller other than P: its name, and what its
    extension adds for its parameters (``_pid_ki5_kd30``)."""
    if not recorded:
        return ""
    s = LoopSettings.from_json(recorded)
    return f"_{s.controller}{s.control.suffix(s.controller) if s.control else ''}"


def _reading_suffix(step: tuple[float, float] | None, rmse_window_s: float | None) -> str:
    """What marks a trial of another reading of the step protocol in its key."""
    suffix = f"_from{step[0]:g}_to{step[1]:g}" if step else ""
    return suffix + (f"_rmse{rmse_window_s:g}s" if rmse_window_s is not None else "")


_WARM: List[bool] = []


def warm_cache() -> None:
    """Compile the network's code once in this process, so that parallel workers find
    Brian2's Cython cache warm instead of compiling the same code side by side."""
    if _WARM:
        return
    settings = LoopSettings(kp=50, duration_s=0.1, profile="ideal")
    run_closed_loop(Step(0.3, 0.85), settings, load_profile("ideal"), progress=False)
    _WARM.append(True)


def calibration_file(out_dir: str | Path, profile: str, chip_seed: int,
                     dt_ms: float | None = None, without: tuple[str, ...] = ()) -> Path:
    """Where the experiments under ``out_dir`` keep chip ``chip_seed``'s calibration
    (of the network without the counter-measures ``without``): measured once, then read
    by every trial (and by a rerun), so that a figure's chip can be traced to the
    weights it ran with; named as the user cache names it
    (:func:`~relnet.network.kept_calibration.kept_name`)."""
    network = RelationalConfig(without=tuple(sorted(without))).netlist_name()
    name = kept_name(load_profile(profile), load_model(None).digest, chip_seed, network,
                     DEFAULT_DT_MS if dt_ms is None else dt_ms)
    return Path(out_dir) / "calibrations" / name


def calibrated(settings: LoopSettings, store: Optional[str]) -> LoopSettings:
    """``settings`` on their chip's calibration, named: the one kept under ``store``'s
    ``calibrations/`` (a reproduction's results, where its other experiments keep
    theirs: one store), or, without ``store``, the user's kept one; measured on first
    use (said on stderr). A chip without mismatch runs as it is."""
    if store is None or settings.mismatch_seed(settings.chip()) is None:
        return replace(settings, calibration=with_kept_calibration(settings).calibration)
    path = calibration_file(store, settings.profile, settings.chip_seed, settings.dt_ms)
    keep_calibration(settings, path)
    return replace(settings, calibration=str(Calibration.file(path)))


def measure_calibrations(profile: Profile, files: set[tuple[str, int, float | None]],
                         progress: bool = True) -> None:
    """Measure each missing calibration of ``files`` (``{(path, chip_seed, dt_ms)}``) of
    the paper's network on ``profile``, and each that cannot serve it (another profile's
    contents, model or network: measured again, said on stderr), here, once per chip:
    every trial then reads its chip's file, so two workers never measure the same chip,
    and the compiled trials (which cannot calibrate) find theirs made on the runtime
    device."""
    for path, seed, dt in sorted(files, key=str):
        chip = OpenLoopSettings(profile=profile.name, chip_seed=seed,
                                dt_ms=DEFAULT_DT_MS if dt is None else dt)
        keep_calibration(chip, path, profile, progress=progress)


def run_experiment(p: Protocol, out_dir: str, workers: int = 1, executor: Any = None,
                   progress: bool = True) -> Dict[str, dict]:
    """Run (or resume) every trial of ``p`` on its engine; return ``{key: summary}``.

    Under the standalone engine each worker process compiles the loop once (into its own
    cache slot, kept for later runs) and runs every further trial without recompiling.
    """
    chip = load_profile(p.profile)      # fail before starting a pool on a bad profile
    p = resolved(p)                     # and on a bad engine
    directory = Path(out_dir) / (p.folder or p.kind)
    specs = protocol(p, out_dir)
    kept = {(s.settings["calibration"], s.settings["chip_seed"], s.settings.get("dt_ms"))
            for s in specs if s.settings["calibration"] not in CALIBRATION_MODES}
    if kept:
        measure_calibrations(chip, kept, progress)
    tasks = [task(s, directory, **_trial_options(p, s)) for s in specs]
    return run_trials(tasks, directory, workers=workers, desc=f"{p.kind} ({p.engine})",
                      progress=progress, executor=executor, **pool_options(p.engine))


def _trial_options(p: Protocol, spec: TrialSpec) -> Dict[str, Any]:
    """What :func:`trial` gets for ``spec`` beyond it: whether it keeps its spikes, and
    what its controller's extension says it depends on beyond its settings (the
    populations it adds), given only where they are not the defaults, so that a
    stored trial's digest stays what it was."""
    options: Dict[str, Any] = {} if p.save_spikes else {"save_spikes": False}
    control = LoopSettings.from_json(spec.settings).resolved()
    made = control.control.made_with(control.controller) if control.control else {}
    return {**options, "made_with": made} if made else options


def pool_options(engine: str) -> dict:
    """How :func:`~relnet.study.sweep.run_trials` starts its local workers for trials
    on ``engine``: compiled trials in new interpreters (Brian2 picks its device once per
    process) with no Cython cache to warm, runtime ones forked after warming it."""
    compiled = engine != RUNTIME
    return {"before_pool": None if compiled else warm_cache, "fresh_processes": compiled}


def _recorded_controller(settings: dict[str, Any]) -> dict[str, Any]:
    """The controller fields of a recorded trial's ``settings`` (none for P)."""
    cls = settings_class(settings.get("controller", P))
    if cls is None:
        return {}
    own = {f.name for f in fields(cls)}
    return {"controller": settings["controller"],
            **{k: v for k, v in settings.items() if k in own}}


def summarise(results: dict[str, dict]) -> list[dict[str, Any]]:
    """Group trial summaries by (experiment, Kp, tau): mean and std of each measure."""
    groups = {}
    for r in results.values():
        s = r["settings"]
        name = _controller_suffix(_recorded_controller(s))[1:] or "p"
        groups.setdefault((r["experiment"], s["kp"], s["tau_s"], name), []).append(r)
    table = []
    for (kind, kp, tau, name), rows in sorted(groups.items()):
        entry = {"experiment": kind, "kp": kp, "tau_s": tau, "trials": len(rows)}
        if name != "p":
            entry["controller"] = name
        for m in ("rmse", "rise_time_s", "overshoot", "steady_state_error", "decode_rmse"):
            vals = np.asarray([r[m] for r in rows], dtype=float)
            ok = vals[np.isfinite(vals)]
            entry[m] = float(ok.mean()) if ok.size else math.nan
            entry[f"{m}_std"] = float(ok.std()) if ok.size else math.nan
            entry[f"{m}_n"] = int(ok.size)
        table.append(entry)
    return table
