"""The paper's closed-loop experiments (Sec. III) as trials, sweeps and summaries.

A trial is one run of the loop with one Poisson seed on one chip (mismatch seed).
Each trial stores ``<key>.npz`` (trajectories, decoded error, spikes) and
``<key>.json`` (measures and every parameter) under ``results/<experiment>/``; the JSON
is written last, so its presence marks a finished trial and a rerun skips it.
"""
import math
from pathlib import Path

import numpy as np

from relnet.builder import DEFAULT_DT_MS
from relnet.calibration import Calibration
from relnet.errors import UsageError
from relnet.loop import DiscretePursuit, LoopSettings, Sine, Step, run_closed_loop
from relnet.openloop import save_npz_atomic
from relnet.profiles import load_profile
from relnet.sweep import run_trials

#: The paper's settings: Kp sweep at tau = 0.75 s, tau sweep at Kp = 150.
KP_SWEEP = (50.0, 100.0, 150.0)
TAU_SWEEP = (0.005, 0.75, 5.0)
KP_FOR_TAU = 150.0
TAU_FOR_KP = 0.75
#: Durations: the step's RMSE window is the 40 s after onset (paper).
DURATIONS = {"step": 41.0, "dtp": 26.0, "sine": 36.0}
#: Paper values, for the tables.
PAPER = {"step_rmse_kp": {50: 0.0228, 100: 0.0237, 150: 0.0311},
         "rise_kp": {50: 1.92, 100: 0.89, 150: 0.66},
         "dtp_rmse_kp": {50: 0.0494, 100: 0.0407, 150: 0.048},
         "step_rmse_tau": {0.005: 0.0254, 0.75: 0.0311, 5.0: 0.046},
         "rise_tau": {0.005: 0.54, 0.75: 0.66, 5.0: 0.80}}


def make_schedule(kind, **kw):
    """The target schedule of an experiment: ``step``, ``dtp`` or ``sine``."""
    if kind == "step":
        return Step(start=kw.get("start", 0.3), end=kw.get("end", 0.85),
                    onset_s=kw.get("onset_s", 1.0))
    if kind == "dtp":
        return DiscretePursuit()
    if kind == "sine":
        return Sine(period_s=kw.get("period_s", 12.0))
    raise UsageError(f"unknown experiment {kind!r}: step, dtp or sine")


def trial(kind, settings, schedule, directory, key, save_spikes=True):
    """Run one trial, store its npz, return its JSON-able summary (module-level, so a
    process pool or a dask cluster can run it)."""
    settings = LoopSettings(**{k: tuple(v) if isinstance(v, list) else v
                               for k, v in settings.items()})
    sched = make_schedule(kind, **schedule)
    result = run_closed_loop(sched, settings, load_profile(settings.profile), progress=False)
    save_trial_arrays(result, Path(directory) / f"{key}.npz", save_spikes)
    return {"key": key, "experiment": kind, **result.to_json()}


def save_trial_arrays(result, path, save_spikes=True):
    """Write the trajectories (and the spikes of A, B and C) of a trial to ``path``."""
    s = result.series
    arrays = {k: s[k] for k in ("t", "target", "position", "t_dec", "c", "command")}
    if save_spikes:
        built = s["built"]
        # a compiled program's monitors are read once, into the series
        i = s["spike_i"] if "spike_i" in s else np.asarray(built.spikes.i_)
        t = s["spike_t"] if "spike_t" in s else np.asarray(built.spikes.t_)
        for name in ("A", "B", "C"):
            sl = built.neuron_slices[name]
            mine = (i >= sl.start) & (i < sl.stop)
            arrays[f"spikes_{name}_t"] = t[mine]
            arrays[f"spikes_{name}_i"] = (i[mine] - sl.start).astype(np.int16)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    save_npz_atomic(path, **arrays)


