"""Where the head rests, per chip: steps up and down at Kp 50, 100 and 150.

For chips 1..N of the profile, calibrated as every run is by default (the rest trim
included), a 20 s step 0.3 -> 0.7 and one 0.7 -> 0.3 (onset 1 s, Poisson seed 3) at each
Kp; one row per chip, Kp and direction: the final position (the mean over the last 5 s)
and its offset from the target, the overshoot (a fraction of the step) and the rise
time. Each trial is written as it finishes (OUT/rest_per_chip/*.json), so a rerun
resumes; the table is OUT/rest_per_chip.json and the figure OUT/rest_per_chip.png.

    python experiments/rest_per_chip.py [--chips 20] [--out results] [--raw]
"""
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
from _common import parse, run
from tqdm import tqdm

from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.network.chip_settings import RAW
from relnet.storage import write_json_atomic

#: the published figures and tables (in figures/) this script's results make
FIGURES = ()

KPS = (50.0, 100.0, 150.0)
STEPS = {"up": (0.3, 0.7), "down": (0.7, 0.3)}
DURATION_S, LAST_S, SEED = 20.0, 5.0, 3


def trial(settings: LoopSettings, start: float, end: float) -> dict:
    """One step trial's row: final position over the last :data:`LAST_S`, its offset,
    overshoot and rise time."""
    result = run_closed_loop(Step(start, end, onset_s=1.0), settings, progress=False)
    t, position = result.series["t"], result.series["position"]
    final = float(np.mean(position[t >= DURATION_S - LAST_S]))
    worst = float(np.max(np.abs(position[t >= DURATION_S - LAST_S] - end)))
    m = result.measures
    return {"chip": settings.chip_seed, "kp": settings.kp, "start": start, "end": end,
            "final": final, "offset": final - end, "worst_last_5s": worst,
            "overshoot": m["overshoot"], "rise_time_s": m["rise_time_s"],
            "trim_gain": m["trim_gain"], "trim_worst_shift": m["trim_worst_shift"]}


def main() -> None:
    args = parse(__doc__, trials=None, chips=20, calibrate=True)
    out = Path(args.out) / "rest_per_chip"
    base = LoopSettings(profile=args.profile, engine=args.engine, duration_s=DURATION_S,
                        seed=SEED, **({"calibration": RAW} if args.raw else {}))
    jobs = [(chip, kp, way) for chip in range(1, args.chips + 1) for kp in KPS
            for way in STEPS]
    print(f"rest_per_chip: {len(jobs)} trials of {DURATION_S:g} s on chips 1..{args.chips} "
          f"of {args.profile} ({args.engine})", flush=True)
    rows = []
    for chip, kp, way in tqdm(jobs, unit="trial"):
        path = out / f"chip{chip}_kp{kp:g}_{way}{'_raw' if args.raw else ''}.json"
        if not path.exists():
            write_json_atomic(path, trial(replace(base, chip_seed=chip, kp=kp), *STEPS[way]))
        rows.append({**json.loads(path.read_text()), "direction": way})
    write_json_atomic(Path(args.out) / f"rest_per_chip{'_raw' if args.raw else ''}.json", rows)
    print_table(rows)


def print_table(rows: list) -> None:
    """Per Kp: the worst |final - target| over chips and directions, and the
    overshoot's mean and spread (up steps, Kp 100 is the acceptance's)."""
    print("| Kp | worst \\|final - target\\| | chips within 0.01 | overshoot mean | "
          "overshoot min - max |")
    print("|---|---|---|---|---|")
    for kp in KPS:
        mine = [r for r in rows if r["kp"] == kp]
        chips = sorted({r["chip"] for r in mine})
        within = [c for c in chips if all(abs(r["offset"]) <= 0.01 for r in mine
                                          if r["chip"] == c)]
        over = [r["overshoot"] for r in mine]
        print(f"| {kp:g} | {max(abs(r['offset']) for r in mine):.3f} | {len(within)} of "
              f"{len(chips)} | {np.mean(over):.3f} | {min(over):.3f} - {max(over):.3f} |")


if __name__ == "__main__":
    run(main)
