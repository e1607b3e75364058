"""A chip calibrated once, on first use, and kept: how a DYNAP-SE user runs a chip.

With ``calibration="auto"`` (the default), a run on a mismatched chip uses the
calibration kept for that chip in the user cache
(:func:`calibration_dir`), measuring it first if there is none. A kept calibration is
named by what it depends on: the profile's contents, the neuron model's, the chip seed,
the network and the time step; an edited profile file is another chip and is
calibrated anew. Two processes that need the same chip at once measure it once: the
second waits on a lock and reads what the first wrote.

A controller from an extension (:mod:`relnet.network.extensions`) may keep files of its
own that follow the calibration (the PID terms' D readout trim, :mod:`relnet.pid`); the
closed loop asks for those after this (:mod:`relnet.control.closed_loop`).
"""

from __future__ import annotations

import functools
import multiprocessing
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, replace
from pathlib import Path
from collections.abc import Callable
from typing import TYPE_CHECKING

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.errors import UsageError
from relnet.network import calibration
from relnet.network.calibration_record import FORMAT, Calibration, calibration_dir
from relnet.network.chip_settings import AUTO
from relnet.network.run_chip import neuron_model, placed_netlist
from relnet.storage import KeptFile, copy_atomic, shown
from relnet.storage import keep as keep_file

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.profiles import Profile
    from relnet.network.chip_settings import ChipSettings

def needs_kept(settings: ChipSettings, profile: Profile) -> bool:
    """True when ``settings`` run a mismatched chip with ``calibration="auto"``: the run
    uses (and if need be makes) the kept calibration."""
    return settings.calibration == AUTO and settings.mismatch_seed(profile) is not None


def kept_name(profile: Profile, model_digest: str, chip_seed: int, netlist_name: str,
              dt_ms: float = DEFAULT_DT_MS) -> str:
    """The name (without suffix) of a kept calibration, in the user cache and in an
    experiment's ``RESULTS/calibrations/`` alike: the profile's name and content digest,
    the neuron model's digest, the chip, the network and the time step."""
    dt = "" if float(dt_ms) == DEFAULT_DT_MS else f"_dt{float(dt_ms):g}"
    return (f"{profile.name}-{profile.digest[:10]}-{model_digest[:8]}_chip{chip_seed}"
            f"_{netlist_name}{dt}")


def kept_path(settings: ChipSettings, profile: Profile) -> Path:
    """Where the calibration of ``settings``' chip is kept (without suffix)."""
    return calibration_dir() / kept_name(profile, neuron_model(settings).digest,
                                         settings.chip_seed,
                                         settings.network().netlist_name(), settings.dt_ms)


def with_kept_calibration(settings: ChipSettings, profile: Profile | None = None,
                          say: Callable[[str], None] | None = None, fresh_process: bool = False,
                          progress: bool = False) -> ChipSettings:
    """``settings`` with the kept calibration of their chip, made here if missing.

    Parameters
    ----------
    settings : ChipSettings
        Returned unchanged unless :func:`needs_kept`.
    profile : Profile, optional
        Default: ``settings.chip()``.
    say : callable, optional
        Given one line saying what was done (default: printed on stderr).
    fresh_process : bool
        Measure in a new process (needed before a compiled run: Brian2's runtime
        device must not have run in the process that compiles).
    progress : bool
        Show a progress bar while a calibration is measured on first use.

    Returns
    -------
    ChipSettings
        A copy whose ``calibration`` names the kept file.
    """
    profile = profile or settings.chip()
    if needs_kept(settings, profile):
        path = kept_path(settings, profile)
        keep_calibration(settings, path, profile, say, fresh_process, progress)
        settings = replace(settings, calibration=str(path))
    return settings


def keep_calibration(settings: ChipSettings, path: str | Path, profile: Profile | None = None,
                     say: Callable[[str], None] | None = None, fresh_process: bool = False,
                     progress: bool = False) -> None:
    """Make sure the file ``path`` holds the calibration of ``settings``' chip and
    network: read as kept; or copied from the user's kept calibration of the same chip,
    network, model and settings where there is one (an experiment's folder then holds
    the same file, and nothing is measured twice), or from this process's; or measured
    now (:func:`keep`)."""
    profile = profile or settings.chip()
    model = neuron_model(settings)
    network, mismatch = settings.network().netlist_name(), settings.mismatch_seed(profile)
    in_hand = (profile.digest, model.digest, mismatch, network, settings.dt_ms)
    kept = Calibration.file(kept_path(settings, profile))

    def copy_of() -> Path | None:
        """The user's kept file to copy, where it serves (read only when ``path`` must
        be made: a trial that finds its file kept reads no other)."""
        if kept.resolve() == Calibration.file(path).resolve() or not kept.exists():
            return None
        return kept if unusable(kept, profile, mismatch, network, model.digest) is None else None

    def measure() -> None:
        source = copy_of()
        if source is None:
            measure_file(functools.partial(measure_into, progress=progress), settings,
                         profile, path, fresh_process)
            return
        for suffix in (".json", ".npz"):        # the .npz last: it is what is looked for
            copy_atomic(source.with_suffix(suffix), Calibration.file(path).with_suffix(suffix))

    def known() -> str | None:
        source = copy_of()
        if source is not None:
            return f"copied from the kept calibration {shown(source)}"
        if not fresh_process and calibration.measured_here(in_hand):
            return "copied from the calibration this process measured of it"
        return None
    keep(path, profile, settings.chip_seed, mismatch, network, model.digest, measure, say,
         known=known)


