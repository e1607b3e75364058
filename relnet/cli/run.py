"""``relnet run openloop|step|dtp|sine``: one experiment, printed and optionally saved."""
import os
from pathlib import Path

from relnet.chip.quantities import require_positive
from relnet.cli.options import network_config, report, time_step
from relnet.control import openloop
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import DURATIONS, make_schedule
from relnet.control.settings import LoopSettings, OpenLoopSettings
from relnet.errors import UsageError
from relnet.network.calibration_record import Calibration
from relnet.storage import strict, write_json_atomic
from relnet.study.experiments import save_trial_arrays


def _points(args, n):
    if (args.a is not None or args.b is not None) and (args.grid or args.random):
        raise UsageError("--a/--b cannot be combined with --grid or --random")
    if args.grid is not None:
        return openloop.grid_points(args.grid, n)
    if args.random is not None:
        return openloop.random_points(args.random, args.seed)
    if args.a is None or args.b is None:
        raise UsageError("give --a A --b B, --grid N or --random K")
    return [(args.a, args.b)]


def _save_folder(path):
    """``--save DIR``: a folder (made if missing), not a file, and writable."""
    if path is None:
        return None
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"--save {path}: is a file; give a folder to write the results into")
    parent = folder if folder.exists() else next(p for p in folder.parents if p.exists())
    if not os.access(parent, os.W_OK):
        raise UsageError(f"--save {path}: {parent} is not writable")
    return path


def _chip(args, cfg):
    """The chip and network options every run shares, as ChipSettings fields."""
    if args.raw and (args.calibrate or args.calibration):
        raise UsageError("--raw runs the chip uncalibrated: it cannot be combined with "
                         "--calibrate or --calibration")
    if args.calibration and (Calibration.file(args.calibration).exists()
                             or not args.calibrate):
        Calibration.load(args.calibration)      # is it one? (before anything is built)
    return dict(profile=args.profile, mismatch=not args.no_mismatch, seed=args.seed,
                chip_seed=args.chip_seed, dt_ms=time_step(args.dt), n=cfg.n,
                without=cfg.without, calibrate=args.calibrate,
                calibration=args.calibration, raw=args.raw, model=args.model)


def run_openloop(args):
    _save_folder(args.save)
    cfg = network_config(args)
    points = _points(args, cfg.n)
    settings = OpenLoopSettings(hold_s=require_positive(args.hold, "--hold"),
                                tau_s=require_positive(args.tau, "--tau"), **_chip(args, cfg))
    profile = settings.chip()
    result = openloop.run_openloop(points, settings, profile, progress=not args.quiet)
    if args.save:
        openloop.save(result, args.save)
    return report(args, result.to_json(), result.table(profile.name),
                  f"  saved to {args.save}" if args.save else None)


def _schedule(args):
    if args.kind == "step":
        return make_schedule("step", start=args.start, end=args.end)
    if args.kind == "sine":
        return make_schedule("sine", period_s=require_positive(args.period, "--period"))
    return make_schedule("dtp")


def run_closed(args):
    _save_folder(args.save)
    cfg = network_config(args)
    schedule = _schedule(args)
    duration = DURATIONS[args.kind] if args.duration is None else args.duration
    settings = LoopSettings(kp=args.kp, tau_s=args.tau, duration_s=duration,
                            engine=args.engine, trace_rule=args.trace_rule,
                            rmse_window_s=args.rmse_window, long_run=args.long_run,
                            disturbance_deg_s=args.disturbance,
                            disturbance_from_s=args.disturbance_from,
                            load_torque_n_m=args.load_torque, friction_n_m=args.friction,
                            ki=args.ki, kd=args.kd, terms=args.terms,
                            controller=args.controller, **_chip(args, cfg))
    profile = settings.chip()
    result = run_closed_loop(schedule, settings, profile, progress=not args.quiet)
    data = {"experiment": args.kind, **result.to_json()}
    if args.save:
        save_trial_arrays(result, Path(args.save) / "trial.npz")
        write_json_atomic(Path(args.save) / "trial.json", strict(data))
    return report(args, data, result.table(profile.name),
                  f"  saved to {args.save}" if args.save else None)