def protocol(kind, trials=3, chips=1, profile="dynapse1", kp_values=None, tau_values=None,
             duration_s=None, engine="runtime", dt_ms=None, trace_rule=None,
             calibrate=False, out_dir=None):
    """The (key, settings, schedule) of every trial of an experiment, in the paper's
    settings: the Kp sweep at tau 0.75 s and the tau sweep at Kp 150 (sine: Kp sweep).
    A standalone engine's trials carry ``_standalone`` in their key, so the two engines'
    results sit side by side, and so do calibrated chips' (``_calibrated``). ``dt_ms`` and
    ``trace_rule`` (default: the library's) are recorded in the settings, not in the
    key: such trials belong in another directory. Calibrated trials under ``out_dir``
    keep their chip's calibration in :func:`calibration_file`."""
    kp_values = KP_SWEEP if kp_values is None else kp_values
    tau_values = TAU_SWEEP if tau_values is None else tau_values
    combos = [(kp, TAU_FOR_KP) for kp in kp_values]
    if kind != "sine":
        combos += [(KP_FOR_TAU, tau) for tau in tau_values if (KP_FOR_TAU, tau) not in combos]
    out = []
    for chip in range(1, chips + 1):
        for kp, tau in combos:
            for seed in range(1, trials + 1):
                key = f"{kind}_{profile}_kp{kp:g}_tau{tau:g}_chip{chip}_trial{seed}"
                if engine != "runtime":
                    key += f"_{engine}"
                if calibrate:
                    key += "_calibrated"
                settings = {"kp": kp, "tau_s": tau,
                            "duration_s": duration_s or DURATIONS[kind],
                            "profile": profile, "seed": 1000 * chip + seed, "chip_seed": chip,
                            "engine": engine, "calibrate": bool(calibrate)}
                if dt_ms is not None:
                    settings["dt_ms"] = float(dt_ms)
                if trace_rule is not None:
                    settings["trace_rule"] = trace_rule
                if calibrate and out_dir is not None:
                    settings["calibration"] = str(calibration_file(out_dir, profile, chip,
                                                                   dt_ms))
                out.append((key, settings, {}))
    return out


_WARM = []


def warm_cache():
    """Compile the network's code once in this process, so that parallel workers find
    Brian2's Cython cache warm instead of compiling the same code side by side."""
    if _WARM:
        return
    from relnet.loop import LoopSettings, Step, run_closed_loop
    settings = LoopSettings(kp=50, duration_s=0.1, profile="ideal")
    run_closed_loop(Step(0.3, 0.85), settings, load_profile("ideal"), progress=False)
    _WARM.append(True)


def calibration_file(out_dir, profile, chip_seed, dt_ms=None, without=()):
    """Where the experiments under ``out_dir`` keep chip ``chip_seed``'s calibration
    (of the network without the counter-measures ``without``): measured once, then read
    by every trial (and by a rerun), so that a figure's chip can be traced to the
    weights it ran with."""
    dt = "" if dt_ms is None or float(dt_ms) == DEFAULT_DT_MS else f"_dt{float(dt_ms):g}"
    ablated = "".join(f"_without_{x}" for x in sorted(without))
    return Path(out_dir) / "calibrations" / f"{profile}_chip{chip_seed}{ablated}{dt}"


def run_experiment(kind, out_dir, trials=3, chips=1, profile="dynapse1", workers=1,
                   executor=None, progress=True, engine="runtime", **kw):
    """Run (or resume) every trial of ``kind`` on ``engine``; return ``{key: summary}``.

    Under the standalone engine each worker process compiles the loop once (into its own
    cache slot, kept for later runs) and runs every further trial without recompiling.
    """
    chip = load_profile(profile)        # fail before starting a pool on a bad profile
    LoopSettings(engine=engine)         # and on a bad engine
    directory = Path(out_dir) / kind
    specs = protocol(kind, trials, chips, profile, engine=engine, out_dir=out_dir, **kw)
    if kw.get("calibrate"):
        # every trial reads its chip's calibration: measure the missing ones here, once
        # per chip (not once per worker), on the runtime device (the compiled trials
        # cannot), before any trial starts
        from relnet.calibration import calibrated
        from relnet.network import RelationalConfig, relational_netlist
        from relnet.placement import place
        netlist = relational_netlist(RelationalConfig())     # the protocol's network
        netlist.placement = place(netlist, chip)
        for path, seed, dt in sorted({(s["calibration"], s["chip_seed"], s.get("dt_ms"))
                                      for _, s, _ in specs}):
            if not Calibration.file(path).exists():
                calibrated(netlist, chip, chip.mismatch_seed(seed),
                           dt_ms=DEFAULT_DT_MS if dt is None else dt, progress=progress,
                           path=path)
    tasks = [(key, trial, dict(kind=kind, settings=s, schedule=sch, directory=str(directory),
                                key=key)) for key, s, sch in specs]
    # a compiled program needs a fresh process (Brian2 picks its device once per
    # process) and no warm Cython cache
    return run_trials(tasks, directory, workers=workers, desc=f"{kind} ({engine})",
                      progress=progress, executor=executor,
                      before_pool=warm_cache if engine == "runtime" else None,
                      fresh_processes=engine != "runtime")


ABLATION_VARIANTS = ("full", "twin", "hprime", "lateral_h", "lateral_c", "direction")


