"""Brian2 groups of DYNAP-SE neurons, built from the equations and a profile."""

from __future__ import annotations

from typing import Any, TYPE_CHECKING
from collections.abc import Mapping, Sequence

import numpy as np
from brian2 import NeuronGroup, Synapses, amp, farad, get_device, get_unit, volt
from brian2.codegen.runtime.numpy_rt import NumpyCodeObject
from brian2.devices.device import RuntimeDevice

from relnet.chip import equations, mismatch
from relnet.chip.codegen import code_object_class
from relnet.chip.model import load_model
from relnet.chip.quantities import format_current, parse_quantity
from relnet.errors import UsageError

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile

_UNIT = {"amp": amp, "farad": farad}


def namespace(profile: Profile) -> dict[str, Any]:
    """Return the Brian2 namespace of shared physical constants of ``profile``."""
    c = profile.constants
    return {"Ut": c["Ut"] * volt, "kappa": c["kappa"], "I0": c["I0"] * amp}


def parse_overrides(items: Sequence[str], profile: Profile,
                    what: str = "--set") -> dict[str, float]:
    """Parse ``["Itau_mem=10pA", ...]`` into ``{name: SI value}``, checked against the model.

    Raises
    ------
    UsageError
        Unknown parameter name, missing ``=``, wrong unit, or a non-physical current.
    """
    known = {n: "amp" for n in equations.PARAMETERS["currents"]}
    known.update({n: "farad" for n in equations.PARAMETERS["capacitances"]})
    values = {}
    for item in items or ():
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep:
            raise UsageError(f"{what} {item!r}: expected NAME=VALUE, e.g. Itau_mem=10pA")
        if name not in known:
            raise UsageError(f"{what} {item!r}: unknown parameter {name!r}; known: "
                             f"{', '.join(sorted(known))}")
        value = parse_quantity(text, known[name], f"{what} {name}")
        why = profile.bias_problem(name, value) if known[name] == "amp" else None
        if why:
            raise UsageError(f"{what} {name}={text}: {why}")
        if known[name] == "farad" and value <= 0:
            raise UsageError(f"{what} {name}={text}: a capacitance must be positive")
        values[name] = value
    return values


def nominal_parameters(profile: Profile, n: int,
                       overrides: Mapping[str, float] | None = None) -> dict[str, np.ndarray]:
    """Return ``{name: array (n,)}`` of the profile's per-core parameters with overrides."""
    values = dict(profile.neuron)
    values.update(overrides or {})
    return {name: np.full(n, float(values[name])) for name in equations.all_parameters()}


def neuron_parameters(n: int, profile: Profile, parameters: Mapping[str, Any] | None = None,
                      seed: int | None = None,
                      blocks: Sequence[int] | None = None) -> dict[str, np.ndarray]:
    """Return ``{name: array (n,)}`` of every per-neuron parameter (SI units): the
    profile's values, replaced by ``parameters`` where given, then the chip's mismatch
    (drawn in ``blocks``, :func:`relnet.chip.mismatch.draw_factors`).

    This is what :func:`make_neuron_group` sets; the compiled loop also passes it to an
    already compiled program to change the chip without recompiling.
    """
    values = nominal_parameters(profile, n)
    for key, value in (parameters or {}).items():
        if key not in values:
            raise UsageError(f"unknown neuron parameter {key!r}")
        values[key] = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
        _require_makeable(key, values[key], profile)
    return mismatch.apply(values, mismatch.draw_factors(profile, n, seed, blocks))


def _require_makeable(key: str, values: np.ndarray, profile: "Profile") -> None:
    """A UsageError unless the chip can set parameter ``key`` to each of ``values``: a
    bias above the leakage floor and within the generator (weights and ``Ireset`` may sit
    below the floor), a positive capacitance; as the profiles, ``--set`` and the checker
    require."""
    if key in equations.PARAMETERS["capacitances"]:
        if not np.all(values > 0):
            raise UsageError(f"neuron parameter {key} = {values.min():g} F: a capacitance "
                             f"must be positive")
        return
    if key not in equations.PARAMETERS["currents"]:
        return
    for value in np.unique(values):
        why = profile.bias_problem(key, float(value))
        if why:
            raise UsageError(f"neuron parameter {key} = {format_current(float(value))}: "
                             f"{why}")


def make_neuron_group(n: int, profile: "Profile", parameters: "Mapping[str, Any] | None" = None,
                      seed: "int | None" = None, name: str = "neurons", model: object = None,
                      dt: object = None, clock: object = None,
                      blocks: "list | None" = None) -> "NeuronGroup":
    """Build a NeuronGroup of ``n`` DYNAP-SE neurons.

    Parameters
    ----------
    n : int
        Number of neurons.
    profile : Profile
        Supplies the constants, default biases and mismatch sigma/mu.
    parameters : dict, optional
        ``{name: scalar or array (n,)}`` in SI units, replacing the profile's defaults
        (e.g. each core's parameter set). Missing names take the profile's value.
    seed : int, optional
        Chip seed for device mismatch; ``None`` gives a group without mismatch.
    name : str
        Brian2 name of the group.
    model : NeuronModel, str, path or module, optional
        The neuron's equations (default: :mod:`relnet.chip.equations`); anything
        :func:`relnet.chip.model.load_model` takes, e.g. a user's file.
    dt : brian2 Quantity, optional
        Time step of the group's clock.
    clock : brian2.Clock, optional
        A clock shared with other objects, instead of ``dt``.

    Returns
    -------
    brian2.NeuronGroup
    """
    model = load_model(model)
    values = neuron_parameters(n, profile, parameters, seed, blocks)
    group = NeuronGroup(n, model.full_equations(), threshold=model.threshold,
                        reset=model.reset, refractory="t_refr", method=model.method,
                        namespace=namespace(profile), name=name, dt=dt, clock=clock,
                        codeobj_class=code_object_class())
    for key, value in values.items():
        unit = amp if key in equations.PARAMETERS["currents"] else farad
        setattr(group, key, value * unit)
    for key, value in derived_values(values, profile, model).items():
        setattr(group, key + "_", value)      # SI values, the units are the model's
    i0 = profile.constants["I0"] * amp
    for var in equations.state_variables():
        setattr(group, var, i0)
    return group


