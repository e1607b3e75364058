"""Where the head rests, per chip: steps up and down at Kp 50, 100 and 150.

For chips 1..N of the profile, calibrated as every run is by default (the rest trim
included), a 20 s step 0.25 -> 0.75 and one 0.75 -> 0.25 (onset 1 s, Poisson seed 3;
targets between the calibration's 13) at each Kp; one row per chip, Kp and direction:
the final position (the mean over the last 5 s) and its offset from the target, the
largest offset in those 5 s, the overshoot (a fraction of the step) and the rise time.
``--no-rest`` calibrates each chip without the rest trim (kept in OUT/calibrations/),
for the comparison. Each trial is written as it finishes (OUT/rest_per_chip/*.json, on
--workers processes), so a rerun resumes; the rows are OUT/rest_per_chip[_no_rest].json, and
OUT/figures/rest_per_chip.png and .md (the spread across chips, beside the run without
the trim where it is there) with rest_per_chip.sources.json.

    python experiments/rest_per_chip.py [--chips 20] [--out results] [--no-rest | --raw]
"""
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
from _common import executor, parse, run

from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.errors import UsageError
from relnet.network.calibration import calibrate
from relnet.network.calibration_record import Calibration, CalibrationSettings
from relnet.network.chip_settings import RAW
from relnet.network.run_chip import placed_netlist
from relnet.params import add_params
from relnet.storage import require_writable, write_json_atomic, write_text_atomic
from relnet.study.sweep import run_trials

#: the published figures and tables (in figures/) this script's results make
FIGURES = ("rest_per_chip",)

KPS = (50.0, 100.0, 150.0)
STEPS = {"up": (0.25, 0.75), "down": (0.75, 0.25)}
DURATION_S, LAST_S, SEED = 20.0, 5.0, 3


def trial(chip: int, kp: float, start: float, end: float, profile: str, engine: str,
          mode: str, out: str) -> dict:
    """One step trial's row (``mode``: ``trim``, the default calibration; ``no_rest``,
    calibrated without the rest trim; ``raw``): the final position over the last
    :data:`LAST_S`, its offset, the largest offset in that time, overshoot and rise."""
    settings = LoopSettings(profile=profile, engine=engine, duration_s=DURATION_S,
                            seed=SEED, chip_seed=chip, kp=kp,
                            **({"calibration": RAW} if mode == "raw" else {}))
    if mode == "no_rest":
        settings = without_rest(settings, Path(out))
    result = run_closed_loop(Step(start, end, onset_s=1.0), settings, progress=False)
    t, position = result.series["t"], result.series["position"]
    last = position[t >= DURATION_S - LAST_S]
    m = result.measures
    return {"chip": chip, "kp": kp, "start": start, "end": end, "mode": mode,
            "final": float(np.mean(last)), "offset": float(np.mean(last)) - end,
            "worst_last_5s": float(np.max(np.abs(last - end))),
            "overshoot": m["overshoot"], "rise_time_s": m["rise_time_s"],
            "trim_gain": m["trim_gain"], "trim_worst_shift": m["trim_worst_shift"]}


def without_rest(settings: LoopSettings, out: Path) -> LoopSettings:
    """``settings`` with their chip calibrated without the rest trim, into
    ``out/calibrations`` (measured once, read after)."""
    profile = settings.chip()
    path = out / "calibrations" / f"{profile.name}_chip{settings.chip_seed}_no_rest"
    if not Calibration.file(path).exists():
        netlist = placed_netlist(profile, settings.network())
        calibrate(netlist, profile, settings.mismatch_seed(profile),
                  CalibrationSettings(rest=False), progress=False).save(path)
    return replace(settings, calibration=str(Calibration.file(path)))