def ablation_trial(profile, without, seed, points, hold_s=1.0, grid=None, dt_ms=None,
                   calibration=None):
    """Open-loop decode error of ``points`` random pairs (or of the ``grid x grid``
    neuron-centred pairs) on chip ``seed`` (module-level so that a pool can run it);
    with ``calibration`` (a file, measured there if missing), on the calibrated chip."""
    from relnet.openloop import OpenLoopSettings, grid_points, random_points, run_openloop
    settings = OpenLoopSettings(profile=profile, seed=seed, hold_s=hold_s,
                                without=tuple(without),
                                dt_ms=DEFAULT_DT_MS if dt_ms is None else float(dt_ms),
                                calibrate=calibration is not None, calibration=calibration)
    pairs = grid_points(grid) if grid else random_points(points, 1000 + seed)
    result = run_openloop(pairs, settings, load_profile(profile), progress=False)
    return {"profile": profile, "without": list(without), "seed": seed,
            "rmse": result.rmse, "max_abs_err": result.max_abs_err,
            "latency_s": result.latency_s, "points": result.points,
            "calibrate": settings.calibrate, "settings": result.settings}


def fixed_point_trial(profile, chip_seed, target=0.85, half_width=0.15, points=11,
                      hold_s=2.0, seed=7, kp=100.0, tau_s=0.75, dt_ms=None, calibrate=False,
                      calibration=None):
    """Where the controller should come to rest on chip ``chip_seed``, from the open loop,
    and where it does, from the closed loop (module-level so that a pool can run it).

    Open loop: a held at ``target``, b swept over ``target +- half_width``; the decoded c
    (mean of each hold's second half, decoder as in the loop: tau ``tau_s``) crosses zero
    at b0, so a P controller on this chip comes to rest at b0, ``b0 - target`` away.
    Closed loop: the step 0.3 -> ``target`` at Kp ``kp``, its final position.
    ``calibrate``: both on the chip calibrated first (one calibration, reused; kept in
    the file ``calibration`` if given, or read from it if it is there).
    """
    from relnet.metrics import zero_crossing
    from relnet.openloop import OpenLoopSettings, run_openloop
    dt = DEFAULT_DT_MS if dt_ms is None else float(dt_ms)
    chip = load_profile(profile)
    b = np.linspace(target - half_width, target + half_width, points)
    b = b[(b >= 0) & (b <= 1)]
    swept = run_openloop([(target, float(v)) for v in b],
                         OpenLoopSettings(profile=profile, chip_seed=chip_seed, seed=seed,
                                          hold_s=hold_s, tau_s=tau_s, dt_ms=dt,
                                          calibrate=calibrate, calibration=calibration),
                         chip, progress=False)
    c = [row[2] for row in swept.points]
    rest = zero_crossing(b, c)
    loop = run_closed_loop(Step(0.3, target, onset_s=1.0),
                           LoopSettings(kp=kp, tau_s=tau_s, profile=profile, seed=seed,
                                        chip_seed=chip_seed, dt_ms=dt, calibrate=calibrate,
                                        calibration=calibration),
                           chip, progress=False)
    tail = loop.series["t"] >= loop.series["t"][-1] - 5.0
    return {"profile": profile, "chip_seed": chip_seed, "target": target, "b": b.tolist(),
            "c_decoded": c, "rest_open_loop": rest,
            "predicted_offset": rest - target if math.isfinite(rest) else float("nan"),
            "rest_closed_loop": float(np.mean(loop.series["position"][tail])),
            "closed_loop_steady_state_error": loop.measures["steady_state_error"],
            "kp": kp, "tau_s": tau_s, "seed": seed, "hold_s": hold_s, "dt_ms": dt,
            "calibrate": calibrate, "calibration": calibration,
            "settling_time_s": loop.measures["settling_time_s"]}


def run_ablation(out_dir, profiles=("dynapse1", "dynapse1_mm10", "ideal"), seeds=3, points=16,
                 workers=1, executor=None, progress=True, calibrate=False):
    """Run (or resume) the counter-measure ablation; return ``{key: result}``. With
    ``calibrate``, each variant on each chip is calibrated first (its calibration kept in
    :func:`calibration_file`), and the trials carry ``_calibrated`` in their key."""
    trials = []
    for profile in profiles:
        load_profile(profile)
        for variant in ABLATION_VARIANTS:
            without = [] if variant == "full" else [variant]
            # the ideal chip has no mismatch: one chip says all
            for seed in range(1, (1 if profile == "ideal" else seeds) + 1):
                key = f"{profile}_{variant}_seed{seed}_p{points}"
                kept = None
                if calibrate:
                    key += "_calibrated"
                    kept = str(calibration_file(out_dir, profile, seed, without=without))
                trials.append((key, ablation_trial, dict(profile=profile, without=without,
                                                         seed=seed, points=points,
                                                         calibration=kept)))
    return run_trials(trials, Path(out_dir) / "openloop_accuracy", workers=workers,
                      desc="ablation", progress=progress, executor=executor,
                      before_pool=warm_cache)


