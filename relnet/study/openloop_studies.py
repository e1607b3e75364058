"""Open-loop studies of the network on a chip: the counter-measure ablation and where
each chip's P controller should come to rest, on either engine (:func:`engine_for`
says when compiling pays)."""
import math
from pathlib import Path

import numpy as np

from relnet.chip.compiler import compiler_works
from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.profiles import load_profile
from relnet.control.closed_loop import run_closed_loop
from relnet.control.measures import zero_crossing
from relnet.control.openloop import grid_points, random_points, run_openloop
from relnet.control.schedules import Step
from relnet.control.settings import AUTO, RUNTIME, STANDALONE, LoopSettings, OpenLoopSettings
from relnet.network.chip_settings import FRESH, RAW
from relnet.network.kept_calibration import keep_calibration
from relnet.study.experiments import calibration_file, pool_options
from relnet.study.specs import (ABLATION_HOLD_S, ABLATION_VARIANTS, Ablation, AblationTrial,
                               FixedPointTrial)
from relnet.study.sweep import run_trials


#: Simulated seconds of one program's trials from which ``auto`` compiles them. On two
#: workers a program costs about 10 s of wall time (its build, which the other worker
#: waits for, then copies), and each simulated second 0.27 s on the runtime engine
#: against 0.06 s compiled: even at about 47 s (docs/notes/quick-reproduction.md).
COMPILE_PAYS_S = 50.0


def engine_for(engine: str, simulated_s: float) -> str:
    """The engine of one program's trials that simulate ``simulated_s`` in all:
    ``engine``, or for ``auto`` the compiled one from :data:`COMPILE_PAYS_S` on (where a
    C++ compiler works), the runtime one below."""
    if engine != AUTO:
        return engine
    return STANDALONE if simulated_s >= COMPILE_PAYS_S and compiler_works() else RUNTIME


def ablation_trial(spec: AblationTrial) -> dict:
    """The open-loop decode error of the probe ``spec`` (module-level so that a pool can
    run it)."""
    s = spec
    settings = OpenLoopSettings(profile=s.profile, seed=s.seed, chip_seed=s.seed,
                                hold_s=s.hold_s, without=tuple(s.without),
                                dt_ms=DEFAULT_DT_MS if s.dt_ms is None else float(s.dt_ms),
                                calibration=RAW if s.calibration is None else s.calibration,
                                engine=s.engine)
    if s.calibration is not None:
        # a compiled run must not follow the runtime device in its process
        keep_calibration(settings, s.calibration, fresh_process=s.engine == "standalone")
    pairs = grid_points(s.grid) if s.grid else random_points(s.points, 1000 + s.seed)
    result = run_openloop(pairs, settings, load_profile(s.profile), progress=False)
    return {"profile": s.profile, "without": list(s.without), "seed": s.seed,
            "rmse": result.rmse, "max_abs_err": result.max_abs_err,
            "latency_s": result.latency_s, "points": result.points,
            "calibrate": s.calibration is not None, "settings": result.settings}


def fixed_point_trial(spec: FixedPointTrial) -> dict:
    """Where the controller should come to rest on chip ``spec.chip_seed``, from the open
    loop, and where it does, from the closed loop (module-level so that a pool can run
    it).

    Open loop: a held at ``target``, b swept over ``target +- half_width``; the decoded c
    (mean of each hold's second half, decoder as in the loop: tau ``tau_s``) crosses zero
    at b0, so a P controller on this chip comes to rest at b0, ``b0 - target`` away.
    Closed loop: the step 0.3 -> ``target`` at Kp ``kp``, its final position.
    """
    s = spec
    dt = DEFAULT_DT_MS if s.dt_ms is None else float(s.dt_ms)
    mode = (s.calibration or FRESH) if s.calibrate else (s.calibration or RAW)
    if s.calibrate and s.calibration:
        keep_calibration(OpenLoopSettings(profile=s.profile, chip_seed=s.chip_seed, dt_ms=dt),
                         s.calibration, fresh_process=s.engine == "standalone")
    chip = load_profile(s.profile)
    b = np.linspace(s.target - s.half_width, s.target + s.half_width, s.points)
    b = b[(b >= 0) & (b <= 1)]
    swept = run_openloop([(s.target, float(v)) for v in b],
                         OpenLoopSettings(profile=s.profile, chip_seed=s.chip_seed, seed=s.seed,
                                          hold_s=s.hold_s, tau_s=s.tau_s, dt_ms=dt,
                                          calibration=mode, engine=s.engine),
                         chip, progress=False)
    c = [row[2] for row in swept.points]
    rest = zero_crossing(b, c)
    loop = run_closed_loop(Step(0.3, s.target, onset_s=1.0),
                           LoopSettings(kp=s.kp, tau_s=s.tau_s, profile=s.profile, seed=s.seed,
                                        chip_seed=s.chip_seed, dt_ms=dt, calibration=mode,
                                        engine=s.engine),
                           chip, progress=False)
    tail = loop.series["t"] >= loop.series["t"][-1] - 5.0
    return {"profile": s.profile, "chip_seed": s.chip_seed, "target": s.target,
            "b": b.tolist(), "c_decoded": c, "rest_open_loop": rest,
            "predicted_offset": rest - s.target if math.isfinite(rest) else float("nan"),
            "rest_closed_loop": float(np.mean(loop.series["position"][tail])),
            "closed_loop_steady_state_error": loop.measures["steady_state_error"],
            "kp": s.kp, "tau_s": s.tau_s, "seed": s.seed, "hold_s": s.hold_s, "dt_ms": dt,
            "calibrate": s.calibrate, "calibration": s.calibration, "engine": s.engine,
            "settling_time_s": loop.measures["settling_time_s"]}


def run_ablation(p: Ablation, out_dir: str, workers: int = 1, executor: object = None,
                 progress: bool = True) -> dict:
    """Run (or resume) the counter-measure ablation ``p``; return ``{key: result}``. With
    ``p.calibrate``, each variant on each chip is calibrated first (its calibration kept
    in :func:`calibration_file`), and the trials carry ``_calibrated`` in their key. Each
    variant on each profile is one program: ``p.engine`` (``auto``: :func:`engine_for`
    the seconds a variant simulates on all the profiles, which share its program:
    :func:`relnet.control.compiled.cache.seed_from_sibling`)."""
    # the ideal chip has no mismatch: one chip says all
    chips = {profile: 1 if profile == "ideal" else p.seeds for profile in p.profiles}
    on = engine_for(p.engine, sum(chips.values()) * p.points * ABLATION_HOLD_S)
    trials = []
    for profile in p.profiles:
        load_profile(profile)
        for variant in ABLATION_VARIANTS:
            without = () if variant == "full" else (variant,)
            for seed in range(1, chips[profile] + 1):
                key = f"{profile}_{variant}_seed{seed}_p{p.points}"
                kept = None
                if p.calibrate:
                    key += "_calibrated"
                    kept = str(calibration_file(out_dir, profile, seed, without=without))
                trials.append((key, ablation_trial, {"spec": AblationTrial(
                    profile, without, seed, p.points, calibration=kept, engine=on)}))
    return run_trials(trials, Path(out_dir) / "openloop_accuracy", workers=workers,
                      desc="ablation", progress=progress, executor=executor,
                      **pool_options(on))
