"""Open-loop accuracy of the relational network, and an ablation of its counter-measures.

Zhao, Risi, Monforte, Bartolozzi, Indiveri, Donati: "Closed-loop spiking control on a
neuromorphic processor implemented on the iCub" (Sec. II-C). The paper claims that each
mismatch counter-measure (inhibitory twin H', lateral excitation in H and in C, the
redundant H/H' pair, the direction neurons) helps, but shows no ablation. This script
measures the decode error of c = a - b for the full network and with each counter-measure
removed, on the dynapse1 profile (with device mismatch) and on the ideal chip, over
several mismatch seeds. Results go to results/openloop_accuracy/ (one JSON per run; a
rerun skips finished runs); the table is printed as Markdown.

    python experiments/openloop_accuracy.py [--points 20] [--seeds 3] [--workers 2]
"""
import argparse

import numpy as np

from relnet.openloop import OpenLoopSettings, random_points, run_openloop
from relnet.profiles import load_profile
from relnet.sweep import run_trials

VARIANTS = ["full", "twin", "hprime", "lateral_h", "lateral_c", "direction"]
PROFILES = ["dynapse1", "ideal"]


def one_run(profile, without, seed, points, hold_s):
    """Decode ``points`` random pairs on a chip of seed ``seed``; return the errors."""
    settings = OpenLoopSettings(profile=profile, seed=seed, hold_s=hold_s,
                                without=tuple(without))
    result = run_openloop(random_points(points, 1000 + seed), settings,
                          load_profile(profile), progress=False)
    return {"profile": profile, "without": list(without), "seed": seed,
            "rmse": result.rmse, "max_abs_err": result.max_abs_err,
            "latency_s": result.latency_s, "points": result.points,
            "settings": result.settings}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=20)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--hold", type=float, default=1.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default="results/openloop_accuracy")
    args = parser.parse_args()

    trials = []
    for profile in PROFILES:
        for variant in VARIANTS:
            without = [] if variant == "full" else [variant]
            for seed in range(1, args.seeds + 1):
                key = f"{profile}_{variant}_seed{seed}_p{args.points}"
                trials.append((key, one_run, dict(profile=profile, without=without,
                                                  seed=seed, points=args.points,
                                                  hold_s=args.hold)))
    results = run_trials(trials, args.out, workers=args.workers, desc="ablation")

    print(f"\n| network | dynapse1 RMSE (mean ± std, {args.seeds} chips) | ideal RMSE |")
    print("|---|---|---|")
    for variant in VARIANTS:
        cells = []
        for profile in PROFILES:
            rmse = [r["rmse"] for k, r in results.items()
                    if r["profile"] == profile and (r["without"] or ["full"])[0] == variant]
            cells.append(f"{np.mean(rmse):.3f} ± {np.std(rmse):.3f}")
        name = "full network" if variant == "full" else f"without {variant}"
        print(f"| {name} | {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    main()
