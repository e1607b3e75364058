"""The paper's experiments on the iCub's own model beside the rotor, as ``relnet
reproduce`` runs them (the study ``icub_loop``, :mod:`relnet.study.studies`;
``experiments/icub_loop.py`` runs the same): the step, DTP and the sine at Kp 50, 100
and 150 (trace tau 0.75 s) on each calibrated chip and seed, each driving the rotor and
the iCub (``--plant icub``) on the same chip and seed, both on the runtime engine. The
step runs 10 s (its rise, overshoot and rest are within them), DTP and the sine their
paper's durations. Trials go to ``RESULTS/icub`` (a rerun resumes); the table to
``icub_loop.md``, the figure to ``icub_loop.png`` and the trials they were made from to
``icub_loop.sources.json`` in the figures folder."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np

from relnet.control.closed_loop import run_closed_loop
from relnet.control.plant import plant_of
from relnet.control.schedules import DURATIONS, make_schedule
from relnet.control.settings import RUNTIME, LoopSettings
from relnet.errors import UsageError
from relnet.plants.icub_model import head_model
from relnet.plants.icub_report import draw, table
from relnet.storage import write_text_atomic
from relnet.study.experiments import calibrated
from relnet.study.studies import StudyRun, stored_for_drawing, write_sources
from relnet.study.sweep import run_trials
from relnet.study.trials import MissingResults

#: Its name: the figures' and the command's.
NAME = "icub_loop"
#: The trials' folder under the results.
FOLDER = "icub"
#: The experiments, the gains and the two plants, as the study runs them.
EXPERIMENTS = ("step", "dtp", "sine")
GAINS = (50.0, 100.0, 150.0)
PLANTS = ("rotor", "icub")
#: The step's simulated seconds (the paper's 41 s hold nothing more to see).
STEP_S = 10.0
#: What each trial keeps of its measures.
KEPT = ("rmse", "rise_time_s", "overshoot", "settling_time_s", "steady_state_error",
        "final_position", "saturated_fraction")

Trial = Tuple[str, Callable[..., dict], dict]


def icub_trial(experiment: str, plant: str, kp: float, profile: str, chip_seed: int,
               seed: int, duration_s: float, store: Optional[str] = None) -> Dict[str, Any]:
    """One trial of ``experiment`` at ``kp`` for ``duration_s`` driving ``plant`` on
    calibrated chip ``chip_seed`` (its calibration kept under ``store``): its measures
    and trajectory."""
    settings = calibrated(LoopSettings(kp=kp, tau_s=0.75, profile=profile,
                                       chip_seed=chip_seed, seed=seed, duration_s=duration_s,
                                       engine=RUNTIME, plant=plant_of(plant)), store)
    result = run_closed_loop(make_schedule(experiment), settings, progress=False)
    s, m = result.series, result.measures
    return {"experiment": experiment, "plant": plant, "kp": kp, "chip_seed": chip_seed,
            "seed": seed, "duration_s": duration_s, **{k: m.get(k) for k in KEPT},
            # the trajectory (every 20 ms read), for the figure
            "t": np.round(s["t"], 4).tolist(), "position": np.round(s["position"], 5).tolist(),
            "target": np.round(s["target"], 5).tolist()}


def duration_of(experiment: str) -> float:
    """The simulated seconds of ``experiment``'s trials in this study."""
    return STEP_S if experiment == "step" else DURATIONS[experiment]


def trials(spec: StudyRun) -> List[Trial]:
    """Every trial: each experiment, gain, chip and seed, on the rotor and the iCub."""
    return [(f"{e}_{p}_kp{kp:g}_chip{c}_seed{s}", icub_trial,
             {"experiment": e, "plant": p, "kp": kp, "profile": spec.profile,
              "chip_seed": c, "seed": s, "duration_s": duration_of(e),
              "store": str(spec.results)})
            for e in EXPERIMENTS for kp in GAINS for c in range(1, spec.chips + 1)
            for s in range(1, spec.trials + 1) for p in PLANTS]


def _write(spec: StudyRun, done: Dict[str, dict], made_by: str) -> List[Path]:
    """The table, the figure and their sources, from the trials (by key)."""
    figures = Path(spec.figures)
    figures.mkdir(parents=True, exist_ok=True)
    rows = [done[key] for key, _, _ in trials(spec) if key in done]
    paths = [figures / f"{NAME}.md", figures / f"{NAME}.png", figures / f"{NAME}.sources.json"]
    write_text_atomic(paths[0], table(rows) + "\n")
    draw(rows, paths[1])
    write_sources(paths[2], made_by, spec, FOLDER, list(done))
    return paths


class ICubLoopStudy:
    """The study ``icub_loop`` (:class:`relnet.study.studies.Study`)."""

    name = NAME

    def run(self, spec: StudyRun, made_by: str = "relnet reproduce") -> List[Path]:
        """Run what is not stored yet (resuming), then draw; a MissingResults, which
        the reproduction reports, where MuJoCo or icub-models is not installed."""
        try:
            head_model()
        except UsageError as err:
            raise MissingResults(f"{NAME}: {err}") from None
        folder = Path(spec.results) / FOLDER
        needed = trials(spec)
        # each chip calibrated once, before the pool starts: its first trial alone
        firsts = [t for t in needed if t[2]["seed"] == 1 and t[2]["kp"] == GAINS[0]
                  and t[2]["experiment"] == "step" and t[2]["plant"] == PLANTS[0]]
        done = run_trials(firsts, folder, workers=1, desc="first trial of each chip")
        done.update(run_trials(needed, folder, workers=spec.workers, executor=spec.executor,
                               desc="rotor and iCub trials"))
        return _write(spec, done, made_by)

    def draw(self, spec: StudyRun) -> List[Path]:
        """Draw from the stored trials, those made as their spec asks now only."""
        stored = stored_for_drawing(NAME, trials(spec), Path(spec.results) / FOLDER,
                                    "experiments/icub_loop.py")
        return _write(spec, stored, "relnet reproduce --figures-only")


#: The object the entry point names.
STUDY: Any = ICubLoopStudy()
