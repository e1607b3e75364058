"""``relnet reproduce``: every experiment the paper's figures need, then every figure."""
import time
from contextlib import ExitStack

from relnet.control.settings import AUTO, ENGINES, LoopSettings
from relnet.study import experiments, figures, openloop_studies
from relnet.study.specs import Protocol
from relnet.study.sweep import Executors
from relnet.study.trials import CONSISTENT_STEP, load_trials


def _engine(args):
    """The engine of this reproduction, ``auto`` resolved once. Redrawing only, ``auto``
    reads the results the other engine left when the one it picks left none."""
    engine = LoopSettings(engine=args.engine).engine
    if args.figures_only and args.engine == AUTO:
        other = next(e for e in ENGINES if e != engine)
        if (not load_trials(args.results, "step", args.profile, engine)
                and load_trials(args.results, "step", args.profile, other)):
            return other
    return engine


def _experiments(args, engine, trials, executor):
    sweep = args.checked.sweep
    # the step protocol under both readings (docs/loop-dynamics.md), then the pursuits
    for kind, step in (("step", None), ("step", CONSISTENT_STEP), ("dtp", None),
                       ("sine", None)):
        protocol = Protocol(kind, trials=trials, chips=sweep.chips, profile=args.profile,
                            engine=engine, calibrate=not args.raw, step=step)
        experiments.run_experiment(protocol, args.results, workers=sweep.workers,
                                   executor=executor)
    # auto: each variant's trials compiled where that pays (openloop_studies.engine_for)
    openloop_studies.run_ablation(args.results, seeds=1 if args.quick else 3,
                                  points=8 if args.quick else 16, workers=sweep.workers,
                                  executor=executor, engine=args.engine)


def run(args):
    # the chip, engine, sweep and output folders were checked at the front door
    out = args.checked.figures
    trials = 1 if args.quick else 3
    t0 = time.perf_counter()
    engine = _engine(args)
    if not args.figures_only:
        with ExitStack() as stack:
            # compiled trials share one local pool, whose workers keep their programs
            executors = Executors(args.scheduler, args.checked.sweep.workers, stack)
            _experiments(args, engine, trials, executors.get(engine))
    made = figures.make_all(args.results, out, args.profile, engine)
    print(f"made {len(made)} figures and tables in {out}/ from {args.results}/ "
          f"in {time.perf_counter() - t0:.0f} s:")
    for path in made:
        print(f"  {path}")
    return 0
