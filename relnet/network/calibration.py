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
   connections (all others emptied), with every multiplicity ``(m_a, m_b)``.
2. Drive A and B from their generators at ``rate_hz`` and count each hidden neuron's
   spikes with A alone, B alone, and both. (The configurations are measured side by
   side, as copies of the chip in one simulation: :mod:`relnet.network.calibration_bench`.)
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

5. Last (with ``rest``, the default), on copies of the whole chip so calibrated: where
   the closed loop rests for each target, and the host's trim of the target's encoding
   and of the command's gain that puts it on target (:mod:`relnet.network.calibration_rest`).

With ``input_layer``, each A and B neuron's weight from its generator is trimmed first,
so that all answer the encoder's peak alike (off by default: it did not help).

The result is a :class:`Calibration`, which writes the chosen multiplicities into a
netlist (:meth:`Calibration.apply`); it belongs to one chip (profile + chip seed) and one
network structure.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any, Dict, TYPE_CHECKING
from pathlib import Path

import numpy as np
from tqdm import tqdm

from relnet.chip.equations import DEFAULT_DT_MS
from relnet.chip.model import load_model
from relnet.errors import PlacementError, UsageError
from relnet.netlist.checker import check
from relnet.chip.compiler import compiler_works
from relnet.network.calibration_bench import SIMULATIONS, Bench
from relnet.network.compiled_bench import BenchTiming, CompiledBench
from relnet.network.calibration_rest import (DECODE_PERIOD_S, ENCODE_PERIOD_S, FOLLOW_HZ,
                                             REST_PASSES, SLOPE_PAIRS, calibrate_rests)
from relnet.network.calibration_record import (ENGINE_WORDS, Calibration, CalibrationSettings,
                                               half_to_twice, hidden_projections,
                                               input_projections, twin_projections)

if TYPE_CHECKING:  # the names of annotations only
    from relnet.chip.model import NeuronModel
    from relnet.chip.profiles import Profile
    from relnet.netlist.netlist import Netlist


def cam_budget(netlist: Netlist, profile: Profile, population: str,
               excluded: Any) -> np.ndarray:
    """CAM entries left to each neuron of ``population`` by every projection into it
    except ``excluded`` (the ones being calibrated): ``cam_per_neuron`` minus the rest."""
    size = next(p.size for p in netlist.populations if p.name == population)
    used = np.zeros(size)
    for proj in netlist.projections:
        if proj.post == population and not any(proj is e for e in excluded):
            np.add.at(used, proj.post_idx, proj.multiplicity)
    return profile.topology.cam_per_neuron - used


def calibrate(netlist: "Netlist", profile: "Profile", mismatch_seed: "int | None",
              settings: "CalibrationSettings | None" = None, dt_ms: "float | None" = None,
              progress: bool = True, model: object = None) -> "Calibration":
    """Calibrate the hidden layer of ``netlist`` on the chip ``(profile, mismatch_seed)``.

    Parameters
    ----------
    netlist : Netlist
        The relational network, placed (its neurons are the ones calibrated).
    profile : Profile
    mismatch_seed : int or None
        Device mismatch of the chip (``None``: no mismatch).
    settings : CalibrationSettings, optional
    dt_ms : float, optional
        Time step (default: the builder's).
    progress : bool
        Show a progress bar over the configurations.
    model : NeuronModel, path or module, optional
        The neuron's equations (default: :mod:`relnet.chip.equations`).

    Returns
    -------
    Calibration
    """
    model = load_model(model)
    cfg = settings or CalibrationSettings()
    roles = hidden_projections(netlist)
    if not roles:
        raise UsageError(f"netlist {netlist.name!r} has no population fed by both A and B")
    inputs = input_projections(netlist) if cfg.input_layer else {}
    twins = twin_projections(netlist) if cfg.twins else {}
    top = cfg.max_per_input
    total = (sum(len(half_to_twice(p)) for p in inputs.values()) + 2 * top + top * top
             + (len(half_to_twice(next(iter(twins.values())))) if twins else 0)
             + (REST_PASSES if cfg.rest else 0))
    # the bench compiled as one program (relnet.network.calibration_program), or not
    engine = bench_engine(cfg.engine)
    with tqdm(total=total, desc=f"calibration ({ENGINE_WORDS[engine]})", unit="config",
              disable=not progress, leave=False) as bar:
        bench = make_bench(engine, netlist, profile, mismatch_seed, cfg,
                           dt_ms or DEFAULT_DT_MS, model, bar)
        layer = _choose_input_layer(bench, inputs, profile)
        hidden, measured, target = _choose_hidden(bench, roles, profile)
        if twins:
            layer.update(_choose_twins(bench, roles, twins, hidden))
        for x, chosen in layer.items():
            measured[x] = {"nominal_hz": chosen["nominal_hz"],
                           "calibrated_hz": chosen["calibrated_hz"]}
        result = Calibration(profile=profile.name, mismatch_seed=mismatch_seed,
                             netlist=netlist.name, settings=asdict(cfg), target_hz=target, hidden=hidden,
                             rates=measured,
                             inputs={x: {"m_in": c["m_in"]} for x, c in layer.items()},
                             dt_ms=float(dt_ms or DEFAULT_DT_MS),
                             profile_digest=profile.digest, model_digest=model.digest,
                             engine=engine)
        if cfg.rest:
            # the last phase: the rests of the chip as calibrated so far, the trim that
            # puts them on target, and the rests with it
            result.rest = calibrate_rests(bench.on(applied(result, netlist, profile)), bar)
    return result


