"""Spike-based calibration of a chip: trim each hidden neuron's two input weights.

Under device mismatch the hidden layer H (and its twin H2) is where the relational
network fails: a hidden neuron should fire only when both its A and its B input are
active, but at 20 % mismatch about a third of them fire on one input alone and others
stay silent with both. (On dynapse1 chip 1, with mismatch left only in H and H2 the
8 x 8 grid's decode RMSE is 0.177 of the whole chip's 0.219; only in A and B, in the
H' twins, or in C and the direction neurons, it is 0.034, 0.031, 0.026.) On a DYNAP-SE1 a neuron's biases are shared by its
core, but the weight of each connection is a number of CAM entries, set per neuron. So
a chip can be calibrated from spikes, as on the hardware, without reading a single
circuit parameter:

1. Program a calibration netlist on the same neurons: only the A -> H and B -> H
   connections (all others emptied), with every multiplicity ``(m_a, m_b)`` in turn.
2. Drive A and B from their generators at ``rate_hz`` and count each hidden neuron's
   spikes with A alone, B alone, and both.
3. Give each hidden neuron the ``(m_a, m_b)`` within its CAM budget (the entries its
   other connections leave free) for which it stays silent on A alone and on B alone
   and fires with both at the rate closest to the population's median at the nominal
   weights. A neuron with no such choice is switched off (its input and output CAM
   entries are removed): the twin copy carries its value, which is the twin's purpose.
   A k-diagonal is never left without a neuron: if all of its neurons in every copy
   fail, the least bad one is kept.

4. Then, with both inputs on, give each inhibitory twin H' the weight from its H neuron
   (half to twice the nominal entries) at which it fires closest to the twins' median
   at the nominal weight.

With ``input_layer``, each A and B neuron's weight from its generator is trimmed first,
so that all answer the encoder's peak alike (off by default: it did not help).

The result is a :class:`Calibration`, which writes the chosen multiplicities into a
netlist (:meth:`Calibration.apply`); it belongs to one chip (profile + chip seed) and one
network structure.
"""
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from brian2 import second
from brian2 import seed as brian_seed
from tqdm import tqdm

from relnet.errors import UsageError
from relnet.quantities import require_positive


@dataclass
class CalibrationSettings:
    """How the calibration measures (recorded with its result)."""

    duration_s: float = 2.0      # counting window per configuration
    settle_s: float = 0.2        # run before counting, after the weights change
    rate_hz: float = 250.0       # generator rate driving A and B (the encoder's peak)
    #: at most this on one input alone counts as silent; 0: not one spike in the window
    #: (1 Hz let through neurons that fired on one input in the network)
    silent_hz: float = 0.0
    max_per_input: int = 4       # largest multiplicity tried per input
    seed: int = 0                # Poisson noise of the calibration runs (Brian2)
    #: also trim each A and B neuron's generator weight first (off: on 3 chips it did
    #: not lower the decode error, see README)
    input_layer: bool = False
    #: then trim each H' neuron's weight from its H neuron (half to twice the nominal 4)
    #: so that every twin answers its calibrated hidden neuron alike
    twins: bool = True

    def __post_init__(self):
        for name in ("duration_s", "rate_hz"):
            require_positive(getattr(self, name), f"calibration {name}")
        for name in ("settle_s", "silent_hz"):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0:
                raise UsageError(f"calibration {name} = {value!r}: must be >= 0")
        if not isinstance(self.max_per_input, int) or self.max_per_input < 1:
            raise UsageError(f"calibration max_per_input = {self.max_per_input!r}: "
                             f"a whole number >= 1")


