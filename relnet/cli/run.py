"""``relnet run openloop|step|dtp|sine``: one experiment, printed and optionally saved."""
import sys
from pathlib import Path

from relnet.chip.quantities import require_positive
from relnet.cli.options import add_network, add_run_common, network_config, print_json, time_step
from relnet.control import openloop
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import DURATIONS, make_schedule
from relnet.control.settings import LoopSettings, OpenLoopSettings
from relnet.errors import UsageError
from relnet.storage import strict, write_json_atomic
from relnet.study.experiments import save_trial_arrays

CLOSED_LOOPS = (("step", "step response"),
                ("dtp", "discrete target pursuit (0.3, 0.85 at 10 s, 0.3 at 16 s)"),
                ("sine", "sinusoidal pursuit"))


def add_parser(sub):
    run = sub.add_parser("run", help="run an experiment (openloop, step, dtp, sine)")
    runs = run.add_subparsers(dest="experiment", metavar="EXPERIMENT")
    _add_openloop(runs)
    for kind, text in CLOSED_LOOPS:
        _add_closed_loop(runs, kind, text)
    run.set_defaults(handler=lambda args: _missing_experiment(run))


def _missing_experiment(parser):
    parser.print_help(sys.stderr)
    return 2


def _add_openloop(runs):
    p = runs.add_parser("openloop", help="hold a and b fixed and decode c from C")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--grid", type=int, metavar="N", help="N x N neuron-centred pairs")
    what.add_argument("--random", type=int, metavar="K", help="K random pairs in [0,1]^2")
    p.add_argument("--a", type=float, help="target value in [0, 1] (with --b)")
    p.add_argument("--b", type=float, help="encoder value in [0, 1] (with --a)")
    p.add_argument("--hold", type=float, default=1.0, metavar="S",
                   help="seconds each pair is held (default 1.0)")
    p.add_argument("--tau", type=float, default=0.1, metavar="S",
                   help="decoder trace time constant in s (default 0.1)")
    add_run_common(p)
    add_network(p)
    p.set_defaults(handler=run_openloop)


def _add_closed_loop(runs, kind, text):
    p = runs.add_parser(kind, help=f"closed loop: {text}")
    p.add_argument("--kp", type=float, default=100.0, help="proportional gain (default 100)")
    p.add_argument("--tau", type=float, default=0.75, metavar="S",
                   help="decoder trace time constant in s (default 0.75)")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="simulated seconds (default: step 41, dtp 26, sine 36)")
    if kind == "step":
        p.add_argument("--from", dest="start", type=float, default=0.3, metavar="A0",
                       help="target before the step (default 0.3)")
        p.add_argument("--to", dest="end", type=float, default=0.85, metavar="A1",
                       help="target after the step at 1 s (default 0.85)")
    if kind == "sine":
        p.add_argument("--period", type=float, default=12.0, metavar="S",
                       help="period of the target in s (default 12)")
    p.add_argument("--engine", default="runtime", metavar="ENGINE",
                   help="runtime (default: Python loop with the pymunk plant, the "
                   "reference) or standalone (the whole loop compiled by Brian2's "
                   "cpp_standalone; compiles once, about 20 s, then runs ~7x faster)")
    p.add_argument("--trace-rule", default="exponential", metavar="RULE",
                   help="how C's traces decay: exponential (default) or paper (Eq. 2 "
                   "read literally: each read decays a trace by the time since its "
                   "neuron's last spike)")
    add_run_common(p)
    add_network(p)
    p.set_defaults(handler=run_closed, kind=kind)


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


def _chip(args, cfg):
    """The chip and network options every run shares, as ChipSettings fields."""
    return dict(profile=args.profile, mismatch=not args.no_mismatch, seed=args.seed,
                chip_seed=args.chip_seed, dt_ms=time_step(args.dt), n=cfg.n,
                without=cfg.without, calibrate=args.calibrate,
                calibration=args.calibration, model=args.model)


def run_openloop(args):
    cfg = network_config(args)
    points = _points(args, cfg.n)
    settings = OpenLoopSettings(hold_s=require_positive(args.hold, "--hold"),
                                tau_s=require_positive(args.tau, "--tau"), **_chip(args, cfg))
    profile = settings.chip()
    result = openloop.run_openloop(points, settings, profile, progress=not args.quiet)
    if args.save:
        openloop.save(result, args.save)
    if args.json:
        print_json(result.to_json())
        return 0
    print(result.table(profile.name))
    if args.save:
        print(f"  saved to {args.save}")
    return 0


def _schedule(args):
    if args.kind == "step":
        return make_schedule("step", start=args.start, end=args.end)
    if args.kind == "sine":
        return make_schedule("sine", period_s=require_positive(args.period, "--period"))
    return make_schedule("dtp")


def run_closed(args):
    cfg = network_config(args)
    schedule = _schedule(args)
    duration = DURATIONS[args.kind] if args.duration is None else args.duration
    settings = LoopSettings(kp=args.kp, tau_s=args.tau, duration_s=duration,
                            engine=args.engine, trace_rule=args.trace_rule, **_chip(args, cfg))
    profile = settings.chip()
    result = run_closed_loop(schedule, settings, profile, progress=not args.quiet)
    data = {"experiment": args.kind, **result.to_json()}
    if args.save:
        save_trial_arrays(result, Path(args.save) / "trial.npz")
        write_json_atomic(Path(args.save) / "trial.json", strict(data))
    if args.json:
        print_json(data)
        return 0
    print(result.table(profile.name))
    if args.save:
        print(f"  saved to {args.save}")
    return 0
