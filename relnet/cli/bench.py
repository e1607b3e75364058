"""``relnet bench``: how fast the simulation runs on this machine."""

from __future__ import annotations

from argparse import Namespace

from relnet.chip.profiles import load_profile
from relnet.chip.quantities import require_positive
from relnet.cli.options import named, report, time_step
from relnet.cli.parsers import BENCH_DURATION_S, BENCH_REPEATS
from relnet.control.plant import plant_of
from relnet.errors import UsageError
from relnet.study.bench import reproduce_quick, run_bench, table


def _realtime(args: Namespace) -> int:
    """``--realtime``: the plants' bench (:mod:`relnet.plants.bench`), which measures on
    its own, at ``--dt``, for ``--duration``: an option of the other measurements is
    refused, not ignored."""
    given = [flag for flag, on in (("--quick", args.quick), ("--reproduce", args.reproduce),
                                   ("--repeat", args.repeat is not None)) if on]
    if given:
        raise UsageError(f"--realtime measures on its own: give it without "
                         f"{' and '.join(given)}")
    if args.duration is not None:
        require_positive(args.duration, "--duration")
    args.dt_ms = time_step(args.dt_ms)
    return int(named(args.realtime_handler)(args))


def _plant(args: Namespace) -> int:
    """``--plant NAME``: the plants' bench of what NAME adds to the loop
    (:mod:`relnet.plants.plant_bench`), refused beside the other measurements."""
    given = [flag for flag, on in (("--quick", args.quick), ("--reproduce", args.reproduce),
                                   ("--realtime", args.realtime)) if on]
    if given:
        raise UsageError(f"--plant {args.plant} measures on its own: give it without "
                         f"{' and '.join(given)}")
    plant_of(args.plant)                    # an unknown plant: refused before any work
    if args.duration is not None:
        require_positive(args.duration, "--duration")
    if args.repeat is not None and args.repeat < 1:
        raise UsageError(f"--repeat {args.repeat}: must be at least 1")
    args.dt_ms = time_step(args.dt_ms)
    return int(named(args.plant_handler)(args))


def run(args: Namespace) -> int:
    if args.plant is not None:
        return _plant(args)
    if args.realtime:
        return _realtime(args)
    if args.quick and args.duration is not None:
        raise UsageError(f"--duration {args.duration:g} with --quick: --quick runs 1 s; "
                         f"give one or the other")
    duration = 1.0 if args.quick else require_positive(
        BENCH_DURATION_S if args.duration is None else args.duration, "--duration")
    say = None if args.json else (lambda text: print(f"  measuring: {text} ...", flush=True))
    repeats = BENCH_REPEATS if args.repeat is None else args.repeat
    if repeats < 1:
        raise UsageError(f"--repeat {repeats}: must be at least 1")
    r = run_bench(duration, quick=args.quick, progress=say, dt_ms=time_step(args.dt_ms),
                  repeats=repeats, profile_name=load_profile(args.profile).name)
    if args.reproduce:
        if say:
            say("relnet reproduce --quick from empty results and caches, at its own "
                "settings: --dt, --duration and --profile are not its (minutes)")
        timed = reproduce_quick()
        r["reproduce_quick_s"] = timed.get("reproduce_quick_s")
        if "error" in timed:
            r["reproduce_quick_error"] = timed["error"]
    return report(args, r, table(r))
