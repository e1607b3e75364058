"""Step response of the spiking P controller (paper Sec. III, Figs. step and tau, Tables I-II).

Zhao et al., "Closed-loop spiking control on a neuromorphic processor implemented on the
iCub". The target steps from 0.3 to 0.85 at 1 s; RMSE between target and encoder over the
40 s after the step, and the rise time to 90 % of the step, for Kp in {50, 100, 150} at
tau = 0.75 s and for tau in {0.005, 0.75, 5} s at Kp = 150. Several trials per setting
(Poisson noise) on one or more chips (mismatch seeds). Resumable: finished trials are kept.
Where the paper is ambiguous (docs/loop-dynamics.md: a 0.55 step cannot give its RMSE),
--from/--to and --rmse-window give another reading; its trials carry it in their key.

    python experiments/step_response.py [--trials 3] [--chips 1] [--profile dynapse1_mm10]
        [--engine standalone] [--raw] [--from 0.3 --to 0.469] [--rmse-window 40]
"""
from relnet.study.experiments import run_experiment, summarise

from _common import controller_of, executor, parse, print_table, run


def _reading(parser):
    parser.add_argument("--from", dest="start", type=float, default=0.3,
                        help="target before the step (default 0.3, the paper's)")
    parser.add_argument("--to", dest="end", type=float, default=0.85,
                        help="target after the step (default 0.85, the paper's)")
    parser.add_argument("--rmse-window", type=float, default=40.0, metavar="S",
                        help="RMSE over the S seconds after the step (default 40)")


def main():
    args = parse(__doc__, calibrate=True, controller=True, extra=_reading)
    paper = (args.start, args.end) == (0.3, 0.85)
    results = run_experiment("step", args.out, trials=args.trials, chips=args.chips,
                             profile=args.profile, workers=args.workers,
                             executor=executor(args), engine=args.engine,
                             calibrate=args.calibrate, controller=controller_of(args),
                             step=None if paper else (args.start, args.end),
                             rmse_window_s=None if args.rmse_window == 40.0
                             else args.rmse_window)
    print_table(summarise(results))


if __name__ == "__main__":
    run(main)
