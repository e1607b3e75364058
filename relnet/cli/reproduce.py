"""``relnet reproduce``: every experiment the paper's figures need, then every figure."""
import time
from pathlib import Path

from relnet.chip.profiles import DEFAULT_PROFILE, load_profile
from relnet.cli.options import workers
from relnet.control.settings import LoopSettings
from relnet.study import experiments, figures, openloop_studies
from relnet.study.sweep import cluster_executor


def add_parser(sub):
    p = sub.add_parser("reproduce", help="run every experiment the paper's figures need "
                       "(skipping finished trials), then make every figure and table")
    p.add_argument("--quick", action="store_true", help="1 trial per setting and a small "
                   "ablation: same protocols, under 15 minutes on 2 cores")
    p.add_argument("--workers", type=int, default=None, help="parallel processes "
                   "(default: one per core)")
    p.add_argument("--results", default="results", metavar="DIR")
    p.add_argument("--figures", default=None, metavar="DIR",
                   help="where the figures and tables go (default RESULTS/figures; "
                   "--figures figures/ replaces the published ones)")
    p.add_argument("--profile", default=DEFAULT_PROFILE, metavar="NAME|FILE",
                   help=f"chip of the closed-loop experiments (default {DEFAULT_PROFILE})")
    p.add_argument("--figures-only", action="store_true", help="simulate nothing, redraw")
    p.add_argument("--engine", default="runtime", metavar="ENGINE",
                   help="closed loop on runtime (default, the reference) or standalone "
                   "(compiled, ~7x faster; the open-loop ablation stays on runtime); the "
                   "figures show that engine's trials")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run the trials on a "
                   "dask.distributed cluster (e.g. tcp://10.0.0.5:8786) instead of local "
                   "processes; needs pip install 'relnet[cluster]'")
    p.set_defaults(handler=run)


def run(args):
    load_profile(args.profile)
    LoopSettings(engine=args.engine)        # a bad --engine fails before any work
    pool = workers(args.workers)
    trials = 1 if args.quick else 3
    out = Path(args.figures) if args.figures else Path(args.results) / "figures"
    t0 = time.perf_counter()
    if not args.figures_only:
        executor = cluster_executor(args.scheduler) if args.scheduler else None
        for kind in ("step", "dtp", "sine"):
            experiments.run_experiment(kind, args.results, trials=trials, chips=1,
                                       profile=args.profile, workers=pool,
                                       executor=executor, engine=args.engine)
        openloop_studies.run_ablation(args.results, seeds=1 if args.quick else 3,
                                      points=8 if args.quick else 16, workers=pool,
                                      executor=executor)
    made = figures.make_all(args.results, out, args.profile, args.engine)
    print(f"made {len(made)} figures and tables in {out}/ from {args.results}/ "
          f"in {time.perf_counter() - t0:.0f} s:")
    for path in made:
        print(f"  {path}")
    return 0
