"""A run's settings made into a built network: the relational netlist, placed on the
profile, calibrated if asked, with the controller's populations and their trim, built
with the chip's mismatch (:func:`prepare`)."""
from copy import deepcopy

from relnet.chip.model import load_model
from relnet.errors import UsageError
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.calibration import calibrated
from relnet.network.relational import relational_netlist
from relnet.network.term_trim import load_gains
from relnet.network.terms import add_terms, with_readout


def neuron_model(settings):
    """The :class:`~relnet.chip.model.NeuronModel` of ``settings.model``, loaded once per
    settings object (the settings themselves import no simulator)."""
    if getattr(settings, "_model", None) is None:
        object.__setattr__(settings, "_model", load_model(settings.model))
    return settings._model


def placed_netlist(profile, config=None, terms=None):
    """The relational network of ``config`` (default: the paper's), with the I and D
    populations of ``terms`` (a :class:`TermsConfig`; default: none), placed on
    ``profile``."""
    netlist = relational_netlist(config)
    if terms is not None:
        add_terms(netlist, netlist.meta["n"], terms)
    netlist.placement = place(netlist, profile)
    return netlist


def with_terms(netlist, profile, terms):
    """``netlist`` (the relational network, perhaps calibrated) with the populations of
    ``terms`` added and placed again; the relational part keeps its cores, being placed
    first."""
    if not terms.populations():
        return netlist
    out = add_terms(deepcopy(netlist), netlist.meta["n"], terms)
    out.placement = place(out, profile)
    return out


def with_trim(netlist, settings):
    """``netlist`` (in place) with the readout gains of ``settings.term_trim``, if any;
    a UsageError if its controller has no D term to trim."""
    if not settings.term_trim:
        return netlist
    if "d" not in settings.terms_config().terms():
        raise UsageError(f"a D readout trim ({settings.term_trim}) needs a controller with "
                         f"a D term, not {settings.controller!r}")
    return with_readout(netlist, load_gains(settings.term_trim))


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
    netlist = with_trim(with_terms(netlist, profile, settings.terms_config()), settings)
    return build(netlist, profile, seed=mismatch_seed, dt_ms=settings.dt_ms, model=model)