def bench_engine(engine: str) -> str:
    """``"standalone"`` or ``"runtime"``: ``engine`` itself, or for ``"auto"`` the
    compiled bench where a C++ compiler works (:func:`relnet.chip.compiler.compiler_works`)."""
    if engine not in ("auto", *ENGINE_WORDS):
        raise UsageError(f"calibration engine {engine!r}: one of auto, "
                         f"{', '.join(ENGINE_WORDS)}")
    if engine == "auto":
        return "standalone" if compiler_works() else "runtime"
    return engine


def make_bench(engine: str, netlist: Netlist, profile: Profile, mismatch_seed: int | None,
               cfg: CalibrationSettings, dt_ms: float, model: NeuronModel,
               bar: "tqdm") -> Bench:
    """The calibration's bench on ``engine`` (``"standalone"`` or ``"runtime"``); the
    compiled one runs as many copies at once as the rest phase's loops split in two
    (at least as many as the default settings' do, so that shorter calibrations share
    their program)."""
    if engine == "runtime":
        return Bench(netlist, profile, mismatch_seed, cfg, dt_ms, model, bar)
    # each rest pass holds half the slope's pairs beside its targets' loops
    loops = max(cfg.rest_points, CalibrationSettings().rest_points) + len(SLOPE_PAIRS) // 2
    timing = BenchTiming(copies=-(-loops // SIMULATIONS), encode_period_s=ENCODE_PERIOD_S,
                         decode_period_s=DECODE_PERIOD_S, follow_hz=FOLLOW_HZ)
    return CompiledBench(netlist, profile, mismatch_seed, cfg, dt_ms, model, bar, timing)


def _choose_input_layer(bench: Bench, inputs: dict, profile: Profile) -> dict[str, Any]:
    """Phase 1: each A and B neuron's weight from its generator, so that every one
    answers the encoder's peak rate alike (the bumps then sit where the encoder puts
    them). Kept in the bench from here on."""
    layer = {}
    for x, proj in inputs.items():
        tried = half_to_twice(proj)
        nominal_m = int(np.max(proj.multiplicity))
        rates = np.array([bench.rates_of(x, hz)
                          for hz in bench.count([([(proj, m)], x) for m in tried])])
        want = float(np.median(rates[list(tried).index(nominal_m)]))
        budget = cam_budget(bench.netlist, profile, x, [proj])[proj.post_idx]
        miss = np.abs(rates - want) + np.where(np.array(tried)[:, None] <= budget, 0, np.inf)
        chosen = np.array(tried)[np.argmin(miss, axis=0)]
        layer[x] = {"m_in": chosen, "nominal_hz": rates[list(tried).index(nominal_m)],
                    "calibrated_hz": rates[np.argmin(miss, axis=0), np.arange(len(chosen))]}
        bench.keep([(proj, chosen)])
    return layer


def _choose_hidden(bench: Bench, roles: dict, profile: Profile) -> tuple[dict, dict, float]:
    """Phase 2: each hidden neuron's (m_a, m_b), from its rates with A alone, B alone
    and both, at every pair of multiplicities; returns the choices, the rates and the
    target rate (the population's median with both inputs at the nominal weights)."""
    cfg, top = bench.cfg, bench.cfg.max_per_input
    nominal = {pop: (int(np.max(r["a"].multiplicity)), int(np.max(r["b"].multiplicity)))
               for pop, r in roles.items()}
    alone = range(1, top + 1)
    configs = ([("A", m, 0) for m in alone] + [("B", 0, m) for m in alone] +
               [("AB", ma, mb) for ma in alone for mb in alone])
    counts = dict(zip(configs, bench.count(
        [([(r[role], m) for r in roles.values() for role, m in (("a", ma), ("b", mb))], drive)
         for drive, ma, mb in configs])))
    hz = {pop: {key: bench.rates_of(pop, value) for key, value in counts.items()}
          for pop in roles}
    target = float(np.median(np.concatenate(
        [hz[pop][("AB",) + nominal[pop]] for pop in roles])))
    hidden, measured, score_of = {}, {}, {}
    for pop, r in roles.items():
        budget = cam_budget(bench.netlist, profile, pop, [r["a"], r["b"]])
        hidden[pop], got, score_of[pop] = _choose_pairs(hz[pop], budget, nominal[pop],
                                                        target, cfg.silent_hz)
        measured[pop] = {"nominal_hz": hz[pop][("AB",) + nominal[pop]], "calibrated_hz": got}
    _keep_every_diagonal(bench.netlist, roles, hidden, measured, score_of)
    return hidden, measured, target


def _choose_pairs(hz: Any, budget: np.ndarray, nominal: tuple[int, int], target: float,
                  silent_hz: float) -> tuple[Any, Any, Any]:
    """For one hidden population: the (m_a, m_b) within each neuron's CAM ``budget`` at
    which it is silent on one input alone and fires with both closest to ``target``
    (neurons with no such choice are off), and the least bad choice of each neuron, for
    a diagonal that would otherwise go dark."""
    size = len(budget)
    cost, soft = np.full(size, np.inf), np.full(size, np.inf)
    m_a, m_b = np.full(size, nominal[0]), np.full(size, nominal[1])
    soft_a, soft_b = m_a.copy(), m_b.copy()
    got = np.full(size, np.nan)
    soft_got = got.copy()
    for (drive, ma, mb), values in hz.items():
        if drive != "AB":
            continue
        fits = ma + mb <= budget
        a_alone, b_alone = hz[("A", ma, 0)], hz[("B", 0, mb)]
        # a small preference for the nominal weights breaks ties
        c = np.abs(values - target) + 1e-3 * (abs(ma - nominal[0]) + abs(mb - nominal[1]))
        ok = fits & (a_alone <= silent_hz) & (b_alone <= silent_hz) & (values > silent_hz)
        better = ok & (c < cost)
        m_a[better], m_b[better], cost[better], got[better] = ma, mb, c[better], values[better]
        s = np.where(fits & (values > silent_hz), c + 10 * (a_alone + b_alone), np.inf)
        better = s < soft
        soft_a[better], soft_b[better], soft[better] = ma, mb, s[better]
        soft_got[better] = values[better]
    chosen = {"m_a": m_a, "m_b": m_b, "off": ~np.isfinite(cost)}
    return chosen, got, (soft, soft_a, soft_b, soft_got)


def _choose_twins(bench: Bench, roles: dict, twins: dict, hidden: dict) -> dict[str, Any]:
    """Phase 3: each H' neuron's weight from its (now calibrated) H neuron, so that every
    twin fires with both inputs on at the twins' median rate at the nominal weight."""
    weights = []
    for pop, r in roles.items():
        on = ~hidden[pop]["off"]
        weights += [(r["a"], np.where(on, hidden[pop]["m_a"], 0)[r["a"].post_idx]),
                    (r["b"], np.where(on, hidden[pop]["m_b"], 0)[r["b"].post_idx])]
    tried = list(half_to_twice(next(iter(twins.values()))))
    counted = bench.count([(weights + [(proj, m) for proj in twins.values()], "AB")
                           for m in tried])
    rates = {x: [bench.rates_of(x, hz) for hz in counted] for x in twins}
    layer = {}
    for x, proj in twins.items():
        r = np.array(rates[x])
        nominal_m = int(np.max(proj.multiplicity))
        live = ~hidden[proj.pre]["off"][proj.pre_idx]
        at_nominal = r[tried.index(nominal_m)]
        want = float(np.median(at_nominal[live]))
        pick = np.where(live, np.argmin(np.abs(r - want), axis=0), tried.index(nominal_m))
        layer[x] = {"m_in": np.array(tried)[pick], "nominal_hz": at_nominal,
                    "calibrated_hz": r[pick, np.arange(r.shape[1])]}
    return layer


def _keep_every_diagonal(netlist: Netlist, roles: dict, hidden: dict, measured: dict,
                         score_of: Any) -> None:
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


#: This process's calibrations: (profile and model contents, chip seed, netlist, dt) ->
#: Calibration. A chip is calibrated once, as on the hardware, and every trial on it
#: reuses that; an edited profile file is another chip.
_DONE: Dict[tuple, "Calibration"] = {}


def calibrated(netlist: Netlist, profile: Profile, mismatch_seed: int | None,
               dt_ms: float | None = None, progress: bool = False,
               path: str | Path | None = None, measure: bool = True,
               model: NeuronModel | None = None) -> Netlist:
    """Return ``netlist`` calibrated for the chip ``(profile, mismatch_seed)``.

    Parameters
    ----------
    netlist, profile, mismatch_seed, dt_ms, progress, model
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
    model = load_model(model)
    if path is not None and (Calibration.file(path).exists() or not measure):
        chosen = checked_file(path, profile, mismatch_seed, netlist.name, model.digest)
    else:
        chosen = measured(netlist, profile, mismatch_seed, dt_ms, progress, model)
        if path is not None:
            chosen.save(path)
    return applied(chosen, netlist, profile)


def checked_file(path: str | Path, profile: "Profile", mismatch_seed: "int | None",
                 netlist_name: str, model_digest: str) -> "Calibration":
    """The calibration in the file ``path``, checked to belong to the chip
    ``(profile, mismatch_seed)``, the network ``netlist_name`` and the neuron model
    ``model_digest``; a UsageError naming the file otherwise."""
    chosen = Calibration.load(path)
    chosen.require_chip(profile.name, mismatch_seed, netlist_name,
                        where=str(Calibration.file(path)), digest=profile.digest,
                        model_digest=model_digest)
    return chosen


def measured_here(key: tuple) -> bool:
    """Whether this process has measured the calibration ``key`` names (the profile's
    and the model's digests, the mismatch seed, the network's name, the time step), so
    that writing it to another file measures nothing."""
    return key in _DONE


def measured(netlist: "Netlist", profile: "Profile", mismatch_seed: "int | None",
             dt_ms: "float | None", progress: bool, model: "NeuronModel") -> "Calibration":
    """The calibration of ``netlist`` on the chip ``(profile, mismatch_seed)``, measured the
    first time this process asks (:func:`calibrate`) and reused after."""
    key = (profile.digest, model.digest, mismatch_seed, netlist.name, dt_ms)
    if key not in _DONE:
        _DONE[key] = calibrate(netlist, profile, mismatch_seed, dt_ms=dt_ms, progress=progress,
                               model=model)
    return _DONE[key]


def applied(chosen: "Calibration", netlist: "Netlist", profile: "Profile") -> "Netlist":
    """``netlist`` with the multiplicities of ``chosen``, checked to fit ``profile``
    (a PlacementError otherwise)."""
    out = chosen.apply(netlist)
    if netlist.placement:
        report = check(out, out.placement, profile)
        if not report.ok:
            err = PlacementError(f"the calibrated {netlist.name} does not fit {profile.name}: "
                                 f"{report.violations[0].detail}")
            err.violations = report.violations
            raise err
    return out
