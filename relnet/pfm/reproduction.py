"""The fully spiking loop beside the P loop as ``relnet reproduce`` runs it (the study
``pfm_loop``, :mod:`relnet.study.studies`; ``experiments/pfm_loop.py`` runs the same):
on each calibrated chip the pointers' open-loop transfer, then the step under P at Kp
50, 100 and 150 and under PFM at the pulse widths matched to them, then DTP at the same
gains and the sine at Kp 100's, on the same seeds. Trials go to ``RESULTS/pfm`` (a rerun resumes); the tables to ``pfm_loop.md``, the
figure to ``pfm_loop.png`` and the trials they were made from to
``pfm_loop.sources.json`` in the figures folder."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Dict, List, Tuple

from relnet.pfm.report import draw, loop_table, pursuit_table, transfer_table
from relnet.pfm.study import (MATCHED_GAINS, loop_trial, pointer_transfer, pointer_trim,
                              pursuit_trial)
from relnet.storage import write_text_atomic
from relnet.study.studies import StudyRun, stored_for_drawing, write_sources
from relnet.storage import file_digest
from relnet.study.sweep import run_trials, stored_results

#: Its name: the figures' and the command's.
NAME = "pfm_loop"
#: The trials' folder under the results.
FOLDER = "pfm"

Trial = Tuple[str, Callable[..., dict], dict]
#: The gain the pursuits run at: P's Kp 100 (the paper's) and PFM's width matched to it.
PURSUIT_GAIN = MATCHED_GAINS[1]


def transfer_trials(spec: StudyRun) -> List[Trial]:
    """The open-loop transfer of each chip."""
    return [(f"transfer_chip{c}", pointer_transfer,
             {"profile": spec.profile, "chip_seed": c, "store": str(spec.results)}) for c in range(1, spec.chips + 1)]


def trim_trials(spec: StudyRun) -> List[Trial]:
    """Each chip's pointer trim (its stored JSON is the trim file)."""
    return [(f"pointer_trim_chip{c}", pointer_trim, {"profile": spec.profile, "chip_seed": c, "store": str(spec.results)})
            for c in range(1, spec.chips + 1)]


def trimmed_transfer_trials(spec: StudyRun) -> List[Trial]:
    """The open-loop transfer of each chip with the entries its trim fitted, keyed by the
    trim's contents (its digest: a trim measured again is transferred again)."""
    folder = Path(spec.results) / FOLDER
    trims = [folder / f"pointer_trim_chip{c}.json" for c in range(1, spec.chips + 1)]
    return [(f"transfer_trimmed_chip{c}", pointer_transfer,
             {"profile": spec.profile, "chip_seed": c, "trim": str(trim), "store": str(spec.results),
              "trim_sha256": file_digest(trim) if trim.is_file() else None})
            for c, trim in zip(range(1, spec.chips + 1), trims)]


def pursuit_trials(spec: StudyRun) -> List[Trial]:
    """The pursuits under P and PFM on every chip and seed: DTP at each matched gain (the
    paper's trend: its RMSE lowest at Kp 100), the sine at Kp 100's."""
    gains = [("dtp", kp, width) for kp, width in MATCHED_GAINS] + [("sine", *PURSUIT_GAIN)]
    return [(f"{schedule}_{kind}_kp{kp:g}_chip{c}_seed{s}", pursuit_trial,
             {"kind": kind, "schedule": schedule, "kp": kp, "pulse_ms": width,
              "profile": spec.profile, "chip_seed": c, "seed": s, "store": str(spec.results)})
            for schedule, kp, width in gains for c in range(1, spec.chips + 1)
            for s in range(1, spec.trials + 1) for kind in ("p", "pfm")]


def loop_trials(spec: StudyRun) -> List[Trial]:
    """The step trials: P and PFM at each matched gain, on every chip and seed."""
    return [(f"p_kp{kp:g}_chip{c}_seed{s}" if kind == "p" else
             f"pfm_w{width:g}_chip{c}_seed{s}", loop_trial,
             {"kind": kind, "kp": kp, "pulse_ms": width, "profile": spec.profile,
              "chip_seed": c, "seed": s, "store": str(spec.results)})
            for c in range(1, spec.chips + 1) for s in range(1, spec.trials + 1)
            for kp, width in MATCHED_GAINS for kind in ("p", "pfm")]


def _write(spec: StudyRun, trials: Dict[str, dict], made_by: str) -> List[Path]:
    """The tables, the figure and their sources, from the trials (by key); returns the
    paths written."""
    figures = Path(spec.figures)
    figures.mkdir(parents=True, exist_ok=True)
    of = lambda keys: [trials[k] for k, _, _ in keys if k in trials]   # noqa: E731
    transfers = of(transfer_trials(spec)) + of(trimmed_transfer_trials(spec))
    loops, pursuits = of(loop_trials(spec)), of(pursuit_trials(spec))
    text = "\n\n".join((transfer_table(transfers), loop_table(loops),
                         pursuit_table(pursuits)))
    paths = [figures / f"{NAME}.md", figures / f"{NAME}.png", figures / f"{NAME}.sources.json"]
    write_text_atomic(paths[0], text + "\n")
    draw(loops, paths[1])
    write_sources(paths[2], made_by, spec, FOLDER, list(trials))
    return paths


class PFMLoopStudy:
    """The study ``pfm_loop`` (:class:`relnet.study.studies.Study`)."""

    name = NAME

    def run(self, spec: StudyRun, made_by: str = "relnet reproduce",
            trim: bool = False) -> List[Path]:
        """Run and draw (``trim``: also fit each chip's pointer entries and measure
        the transfer with them beside the graded one; the loops keep the graded)."""
        folder = Path(spec.results) / FOLDER
        # the chips are calibrated on first use, one by one, before the pool starts
        trials = run_trials(transfer_trials(spec), folder, workers=1,
                            desc="pointer transfer")
        pool = dict(workers=spec.workers, executor=spec.executor)
        if trim:
            run_trials(trim_trials(spec), folder, desc="pointer trims", **pool)
            trials.update(run_trials(trimmed_transfer_trials(spec), folder,
                                     desc="trimmed transfer", **pool))
        trials.update(run_trials(loop_trials(spec), folder, desc="P and PFM steps", **pool))
        trials.update(run_trials(pursuit_trials(spec), folder, desc="P and PFM pursuits",
                                 **pool))
        return _write(spec, trials, made_by)

    def draw(self, spec: StudyRun) -> List[Path]:
        """Draw from the stored trials, those made as their spec asks now only (a trial
        of an edited protocol or default is stale, as :func:`run_trials` judges it)."""
        folder = Path(spec.results) / FOLDER
        needed = [*transfer_trials(spec), *loop_trials(spec), *pursuit_trials(spec)]
        stored = stored_for_drawing(NAME, needed, folder, "experiments/pfm_loop.py")
        # a trimmed transfer stored as its spec asks is drawn too
        trimmed = stored_results(trimmed_transfer_trials(spec), folder)
        stored.update({k: v for k, v in trimmed.items() if v is not None})
        return _write(spec, stored, "relnet reproduce --figures-only")


#: The object the entry point names.
STUDY: Any = PFMLoopStudy()
