"""``relnet bench --plant NAME``: what a plant adds to the runtime loop's wall time.

The same step (0.3 to 0.7, Kp 100) on the same chip and seeds, with the rotor and with
plant NAME in turn, both on the runtime engine, the chip as it comes: the median
whole-trial wall time of each over ``--repeat`` trials, and the fraction NAME adds. A
first 0.5 s trial of each, whose wall time is reported too, pays the imports and the
network's compiled code once.
"""

from __future__ import annotations

from argparse import Namespace
from typing import Any, Callable, Dict, List

import numpy as np

from relnet.control.closed_loop import run_closed_loop
from relnet.control.plant import DEFAULT_PLANT, plant_of
from relnet.control.schedules import Step
from relnet.control.settings import RUNTIME, LoopSettings
from relnet.network.chip_settings import RAW
from relnet.storage import dumps_strict
from relnet.study.bench import cpu_name

#: The trial's simulated seconds when ``--duration`` is not given.
PLANT_BENCH_S = 10.0


def _wall(plant: str, duration_s: float, seed: int, profile: str, dt_ms: float) -> float:
    """Whole-trial wall seconds of a step driving ``plant``, on seed ``seed``."""
    settings = LoopSettings(profile=profile, duration_s=duration_s, engine=RUNTIME,
                            calibration=RAW, dt_ms=dt_ms, seed=seed, chip_seed=seed,
                            kp=100.0, plant=plant_of(plant))
    return run_closed_loop(Step(0.3, 0.7, onset_s=1.0), settings, progress=False).wall_s


def plant_cost(plant: str, duration_s: float, repeats: int, profile: str,
               dt_ms: float) -> Dict[str, Any]:
    """The rotor's and ``plant``'s trial wall times (s, medians and each) and the
    fraction ``plant`` adds."""
    # a first short trial of each loads the network's compiled code and the plant's
    # modules, which the measured ones reuse; the two alternate, so that a machine's
    # drift falls on both
    first = {name: _wall(name, 0.5, 1, profile, dt_ms) for name in (DEFAULT_PLANT, plant)}
    rotor: List[float] = []
    other: List[float] = []
    for seed in range(1, repeats + 1):
        rotor.append(_wall(DEFAULT_PLANT, duration_s, seed, profile, dt_ms))
        other.append(_wall(plant, duration_s, seed, profile, dt_ms))
    return {"cpu": cpu_name(), "profile": profile, "dt_ms": dt_ms, "plant": plant,
            "duration_s": duration_s, "repeats": repeats,
            "rotor_wall_s": float(np.median(rotor)), "rotor_wall_runs": rotor,
            "plant_wall_s": float(np.median(other)), "plant_wall_runs": other,
            "plant_added_fraction": float(np.median(other) / np.median(rotor) - 1),
            "rotor_first_wall_s": first[DEFAULT_PLANT], "plant_first_wall_s": first[plant]}


def table(r: Dict[str, Any]) -> str:
    """The readable report."""
    return "\n".join([
        f"relnet bench --plant {r['plant']} on {r['cpu']} ({r['profile']}, "
        f"{r['duration_s']:g} s steps, median of {r['repeats']})",
        f"  rotor: {r['rotor_wall_s']:.2f} s wall; {r['plant']}: {r['plant_wall_s']:.2f} s "
        f"wall: the plant adds {100 * r['plant_added_fraction']:+.1f} %"])


def run(args: Namespace, say: Callable[[str], None] = print) -> int:
    """``relnet bench --plant NAME``."""
    duration = PLANT_BENCH_S if args.duration is None else float(args.duration)
    repeats = 3 if args.repeat is None else int(args.repeat)
    if not args.json:
        say(f"  measuring: {repeats} steps of {duration:g} s with the rotor, then with "
            f"--plant {args.plant} (runtime engine) ...")
    r = plant_cost(args.plant, duration, repeats, args.profile, float(args.dt_ms))
    print(dumps_strict(r) if args.json else table(r))
    return 0
