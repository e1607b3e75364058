"""A chip calibrated once, on first use, and kept: how a DYNAP-SE user runs a chip.

With no calibration asked for (``calibrate``, ``calibration``) and ``raw`` off, a run on
a mismatched chip uses the calibration kept for that chip in the user cache
(:func:`calibration_dir`), measuring it first if there is none. A kept calibration is
named by what it depends on: the profile's contents, the neuron model's, the chip seed,
the network and the time step; an edited profile file is another chip and is
calibrated anew. Two processes that need the same chip at once measure it once: the
second waits on a lock and reads what the first wrote.

A network with a spiking D term also keeps its D readout trim beside the calibration
(:mod:`relnet.network.term_trim`), measured after it on first use and measured again
whenever the calibration it followed is.
"""
import functools
import hashlib
import multiprocessing
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

from brian2 import seed

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.errors import UsageError
from relnet.network.calibration import calibrated
from relnet.network.calibration_record import Calibration
from relnet.network.prepare import neuron_model, placed_netlist, prepare
from relnet.network.term_trim import PROTOCOL, lag_gains, measure_rates, trim_record
from relnet.storage import KeptFile, read_json, user_cache, write_json_atomic
from relnet.storage import keep as keep_file

#: Environment variable naming the folder of kept calibrations (default: the user cache).
CALIBRATION_ENV = "RELNET_CALIBRATION_DIR"


def calibration_dir():
    """Folder of the kept calibrations: ``$RELNET_CALIBRATION_DIR``, or
    ``$XDG_CACHE_HOME/relnet/calibrations`` (``~/.cache/relnet/calibrations``)."""
    return user_cache("calibrations", CALIBRATION_ENV)


def needs_kept(settings, profile):
    """True when ``settings`` run a mismatched chip with no calibration asked for and
    without ``raw``: the run uses (and if need be makes) the kept calibration."""
    return not (settings.raw or settings.calibrate or settings.calibration
                or settings.mismatch_seed(profile) is None)


def kept_name(profile, model_digest, chip_seed, netlist_name, dt_ms=DEFAULT_DT_MS):
    """The name (without suffix) of a kept calibration, in the user cache and in an
    experiment's ``RESULTS/calibrations/`` alike: the profile's name and content digest,
    the neuron model's digest, the chip, the network and the time step."""
    dt = "" if float(dt_ms) == DEFAULT_DT_MS else f"_dt{float(dt_ms):g}"
    return (f"{profile.name}-{profile.digest[:10]}-{model_digest[:8]}_chip{chip_seed}"
            f"_{netlist_name}{dt}")


def kept_path(settings, profile):
    """Where the calibration of ``settings``' chip is kept (without suffix)."""
    return calibration_dir() / kept_name(profile, neuron_model(settings).digest,
                                         settings.chip_seed,
                                         settings.network().netlist_name(), settings.dt_ms)


