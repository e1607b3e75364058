"""The spiking I and D terms of a PI, PD or PID controller: populations that read C
and turn its error into the integral and the derivative by the chip's own dynamics.

Both read the error push-pull, as a rate: neuron ``k`` of C stands for the signed
diagonal ``d = k - (n - 1)``; the ``_pos`` population of a term takes it with
``d + baseline`` CAM entries and the ``_neg`` one with ``baseline - d``, at least 1 and
at most ``cap``, for ``|d| <= reach`` (the CAM's 64 entries bound the sum). C's bump at d = 0 drives both sides alike, so
both fire at rest and a side's input is linear in the error across the bump; the
term's value is the difference of the two sides' rates. Since P reads C's centre of
mass and ``sum (d + baseline) r_d - sum (baseline - d) r_d = 2 sum d r_d``, the two sides
balance where P's error is zero, up to their own mismatch.

- **I** (``I_pos``, ``I_neg``, the *integrator* core): the memory is the slowest DPI
  the chip's bias generator makes (the core's ``fast_exc`` with its leak at the
  smallest bias step: 0.85 s), stretched by membrane-gated recurrent excitation within
  each side. It leaks, or, with too much recurrence under mismatch, latches:
  ``experiments/pid.py`` measures it on each chip.
- **D** (``D_pos``, ``D_neg``, the *derivative* core): the same spikes reach each
  neuron through the fast excitatory DPI (10 ms) and through a slow subtractive
  inhibitory one (0.2 s) of the same weight: the difference is the input's high-pass,
  so a side fires while its input grows, i.e. ``D_pos`` while the error grows and
  ``D_neg`` while it shrinks.

Every weight is a multiplicity; every time constant is a bias of its core.
"""
from dataclasses import dataclass, field

import numpy as np

from relnet.errors import UsageError
from relnet.netlist.netlist import Population, Projection
from relnet.network.relational import si_parameters

#: The controllers, by their terms.
CONTROLLERS = ("p", "pi", "pd", "pid")

#: The two cores' parameter sets. Time constants follow from tau = C Ut / (kappa Itau)
#: with the profile's capacitances (fast_exc 1.4 pF, sub_inh 2 pF; Ut 25 mV, kappa
#: 0.7): 15 pA / 255 = 0.059 pA (the smallest step of the bias generator) -> 0.85 s;
#: 0.36 pA -> 0.20 s.
TERM_PARAMETER_SETS = {
    "integrator": {"Itau_fast_exc": "0.0589 pA", "Iw_fast_exc": "0.5 pA",
                   "Iw_slow_exc": "3 pA"},
    "derivative": {"Iw_fast_exc": "20 pA", "Itau_sub_inh": "0.36 pA",
                   "Iw_sub_inh": "1.4 pA"},
}

#: The populations each term adds, as (name, parameter set, side: +1 reads d + baseline,
#: -1 reads baseline - d).
TERM_POPULATIONS = {
    "i": (("I_pos", "integrator", +1), ("I_neg", "integrator", -1)),
    "d": (("D_pos", "derivative", +1), ("D_neg", "derivative", -1)),
}


@dataclass
class TermsConfig:
    """The shape of the I and D populations (multiplicities are CAM entries)."""

    controller: str = "p"
    size: int = 8               # neurons per population
    #: per term: (CAM entries from C's centre neuron to each side, growing by one per
    #: C neuron up to cap, for |d| <= reach); D's neurons take each entry twice (fast
    #: excitation, slow inhibition), so the CAM's 64 entries bound it tighter
    i_drive: tuple = (2, 5, 9)
    d_drive: tuple = (2, 4, 6)
    i_recurrent: int = 1        # I side -> each neuron of its side (slow_exc)
    parameter_sets: dict = field(default_factory=lambda: {
        k: dict(v) for k, v in TERM_PARAMETER_SETS.items()})

    def __post_init__(self):
        check_controller(self.controller)

    def terms(self):
        """The spiking terms this controller adds: a subset of ``("i", "d")``."""
        return tuple(t for t in ("i", "d") if t in self.controller)

    def populations(self):
        """``[(name, parameter set, side)]`` of every population added."""
        return [pop for term in self.terms() for pop in TERM_POPULATIONS[term]]


def check_controller(name):
    """Raise a UsageError unless ``name`` is one of :data:`CONTROLLERS`."""
    if name not in CONTROLLERS:
        raise UsageError(f"--controller {name!r}: one of {', '.join(CONTROLLERS)}")


def side_drive(n, side, baseline, cap, reach):
    """``(C indices, multiplicities)`` of the C neurons driving ``side`` (+1 or -1):
    ``side * d + baseline`` CAM entries, at most ``cap``, for ``|d| <= reach``."""
    d = np.arange(2 * n - 1) - (n - 1)
    entries = np.minimum(side * d + baseline, cap)
    k = np.flatnonzero((entries >= 1) & (np.abs(d) <= reach))
    return k, entries[k]


def add_terms(netlist, n, config):
    """Append the I and D populations of ``config.controller`` to ``netlist`` (in
    place) and return it; a P controller adds nothing. The netlist keeps its name: a
    calibration of the relational network (the part it trims) still applies."""
    pops = config.populations()
    if not pops:
        return netlist
    size = config.size
    every = np.arange(size)
    for name, params, side in pops:
        netlist.populations.append(Population(name, size, "excitatory", params))
        k, mult = side_drive(n, side, *(config.i_drive if params == "integrator"
                                        else config.d_drive))
        pre, post = np.repeat(k, size), np.tile(every, len(k))
        weights = np.repeat(mult, size).astype(float)
        # fast_exc on both cores: its time constant is the core's (0.85 s on the
        # integrator's)
        netlist.projections.append(Projection("C", name, "fast_exc", pre, post, weights,
                                              f"C->{name}"))
        if params == "derivative":
            netlist.projections.append(Projection("C", name, "sub_inh", pre, post,
                                                  weights.copy(), f"C->{name} (slow)"))
        elif config.i_recurrent:
            self_pre, self_post = (a.ravel() for a in np.meshgrid(every, every, indexing="ij"))
            netlist.projections.append(Projection(
                name, name, "slow_exc", self_pre, self_post,
                np.full(len(self_pre), float(config.i_recurrent)), f"{name} recurrent"))
    for key, values in config.parameter_sets.items():
        if any(p[1] == key for p in pops):
            netlist.parameter_sets[key] = si_parameters(values)
    netlist.meta = {**(netlist.meta or {}), "controller": config.controller,
                    "terms": {"size": size, "i_drive": list(config.i_drive),
                              "d_drive": list(config.d_drive),
                              "i_recurrent": config.i_recurrent}}
    return netlist
