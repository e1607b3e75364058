"""Shared command line of the experiment scripts (trials, chips, profile, workers)."""
from __future__ import annotations
from argparse import ArgumentParser, Namespace
from collections.abc import Callable
from typing import Any

import argparse
import sys
from contextlib import ExitStack
from pathlib import Path

from relnet.control.settings import SWEEP_ENGINE, LoopSettings
from relnet.errors import RelnetError
from relnet.network.extensions import add_control_options, control_from_options
from relnet.params import add_params, settings_from
from relnet.storage import require_writable
from relnet.study.experiments import resolved, run_experiment
from relnet.study.studies import StudyRun
from relnet.study.specs import Protocol
from relnet.study.sweep import Executors, SweepOptions

#: Where the script's sweeps go (as ``relnet reproduce``'s), made once; closed when the
#: script ends.
_OPEN = ExitStack()
_EXECUTORS = {}


def run(main: Callable[[], None]) -> None:
    """Run a script's ``main()`` as the ``relnet`` command runs its handlers: a user's
    mistake (a bad profile, a value out of range) is one line and exit 2, not a
    traceback; an interrupt keeps every finished trial."""
    name = Path(sys.argv[0]).name
    try:
        with _OPEN:
            main()
    except RelnetError as err:
        print(f"{name}: error: {err}", file=sys.stderr)
        sys.exit(err.exit_code)
    except KeyboardInterrupt:
        print(f"{name}: interrupted; finished trials are kept (rerun to resume)",
              file=sys.stderr)
        sys.exit(130)


def parse(doc: str, trials: int = 3, chips: Any = 1, extra: Any = None,
        engine: bool = True, calibrate: bool = False, controller: bool = False) -> Namespace:
    """The scripts' shared options, built from the declarations of the sweep
    (:class:`~relnet.study.sweep.SweepOptions`) and of the run
    (:class:`~relnet.control.settings.LoopSettings`), so that scripts and ``relnet``
    share flags, defaults and checks; ``extra(parser)`` adds a script's own. A script
    without Poisson-noise trials passes ``trials=None``, one that runs the runtime engine
    only ``engine=False``, one that can calibrate its chips ``calibrate=True``: it then
    has no option it would ignore; a closed-loop script passes ``controller=True`` for
    ``--controller`` and the options of the installed controllers' parameters (read
    them with :func:`controller_of`)."""
    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    sweep = ["chips", "workers", "out", "scheduler"] + (["trials"] if trials is not None else [])
    add_params(parser, SweepOptions, only=sweep, defaults={"trials": trials, "chips": chips})
    run_options = ["profile"] + (["engine"] if engine else []) + (
        ["controller"] if controller else [])
    add_params(parser, LoopSettings, only=run_options, defaults={"engine": SWEEP_ENGINE})
    if controller:
        add_control_options(parser)
    if calibrate:
        # each chip is calibrated first unless --raw (kept in OUT/calibrations/)
        parser.add_argument("--raw", action="store_true",
                            help="run the chips uncalibrated, as they come (by default "
                            "each is calibrated first, kept in OUT/calibrations/ and reused)")
        parser.add_argument("--calibrate", action="store_true", help=argparse.SUPPRESS)
    if extra is not None:
        extra(parser)
    args = parser.parse_args()
    if calibrate:
        if args.raw and args.calibrate:
            parser.error("--raw and --calibrate: choose one")
        if args.calibrate:
            print(f"{Path(sys.argv[0]).name}: --calibrate is the default and will go; "
                  f"leave it out (--raw runs the chips as they come)", file=sys.stderr)
        args.calibrate = not args.raw
    args.workers = settings_from(SweepOptions, args).workers
    if engine:
        args.engine = LoopSettings(engine=args.engine).resolved().engine     # auto: the one it picks
    return args


def executor(args: Namespace, engine: str = "runtime") -> Any:
    """Where a sweep of the script goes (:class:`relnet.study.sweep.Executors`): the
    dask scheduler of --scheduler; for compiled trials (``engine``) on several workers
    the local pool all its compiled sweeps share; otherwise None."""
    if "run" not in _EXECUTORS:
        _OPEN.callback(_EXECUTORS.clear)          # after the pool has shut down
        _EXECUTORS["run"] = Executors(args.scheduler, args.workers, _OPEN)
    return _EXECUTORS["run"].get(engine)


def study_spec(args: Namespace) -> StudyRun:
    """The :class:`relnet.study.studies.StudyRun` of a study's script: its results under
    ``--out``, its figures under ``--figures`` (default OUT/figures, checked writable)."""
    figures = Path(args.figures or Path(args.out) / "figures")
    require_writable(figures, "--figures")
    return StudyRun(Path(args.out), figures, args.profile, args.chips, args.trials,
                    args.workers, executor(args))


def add_figures_option(parser: ArgumentParser) -> None:
    """A study script's ``--figures DIR``."""
    parser.add_argument("--figures", metavar="DIR", help="where the table goes "
                        "(default: OUT/figures)")


def print_table(table: list[dict[str, Any]]) -> None:
    print("| experiment | controller | Kp | tau (s) | trials | RMSE | rise time (s) | overshoot | steady-state error |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in table:
        print(f"| {r['experiment']} | {r.get('controller', 'p')} | {r['kp']:g} | {r['tau_s']:g} | {r['trials']} | "
              f"{r['rmse']:.4f} ± {r['rmse_std']:.4f} | {r['rise_time_s']:.2f} ± "
              f"{r['rise_time_s_std']:.2f} | {r['overshoot']:.3f} | "
              f"{r['steady_state_error']:.4f} |")


def controller_of(args: Namespace) -> dict[str, Any]:
    """The controller options of :func:`parse` as ``Protocol(controller=...)`` takes them
    (the flat fields a trial records)."""
    control = control_from_options(args)
    return {"controller": args.controller, **(control.values() if control else {})}


def protocol_of(args: Namespace, kind: str, **fields: Any) -> Any:
    """The :class:`~relnet.study.specs.Protocol` of experiment ``kind`` under the
    options of :func:`parse` (those the script has), with ``fields`` on top."""
    given = {name: getattr(args, name) for name in ("trials", "chips", "profile", "engine",
                                                    "calibrate") if hasattr(args, name)}
    if hasattr(args, "controller"):
        given["controller"] = controller_of(args)
    return Protocol(kind=kind, **{**given, **fields})


def run_protocol(args: Namespace, protocol: Any, out: Any = None) -> dict[str, Any]:
    """Run (or resume) ``protocol`` under ``out`` (default ``--out``) with the scripts'
    workers and scheduler."""
    return run_experiment(protocol, out or args.out, workers=args.workers,
                          executor=executor(args, resolved(protocol).engine))
