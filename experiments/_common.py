"""Shared command line of the experiment scripts (trials, chips, profile, workers)."""
import argparse


def parse(doc, trials=3):
    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--trials", type=int, default=trials,
                        help="Poisson-noise trials per setting")
    parser.add_argument("--chips", type=int, default=1, help="mismatch seeds (chips)")
    parser.add_argument("--profile", default="dynapse1_mm10")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default="results")
    parser.add_argument("--engine", default="runtime", choices=("runtime", "standalone"),
                        help="runtime (reference) or standalone (compiled loop)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="dask.distributed scheduler to run the trials on")
    return parser.parse_args()


def executor(args):
    """The dask executor of --scheduler, or None for a local process pool."""
    if not args.scheduler:
        return None
    from relnet.sweep import cluster_executor
    return cluster_executor(args.scheduler)


def print_table(table):
    print("| experiment | Kp | tau (s) | trials | RMSE | rise time (s) | overshoot | steady-state error |")
    print("|---|---|---|---|---|---|---|---|")
    for r in table:
        print(f"| {r['experiment']} | {r['kp']:g} | {r['tau_s']:g} | {r['trials']} | "
              f"{r['rmse']:.4f} ± {r['rmse_std']:.4f} | {r['rise_time_s']:.2f} ± "
              f"{r['rise_time_s_std']:.2f} | {r['overshoot']:.3f} | "
              f"{r['steady_state_error']:.4f} |")
