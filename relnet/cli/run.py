"""``relnet run openloop|step|dtp|sine``: one experiment, printed and optionally saved."""
from pathlib import Path

from relnet.chip.quantities import require_unit_interval
from relnet.cli.options import report
from relnet.cli.parsers import SCHEDULE_PREFIX
from relnet.control import openloop
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Sine, Step, make_schedule
from relnet.control.settings import LoopSettings, OpenLoopSettings
from relnet.errors import UsageError
from relnet.params import settings_from
from relnet.network.calibration_record import Calibration
from relnet.network.chip_settings import AUTO, FRESH, RAW
from relnet.network.kept_calibration import keep_calibration
from relnet.storage import require_writable, strict, write_json_atomic
from relnet.study.experiments import save_trial_arrays


#: The most pairs an open-loop run holds: 1 s each, this is a day of simulated time.
MAX_PAIRS = 86400


def _points(args, n):
    if (args.a is not None or args.b is not None) and (args.grid or args.random):
        raise UsageError("--a/--b cannot be combined with --grid or --random")
    if args.grid is not None:
        if args.grid ** 2 > MAX_PAIRS:
            raise UsageError(f"--grid {args.grid}: at most {int(MAX_PAIRS ** 0.5)} (a grid "
                             f"of {MAX_PAIRS} pairs)")
        return openloop.grid_points(args.grid, n)
    if args.random is not None:
        if args.random > MAX_PAIRS:
            raise UsageError(f"--random {args.random}: at most {MAX_PAIRS} pairs")
        return openloop.random_points(args.random, args.seed)
    if args.a is None or args.b is None:
        raise UsageError("give --a A --b B, --grid N or --random K")
    return [(require_unit_interval(args.a, "--a"), require_unit_interval(args.b, "--b"))]


def _save_folder(path):
    """``--save DIR``: a folder (made if missing) that takes files, or None."""
    return None if path is None else require_writable(path, "--save")


def _calibration_of(args):
    """``--calibration`` as the settings take it, from it and ``--calibrate``: alone,
    ``fresh``; with a FILE, that file, measured into it first if it is not there."""
    if not args.calibrate:
        return args.calibration
    if args.calibration == RAW:
        raise UsageError("--raw runs the chip uncalibrated: it cannot be combined with "
                         "--calibrate")
    return FRESH if args.calibration in (AUTO, FRESH) else args.calibration


def _settings(cls, args):
    """The run's settings; a calibration file named to be read is one, and one named to
    be made with ``--calibrate`` is measured now, before anything else is built."""
    settings = settings_from(cls, args, calibration=_calibration_of(args))
    path = settings.calibration_file()
    if path and args.calibrate and not Calibration.file(path).exists():
        keep_calibration(settings, path, progress=not args.quiet)
    elif path:
        Calibration.load(path)
    return settings


def run_openloop(args):
    _save_folder(args.save)
    settings = _settings(OpenLoopSettings, args)
    points = _points(args, settings.n)
    profile = settings.chip()
    result = openloop.run_openloop(points, settings, profile, progress=not args.quiet)
    if args.save:
        openloop.save(result, args.save)
    return report(args, result.to_json(), result.table(profile.name),
                  f"  saved to {args.save}" if args.save else None)


def _schedule(args):
    if args.kind == "step":
        return settings_from(Step, args, prefix=SCHEDULE_PREFIX)
    if args.kind == "sine":
        return settings_from(Sine, args, prefix=SCHEDULE_PREFIX)
    return make_schedule("dtp")


def run_closed(args):
    _save_folder(args.save)
    schedule = _schedule(args)
    settings = _settings(LoopSettings, args)
    profile = settings.chip()
    result = run_closed_loop(schedule, settings, profile, progress=not args.quiet)
    data = {"experiment": args.kind, **result.to_json()}
    if args.save:
        save_trial_arrays(result, Path(args.save) / "trial.npz")
        write_json_atomic(Path(args.save) / "trial.json", strict(data))
    return report(args, data, result.table(profile.name),
                  f"  saved to {args.save}" if args.save else None)
