"""``relnet reproduce``: every experiment the paper's figures need (those the registry
marks ``reproduced``), then every figure, then the studies the installed packages add
(:mod:`relnet.study.studies`)."""

from __future__ import annotations

import time
from contextlib import ExitStack
from argparse import Namespace
from typing import Any

from relnet.cli.options import report
from relnet.control.schedules import EXPERIMENTS
from relnet.control.settings import AUTO, LoopSettings
from relnet.study import experiments, figures, openloop_studies
from relnet.study.specs import Ablation, Protocol
from relnet.study.studies import StudyRun, studies
from relnet.study.sweep import Executors
from relnet.study.trials import MissingResults, Selection, stored_engine


def _selection(args: Namespace) -> Selection:
    """The trials this reproduction runs and draws: its chip, its engine (``auto``
    resolved once; redrawing only, the other engine's trials where the one it picks left
    none) and, with ``--raw``, the chips as they came."""
    which = Selection(args.profile, LoopSettings(engine=args.engine).resolved().engine,
                      calibrated=False if args.raw else None)
    if args.figures_only and args.engine == AUTO:
        return stored_engine(args.results, which, which.engine)
    return which


def protocols(args: Namespace, engine: str, trials: int) -> list[Protocol]:
    """What this reproduction runs: each experiment the registry marks ``reproduced``,
    under each of its readings (the step's, docs/loop-dynamics.md), in registry order."""
    chips = args.checked.sweep.chips
    return [Protocol(entry.kind, trials=trials, chips=chips, profile=args.profile,
                     engine=engine, calibrate=not args.raw, step=step)
            for entry in EXPERIMENTS.values() if entry.reproduced for step in entry.readings]


def _experiments(args: Namespace, engine: str, trials: int, executor: Any) -> None:
    sweep = args.checked.sweep
    for protocol in protocols(args, engine, trials):
        experiments.run_experiment(protocol, args.results, workers=sweep.workers,
                                   executor=executor)
    # auto: each variant's trials compiled where that pays (openloop_studies.engine_for)
    ablation = Ablation(seeds=1 if args.quick else 3, points=8 if args.quick else 16,
                        engine=args.engine)
    openloop_studies.run_ablation(ablation, args.results, workers=sweep.workers,
                                  executor=executor)


def _studies(args: Namespace, trials: int, executor: Any) -> tuple[list, list[str]]:
    """Each study's figures (run; with ``--figures-only`` or ``--quick``, drawn from what
    is stored: a study is minutes of runtime trials, the quick reproduction is not), and
    a line for each that had nothing stored to draw or cannot run here."""
    spec = StudyRun(args.results, args.checked.figures, args.profile,
                    args.checked.sweep.chips, trials, args.checked.sweep.workers, executor)
    made: list = []
    absent: list[str] = []
    for study in studies().values():
        running = not (args.figures_only or args.quick)
        try:
            made += study.run(spec) if running else study.draw(spec)
        except MissingResults as err:
            # a study that cannot run here (its extra is not installed) says so
            why = " (--quick runs no study)" if args.quick and not args.figures_only else ""
            absent.append(f"not {'run' if running else 'drawn'}{why}: {err}")
    return made, absent


def run(args: Namespace) -> int:
    # the chip, engine, sweep and output folders were checked at the front door
    out = args.checked.figures
    trials = 1 if args.quick else 3
    t0 = time.perf_counter()
    which = _selection(args)
    with ExitStack() as stack:
        # compiled trials share one local pool, whose workers keep their programs
        executors = Executors(args.scheduler, args.checked.sweep.workers, stack)
        if not args.figures_only:
            _experiments(args, which.engine, trials, executors.get(which.engine))
        absent: list[str] = []
        made = figures.make_all(args.results, out, which, absent)
        # the studies run their trials on the runtime engine
        extra, not_studied = _studies(args, trials, executors.get("runtime"))
    made += extra
    absent += not_studied
    wall = time.perf_counter() - t0
    data = {"results": str(args.results), "figures": str(out), "profile": which.profile,
            "engine": which.engine, "calibrated": which.calibrated is not False,
            "trials_per_setting": trials, "made": [str(p) for p in made], "wall_s": wall,
            "not_drawn": absent}
    lines = [f"made {len(made)} figures and tables in {out}/ from {args.results}/ in "
             f"{wall:.0f} s:"] + [f"  {path}" for path in made] + absent
    return report(args, data, "\n".join(lines))
