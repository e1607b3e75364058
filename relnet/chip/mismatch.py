"""Device mismatch: every neuron's circuits differ from their nominal bias.

Each per-neuron parameter (a current or a capacitance, see
:data:`relnet.chip.equations.PARAMETERS`) is multiplied by its own factor, drawn from a normal
distribution of mean 1 and sigma/mu given by the profile for that parameter's family,
truncated at ``truncate_at_sigma`` standard deviations so that no factor reaches zero.
The physical constants ``Ut``, ``kappa`` and ``I0`` are never touched.
Draws come from a numpy Generator seeded by the caller: same seed, same chip.
"""
import numpy as np
from scipy.stats import truncnorm

from relnet.chip.equations import PARAMETERS


def draw_factors(profile, n, seed):
    """Draw the mismatch factors of ``n`` neurons.

    Parameters
    ----------
    profile : Profile
        Gives sigma/mu per family (``currents``, ``capacitances``) and the truncation.
    n : int
        Number of neurons.
    seed : int or None
        Seed of the chip. ``None`` means no mismatch (all factors 1).

    Returns
    -------
    dict
        Parameter name -> array of shape ``(n,)`` of multiplicative factors.
    """
    factors = {}
    rng = np.random.default_rng(seed) if seed is not None else None
    cut = profile.mismatch["truncate_at_sigma"]
    # Fixed order of draws (family, then parameter) keeps a seed's chip stable when
    # callers only read some parameters.
    for family in ("currents", "capacitances"):
        sigma = profile.mismatch[family]
        for name in PARAMETERS[family]:
            if rng is None or sigma == 0:
                factors[name] = np.ones(n)
            else:
                factors[name] = truncnorm.rvs(-cut, cut, loc=1.0, scale=sigma, size=n,
                                              random_state=rng)
    return factors


def apply(values, factors):
    """Return ``values`` (name -> array) multiplied by ``factors`` (name -> array)."""
    return {name: np.asarray(value) * factors[name] for name, value in values.items()}
