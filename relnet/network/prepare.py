"""A run's settings made into a built network: the relational netlist, placed on the
profile, calibrated if asked, with what the settings' controller adds to the chip (an
extension's populations: :meth:`ChipSettings.with_controller`), built with the chip's
mismatch (:func:`prepare`)."""
from relnet.chip.model import load_model
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.calibration import calibrated
from relnet.network.relational import relational_netlist


def neuron_model(settings):
    """The :class:`~relnet.chip.model.NeuronModel` of ``settings.model``, loaded once per
    settings object (the settings themselves import no simulator)."""
    if getattr(settings, "_model", None) is None:
        object.__setattr__(settings, "_model", load_model(settings.model))
    return settings._model


def placed_netlist(profile, config=None):
    """The relational network of ``config`` (default: the paper's), placed on
    ``profile``."""
    netlist = relational_netlist(config)
    netlist.placement = place(netlist, profile)
    return netlist


def prepare(settings, profile=None, progress=False):
    """Build the network for ``settings`` (placed on its profile; with
    ``settings.calibrate``, calibrated first; with ``settings.calibration``, with that
    file's calibration).

    Brian2's random state is left as the calibration left it: seed it after this.
    """
    profile = profile or settings.chip()
    model = neuron_model(settings)
    netlist = placed_netlist(profile, settings.network())
    mismatch_seed = settings.mismatch_seed(profile)
    if settings.calibrate or settings.calibration:
        netlist = calibrated(netlist, profile, mismatch_seed, dt_ms=settings.dt_ms,
                             progress=progress, path=settings.calibration,
                             measure=settings.calibrate, model=model)
    netlist = settings.with_controller(netlist, profile)
    return build(netlist, profile, seed=mismatch_seed, dt_ms=settings.dt_ms, model=model)