def with_kept_calibration(settings, profile=None, say=None, fresh_process=False,
                          progress=False):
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
        A copy whose ``calibration`` names the kept file (and, with a spiking D term,
        whose ``term_trim`` names the kept D readout trim).
    """
    profile = profile or settings.chip()
    if needs_kept(settings, profile):
        path = kept_path(settings, profile)
        keep(path, profile, settings.chip_seed, settings.mismatch_seed(profile),
             settings.network().netlist_name(), neuron_model(settings).digest,
             lambda: _measure(functools.partial(measure_into, progress=progress), settings,
                              profile, path, fresh_process), say)
        settings = replace(settings, calibration=str(path))
    return with_kept_trim(settings, profile, say, fresh_process)


def with_kept_trim(settings, profile, say=None, fresh_process=False):
    """``settings`` whose controller has a spiking D term, run on a calibration file
    (kept or given) and no trim of their own, with the D readout trim that follows that
    calibration, measured on first use and kept (:func:`keep_trim`); others unchanged."""
    calibration = settings.calibration and Calibration.file(settings.calibration)
    if (settings.term_trim or not calibration or not calibration.exists()
            or "d" not in settings.terms_config().terms()):
        return settings
    trim = trim_path(settings, profile)
    keep_trim(trim, calibration,
              lambda: _measure(measure_trim_into, settings, profile, trim, fresh_process), say)
    return replace(settings, term_trim=str(trim))


def trim_path(settings, profile):
    """Where the D readout trim of ``settings``' chip and controller is kept: beside its
    kept calibration, or, for a calibration file of the user's, in the folder of kept
    calibrations under that file's digest; named by the controller (the D neurons'
    place, hence their mismatch, depends on whether an I term comes first), by the
    terms' shape and biases (an edited :class:`~relnet.network.terms.TermsConfig` is
    another network) and by how the trim is measured
    (:data:`~relnet.network.term_trim.PROTOCOL`)."""
    digest = settings.terms_config().digest(PROTOCOL)
    kept = kept_path(settings, profile)
    given = settings.calibration and Calibration.file(settings.calibration)
    if given and given != Calibration.file(kept):
        kept = calibration_dir() / f"calibration-{file_digest(given)[:16]}"
        kept.parent.mkdir(parents=True, exist_ok=True)
    return kept.with_name(f"{kept.name}_{settings.controller}-{digest}_dtrim.json")


def keep_trim(path, calibration_file, measure, say=None):
    """Make sure the trim file ``path`` follows ``calibration_file``: read it as kept, or
    (missing, unreadable, or measured after another calibration) call ``measure()`` to
    write it (:func:`relnet.storage.keep`)."""
    digest = file_digest(calibration_file)

    def stale():
        try:
            followed = read_json(path, "D readout trim").get("calibration_sha256")
        except UsageError as err:
            return f"is unreadable ({err})"
        return None if followed == digest else "followed another calibration"
    keep_file(KeptFile(Path(path), "D readout", "trimmed", "trimming it from spikes on "
                       "held errors (20-40 s)", stale, measure), say or say_on_stderr)


def file_digest(path):
    """The SHA-256 of the file ``path`` (hex)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def keep(path, profile, chip_seed, mismatch_seed, netlist_name, model_digest, measure,
         say=None):
    """Make sure the calibration file ``path`` serves this chip and network: read it as
    kept, or (missing, unreadable, or another chip's, profile contents', model's or
    network's) call ``measure()`` to write it (:func:`relnet.storage.keep`); one line on
    stderr (or to ``say``) says which."""
    kept = Calibration.file(path)

    def stale():
        why = unusable(path, profile, mismatch_seed, netlist_name, model_digest)
        return why and f"cannot serve this chip ({why})"
    keep_file(KeptFile(kept, f"chip {chip_seed} of {profile.name}", "calibrated",
                       "calibrating it from its spikes (about a minute)", stale, measure,
                       companions=(kept.with_suffix(".json"),),
                       hint=" (--raw runs it uncalibrated)"), say or say_on_stderr)


def unusable(path, profile, chip_seed, netlist_name, model_digest):
    """Why the calibration file at ``path`` cannot serve this chip and network (it is
    unreadable, or another chip's, profile contents', model's or network's), or None if
    it is missing or sound."""
    if not Calibration.file(path).exists():
        return None
    try:
        kept = Calibration.load(path)
        kept.require_chip(profile.name, chip_seed, netlist_name, digest=profile.digest,
                          model_digest=model_digest)
    except UsageError as err:
        return str(err)
    return None


def _measure(function, settings, profile, path, fresh_process):
    if fresh_process:
        spawn = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(1, mp_context=spawn) as pool:
            pool.submit(function, settings, path).result()
    else:
        function(settings, path, profile)


def measure_into(settings, path, profile=None, progress=False):
    """Measure the calibration of ``settings``' chip and write it to ``path``."""
    profile = profile or settings.chip()
    calibrated(placed_netlist(profile, settings.network()), profile,
               settings.mismatch_seed(profile), dt_ms=settings.dt_ms, path=Path(path),
               model=neuron_model(settings), progress=progress)


def measure_trim_into(settings, path, profile=None):
    """Measure the D readout trim of ``settings``' calibrated chip (``settings.calibration``
    names its calibration) and write it to ``path``."""
    profile = profile or settings.chip()
    built = prepare(replace(settings, term_trim=None), profile)
    seed(settings.mismatch_seed(profile))
    rates, errors = measure_rates(built, settings.n, settings.rate_max_hz)
    calibration = Calibration.file(settings.calibration)
    write_json_atomic(path, trim_record(
        rates, errors, lag_gains(rates), profile=profile.name, chip_seed=settings.chip_seed,
        controller=settings.controller, calibration=str(calibration),
        calibration_sha256=file_digest(calibration)))


def say_on_stderr(line):
    """One line on stderr about what was done to a chip."""
    print(f"relnet: {line}", file=sys.stderr, flush=True)
