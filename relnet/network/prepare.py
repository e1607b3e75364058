"""A run's settings made into its chip, once (:func:`resolve_chip`): the profile and the
neuron model loaded, the calibration the settings name (``auto``: the kept one, measured
on first use) read and checked, or measured; the relational netlist placed on the
profile and calibrated, with what the run's controller adds
(:attr:`~relnet.network.run_chip.RunChip.netlist`); then built with the chip's mismatch
(:func:`build_chip`; :func:`prepare` does both).

The engines take the resolved :class:`~relnet.network.run_chip.RunChip` and read
nothing of the settings' chip again.
"""
from dataclasses import replace
from typing import TYPE_CHECKING, Optional, TypeVar

from relnet.errors import UsageError
from relnet.network.builder import build
from relnet.network.calibration import checked_file, measured
from relnet.network.calibration_record import CalibrationSettings
from relnet.network.chip_settings import AUTO, FRESH, RAW
from relnet.network.kept_calibration import with_kept_calibration
from relnet.network.run_chip import Addition, RunChip, neuron_model, placed_netlist

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.profiles import Profile
    from relnet.network.builder import Built
    from relnet.network.chip_settings import ChipSettings


#: Settings of any kind a chip runs on (the chip's, an open or a closed loop's).
S = TypeVar("S", bound="ChipSettings")

def resolve_chip(settings: "ChipSettings", profile: "Profile | None" = None,
                 progress: bool = False, add: Optional[Addition] = None,
                 fresh_process: bool = False) -> RunChip:
    """The chip of ``settings``, calibrated as ``settings.calibration`` says: ``auto``, a
    mismatched chip from the calibration kept for it, measured on first use
    (:func:`~relnet.network.kept_calibration.with_kept_calibration`; ``fresh_process``:
    measured in a new interpreter, as before a compiled run); ``fresh``, measured now;
    a file, that file's calibration, checked against this chip; ``raw``, as it comes.
    Its netlist, given what ``add`` adds (the run's controller; nothing by default), is
    placed when first asked for (:attr:`RunChip.netlist`).

    Brian2's random state is left as a ``fresh`` calibration left it: seed it after this.
    A ``profile`` given must be the one the settings name (the run records, and a new
    interpreter calibrating it reloads, the settings' profile).
    """
    profile, model = given_profile(settings, profile), neuron_model(settings)
    require_calibrated_rate(settings, profile)
    settings = with_kept_calibration(settings, profile, fresh_process=fresh_process,
                                     progress=progress)
    config, path = settings.network(), settings.calibration_file()
    mismatch_seed = settings.mismatch_seed(profile)
    calibration = None
    if settings.calibration == FRESH:
        calibration = measured(placed_netlist(profile, config), profile, mismatch_seed,
                               settings.dt_ms, progress, model)
    elif path:
        calibration = checked_file(path, profile, mismatch_seed, config.netlist_name(),
                                   model.digest)
    return RunChip(profile, model, mismatch_seed, calibration, config, settings.dt_ms,
                   settings.chip_seed, path, add)


def given_profile(settings: "ChipSettings", profile: "Profile | None") -> "Profile":
    """``profile``, or the settings' own when none is given; a UsageError when it is
    another chip than the one ``settings.profile`` names (another profile, or the same
    one edited): the run would record one chip and run another."""
    named = settings.chip()
    if profile is None or profile is named or profile.digest == named.digest:
        return profile or named
    raise UsageError(f"the profile given ({profile.name}, {profile.digest}) is not the one "
                     f"the settings name ({settings.flag('profile')} {settings.profile}: "
                     f"{named.name}, {named.digest}); name it in the settings (an edited "
                     f"profile as a .toml file) or give no profile")


def require_calibrated_rate(settings: "ChipSettings", profile: "Profile") -> None:
    """A UsageError for a calibrated mismatched chip driven at another peak rate than
    the calibration measures at (its weights were chosen for the generators' rate)."""
    rate = CalibrationSettings().rate_hz
    if (settings.rate_max_hz != rate and settings.calibration != RAW
            and settings.mismatch_seed(profile) is not None):
        raise UsageError(f"{settings.flag('rate_max_hz')} {settings.rate_max_hz:g}: the "
                         f"chip's calibration is measured with its inputs at {rate:g} Hz; "
                         f"give {settings.flag('calibration')} raw to run it uncalibrated "
                         f"at another rate")


def recorded(settings: S, chip: RunChip) -> S:
    """``settings`` as a run on ``chip`` records them: an ``auto`` calibration named by
    the file kept for the chip, and a model given as an object (a module) as the
    :class:`~relnet.chip.model.NeuronModel` the chip runs (recorded by its source and
    digest)."""
    if settings.calibration == AUTO and chip.calibration_file:
        settings = replace(settings, calibration=chip.calibration_file)
    if settings.model is not None and not isinstance(settings.model, str):
        settings = replace(settings, model=chip.model)
    return settings


def build_chip(chip: RunChip) -> "Built":
    """The Brian2 network of ``chip``, with its mismatch and its calibration's trim."""
    built = build(chip.netlist, chip.profile, seed=chip.mismatch_seed, dt_ms=chip.dt_ms,
                  model=chip.model)
    built.trim = chip.trim
    return built


def prepare(settings: "ChipSettings", profile: "Profile | None" = None,
            progress: bool = False, add: Optional[Addition] = None) -> "Built":
    """Build the network of ``settings`` (:func:`resolve_chip`, then :func:`build_chip`).

    Brian2's random state is left as the calibration left it: seed it after this.
    """
    return build_chip(resolve_chip(settings, profile, progress, add))
