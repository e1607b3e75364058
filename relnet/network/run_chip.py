"""The chip of one run (:class:`RunChip`), and what every way to it reads first: the
settings' neuron model, loaded once, and the relational netlist placed on the profile.
:func:`relnet.network.prepare.resolve_chip` makes a run's chip from its settings."""
from dataclasses import dataclass
from functools import cached_property
from typing import Callable, Optional, TYPE_CHECKING

from relnet.chip.model import load_model
from relnet.netlist.placement import place
from relnet.network.calibration import applied
from relnet.network.relational import relational_netlist
from relnet.network.rest_trim import NO_TRIM

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.netlist.netlist import Netlist
    from relnet.network.calibration_record import Calibration
    from relnet.network.chip_settings import ChipSettings
    from relnet.network.relational import RelationalConfig
    from relnet.network.rest_trim import RestTrim

#: What a run's controller adds to the chip: ``add(netlist, profile) -> netlist`` (the
#: closed loop's :meth:`relnet.control.settings.LoopSettings.with_controller`).
Addition = Callable[["Netlist", "Profile"], "Netlist"]


@dataclass(frozen=True)
class RunChip:
    """The chip of one run, resolved from its settings by
    :func:`relnet.network.prepare.resolve_chip`.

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
    chip_seed : int
        Which chip (``--chip``).
    calibration_file : str or None
        The file the calibration was read from (a kept one, or the settings'), if any.
    add : callable, optional
        What the run's controller adds to the netlist (an :data:`Addition`).
    """

    profile: "Profile"
    model: "NeuronModel"
    mismatch_seed: Optional[int]
    calibration: Optional["Calibration"]
    config: "RelationalConfig"
    dt_ms: float
    chip_seed: int
    calibration_file: Optional[str] = None
    add: Optional[Addition] = None

    @property
    def trim(self) -> "RestTrim":
        """The host's share of the calibration: the target's encoding and the command's
        gain (:data:`~relnet.network.rest_trim.NO_TRIM` on a raw chip)."""
        return NO_TRIM if self.calibration is None else self.calibration.rest_trim()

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
    """The :class:`~relnet.chip.model.NeuronModel` of ``settings.model`` (loaded here:
    the settings themselves import no simulator)."""
    return load_model(settings.model)


def placed_netlist(profile: "Profile", config: "RelationalConfig | None" = None) -> "Netlist":
    """The relational network of ``config`` (default: the paper's), placed on
    ``profile``."""
    netlist = relational_netlist(config)
    netlist.placement = place(netlist, profile)
    return netlist


