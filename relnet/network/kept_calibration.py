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
import fcntl
import hashlib
import multiprocessing
import sys
import time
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
from relnet.storage import read_json, user_cache, write_json_atomic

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


def kept_path(settings, profile):
    """Where the calibration of ``settings``' chip is kept (without suffix)."""
    model = neuron_model(settings)
    dt = "" if float(settings.dt_ms) == DEFAULT_DT_MS else f"_dt{float(settings.dt_ms):g}"
    name = (f"{profile.name}-{profile.digest[:10]}-{model.digest[:8]}_chip{settings.chip_seed}"
            f"_{settings.network().netlist_name()}{dt}")
    return calibration_dir() / name


def with_kept_calibration(settings, profile=None, say=None, fresh_process=False):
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
             lambda: _measure(measure_into, settings, profile, path, fresh_process), say)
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
    write it; under a lock, as :func:`keep`."""
    say = say or say_on_stderr
    path = Path(path)
    with open(path.with_name(path.name + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        digest = file_digest(calibration_file)
        if path.exists():
            try:
                kept = read_json(path, "D readout trim").get("calibration_sha256")
            except UsageError as err:
                kept = str(err)
            if kept == digest:
                say(f"D readout trimmed as kept in {path}")
                return
            say(f"{path} followed another calibration; measuring it again")
            path.unlink()
        say("trimming the D readout from spikes on held errors (first use, 20-40 s) ...")
        t0 = time.perf_counter()
        measure()
        say(f"D readout trimmed on first use in {time.perf_counter() - t0:.0f} s, kept in "
            f"{path}")


def file_digest(path):
    """The SHA-256 of the file ``path`` (hex)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def keep(path, profile, chip_seed, mismatch_seed, netlist_name, model_digest, measure,
         say=None):
    """Make sure the calibration file ``path`` serves this chip and network: read it as
    kept, or (missing, unreadable, or another chip's, profile contents', model's or
    network's) call ``measure()`` to write it; one line on stderr (or to ``say``) says
    which. Under a lock beside the file, so two processes that need the same chip at
    once measure it once: the second waits and reads what the first wrote."""
    say = say or say_on_stderr
    kept = Calibration.file(path)
    kept.parent.mkdir(parents=True, exist_ok=True)
    with open(kept.with_name(kept.name + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        stale = unusable(path, profile, mismatch_seed, netlist_name, model_digest)
        if stale:
            say(f"{kept} cannot serve this chip ({stale}); measuring it again")
            for old in (kept, kept.with_suffix(".json")):
                old.unlink(missing_ok=True)
        if kept.exists():
            say(f"chip {chip_seed} of {profile.name}: calibrated as kept in {kept} (--raw "
                f"runs it uncalibrated)")
            return
        say(f"chip {chip_seed} of {profile.name}: calibrating from its spikes on first use "
            f"(about a minute) ...")
        t0 = time.perf_counter()
        measure()
        say(f"chip {chip_seed} of {profile.name}: calibrated on first use in "
            f"{time.perf_counter() - t0:.0f} s, kept in {kept} (--raw runs it uncalibrated)")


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


def measure_into(settings, path, profile=None):
    """Measure the calibration of ``settings``' chip and write it to ``path``."""
    profile = profile or settings.chip()
    calibrated(placed_netlist(profile, settings.network()), profile,
               settings.mismatch_seed(profile), dt_ms=settings.dt_ms, path=Path(path),
               model=neuron_model(settings))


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
