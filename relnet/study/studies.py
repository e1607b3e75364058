"""Studies beyond the experiments' sweeps that ``relnet reproduce`` runs and draws, found
by name: a package declares one under the ``relnet.studies`` entry-point group
(``relnet.pfm`` declares ``pfm_loop``, the fully spiking loop beside the P loop), or a
script registers one (:func:`register_study`). The core imports none of them.

A study keeps its trials under the results folder (a rerun resumes), and writes its
figures and tables into the figures folder with a ``<name>.sources.json`` naming the
trials they were made from, as the experiments' figures do.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any, Dict, List, Protocol

from relnet.errors import RelnetError
from relnet.storage import write_json_atomic
from relnet.study.sweep import load_result, stored_results
from relnet.study.trials import MissingResults

#: The entry-point group that names the studies ``relnet reproduce`` runs.
GROUP = "relnet.studies"


@dataclass(frozen=True)
class StudyRun:
    """What a reproduction asks of a study: where its trials and figures go, on which
    chips, how many trials each, and how many at once."""

    results: Path
    figures: Path
    profile: str
    chips: int
    trials: int
    workers: int = 1
    #: a dask client for the trials (None: local processes)
    executor: Any = None


class Study(Protocol):
    """A study ``relnet reproduce`` runs after the experiments."""

    #: its name: its folder under the results and its figures' names
    name: str

    def run(self, spec: StudyRun) -> List[Path]:
        """Run what is not yet stored (resuming), then draw; return the paths written."""

    def draw(self, spec: StudyRun) -> List[Path]:
        """Draw from the stored trials alone; a MissingResults if there are none."""


_REGISTERED: Dict[str, Study] = {}


def register_study(study: Study) -> Study:
    """Make ``study`` one that ``relnet reproduce`` runs, as an entry point of the
    ``relnet.studies`` group would (for a script or a test)."""
    if not (isinstance(getattr(study, "name", None), str) and callable(
            getattr(study, "run", None)) and callable(getattr(study, "draw", None))):
        raise TypeError(f"{study!r}: a study has a name, run(spec) and draw(spec)")
    _REGISTERED[study.name] = study
    return study


def studies() -> Dict[str, Study]:
    """Every study ``relnet reproduce`` runs, by name: the installed packages', then
    those registered, in name order."""
    found: Dict[str, Study] = {}
    for point in entry_points(group=GROUP):
        try:
            found[point.name] = point.load()
        except ImportError as err:
            raise RelnetError(f"study {point.name} ({point.value}) does not import: "
                             f"{err}") from err
    found.update(_REGISTERED)
    return dict(sorted(found.items()))


def stored_for_drawing(name: str, needed: List[Any], folder: Path,
                       script: str) -> Dict[str, dict]:
    """The trials ``needed`` (``(key, function, kwargs)``) stored in ``folder`` as their
    spec asks now, by key, for study ``name``'s drawing; a MissingResults naming how
    many are not (and how many of those were stored from another spec) and what makes
    them (``relnet reproduce`` or ``script``)."""
    stored = stored_results(needed, folder)
    missing = sorted(key for key, _, _ in needed if stored[key] is None)
    if missing:
        stale = [key for key in missing if load_result(folder, key) is not None]
        raise MissingResults(f"{name}: {len(missing)} trial(s) not in {folder} as their "
                             f"spec asks now ({len(stale)} of them stored from another; "
                             f"first {missing[0]}); relnet reproduce or python {script} "
                             f"makes them")
    return {k: v for k, v in stored.items() if v is not None}


def write_sources(path: Path, made_by: str, spec: StudyRun, folder: str,
                  keys: List[str]) -> Path:
    """A study's ``<name>.sources.json``: what made its figures (``made_by``), on which
    profile, from which trials (``keys``) of ``spec``'s results ``folder``."""
    write_json_atomic(path, {"made_by": made_by, "profile": spec.profile,
                             "results": str(Path(spec.results) / folder),
                             "trials": sorted(keys)})
    return path
