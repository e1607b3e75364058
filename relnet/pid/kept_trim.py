"""The PID terms' D readout trim, kept beside the chip's calibration: measured from
spikes on first use (:mod:`relnet.pid.term_trim`), measured again whenever the
calibration it followed changes, and named by the controller, the terms' shape and the
measuring protocol (:func:`relnet.storage.keep` does the keeping).
"""
import functools
import os
from dataclasses import replace
from pathlib import Path

from brian2 import seed

from relnet.control.closed_loop import loop_network
from relnet.errors import UsageError
from relnet.network.calibration_record import Calibration, calibration_dir
from relnet.network.kept_calibration import file_digest, kept_path, measure_file, say_on_stderr
from relnet.pid.term_trim import PROTOCOL, lag_gains, measure_rates, trim_record
from relnet.pid.terms import TermsConfig
from relnet.storage import KeptFile, read_json, write_json_atomic
from relnet.storage import keep as keep_file


def with_kept_trim(settings, profile, say=None, fresh_process=False, progress=False):
    """``settings`` whose controller has a spiking D term, run on a calibration file
    (kept or given) and no trim of their own, with the D readout trim that follows that
    calibration, measured on first use and kept (:func:`keep_trim`); others unchanged."""
    calibration = settings.calibration_file() and Calibration.file(settings.calibration_file())
    if (settings.control.term_trim or not calibration or not calibration.exists()
            or "d" not in TermsConfig(settings.controller).terms()):
        return settings
    trim = trim_path(settings, profile)
    keep_trim(trim, calibration,
              lambda: measure_file(functools.partial(measure_trim_into, progress=progress),
                                   settings, profile, trim, fresh_process), say)
    return replace(settings, control=replace(settings.control, term_trim=str(trim)))


def trim_path(settings, profile):
    """Where the D readout trim of ``settings``' chip and controller is kept: beside its
    calibration file, kept or given (an experiment's under its output folder); for a
    given file in a folder that takes no files, in the folder of kept calibrations under
    that file's digest; named by the controller (the D neurons'
    place, hence their mismatch, depends on whether an I term comes first), by the
    terms' shape and biases (an edited :class:`~relnet.pid.terms.TermsConfig` is
    another network) and by how the trim is measured
    (:data:`~relnet.pid.term_trim.PROTOCOL`)."""
    digest = TermsConfig(settings.controller).digest(PROTOCOL)
    kept = kept_path(settings, profile)
    given = settings.calibration_file() and Calibration.file(settings.calibration_file())
    if given and given != Calibration.file(kept):
        kept = given.with_suffix("")
        if not os.access(given.parent, os.W_OK):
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


def measure_trim_into(settings, path, profile=None, progress=False):
    """Measure the D readout trim of ``settings``' calibrated chip (``settings.calibration``
    names its calibration) and write it to ``path``."""
    profile = profile or settings.chip()
    built = loop_network(replace(settings, control=replace(settings.control, term_trim=None)),
                         profile)
    seed(settings.mismatch_seed(profile))
    rates, errors = measure_rates(built, settings.n, settings.rate_max_hz, progress=progress)
    calibration = Calibration.file(settings.calibration_file())
    write_json_atomic(path, trim_record(
        rates, errors, lag_gains(rates), profile=profile.name, chip_seed=settings.chip_seed,
        controller=settings.controller, calibration=str(calibration),
        calibration_sha256=file_digest(calibration)))
