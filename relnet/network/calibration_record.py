"""A chip's calibration as data: the CAM counts chosen for it, applied to a netlist,
checked against the chip it is used on, and kept in a file.

:mod:`relnet.network.calibration` measures one; this module holds the result.
"""

from __future__ import annotations

import json
import zipfile
from copy import deepcopy
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, TYPE_CHECKING
from collections.abc import Mapping

import numpy as np

from relnet.chip.quantities import require_positive
from relnet.errors import UsageError
from relnet.network.encoding import RATE_MAX_HZ
from relnet.network.rest_trim import NO_TRIM, RestTrim
from relnet.params import check_declared, param
from relnet.storage import save_npz_atomic, user_cache, write_json_atomic

if TYPE_CHECKING:  # the names of annotations only
    from relnet.netlist.netlist import Netlist, Projection


@dataclass
class CalibrationSettings:
    """How the calibration measures (recorded with its result)."""

    duration_s: float = param(2.0, "--duration", "counting window per weight setting",
                              unit="s", low=0.0, low_open=True, metavar="S")
    settle_s: float = 0.2        # run before counting, after the weights change
    rate_hz: float = RATE_MAX_HZ  # generator rate driving A and B (the encoder's peak)
    #: at most this on one input alone counts as silent; 0: not one spike in the window
    #: (1 Hz let through neurons that fired on one input in the network)
    silent_hz: float = 0.0
    max_per_input: int = 4       # largest multiplicity tried per input
    seed: int = 0                # Poisson noise of the calibration runs (Brian2)
    #: also trim each A and B neuron's generator weight first (off: on 3 chips it did
    #: not lower the decode error, docs/network.md)
    input_layer: bool = param(False, "--input-layer", "also trim each A and B neuron's "
                              "weight from its generator", kind=bool)
    #: then trim each H' neuron's weight from its H neuron (half to twice the nominal 4)
    #: so that every twin answers its calibrated hidden neuron alike
    twins: bool = True
    #: then measure where the loop rests for each target and trim the target's encoding
    #: and the command's gain to put it there (:mod:`relnet.network.calibration_rest`)
    rest: bool = param(True, "--no-rest", "do not measure where the loop rests nor trim "
                       "the target's encoding and the command's gain to put it on target",
                       kind=bool, negate=True)
    rest_points: int = 13        # targets over [0.1, 0.9] the rests are measured at
    rest_settle_s: float = 1.0   # the copies' loops settle this long before the window
    #: 10 s: a rest's noise is then about 0.003, at 2 s 0.008 (docs/notes/compiled-calibration.md)
    rest_s: float = param(10.0, "--rest-window", "how long each rest is averaged",
                          unit="s", low=0.0, low_open=True, metavar="S")

    #: how, not what (a kept calibration serves whichever engine measured it)
    engine: str = param("auto", "--engine", "standalone (the bench compiled, built once per "
                        "network structure), runtime (several times slower) or auto "
                        "(standalone where a C++ compiler works)", kind=str,
                        choices=("auto", "standalone", "runtime"), metavar="ENGINE")

    def __post_init__(self) -> None:
        check_declared(self)
        require_positive(self.rate_hz, "calibration rate_hz")
        if not isinstance(self.rest_points, int) or self.rest_points < 2:
            raise UsageError(f"calibration rest_points = {self.rest_points!r}: a whole "
                             f"number >= 2")
        for name in ("settle_s", "silent_hz", "rest_settle_s"):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0:
                raise UsageError(f"calibration {name} = {value!r}: must be >= 0")
        if not isinstance(self.max_per_input, int) or self.max_per_input < 1:
            raise UsageError(f"calibration max_per_input = {self.max_per_input!r}: "
                             f"a whole number >= 1")

#: How the report names the engine that measured a calibration (:attr:`Calibration.engine`).
ENGINE_WORDS = {"standalone": "compiled bench", "runtime": "runtime engine"}

#: The calibration file's format: 2 adds the rest trim; a kept file of format 1 is
#: measured again, a file given by name is used without a trim.
FORMAT = 2
#: The npz prefix of the rest trim's arrays (and its numbers' key in the file's meta).
REST = "rest"
REST_ARRAYS = ("targets", "encoded", "before", "after")
REST_NUMBERS = ("gain", "slope_before", "slope_after")
#: The rests' noise (each rest's standard error over its window), in files that have it.
REST_NOISE = ("noise_before", "noise_after")