@dataclass
class Calibration:
    """A chip's calibration: the chosen multiplicities, which hidden neurons are off, and
    the rates they were chosen from."""

    profile: str
    chip_seed: int
    netlist: str
    settings: dict
    target_hz: float
    #: hidden population -> {"m_a", "m_b": int arrays (n*n,), "off": bool array}
    hidden: dict
    #: population fed one-to-one (the twins Hp, H2p; A, B with ``input_layer``) ->
    #: {"m_in": int array}: the weight from its driver (its H neuron, its generator)
    inputs: dict = field(default_factory=dict)
    #: population -> {"nominal_hz", "calibrated_hz": rates with both inputs (n*n,)}
    rates: dict = field(default_factory=dict, repr=False)
    #: time step of the calibration runs (ms); a record, not a condition of use
    dt_ms: float = None

    def apply(self, netlist):
        """Return a copy of ``netlist`` with the calibrated multiplicities (A -> H,
        B -> H, H -> H', and generator -> A, B if trimmed) and the H -> C entries of
        switched-off neurons removed (multiplicity 0)."""
        from copy import deepcopy
        if netlist.name != self.netlist:
            raise UsageError(f"calibration of {self.netlist!r} applied to {netlist.name!r}")
        out = deepcopy(netlist)
        for x, proj in _driver_projections(out).items():
            if x in self.inputs:
                proj.multiplicity = self.inputs[x]["m_in"][proj.post_idx].astype(float)
        for pop, roles in _hidden_projections(out).items():
            chosen = self.hidden[pop]
            a, b, down = roles["a"], roles["b"], roles["out"]
            a.multiplicity = np.where(chosen["off"], 0, chosen["m_a"])[a.post_idx].astype(float)
            b.multiplicity = np.where(chosen["off"], 0, chosen["m_b"])[b.post_idx].astype(float)
            for proj in down:
                proj.multiplicity = np.where(chosen["off"][proj.pre_idx], 0.0,
                                             proj.multiplicity)
        out.meta = {**out.meta, "calibration": {"profile": self.profile,
                                                "chip_seed": self.chip_seed}}
        return out

    def require_chip(self, profile, chip_seed, netlist, where="calibration"):
        """Raise :class:`UsageError` unless this calibration belongs to the chip
        ``(profile, chip_seed)`` and to ``netlist``'s structure; ``where`` names it."""
        for key, mine, theirs in (("profile", self.profile, profile),
                                  ("chip_seed", self.chip_seed, chip_seed),
                                  ("netlist", self.netlist, netlist)):
            if mine != theirs:
                raise UsageError(
                    f"{where}: {key} is {mine!r}, this run's is {theirs!r}; a calibration "
                    f"belongs to one chip and one network (make this one's with relnet "
                    f"calibrate --save FILE and the run's --profile, --chip-seed, --n, "
                    f"--without)")

    def summary(self):
        """``{population: {...}}``: neurons off, multiplicities used, rate spread."""
        out = {}
        for pop, chosen in self.hidden.items():
            on = ~chosen["off"]
            pairs = {}
            for ma, mb in zip(chosen["m_a"][on].tolist(), chosen["m_b"][on].tolist()):
                pairs[f"{ma}+{mb}"] = pairs.get(f"{ma}+{mb}", 0) + 1
            out[pop] = {"neurons": int(len(on)), "off": int((~on).sum()),
                        "multiplicities": dict(sorted(pairs.items())),
                        **self._spread(pop, on)}
        for pop, chosen in self.inputs.items():
            used = np.unique(chosen["m_in"], return_counts=True)
            # a twin whose hidden neuron is off is silent either way: not in the spread
            driven = self.rates[pop]["nominal_hz"] > 0 if pop in self.rates else None
            out[pop] = {"neurons": int(len(chosen["m_in"])), "off": 0,
                        "multiplicities": {str(m): int(c) for m, c in zip(*used)},
                        **self._spread(pop, driven)}
        return out

    def _spread(self, pop, on):
        rates = self.rates.get(pop)
        if not rates:
            return {"nominal_hz_mean": None, "nominal_hz_std": None, "calibrated_hz_std": None}
        return {"nominal_hz_mean": _f(np.mean(rates["nominal_hz"])),
                "nominal_hz_std": _f(np.std(rates["nominal_hz"])),
                "calibrated_hz_std": _f(np.std(rates["calibrated_hz"][on]))}

    def to_json(self):
        return {"profile": self.profile, "chip_seed": self.chip_seed,
                "netlist": self.netlist, "settings": self.settings,
                "target_hz": self.target_hz, "dt_ms": self.dt_ms,
                "populations": self.summary()}

    def save(self, path):
        """Write ``path`` (npz: every array) and ``path`` with ``.json`` (the summary),
        each atomically."""
        from relnet.netlist import write_json_atomic
        from relnet.openloop import save_npz_atomic
        path = self.file(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {f"{pop}.{key}": value for pop, chosen in {**self.inputs,
                                                             **self.hidden}.items()
                  for key, value in chosen.items()}
        arrays.update({f"{pop}.{key}": value for pop, rates in self.rates.items()
                       for key, value in rates.items()})
        meta = json.dumps({k: v for k, v in self.to_json().items() if k != "populations"})
        save_npz_atomic(path.with_suffix(".npz"), meta=np.asarray(meta), **arrays)
        write_json_atomic(path.with_suffix(".json"), self.to_json())

    @staticmethod
    def file(path):
        """The npz file of the calibration ``path`` (given with or without ``.npz``)."""
        path = Path(path)
        return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")

    @classmethod
    def load(cls, path):
        """Read a calibration written by :meth:`save`."""
        path = cls.file(path)
        try:
            with np.load(path) as data:
                arrays = {key: data[key] for key in data.files}
            meta = json.loads(str(arrays.pop("meta")))
            fields = {k: meta[k] for k in ("profile", "chip_seed", "netlist", "settings",
                                           "target_hz")}
        except FileNotFoundError:
            raise UsageError(f"{path}: no such calibration (make one with relnet calibrate "
                             f"--save {path.with_suffix('')})") from None
        except (OSError, ValueError, KeyError) as err:
            raise UsageError(f"{path}: not a calibration file ({err})") from None
        hidden, inputs, rates = {}, {}, {}
        for key, value in arrays.items():
            pop, _, name = key.partition(".")
            target = (hidden if name in ("m_a", "m_b", "off") else
                      inputs if name == "m_in" else rates)
            target.setdefault(pop, {})[name] = value
        return cls(rates=rates, hidden=hidden, inputs=inputs, dt_ms=meta.get("dt_ms"),
                   **fields)


def _half_to_twice(proj):
    """The multiplicities tried for a one-to-one projection: half to twice its nominal."""
    nominal = int(np.max(proj.multiplicity))
    return range(max(1, nominal // 2), 2 * nominal + 1)


def _f(x):
    return float(np.round(float(x), 3))


def _input_projections(netlist):
    """``{"A": A_in->A, "B": B_in->B}``: each input population's generator weights."""
    return {p.post: p for p in netlist.projections
            if p.pre == f"{p.post}_in" and p.post in ("A", "B")}


def _twin_projections(netlist):
    """``{"Hp": H->Hp, ...}``: each inhibitory twin's weight from its hidden neuron."""
    return {p.post: p for p in netlist.projections if p.post == f"{p.pre}p"}


def _driver_projections(netlist):
    """The one-to-one projections whose weights a calibration may trim, by target."""
    return {**_input_projections(netlist), **_twin_projections(netlist)}


def _hidden_projections(netlist):
    """``{hidden population: {"a": A->h, "b": B->h, "out": [h->C, ...]}}``: the
    populations fed by both A and B."""
    found = {}
    for proj in netlist.projections:
        if proj.pre in ("A", "B"):
            found.setdefault(proj.post, {})[proj.pre.lower()] = proj
    roles = {pop: r for pop, r in found.items() if "a" in r and "b" in r}
    for pop, r in roles.items():
        r["out"] = [p for p in netlist.projections if p.pre == pop and p.post == "C"]
    return roles


def cam_budget(netlist, profile, population, excluded):
    """CAM entries left to each neuron of ``population`` by every projection into it
    except ``excluded`` (the ones being calibrated): ``cam_per_neuron`` minus the rest."""
    size = next(p.size for p in netlist.populations if p.name == population)
    used = np.zeros(size)
    for proj in netlist.projections:
        if proj.post == population and not any(proj is e for e in excluded):
            np.add.at(used, proj.post_idx, proj.multiplicity)
    return profile.topology.cam_per_neuron - used


def calibrate(netlist, profile, chip_seed, settings=None, dt_ms=None, progress=True):
    """Calibrate the hidden layer of ``netlist`` on the chip ``(profile, chip_seed)``.

    Parameters
    ----------
    netlist : Netlist
        The relational network, placed (its neurons are the ones calibrated).
    profile : Profile
    chip_seed : int or None
        Device mismatch of the chip (``None``: no mismatch).
    settings : CalibrationSettings, optional
    dt_ms : float, optional
        Time step (default: the builder's).
    progress : bool
        Show a progress bar over the configurations.

    Returns
    -------
    Calibration
    """
    from relnet.builder import DEFAULT_DT_MS, build
    cfg = settings or CalibrationSettings()
    roles = _hidden_projections(netlist)
    if not roles:
        raise UsageError(f"netlist {netlist.name!r} has no population fed by both A and B")
    built = build(netlist, profile, seed=chip_seed, dt_ms=dt_ms or DEFAULT_DT_MS)
    index = {id(p): k for k, p in enumerate(netlist.projections)}
    # the calibration netlist: every connection between chip neurons emptied
    for syn, _ in built.projection_synapses.values():
        if syn.source is built.neurons:
            syn.multiplicity_ = np.zeros(len(syn))
    brian_seed(cfg.seed)
    top = cfg.max_per_input
    inputs = _input_projections(netlist) if cfg.input_layer else {}
    tried_in = {x: _half_to_twice(p) for x, p in inputs.items()}
    twins = _twin_projections(netlist) if cfg.twins else {}
    tried_twin = _half_to_twice(next(iter(twins.values()))) if twins else range(0)
    bar = tqdm(total=sum(len(t) for t in tried_in.values()) + 2 * top + top * top
               + len(tried_twin), desc="calibration", unit="config",
               disable=not progress, leave=False)

    def set_weights(weights):
        """Give each projection of ``weights`` ([(projection, m)]) multiplicity m."""
        for proj, m in weights:
            syn, sl = built.projection_synapses[index[id(proj)]]
            values = np.asarray(syn.multiplicity_)
            values[sl] = m
            syn.multiplicity_ = values

    def count(weights, drive):
        """Spike rate of every chip neuron with ``weights`` ([(projection, m)]) set and
        the generators of ``drive`` ("A", "B" or "AB") at ``rate_hz``."""
        set_weights(weights)
        drive_hz = np.zeros(len(built.inputs))
        for x in drive:
            drive_hz[built.input_slices[f"{x}_in"]] = cfg.rate_hz
        built.inputs.rates_ = drive_hz
        built.network.run(cfg.settle_s * second)
        first = built.spikes.num_spikes
        built.network.run(cfg.duration_s * second)
        bar.update()
        spiked = np.bincount(np.asarray(built.spikes.i_[first:]), minlength=netlist.neurons)
        return spiked / cfg.duration_s

    # 1. the input layer: each A and B neuron's weight from its generator, so that
    #    every one answers the encoder's peak rate alike (the bumps then sit where the
    #    encoder puts them)
    layer = {}
    for x, proj in inputs.items():
        nominal_m, tried = int(np.max(proj.multiplicity)), tried_in[x]
        rates = np.array([count([(proj, m)], x)[built.neuron_slices[x]] for m in tried])
        want = float(np.median(rates[list(tried).index(nominal_m)]))
        budget = cam_budget(netlist, profile, x, [proj])[proj.post_idx]
        miss = np.abs(rates - want) + np.where(np.array(tried)[:, None] <= budget, 0, np.inf)
        chosen = np.array(tried)[np.argmin(miss, axis=0)]
        layer[x] = {"m_in": chosen, "nominal_hz": rates[list(tried).index(nominal_m)],
                    "calibrated_hz": rates[np.argmin(miss, axis=0), np.arange(len(chosen))]}
        set_weights([(proj, chosen)])         # kept from here on

    # 2. the hidden layer, driven through the calibrated A and B
    nominal = {pop: (int(np.max(r["a"].multiplicity)), int(np.max(r["b"].multiplicity)))
               for pop, r in roles.items()}
    alone = range(1, top + 1)
    configs = ([("A", m, 0) for m in alone] + [("B", 0, m) for m in alone] +
               [("AB", ma, mb) for ma in range(1, top + 1) for mb in range(1, top + 1)])
    counts = {}
    for drive, ma, mb in configs:
        weights = [(r[role], m) for r in roles.values() for role, m in (("a", ma), ("b", mb))]
        counts[(drive, ma, mb)] = count(weights, drive)
    bar.close()

    hz = {pop: {key: value[built.neuron_slices[pop]] for key, value in counts.items()}
          for pop in roles}
    target = float(np.median(np.concatenate(
        [hz[pop][("AB",) + nominal[pop]] for pop in roles])))
    hidden, measured = {}, {}
    score_of = {}
    for pop, r in roles.items():
        budget = cam_budget(netlist, profile, pop, [r["a"], r["b"]])
        size = len(budget)
        cost, soft = np.full(size, np.inf), np.full(size, np.inf)
        m_a, m_b = np.full(size, nominal[pop][0]), np.full(size, nominal[pop][1])
        soft_a, soft_b = m_a.copy(), m_b.copy()
        got = np.full(size, np.nan)
        soft_got = got.copy()
        for (drive, ma, mb), values in hz[pop].items():
            if drive != "AB":
                continue
            fits = ma + mb <= budget
            a_alone, b_alone = hz[pop][("A", ma, 0)], hz[pop][("B", 0, mb)]
            # a small preference for the nominal weights breaks ties
            c = np.abs(values - target) + 1e-3 * (abs(ma - nominal[pop][0])
                                                  + abs(mb - nominal[pop][1]))
            ok = fits & (a_alone <= cfg.silent_hz) & (b_alone <= cfg.silent_hz) & \
                (values > cfg.silent_hz)
            better = ok & (c < cost)
            m_a[better], m_b[better], cost[better], got[better] = ma, mb, c[better], values[better]
            # the least bad choice, for a diagonal that would otherwise go dark
            s = np.where(fits & (values > cfg.silent_hz), c + 10 * (a_alone + b_alone), np.inf)
            better = s < soft
            soft_a[better], soft_b[better], soft[better] = ma, mb, s[better]
            soft_got[better] = values[better]
        hidden[pop] = {"m_a": m_a, "m_b": m_b, "off": ~np.isfinite(cost)}
        measured[pop] = {"nominal_hz": hz[pop][("AB",) + nominal[pop]], "calibrated_hz": got}
        score_of[pop] = (soft, soft_a, soft_b, soft_got)

    _keep_every_diagonal(netlist, roles, hidden, measured, score_of)

    # 3. the twins: each H' neuron's weight from its (now calibrated) H neuron
    if twins:
        weights = []
        for pop, r in roles.items():
            on = ~hidden[pop]["off"]
            weights += [(r["a"], np.where(on, hidden[pop]["m_a"], 0)[r["a"].post_idx]),
                        (r["b"], np.where(on, hidden[pop]["m_b"], 0)[r["b"].post_idx])]
        tried = list(tried_twin)
        rates = {x: [] for x in twins}
        for m in tried:
            counted = count(weights + [(proj, m) for proj in twins.values()], "AB")
            for x in twins:
                rates[x].append(counted[built.neuron_slices[x]])
        for x, proj in twins.items():
            r = np.array(rates[x])
            nominal_m = int(np.max(proj.multiplicity))
            live = ~hidden[proj.pre]["off"][proj.pre_idx]
            at_nominal = r[list(tried).index(nominal_m)]
            want = float(np.median(at_nominal[live]))
            pick = np.where(live, np.argmin(np.abs(r - want), axis=0),
                            list(tried).index(nominal_m))
            layer[x] = {"m_in": np.array(tried)[pick], "nominal_hz": at_nominal,
                        "calibrated_hz": r[pick, np.arange(r.shape[1])]}
    for x, chosen in layer.items():
        measured[x] = {"nominal_hz": chosen["nominal_hz"],
                       "calibrated_hz": chosen["calibrated_hz"]}
    return Calibration(profile=profile.name, chip_seed=chip_seed, netlist=netlist.name,
                       settings=asdict(cfg), target_hz=target, hidden=hidden, rates=measured,
                       inputs={x: {"m_in": c["m_in"]} for x, c in layer.items()},
                       dt_ms=float(dt_ms or DEFAULT_DT_MS))


def _keep_every_diagonal(netlist, roles, hidden, measured, score_of):
    """Switch back on the least bad neuron of any C neuron's input that lost all of them."""
    feeders = {}                                  # C index -> [(pop, hidden index)]
    for pop, r in roles.items():
        for proj in r["out"]:
            for pre, post in zip(proj.pre_idx.tolist(), proj.post_idx.tolist()):
                feeders.setdefault(post, []).append((pop, pre))
    for members in feeders.values():
        if any(not hidden[pop]["off"][k] for pop, k in members):
            continue
        pop, k = min(members, key=lambda m: score_of[m[0]][0][m[1]])
        soft, soft_a, soft_b, soft_got = score_of[pop]
        if np.isfinite(soft[k]):
            hidden[pop]["off"][k] = False
            hidden[pop]["m_a"][k], hidden[pop]["m_b"][k] = soft_a[k], soft_b[k]
            measured[pop]["calibrated_hz"][k] = soft_got[k]


#: This process's calibrations: (profile, chip seed, netlist, dt) -> Calibration. A chip
#: is calibrated once, as on the hardware, and every trial on it reuses that.
_DONE = {}


def calibrated(netlist, profile, chip_seed, dt_ms=None, progress=False, path=None,
               measure=True):
    """Return ``netlist`` calibrated for the chip ``(profile, chip_seed)``.

    Parameters
    ----------
    netlist, profile, chip_seed, dt_ms, progress
        As for :func:`calibrate`.
    path : str or Path, optional
        A calibration file (:meth:`Calibration.save`). If it exists it is used, after
        checking that it belongs to this chip and network; if not, the calibration is
        measured and written there (with ``measure``) or refused (without).
    measure : bool
        Measure the calibration where no file holds it: the first time in this process
        (reused after), and written to ``path`` if given. Off, ``path`` must exist.

    Raises
    ------
    UsageError
        ``path`` is missing (and ``measure`` is off), unreadable, or another chip's.
    PlacementError
        The calibrated netlist does not fit the chip (it cannot, by construction: each
        neuron's weights are chosen within its CAM budget; this guards that).
    """
    from relnet.checker import check
    from relnet.errors import PlacementError
    key = (profile.name, chip_seed, netlist.name, dt_ms)
    if path is not None and (Calibration.file(path).exists() or not measure):
        chosen = Calibration.load(path)
        chosen.require_chip(profile.name, chip_seed, netlist.name,
                            where=str(Calibration.file(path)))
    else:
        if key not in _DONE:
            _DONE[key] = calibrate(netlist, profile, chip_seed, dt_ms=dt_ms,
                                   progress=progress)
        chosen = _DONE[key]
        if path is not None:
            chosen.save(path)
    out = chosen.apply(netlist)
    if netlist.placement:
        report = check(out, out.placement, profile)
        if not report.ok:
            err = PlacementError(f"the calibrated {netlist.name} does not fit {profile.name}: "
                                 f"{report.violations[0].detail}")
            err.violations = report.violations
            raise err
    return out
