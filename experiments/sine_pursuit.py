"""Sinusoidal target pursuit (paper Sec. III, Figs. raster_sin and curve_sin).

Zhao et al., "Closed-loop spiking control on a neuromorphic processor implemented on the
iCub". The target is 0.5 + 0.3 sin(2 pi t / 12 s); RMSE between target and encoder, for
Kp in {50, 100, 150} at tau = 0.75 s. Resumable: finished trials are kept.

    python experiments/sine_pursuit.py [--trials 3] [--chips 1] [--profile dynapse1_mm10]
        [--engine standalone] [--raw]
"""
from relnet.study.experiments import run_experiment, summarise

from _common import controller_of, executor, parse, print_table, run


def main():
    args = parse(__doc__, calibrate=True, controller=True)
    results = run_experiment("sine", args.out, trials=args.trials, chips=args.chips,
                             profile=args.profile, workers=args.workers,
                             executor=executor(args), engine=args.engine,
                             calibrate=args.calibrate, controller=controller_of(args))
    print_table(summarise(results))


if __name__ == "__main__":
    run(main)