#: Environment variable naming the folder of kept calibrations (default: the user cache).
CALIBRATION_ENV = "RELNET_CALIBRATION_DIR"


def calibration_dir() -> Path:
    """Folder of the kept calibrations: ``$RELNET_CALIBRATION_DIR``, or
    ``$XDG_CACHE_HOME/relnet/calibrations`` (``~/.cache/relnet/calibrations``)."""
    return user_cache("calibrations", CALIBRATION_ENV)


@dataclass
class Calibration:
    """A chip's calibration: the chosen multiplicities, which hidden neurons are off, and
    the rates they were chosen from."""

    profile: str
    #: the seed of the chip's mismatch (None: a chip without), not its number (--chip)
    mismatch_seed: Optional[int]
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
    dt_ms: Optional[float] = None
    #: the content digest of the profile it was measured on (``Profile.digest``); a file
    #: without one (older) is checked by the profile's name only
    profile_digest: Optional[str] = None
    #: the content digest of the neuron model it was measured with (``NeuronModel.digest``)
    model_digest: Optional[str] = None
    #: where the loop rests and the trim that puts it on target: ``targets``,
    #: ``encoded``, ``before``, ``after`` (arrays), ``gain``, ``slope_before``,
    #: ``slope_after`` (empty: none measured, as in a file of format 1)
    rest: dict = field(default_factory=dict, repr=False)
    #: what the file holds: 1, the CAM counts; 2, also the rest trim
    format: int = FORMAT
    #: the engine that measured it: "standalone" (compiled) or "runtime"; a record
    engine: Optional[str] = None

    def rest_trim(self) -> RestTrim:
        """The host's share of this calibration (:data:`NO_TRIM` if it measured none)."""
        if not self.rest:
            return NO_TRIM
        return RestTrim(tuple(np.asarray(self.rest["targets"], float).tolist()),
                        tuple(np.asarray(self.rest["encoded"], float).tolist()),
                        float(self.rest["gain"]))

    def rest_summary(self) -> dict:
        """What the rest phase measured: the largest distance of a rest from its target
        and the slope of c across the diagonal, before and after the trim, and the
        trim's size (``{"measured": False}``: not measured)."""
        if not self.rest:
            return {"measured": False}
        r = self.rest
        return {"measured": True, "targets": _list(r["targets"]),
                "rest_before": _list(r["before"]), "rest_after": _list(r["after"]),
                "encoded": _list(r["encoded"]),
                "worst_rest_offset_before": _worst(r["before"], r["targets"]),
                "worst_rest_offset_after": _worst(r["after"], r["targets"]),
                "slope_before": _f(r["slope_before"]), "slope_after": _f(r["slope_after"]),
                "gain": _f(r["gain"]),
                "worst_shift": _f(np.max(np.abs(np.subtract(r["encoded"], r["targets"])))),
                **_noise_summary(r)}

    def apply(self, netlist: Netlist) -> Netlist:
        """Return a copy of ``netlist`` with the calibrated multiplicities (A -> H,
        B -> H, H -> H', and generator -> A, B if trimmed) and the H -> C entries of
        switched-off neurons removed (multiplicity 0)."""
        if netlist.name != self.netlist:
            raise UsageError(f"calibration of {self.netlist!r} applied to {netlist.name!r}")
        out = deepcopy(netlist)
        self._require_sizes(out)
        for x, proj in driver_projections(out).items():
            if x in self.inputs:
                proj.multiplicity = self.inputs[x]["m_in"][proj.post_idx].astype(float)
        for pop, roles in hidden_projections(out).items():
            chosen = self.hidden[pop]
            a, b, down = roles["a"], roles["b"], roles["out"]
            a.multiplicity = np.where(chosen["off"], 0, chosen["m_a"])[a.post_idx].astype(float)
            b.multiplicity = np.where(chosen["off"], 0, chosen["m_b"])[b.post_idx].astype(float)
            for proj in down:
                proj.multiplicity = np.where(chosen["off"][proj.pre_idx], 0.0,
                                             proj.multiplicity)
        out.meta = {**out.meta, "calibration": {"profile": self.profile,
                                                "mismatch_seed": self.mismatch_seed}}
        return out

    def _require_sizes(self, netlist: Netlist) -> None:
        sizes = {p.name: p.size for p in netlist.populations}
        for pop in hidden_projections(netlist):
            if pop not in self.hidden or len(self.hidden[pop]["off"]) != sizes[pop]:
                raise UsageError(f"the calibration of {self.netlist!r} has no weights for "
                                 f"the {sizes[pop]} neurons of {pop}")
        for x, proj in driver_projections(netlist).items():
            if x in self.inputs and len(self.inputs[x]["m_in"]) < proj.post_idx.max() + 1:
                raise UsageError(f"the calibration of {self.netlist!r} has too few "
                                 f"generator weights for {x}")

    def require_chip(self, profile: str, mismatch_seed: int | None, netlist: str,
                     where: str = "calibration", digest: str | None = None,
                     model_digest: str | None = None) -> None:
        """Raise :class:`UsageError` unless this calibration belongs to the chip
        ``(profile, mismatch_seed)`` and to ``netlist``'s structure (and, where both are
        known, to a profile of the same contents, ``digest``, and the same neuron model,
        ``model_digest``); ``where`` names it."""
        checks: list[tuple[str, object, object]] = [
            ("profile", self.profile, profile), ("mismatch seed", self.mismatch_seed, mismatch_seed),
            ("netlist", self.netlist, netlist)]
        for key, mine, theirs in (("profile_digest", self.profile_digest, digest),
                                  ("model_digest", self.model_digest, model_digest)):
            if mine is not None and theirs is not None:
                checks.append((key, mine, theirs))
        for name, ours, given in checks:
            if ours != given:
                raise UsageError(
                    f"{where}: {name} is {ours!r}, this run's is {given!r}; a calibration "
                    f"belongs to one chip and one network (make this one's with relnet "
                    f"calibrate --save FILE and the run's --profile, --chip, --n, "
                    f"--without)")

    def summary(self) -> dict[str, Any]:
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

    def table(self) -> str:
        """The readable report of ``relnet calibrate``."""
        lines = [f"calibration of {self.netlist} on {self.profile}, chip seed "
                 f"{self.mismatch_seed}: target {self.target_hz:.1f} Hz with both inputs (the "
                 f"median at the nominal weights)"
                 + (f"; measured on the {ENGINE_WORDS.get(self.engine, self.engine)}"
                    if self.engine else ""), "",
                 f"  {'population':<10} {'neurons':>7} {'off':>4} {'rate before (Hz)':>17} "
                 f"{'spread after':>12}  multiplicities used"]
        for pop, row in self.summary().items():
            used = ", ".join(f"{k}: {v}" for k, v in row["multiplicities"].items())
            lines.append(f"  {pop:<10} {row['neurons']:>7} {row['off']:>4} "
                         f"{row['nominal_hz_mean']:8.1f} ± {row['nominal_hz_std']:<6.1f} "
                         f"{row['calibrated_hz_std']:>10.1f}  {used}")
        return "\n".join(lines + self._rest_lines())

    def _rest_lines(self) -> list[str]:
        rest = self.rest_summary()
        if not rest["measured"]:
            return ["", "  rests not measured (no trim of the target's encoding or gain)"]
        worst = lambda key: "-" if rest[key] is None else f"{rest[key]:.3f}"
        return ["", f"  where the loop rests, over {len(rest['targets'])} targets in "
                    f"[{rest['targets'][0]:g}, {rest['targets'][-1]:g}]: worst "
                    f"|rest - target| {worst('worst_rest_offset_before')} before the "
                    f"trim, {worst('worst_rest_offset_after')} after",
                f"  slope of c across the diagonal {rest['slope_before']:.3f}, gain "
                f"{rest['gain']:.3f}; the target's encoding shifted by at most "
                f"{rest['worst_shift']:.3f}"] + (
            [f"  each rest averaged over {self.settings.get('rest_s')} s: noise (standard "
             f"error) {rest['rest_noise']:.4f} rms, {rest['rest_noise_worst']:.4f} at worst"]
            if rest.get("rest_noise") is not None else [])

    def _spread(self, pop: str, on: np.ndarray | None) -> dict[str, float | None]:
        rates = self.rates.get(pop)
        if not rates:
            return {"nominal_hz_mean": None, "nominal_hz_std": None, "calibrated_hz_std": None}
        return {"nominal_hz_mean": _f(np.mean(rates["nominal_hz"])),
                "nominal_hz_std": _f(np.std(rates["nominal_hz"])),
                "calibrated_hz_std": _f(np.std(rates["calibrated_hz"][on]))}

    def to_json(self) -> dict[str, Any]:
        # chip_seed: the key's former name, kept for readers of this JSON
        return {"profile": self.profile, "mismatch_seed": self.mismatch_seed,
                "chip_seed": self.mismatch_seed,
                "netlist": self.netlist, "settings": self.settings,
                "target_hz": self.target_hz, "dt_ms": self.dt_ms,
                "profile_digest": self.profile_digest, "model_digest": self.model_digest,
                "format": self.format, "engine": self.engine, "populations": self.summary(),
                "rest": self.rest_summary()}

    def save(self, path: str | Path) -> None:
        """Write ``path`` (npz: every array) and ``path`` with ``.json`` (the summary),
        each atomically."""
        path = self.file(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {f"{pop}.{key}": value for pop, chosen in {**self.inputs,
                                                             **self.hidden}.items()
                  for key, value in chosen.items()}
        arrays.update({f"{pop}.{key}": value for pop, rates in self.rates.items()
                       for key, value in rates.items()})
        arrays.update({f"{REST}.{key}": np.asarray(self.rest[key], float)
                       for key in REST_ARRAYS + REST_NOISE if key in self.rest})
        meta = {k: v for k, v in self.to_json().items() if k not in ("populations", "rest")}
        if self.rest:
            meta[REST] = {key: float(self.rest[key]) for key in REST_NUMBERS}
        save_npz_atomic(path.with_suffix(".npz"), meta=np.asarray(json.dumps(meta)), **arrays)
        write_json_atomic(path.with_suffix(".json"), self.to_json())

    @staticmethod
    def file(path: str | Path) -> Path:
        """The npz file of the calibration ``path`` (given with or without ``.npz``)."""
        path = Path(path)
        return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        """Read a calibration written by :meth:`save`."""
        path = cls.file(path)
        try:
            with np.load(path) as data:
                arrays = {key: data[key] for key in data.files}
            meta = json.loads(str(arrays.pop("meta")))
            fields = {k: meta[k] for k in ("profile", "netlist", "settings", "target_hz")}
            # older files hold the mismatch seed as chip_seed only (both are written)
            fields["mismatch_seed"] = meta.get("mismatch_seed", meta.get("chip_seed"))
            version, numbers = meta.get("format", 1), meta.get(REST) or {}
            if version not in range(1, FORMAT + 1) or isinstance(version, bool):
                raise ValueError(f"format {version!r}: this relnet reads formats 1 to "
                                 f"{FORMAT}")
            if not isinstance(numbers, dict):
                raise ValueError(f"its {REST} is {numbers!r}, not a table of numbers")
            rest = {key: float(value) for key, value in numbers.items()}
        except FileNotFoundError:
            raise UsageError(f"{path}: no such calibration (make one with relnet calibrate "
                             f"--save {path.with_suffix('')})") from None
        except (OSError, ValueError, KeyError, TypeError, EOFError, zipfile.BadZipFile) as err:
            raise UsageError(f"{path}: not a calibration file ({err})") from None
        hidden, inputs, rates = {}, {}, {}
        for key, value in arrays.items():
            pop, _, name = key.partition(".")
            if pop == REST:
                rest[name] = value
                continue
            target = (hidden if name in ("m_a", "m_b", "off") else
                      inputs if name == "m_in" else rates)
            target.setdefault(pop, {})[name] = value
        _require_weights(path, hidden, inputs)
        _require_rest(path, rest)
        return cls(rates=rates, hidden=hidden, inputs=inputs, dt_ms=meta.get("dt_ms"),
                   profile_digest=meta.get("profile_digest"),
                   model_digest=meta.get("model_digest"), rest=rest, format=int(version),
                   engine=meta.get("engine"), **fields)


def _require_weights(path: str | Path, hidden: Mapping[str, Any],
                     inputs: Mapping[str, Any]) -> None:
    """Each hidden population's m_a, m_b and off, of one length, and every multiplicity
    a whole number >= 0: what :meth:`Calibration.apply` writes into a netlist."""
    for pop, chosen in hidden.items():
        missing = {"m_a", "m_b", "off"} - set(chosen)
        if missing:
            raise UsageError(f"{path}: {pop} has no {', '.join(sorted(missing))}: not a "
                             f"calibration file")
        if len({np.shape(v) for v in chosen.values()}) != 1 or np.ndim(chosen["m_a"]) != 1:
            raise UsageError(f"{path}: {pop}'s m_a, m_b and off differ in shape")
    for pop, chosen in {**hidden, **inputs}.items():
        for name in ("m_a", "m_b", "m_in"):
            m = np.asarray(chosen.get(name, []), dtype=float)
            bad = m[~np.isfinite(m) | (m < 0) | (m != np.round(m))]
            if bad.size:
                raise UsageError(f"{path}: {pop}.{name} holds {bad[:3]}: multiplicities "
                                 f"are whole numbers >= 0")


def _require_rest(path: str | Path, rest: Mapping[str, Any] | None) -> None:
    """A rest trim that :meth:`Calibration.rest_trim` can make, or none."""
    if not rest:
        return
    missing = set(REST_ARRAYS + REST_NUMBERS) - set(rest)
    if missing:
        raise UsageError(f"{path}: its rest trim has no {', '.join(sorted(missing))}: not "
                         f"a calibration file")
    shapes = {np.shape(rest[key]) for key in REST_ARRAYS}
    if len(shapes) != 1 or len(next(iter(shapes))) != 1:
        raise UsageError(f"{path}: the rest trim's {', '.join(REST_ARRAYS)} differ in "
                         f"shape: not a calibration file")
    try:
        RestTrim(tuple(np.ravel(rest["targets"]).tolist()),
                 tuple(np.ravel(rest["encoded"]).tolist()), float(rest["gain"]))
    except UsageError as err:
        raise UsageError(f"{path}: {err}") from None


def _noise_summary(rest: Mapping[str, Any]) -> dict[str, Any]:
    """The rests' noise, where measured: each rest's standard error over its window
    (before and after the trim), their root mean square and the largest."""
    if not all(key in rest for key in REST_NOISE):
        return {}
    both = np.concatenate([np.asarray(rest[key], float) for key in REST_NOISE])
    both = both[np.isfinite(both)] if np.isfinite(both).any() else np.array([np.nan])
    return {**{key: _list(rest[key], 4) for key in REST_NOISE},
            "rest_noise": _list([np.sqrt(np.mean(both ** 2))], 4)[0],
            "rest_noise_worst": _list([np.max(both)], 4)[0]}


def _list(values: Any, digits: int = 3) -> list[float | None]:
    return [round(float(x), digits) if np.isfinite(x) else None
            for x in np.asarray(values, float)]


def _worst(rests: Any, targets: Any) -> float | None:
    off = np.abs(np.asarray(rests, float) - np.asarray(targets, float))
    return _f(np.max(off)) if np.all(np.isfinite(off)) else None


def half_to_twice(proj: Projection) -> range:
    """The multiplicities tried for a one-to-one projection: half to twice its nominal."""
    nominal = int(np.max(proj.multiplicity))
    return range(max(1, nominal // 2), 2 * nominal + 1)


def _f(x: Any) -> float:
    return float(np.round(float(x), 3))


def input_projections(netlist: Netlist) -> dict[str, Projection]:
    """``{"A": A_in->A, "B": B_in->B}``: each input population's generator weights."""
    return {p.post: p for p in netlist.projections
            if p.pre == f"{p.post}_in" and p.post in ("A", "B")}


def twin_projections(netlist: Netlist) -> dict[str, Projection]:
    """``{"Hp": H->Hp, ...}``: each inhibitory twin's weight from its hidden neuron."""
    return {p.post: p for p in netlist.projections if p.post == f"{p.pre}p"}


def driver_projections(netlist: Netlist) -> dict[str, Projection]:
    """The one-to-one projections whose weights a calibration may trim, by target."""
    return {**input_projections(netlist), **twin_projections(netlist)}


def hidden_projections(netlist: Netlist) -> dict[str, dict[str, Any]]:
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
