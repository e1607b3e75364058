"""What every run on a chip shares: which chip, which network on it, how it is simulated.

:class:`ChipSettings` is the core of the open-loop and the closed-loop settings (they
add what their experiment needs); :func:`prepare` turns it into a built network: the
relational netlist, placed on the profile, calibrated if asked, built with the chip's
mismatch.
"""
from copy import deepcopy
from dataclasses import dataclass

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.model import load_model
from relnet.chip.profiles import DEFAULT_PROFILE, load_profile
from relnet.chip.quantities import require_positive, require_seed, require_whole_steps
from relnet.errors import UsageError
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.calibration import calibrated
from relnet.network.relational import RelationalConfig, relational_netlist
from relnet.network.term_trim import load_gains
from relnet.network.terms import TermsConfig, add_terms, check_controller, with_readout
from relnet.storage import fields_json


@dataclass
class ChipSettings:
    """The chip and network of a run (all recorded with its results).

    ``chip_seed`` ``None`` means: the same as ``seed`` (one number names a chip and its
    noise). ``calibrate`` trims the hidden layer's weights from spikes first
    (:mod:`relnet.network.calibration`); ``calibration`` is a file holding such a trim
    (with ``calibrate``: written there if missing, read back if there). With neither,
    a run on a mismatched chip uses its calibration kept in the user cache, measured on
    first use (:mod:`relnet.network.kept_calibration`), unless ``raw``.
    """

    profile: str = DEFAULT_PROFILE
    mismatch: bool = True
    seed: int = 1                    # Poisson noise (Brian2's seed): trials differ in it
    chip_seed: int = None            # device mismatch: fixed per chip
    dt_ms: float = DEFAULT_DT_MS
    n: int = 16
    without: tuple = ()
    rate_max_hz: float = 250.0
    encode_period_s: float = 0.02
    decode_period_s: float = 0.06
    calibrate: bool = False
    calibration: str = None
    raw: bool = False                # no calibration on first use: the chip as it comes
    #: the neuron's equations: ``None`` (:mod:`relnet.chip.equations`), a user's file, or
    #: anything :func:`relnet.chip.model.load_model` takes
    model: object = None
    #: the controller's spiking terms (:data:`relnet.network.terms.CONTROLLERS`): "pi",
    #: "pd" and "pid" add the I and D populations to the network
    controller: str = "p"
    #: a D readout trim file (:mod:`relnet.network.term_trim`); set with the kept
    #: calibration of a chip whose controller has a D term
    term_trim: str = None

    def __post_init__(self):
        self.seed = require_seed(self.seed, "--seed")
        if self.chip_seed is None:
            self.chip_seed = self.seed
        self.chip_seed = require_seed(self.chip_seed, "--chip-seed")
        self.without = tuple(self.without)
        check_controller(self.controller)
        for name in ("dt_ms", "encode_period_s", "decode_period_s", "rate_max_hz"):
            require_positive(getattr(self, name), name)
        if self.rate_max_hz > 1000:
            raise UsageError(f"rate_max_hz = {self.rate_max_hz}: at most 1000 Hz")
        # the encoder and decoder run every so many steps of the network's clock
        for name in ("encode_period_s", "decode_period_s"):
            require_whole_steps(getattr(self, name), self.dt_ms, name)

    def chip(self):
        """The profile, loaded once per settings object."""
        if getattr(self, "_profile", None) is None:
            object.__setattr__(self, "_profile", load_profile(self.profile))
        return self._profile

    def neuron_model(self):
        """The :class:`NeuronModel`, loaded once per settings object."""
        if getattr(self, "_model", None) is None:
            object.__setattr__(self, "_model", load_model(self.model))
        return self._model

    def network(self):
        """The :class:`RelationalConfig` of ``n`` and ``without``."""
        return RelationalConfig(n=self.n, without=tuple(self.without))

    def terms_config(self):
        """The I and D populations the network holds (:class:`TermsConfig`)."""
        return TermsConfig(controller=self.controller)

    def mismatch_seed(self, profile=None):
        """The seed of this chip's mismatch (``None``: a chip without mismatch)."""
        return (profile or self.chip()).mismatch_seed(self.chip_seed, self.mismatch)

    def to_json(self):
        """Every field, tuples as lists; a model given as an object is named by its
        source and digest."""
        if self.model is None or isinstance(self.model, str):
            return fields_json(self)
        model = self.neuron_model()
        return fields_json(self, model=f"{model.source} ({model.digest})")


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
    model = settings.neuron_model()
    netlist = placed_netlist(profile, settings.network())
    mismatch_seed = settings.mismatch_seed(profile)
    if settings.calibrate or settings.calibration:
        netlist = calibrated(netlist, profile, mismatch_seed, dt_ms=settings.dt_ms,
                             progress=progress, path=settings.calibration,
                             measure=settings.calibrate, model=model)
    netlist = with_trim(with_terms(netlist, profile, settings.terms_config()), settings)
    return build(netlist, profile, seed=mismatch_seed, dt_ms=settings.dt_ms, model=model)
