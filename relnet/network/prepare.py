"""A run's settings made into its chip, once (:func:`resolve_chip`): the profile and the
neuron model loaded, the calibration the settings name read and checked (or measured);
the relational netlist placed on the profile and calibrated, with what the run's
controller adds (:attr:`RunChip.netlist`); then built with the chip's mismatch
(:func:`build_chip`; :func:`prepare` does both).

The engines take the resolved :class:`RunChip` and read nothing of the settings' chip
again: the profile, the model and the calibration file are each read once a run.
"""
from dataclasses import dataclass
from functools import cached_property
from typing import Callable, Optional

from relnet.chip.model import load_model
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.calibration import applied, checked_file, measured
from relnet.network.chip_settings import FRESH
from relnet.network.relational import relational_netlist

#: What a run's controller adds to the chip: ``add(netlist, profile) -> netlist`` (the
#: closed loop's :meth:`relnet.control.settings.LoopSettings.with_controller`).
Addition = Callable[["Netlist", "Profile"], "Netlist"]


@dataclass(frozen=True)
class RunChip:
    """The chip of one run, resolved from its settings by :func:`resolve_chip`.

    Attributes
    ----------
    profile : Profile
    model : NeuronModel
    mismatch_seed : int or None
        The seed of the chip's mismatch (None: a chip without mismatch).
    calibration : Calibration or None
        The calibration to apply (checked against this chip), if any.
    config : RelationalConfig
        The relational network on the chip.
    dt_ms : float
    add : callable, optional
        What the run's controller adds to the netlist (an :data:`Addition`).
    """

    profile: "Profile"
    model: "NeuronModel"
    mismatch_seed: Optional[int]
    calibration: Optional["Calibration"]
    config: "RelationalConfig"
    dt_ms: float
    add: Optional[Addition] = None

    @cached_property
    def netlist(self) -> "Netlist":
        """The relational netlist placed on the profile, with the calibration's weights
        (checked to fit) and what ``add`` adds; made when first asked for (the compiled
        engine places its own, once a program, and asks only for the calibration)."""
        netlist = placed_netlist(self.profile, self.config)
        if self.calibration is not None:
            netlist = applied(self.calibration, netlist, self.profile)
        return netlist if self.add is None else self.add(netlist, self.profile)


def neuron_model(settings: "ChipSettings") -> "NeuronModel":
    """The :class:`~relnet.chip.model.NeuronModel` of ``settings.model``, loaded once per
    settings object (the settings themselves import no simulator)."""
    if getattr(settings, "_model", None) is None:
        object.__setattr__(settings, "_model", load_model(settings.model))
    return settings._model


def placed_netlist(profile: "Profile", config: "RelationalConfig | None" = None) -> "Netlist":
    """The relational network of ``config`` (default: the paper's), placed on
    ``profile``."""
    netlist = relational_netlist(config)
    netlist.placement = place(netlist, profile)
    return netlist


def resolve_chip(settings: "ChipSettings", profile: "Profile | None" = None,
                 progress: bool = False, add: Optional[Addition] = None) -> RunChip:
    """The chip of ``settings``, calibrated as ``settings.calibration`` says (``fresh``:
    measured first; a file: that file's calibration, checked against this chip; ``raw``,
    and ``auto`` not yet resolved to a kept file by
    :func:`relnet.network.kept_calibration.with_kept_calibration`: as it comes). Its
    netlist, given what ``add`` adds (the run's controller; nothing by default), is
    placed when first asked for (:attr:`RunChip.netlist`).

    Brian2's random state is left as a ``fresh`` calibration left it: seed it after this.
    """
    profile = profile or settings.chip()
    model = neuron_model(settings)
    config = settings.network()
    mismatch_seed = settings.mismatch_seed(profile)
    calibration = None
    if settings.calibration == FRESH:
        calibration = measured(placed_netlist(profile, config), profile, mismatch_seed,
                               settings.dt_ms, progress, model)
    elif settings.calibration_file():
        calibration = checked_file(settings.calibration_file(), profile, mismatch_seed,
                                   config.netlist_name(), model.digest)
    return RunChip(profile, model, mismatch_seed, calibration, config, settings.dt_ms, add)


def build_chip(chip: RunChip) -> "Built":
    """The Brian2 network of ``chip``, with its mismatch."""
    return build(chip.netlist, chip.profile, seed=chip.mismatch_seed, dt_ms=chip.dt_ms,
                 model=chip.model)


def prepare(settings: "ChipSettings", profile: "Profile | None" = None,
            progress: bool = False, add: Optional[Addition] = None) -> "Built":
    """Build the network of ``settings`` (:func:`resolve_chip`, then :func:`build_chip`).

    Brian2's random state is left as the calibration left it: seed it after this.
    """
    return build_chip(resolve_chip(settings, profile, progress, add))
