"""Mask weights: a core's base weights, shared by all its synapse types.

Where a CAM entry carries a bit mask (DYNAP-SE2: 4 bits), a connection's weight is the
sum of the base weights its mask selects, and the base weights belong to the core:
every synapse type on the core draws from the same four. The model weighs a connection
``multiplicity * Iw_<type>``. The cores of a parameter set hold that when

- the Iw of the synapse types they receive are whole multiples of one unit, the
  smallest of them, ``Iw_<type> = k_type * unit``;
- each ``multiplicity * k_type`` is a sum of the profile's ``base_weights``.

Their base weights are then ``base_weights * unit``, and a connection's mask the base
weights that sum to ``multiplicity * k_type``. The unit belongs to the parameter set
(the cores of one set share their biases), so it is taken over all they receive.
"""
import functools
import itertools
from typing import TYPE_CHECKING, Dict, Iterable, List, Optional, Tuple

if TYPE_CHECKING:  # the names of annotations only
    from relnet.netlist.netlist import Netlist

#: how close to a whole number ``Iw_<type> / unit`` must be
_WHOLE = 1e-9


def set_demands(netlist: "Netlist") -> Dict[str, Dict[str, set]]:
    """``{parameter set: {synapse type: {multiplicity, ...}}}`` of what the populations
    of each parameter set receive."""
    out: Dict[str, Dict[str, set]] = {}
    for proj in netlist.projections:
        params = netlist.population(proj.post).params
        live = proj.multiplicity[proj.multiplicity > 0]
        out.setdefault(params, {}).setdefault(proj.synapse, set()).update(live.tolist())
    return out


def unit_of(values: dict, types: Iterable[str]) -> Tuple[Optional[float], Dict[str, float]]:
    """``(unit, {type: k})`` of a core with parameter values ``values`` receiving
    ``types``: the smallest non-zero Iw, and each type's Iw over it (0 for a type whose
    Iw is 0). ``unit`` is ``None`` when every Iw is 0."""
    iw = {t: values[f"Iw_{t}"] for t in types}
    live = [v for v in iw.values() if v > 0]
    if not live:
        return None, {t: 0.0 for t in iw}
    unit = min(live)
    return unit, {t: v / unit for t, v in iw.items()}


@functools.lru_cache(maxsize=None)
def sums(base_weights: tuple) -> Dict[float, int]:
    """``{sum: mask}``: every sum of ``base_weights`` a mask makes (0 included), with the
    smallest mask (bit k selects base weight k) that makes it."""
    out: Dict[float, int] = {}
    for r in range(len(base_weights) + 1):
        for chosen in itertools.combinations(range(len(base_weights)), r):
            total = sum(base_weights[k] for k in chosen)
            out[total] = min(out.get(total, 1 << len(base_weights)),
                             sum(1 << k for k in chosen))
    return out


def problems(values: dict, demands: Dict[str, set], base_weights: tuple) -> List[str]:
    """Why a core with parameter values ``values`` cannot weigh the connections it
    receives, ``demands = {synapse type: {multiplicity, ...}}``: one sentence each. A
    multiplicity no mask makes on its own is the connection's problem, not the core's
    (the checker reports it per connection)."""
    unit, ks = unit_of(values, demands)
    found: List[str] = []
    if unit is None:
        return found
    made = sums(base_weights)
    for kind in sorted(demands):
        k = ks[kind]
        if abs(k - round(k)) > _WHOLE:
            found.append(f"Iw_{kind} = {values[f'Iw_{kind}']:g} A is not a whole multiple "
                         f"of the core's unit weight {unit:g} A (the smallest Iw of its "
                         f"synapse types {', '.join(sorted(demands))}, which share its "
                         f"base weights)")
            continue
        for m in sorted(demands[kind]):
            need = m * round(k)
            if need not in made and m in made:
                found.append(f"{kind} multiplicity {m:g} is {need:g} units of "
                             f"{unit:g} A: no mask of the base weights {base_weights} "
                             f"sums to it")
    return found


def mask_of(multiplicity: float, k: float, base_weights: tuple) -> int:
    """The mask that weighs a connection of ``multiplicity`` on a type of ``k`` units."""
    return sums(base_weights)[multiplicity * round(k)]


def weight_of(mask: int, k: float, base_weights: tuple) -> float:
    """The multiplicity a mask makes on a type of ``k`` units (0 where ``k`` is 0)."""
    total = sum(b for j, b in enumerate(base_weights) if mask >> j & 1)
    return total / round(k) if round(k) else 0.0