def keep(path: str | Path, profile: Profile, chip_seed: int, mismatch_seed: int | None,
         netlist_name: str, model_digest: str, measure: Callable[[], None],
         say: Callable[[str], None] | None = None,
         known: Callable[[], str | None] = lambda: None) -> None:
    """Make sure the calibration file ``path`` serves this chip and network: read it as
    kept, or (missing, unreadable, or another chip's, profile contents', model's or
    network's) call ``measure()`` to write it (:func:`relnet.storage.keep`); one line on
    stderr (or to ``say``) says which."""
    kept = Calibration.file(path)

    def stale() -> str | None:
        why = unusable(path, profile, mismatch_seed, netlist_name, model_digest)
        return why and f"cannot serve this chip ({why})"
    keep_file(KeptFile(kept, f"chip {chip_seed} of {profile.name}", "calibrated",
                       "calibrating it from its spikes (about 20 s compiled, 80 s on "
                       "the runtime engine)", stale, measure,
                       companions=(kept.with_suffix(".json"),),
                       hint=" (--raw runs it uncalibrated)", known=known), say or say_on_stderr)


def unusable(path: str | Path, profile: Profile, mismatch_seed: int | None, netlist_name: str,
             model_digest: str) -> str | None:
    """Why the calibration file at ``path`` cannot serve this chip and network (it is
    unreadable, or another chip's, profile contents', model's or network's, or measured
    with other calibration settings than a calibration on first use has now), or None if
    it is missing or sound."""
    if not Calibration.file(path).exists():
        return None
    try:
        kept = Calibration.load(path)
        kept.require_chip(profile.name, mismatch_seed, netlist_name, digest=profile.digest,
                          model_digest=model_digest)
    except UsageError as err:
        return str(err)
    if kept.format < FORMAT:
        return f"it is of format {kept.format}, without the rest trim of format {FORMAT}"
    return _other_method(kept.settings)


#: Calibration settings that say how it was measured, not what: a kept calibration
#: serves whichever engine measured it.
HOW_NOT_WHAT = ("engine",)


def _other_method(measured_with: dict) -> "str | None":
    """Why a kept calibration measured with settings ``measured_with`` is not the one a
    calibration on first use makes now (a setting of
    :class:`~relnet.network.calibration_record.CalibrationSettings` whose
    default has changed since, or that this relnet does not know), or None."""
    now = asdict(calibration.CalibrationSettings())
    for key in sorted(set(now) | set(measured_with)):
        if key in HOW_NOT_WHAT:
            continue
        if measured_with.get(key) != now.get(key):
            return (f"it was measured with {key} = {measured_with.get(key)!r}, a "
                    f"calibration now uses {now.get(key)!r}")
    return None


def measure_file(function: Callable[..., None], settings: ChipSettings, profile: Profile,
                 path: str | Path, fresh_process: bool) -> None:
    """``function(settings, path, profile)``, here or (``fresh_process``) in a new
    interpreter, whose Brian2 device is its own."""
    if fresh_process:
        spawn = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(1, mp_context=spawn) as pool:
            pool.submit(function, settings, path).result()
    else:
        function(settings, path, profile)


def measure_into(settings: ChipSettings, path: str | Path, profile: Profile | None = None,
                 progress: bool = False) -> None:
    """Measure the calibration of ``settings``' chip and write it to ``path``."""
    profile = profile or settings.chip()
    calibration.calibrated(placed_netlist(profile, settings.network()), profile,
               settings.mismatch_seed(profile), dt_ms=settings.dt_ms, path=Path(path),
               model=neuron_model(settings), progress=progress)


def say_on_stderr(line: str) -> None:
    """One line on stderr about what was done to a chip."""
    print(f"relnet: {line}", file=sys.stderr, flush=True)