def summarise(results):
    """Group trial summaries by (experiment, Kp, tau): mean and std of each measure."""
    groups = {}
    for r in results.values():
        s = r["settings"]
        groups.setdefault((r["experiment"], s["kp"], s["tau_s"]), []).append(r)
    table = []
    for (kind, kp, tau), rows in sorted(groups.items()):
        entry = {"experiment": kind, "kp": kp, "tau_s": tau, "trials": len(rows)}
        for m in ("rmse", "rise_time_s", "overshoot", "steady_state_error", "decode_rmse"):
            vals = np.asarray([r[m] for r in rows], dtype=float)
            ok = vals[np.isfinite(vals)]
            entry[m] = float(ok.mean()) if ok.size else math.nan
            entry[f"{m}_std"] = float(ok.std()) if ok.size else math.nan
            entry[f"{m}_n"] = int(ok.size)
        table.append(entry)
    return table


#: The measures on which the two engines are compared.
ENGINE_MEASURES = ("rise_time_s", "rmse", "overshoot", "steady_state_error", "decode_rmse")


def compare_samples(first, second, labels=("runtime", "standalone"),
                    measures=ENGINE_MEASURES):
    """Compare two sets of trials (``{key: summary}`` each) measure by measure: mean and
    std over trials, the paired difference where both ran the same seeds, a Welch test,
    and whether the means agree within the trial-to-trial spread
    (``|mean_first - mean_second| <= max(std_first, std_second)``). Row keys are named
    by ``labels`` (``runtime_mean``, ``standalone_std``, ...)."""
    def by_seed(results):
        return {(r["settings"]["seed"], r["settings"]["chip_seed"]): r for r in results.values()}

    one, two = labels
    fa, sb = by_seed(first), by_seed(second)
    both = sorted(set(fa) & set(sb))
    rows = []
    for m in measures:
        a = np.asarray([r[m] for r in fa.values()], dtype=float)
        b = np.asarray([r[m] for r in sb.values()], dtype=float)
        a, b = a[np.isfinite(a)], b[np.isfinite(b)]
        if a.size < 2 or b.size < 2:
            rows.append({"measure": m, f"{one}_n": int(a.size), f"{two}_n": int(b.size),
                         "agree": None})
            continue
        diff = np.asarray([sb[k][m] - fa[k][m] for k in both], dtype=float)
        diff = diff[np.isfinite(diff)]
        spread = max(a.std(ddof=1), b.std(ddof=1))
        rows.append({"measure": m, f"{one}_mean": float(a.mean()),
                     f"{one}_std": float(a.std(ddof=1)), f"{one}_n": int(a.size),
                     f"{two}_mean": float(b.mean()),
                     f"{two}_std": float(b.std(ddof=1)), f"{two}_n": int(b.size),
                     "paired_max_abs_diff": float(np.abs(diff).max()) if diff.size else None,
                     "welch_p": _welch_p(a, b),
                     "agree": bool(abs(a.mean() - b.mean()) <= spread)})
    return rows


def compare_engines(runtime, standalone, measures=ENGINE_MEASURES):
    """:func:`compare_samples` of the runtime and the standalone engine's trials."""
    return compare_samples(runtime, standalone, ("runtime", "standalone"), measures)


def print_comparison(rows, labels):
    """Print :func:`compare_samples` rows as a Markdown table."""
    one, two = labels
    n1 = rows[0].get(f"{one}_n", 0)
    n2 = rows[0].get(f"{two}_n", 0)
    print(f"| measure | {one} ({n1} trials) | {two} ({n2} trials) | max paired diff | "
          f"Welch p | within spread |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        if r["agree"] is None:
            print(f"| {r['measure']} | too few finite values | | | | |")
            continue
        paired = r["paired_max_abs_diff"]
        print(f"| {r['measure']} | {r[one + '_mean']:.4f} ± {r[one + '_std']:.4f} | "
              f"{r[two + '_mean']:.4f} ± {r[two + '_std']:.4f} | "
              f"{'-' if paired is None else f'{paired:.4f}'} | {r['welch_p']:.2f} | "
              f"{'yes' if r['agree'] else 'NO'} |")


def _welch_p(a, b):
    """Welch's t-test p-value; 1 for two identical samples (scipy warns there, and
    the test is undefined for two constant ones)."""
    from scipy.stats import ttest_ind
    if a.size == b.size and np.array_equal(np.sort(a), np.sort(b)):
        return 1.0
    if a.std() == 0 and b.std() == 0:
        return 0.0
    return float(ttest_ind(a, b, equal_var=False).pvalue)