def main() -> None:
    # --no-rest as relnet calibrate declares it: the chips calibrated without the trim
    args = parse(__doc__, trials=None, chips=20, calibrate=True,
                 extra=lambda p: add_params(p, CalibrationSettings, only=("rest",)))
    args.no_rest = not args.rest
    if args.no_rest and not args.calibrate:
        raise UsageError("--no-rest and --raw: choose one")
    mode = "raw" if not args.calibrate else "no_rest" if args.no_rest else "trim"
    tag = "" if mode == "trim" else f"_{mode}"
    trials = [(f"chip{chip}_kp{kp:g}_{way}{tag}", trial,
               {"chip": chip, "kp": kp, "start": STEPS[way][0], "end": STEPS[way][1],
                "profile": args.profile, "engine": args.engine, "mode": mode,
                "out": str(Path(args.out).resolve())})
              for chip in range(1, args.chips + 1) for kp in KPS for way in STEPS]
    print(f"rest_per_chip: {len(trials)} trials of {DURATION_S:g} s on chips "
          f"1..{args.chips} of {args.profile} ({args.engine}, {mode})", flush=True)
    done = run_trials(trials, Path(args.out) / "rest_per_chip", workers=args.workers,
                      desc="rest", executor=executor(args, args.engine),
                      fresh_processes=args.engine == "standalone")
    rows = [done[key] for key, _, _ in trials]
    write_json_atomic(Path(args.out) / f"rest_per_chip{tag}.json", rows)
    print("\n".join(table(rows)))
    draw(Path(args.out))


def draw(out: Path) -> None:
    """OUT/figures/rest_per_chip.png and .md from the rows there (trimmed, and without
    the trim where that run is there), with the files they come from."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    runs = {label: json.loads((out / f"rest_per_chip{tag}.json").read_text())
            for label, tag in (("rest trim", ""), ("no rest trim", "_no_rest"))
            if (out / f"rest_per_chip{tag}.json").exists()}
    folder = require_writable(out / "figures", "--out")
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    for k, (label, rows) in enumerate(runs.items()):
        for j, kp in enumerate(KPS):
            mine = [r for r in rows if r["kp"] == kp]
            x = np.array([r["chip"] for r in mine]) + (j - 1) * 0.2 + k * 0.07
            axes[0].plot(x, [r["offset"] for r in mine], "o^"[k], ms=3, color=f"C{j}",
                         label=f"Kp {kp:g}, {label}")
            up = [r for r in mine if r["start"] < r["end"]]
            axes[1].plot([r["chip"] + (j - 1) * 0.2 for r in up], [r["overshoot"] for r in up],
                         "o^"[k], ms=3, color=f"C{j}")
    axes[0].axhspan(-0.01, 0.01, color="0.9")
    axes[0].set(xlabel="chip", ylabel="final - target (last 5 s)")
    axes[1].set(xlabel="chip", ylabel="overshoot, step up (of the step)")
    axes[0].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    partial = folder / "rest_per_chip.partial.png"
    fig.savefig(partial, dpi=120)
    plt.close(fig)
    partial.replace(folder / "rest_per_chip.png")      # whole, or not at all
    lines = []
    for label, rows in runs.items():
        lines += [f"**{label}**", ""] + table(rows) + [""]
    write_text_atomic(folder / "rest_per_chip.md", "Made by `python experiments/"
                      "rest_per_chip.py` (and `--no-rest`).\n\n" + "\n".join(lines))
    write_json_atomic(folder / "rest_per_chip.sources.json",
                      {"made_by": "experiments/rest_per_chip.py", "results": sorted(
                          str(p) for p in (out / "rest_per_chip").glob("*.json"))})


def table(rows: list) -> list:
    """Per Kp, the lines of a table: the worst and rms final offset over chips and
    directions, the chips within 0.01 on both, and the overshoot's mean and spread."""
    lines = ["| Kp | worst \\|final - target\\| | rms | chips within 0.01 | overshoot mean | "
             "overshoot min - max |", "|---|---|---|---|---|---|"]
    for kp in KPS:
        mine = [r for r in rows if r["kp"] == kp]
        chips = sorted({r["chip"] for r in mine})
        within = [c for c in chips if all(abs(r["offset"]) <= 0.01 for r in mine
                                          if r["chip"] == c)]
        over = [r["overshoot"] for r in mine]
        rms = float(np.sqrt(np.mean([r["offset"] ** 2 for r in mine])))
        lines.append(f"| {kp:g} | {max(abs(r['offset']) for r in mine):.3f} | {rms:.3f} | "
                     f"{len(within)} of {len(chips)} | {np.mean(over):.3f} | "
                     f"{min(over):.3f} - {max(over):.3f} |")
    return lines


if __name__ == "__main__":
    run(main)
