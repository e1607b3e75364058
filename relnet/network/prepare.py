"""A run's settings made into a built network: the relational netlist, placed on the
profile, calibrated if asked, with what the settings' controller adds to the chip (an
extension's populations: :meth:`ChipSettings.with_controller`), built with the chip's
mismatch (:func:`prepare`)."""
from relnet.chip.model import load_model
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.calibration import calibrated
from relnet.network.chip_settings import FRESH
from relnet.network.relational import relational_netlist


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


def prepare(settings: "ChipSettings", profile: "Profile | None" = None,
            progress: bool = False) -> "Built":
    """Build the network for ``settings``: placed on its profile, calibrated as
    ``settings.calibration`` says (``fresh``: measured first; a file: that file's
    calibration; ``raw``, and ``auto`` not yet resolved to a kept file by
    :func:`relnet.network.kept_calibration.with_kept_calibration`: as it comes).

    Brian2's random state is left as the calibration left it: seed it after this.
    """
    profile = profile or settings.chip()
    model = neuron_model(settings)
    netlist = placed_netlist(profile, settings.network())
    mismatch_seed = settings.mismatch_seed(profile)
    fresh = settings.calibration == FRESH
    if fresh or settings.calibration_file():
        netlist = calibrated(netlist, profile, mismatch_seed, dt_ms=settings.dt_ms,
                             progress=progress, path=settings.calibration_file(),
                             measure=fresh, model=model)
    netlist = settings.with_controller(netlist, profile)
    return build(netlist, profile, seed=mismatch_seed, dt_ms=settings.dt_ms, model=model)
