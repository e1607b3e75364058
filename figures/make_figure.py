"""Make one figure (or all) of the paper from stored results.

    python figures/make_figure.py NAME [--results results] [--out figures] [--profile P]
                                     [--engine runtime|standalone]

NAME is one of: connectivity, tuning_curves, raster_dtp, raster_sine, step_kp, step_tau,
dtp_kp, sine_trajectories, rmse_vs_kp, rmse_vs_tau, rise_time_tables, ablation,
ablation_calibrated, all.
Each figure is written as PNG and PDF with a sidecar NAME.sources.json listing the result
files it was made from. A missing result is named, with the command that makes it.
"""
import argparse
import sys

from relnet.control.settings import LoopSettings
from relnet.errors import RelnetError
from relnet.params import add_params
from relnet.study import figures

MAKERS = {
    "connectivity": lambda a: figures.fig_connectivity(a.out),
    "tuning_curves": lambda a: figures.fig_tuning(a.out),
    "raster_dtp": lambda a: figures.fig_raster_dtp(a.results, a.out, a.profile, a.engine),
    "raster_sine": lambda a: figures.fig_raster_sine(a.results, a.out, a.profile, a.engine),
    "step_kp": lambda a: figures.fig_step_kp(a.results, a.out, a.profile, a.engine),
    "step_tau": lambda a: figures.fig_step_tau(a.results, a.out, a.profile, a.engine),
    "dtp_kp": lambda a: figures.fig_dtp_kp(a.results, a.out, a.profile, a.engine),
    "sine_trajectories": lambda a: figures.fig_sine(a.results, a.out, a.profile, a.engine),
    "rmse_vs_kp": lambda a: figures.fig_rmse_kp(a.results, a.out, a.profile, a.engine),
    "rmse_vs_tau": lambda a: figures.fig_rmse_tau(a.results, a.out, a.profile, a.engine),
    "rise_time_tables": lambda a: figures.rise_time_tables(a.results, a.out, a.profile, a.engine),
    "ablation": lambda a: figures.fig_ablation(a.results, a.out),
    "ablation_calibrated": lambda a: figures.fig_ablation(a.results, a.out, calibrated=True),
    "all": lambda a: figures.make_all(a.results, a.out, a.profile, a.engine),
}


def main(name=None):
    """Parse the command line (NAME given by a per-figure script, or as an argument)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    if name is None:
        parser.add_argument("name", choices=sorted(MAKERS))
    parser.add_argument("--results", default="results", metavar="DIR",
                        help="the stored results (default results)")
    parser.add_argument("--out", default="figures", metavar="DIR",
                        help="where the figure goes (default figures)")
    # the chip and engine whose trials to draw, declared as the runs declare them
    add_params(parser, LoopSettings, only=("profile", "engine"))
    args = parser.parse_args()
    if name is not None:
        args.name = name
    try:
        LoopSettings(profile=args.profile, engine=args.engine)    # checked as the runs are
        print(MAKERS[args.name](args))
    except RelnetError as err:
        print(f"{args.name}: {err}", file=sys.stderr)
        sys.exit(err.exit_code)


if __name__ == "__main__":
    main()