def derived_values(values: Mapping[str, Any], profile: Profile,
                   model: NeuronModel | None = None) -> dict[str, np.ndarray]:
    """Return ``{name: array}`` (SI) of the model's derived constants
    (:data:`relnet.chip.equations.DERIVED` unless ``model`` says otherwise) computed from
    the per-neuron parameters ``values`` (SI arrays, as from :func:`neuron_parameters`).

    Computed with numpy rather than as Brian2 string assignments, which would each be
    a code object to compile (about 3 s apiece on a cold cache) and, in a compiled
    program, a step of its own.
    """
    c = profile.constants
    names = {**{k: np.asarray(v, dtype=float) for k, v in values.items()},
             "Ut": c["Ut"], "kappa": c["kappa"], "I0": c["I0"],
             "exp": np.exp, "log": np.log, "sqrt": np.sqrt}
    return {name: np.asarray(eval(compile(expression, f"DERIVED[{name!r}]", "eval"),
                                  {"__builtins__": {}}, names), dtype=float)
            for name, expression in load_model(model).derived.items()}


def parameter_arguments(group: NeuronGroup, values: Mapping[str, Any], profile: Profile,
                        model: NeuronModel | None = None) -> dict[Any, Any]:
    """A compiled program's run arguments that give ``group`` the per-neuron parameters
    ``values`` (SI arrays, as from :func:`neuron_parameters`) and the constants derived
    from them (:func:`derived_values`), each with its unit: a chip's mismatch given to a
    program built without it."""
    args = {getattr(group, key): value * (amp if key in equations.PARAMETERS["currents"]
                                          else farad)
            for key, value in values.items()}
    for key, value in derived_values(values, profile, model).items():
        view = getattr(group, key)
        args[view] = value * get_unit(view.dim)
    return args


def make_synapses(source: Any, target: NeuronGroup, synapse_type: str | Sequence[str], pre: Any,
                  post: Any, multiplicity: Any, name: str | None = None, delay: Any = None,
                  dt: Any = None, clock: Any = None) -> Synapses:
    """Connect ``source[pre[k]] -> target[post[k]]`` with the given synapse type(s).

    The synaptic current lives in the target neuron; a synapse only adds to it. One
    Synapses object can carry every type from one source (``synapse_type`` given per
    pair), which keeps the network cheap: each object costs time at every step.

    Parameters
    ----------
    source, target : brian2 groups
    synapse_type : str or sequence of str
        One of :data:`relnet.chip.equations.SYNAPSE_TYPES`, for all pairs or for each.
    pre, post : array of int
        Indices of the connected pairs.
    multiplicity : array of int
        CAM entries per pair: the weight is ``multiplicity * Iw_<type>`` of the target.
    dt : Quantity, optional
        Time step (default: Brian2's default clock); give the groups' own, or Brian2
        warns that the pathway runs on another clock than the Synapses object.
    clock : brian2.Clock, optional
        A clock to share with the groups instead of ``dt`` (fewer clocks, less
        scheduling at every step).
    """
    pre, post = np.asarray(pre, dtype=int), np.asarray(post, dtype=int)
    types = np.broadcast_to(np.asarray(synapse_type, dtype=object), pre.shape)
    kinds = set(types) if types.size else {str(synapse_type) if isinstance(synapse_type, str)
                                           else equations.SYNAPSE_TYPES[0]}
    unknown = sorted(kinds - set(equations.SYNAPSE_TYPES))
    if unknown:
        raise UsageError(f"unknown synapse type {unknown[0]!r}; known: "
                         f"{', '.join(equations.SYNAPSE_TYPES)}")
    present = [t for t in equations.SYNAPSE_TYPES if t in kinds]
    if len(present) == 1:
        on_pre = equations.ON_PRE.format(type=present[0])
    else:
        on_pre = "\n".join(equations.ON_PRE_OF_TYPE.format(
            type=t, index=equations.SYNAPSE_TYPES.index(t)) for t in present)
    syn = Synapses(source, target, model=equations.SYNAPSE_EQUATIONS, on_pre=on_pre,
                   name=name, delay=delay, dt=dt, clock=clock,
                   codeobj_class=code_object_class())
    _connect_once(syn, pre, post)
    syn.multiplicity = np.asarray(multiplicity, dtype=float)
    syn.syn_type = np.asarray([equations.SYNAPSE_TYPES.index(t) for t in types], dtype=int)
    return syn


def _connect_once(syn: Synapses, pre: Any, post: Any) -> None:
    """``syn.connect(i=pre, j=post)``; in runtime mode with numpy code, since it runs
    once: compiling it in Cython took 6 s per Synapses object on a cold cache (a third
    of the cold start), longer than numpy takes to make the few thousand synapses."""
    if not isinstance(get_device(), RuntimeDevice):
        syn.connect(i=pre, j=post)
        return
    previous, syn.codeobj_class = syn.codeobj_class, NumpyCodeObject
    try:
        syn.connect(i=pre, j=post)
    finally:
        syn.codeobj_class = previous
