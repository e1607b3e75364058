"""The DYNAP-SE2 configuration: one CAM entry per connection with its 4-bit weight mask
over the core's shared base weights, read back into the same network."""
import json

import numpy as np
import pytest
from brian2 import Hz, second, seed

from relnet.chip.bias_names import DYNAPSE2, DYNAPSE2_FOLLOWS, DYNAPSE2_UNMODELLED, DYNAPSE2_WEIGHTS
from relnet.chip.profiles import load_profile
from relnet.cli.main import main
from relnet.netlist import hardware_config as hc
from relnet.netlist import netlist as nl
from relnet.netlist.checker import check
from relnet.netlist.placement import place
from relnet.network.builder import build
from test_hardware_config import _connections

NAMES = {"fast_exc": "AMPA", "slow_exc": "NMDA", "sub_inh": "GABA", "shunt_inh": "SHUNT"}


@pytest.fixture(scope="module")
def dynapse2():
    return load_profile("dynapse2")


def small_netlist(sets=None):
    """16 generators, 200 excitatory neurons and 100 inhibitory ones (two cores), with
    every synapse type but the shunt and multiplicities 1-4."""
    rng = np.random.default_rng(5)

    def pairs(n_pre, n_post, p, top):
        keep = rng.random((n_pre, n_post)) < p
        pre, post = np.nonzero(keep)
        return np.stack([pre, post], 1).tolist(), rng.integers(1, top + 1, len(pre)).tolist()

    projections = []
    for pre, post, syn, n, m, p, top in [("in", "E", "fast_exc", 16, 200, 0.3, 4),
                                          ("E", "E", "slow_exc", 200, 200, 0.02, 1),
                                          ("E", "I", "fast_exc", 200, 100, 0.05, 3),
                                          ("I", "E", "sub_inh", 100, 200, 0.04, 2)]:
        pp, mm = pairs(n, m, p, top)
        projections.append({"pre": pre, "post": post, "synapse": syn, "pairs": pp,
                            "multiplicity": mm})
    netlist = nl.from_dict({
        "parameter_sets": sets or {"exc": {}, "inh": {}},
        "populations": [{"name": "in", "size": 16, "kind": "input", "params": "exc"},
                        {"name": "E", "size": 200, "kind": "excitatory", "params": "exc"},
                        {"name": "I", "size": 100, "kind": "inhibitory", "params": "inh"}],
        "projections": projections})
    return netlist


@pytest.fixture(scope="module")
def netlist(dynapse2):
    out = small_netlist()
    out.placement = place(out, dynapse2)
    return out


@pytest.fixture(scope="module")
def config(netlist, dynapse2):
    return hc.to_config(netlist, dynapse2)


def test_each_connection_is_one_cam_entry_whose_mask_sums_its_weight(config, netlist,
                                                                     dynapse2):
    """Iw: fast_exc 10 pA, slow_exc 5 pA, sub_inh 10 pA on the excitatory cores: the unit
    is 5 pA, so a fast_exc multiplicity m is a mask summing 2 m of the base weights
    1, 2, 4, 8; on the inhibitory core (fast_exc only) the unit is 10 pA."""
    assert config.counts()["cam_entries"] == len(_connections(netlist))
    units = {"exc": {"fast_exc": 2, "slow_exc": 1, "sub_inh": 2}, "inh": {"fast_exc": 1}}
    sites = {}
    for pop, entries in netlist.placement.items():
        first = 0
        for e in entries:
            for k in range(e.count):
                sites[(pop, first + k)] = (e.chip, e.core, e.offset + k)
            first += e.count
    want = {}
    for (pre, post, syn, i, j), m in _connections(netlist).items():
        s, t = sites[(pre, i)], sites[(post, j)]
        k = units[netlist.population(post).params][syn]
        want.setdefault(t, []).append([s[1], s[2], NAMES[syn], int(m * k)])
    got = {(n["chip"], n["core"], n["neuron"]): n["cam"] for n in config.neurons}
    assert {s for s, c in got.items() if c} == set(want)
    for site, entries in want.items():
        assert got[site] == sorted(entries)      # masks 1, 2, 4, 8 are the sums themselves


def test_each_core_writes_its_parameters_and_base_weights_at_their_codes(config, dynapse2):
    biases = set(DYNAPSE2.values()) | set(DYNAPSE2_FOLLOWS) | set(DYNAPSE2_WEIGHTS) | set(
        DYNAPSE2_UNMODELLED)
    assert len(config.cores) == 2
    for core in config.cores:
        assert set(core["biases"]) == biases
        unit = 5e-12 if core["parameter_set"] == "exc" else 10e-12
        for j, bias in enumerate(DYNAPSE2_WEIGHTS):
            current = dynapse2.bias_current(*core["biases"][bias], bias)
            assert current == pytest.approx((1, 2, 4, 8)[j] * unit, rel=0.03)
    for r in config.rounding:
        coarse, fine = next(c for c in config.cores if (c["chip"], c["core"]) ==
                            (r["chip"], r["core"]))["biases"][r["bias"]]
        assert dynapse2.bias_current(coarse, fine, r["bias"]) == r["code"]
        scale, kind = dynapse2.transistor(r["bias"])
        step = dynapse2.generator.ranges(scale, kind)[coarse] / 255
        assert abs(r["code"] - r["wanted"]) <= step / 2 + 1e-24


def test_the_json_round_trip_gives_the_same_network(config, netlist, dynapse2, tmp_path):
    hc.save(config, tmp_path / "board.json")
    back = hc.to_netlist(hc.load(tmp_path / "board.json"), dynapse2)
    assert _connections(back) == _connections(netlist)
    assert back.parameter_sets == hc.at_codes(netlist, dynapse2).parameter_sets


def _spikes(netlist, profile, chip_seed):
    built = build(netlist, profile, seed=chip_seed)
    seed(11)
    built.inputs.rates = np.linspace(20, 250, 16) * Hz
    built.network.run(2 * second)
    return np.asarray(built.spikes.i), np.asarray(built.spikes.t / second)


@pytest.mark.slow
@pytest.mark.parametrize("chip_seed", [None, 3])
def test_the_network_read_back_spikes_as_the_one_written(chip_seed, netlist, dynapse2,
                                                         config):
    back = hc.to_netlist(config, dynapse2)
    want_i, want_t = _spikes(hc.at_codes(netlist, dynapse2), dynapse2, chip_seed)
    got_i, got_t = _spikes(back, dynapse2, chip_seed)
    assert len(want_i) > 1000
    assert np.array_equal(want_i, got_i) and np.array_equal(want_t, got_t)


def test_types_whose_weights_share_no_unit_are_refused(dynapse2, netlist):
    odd = small_netlist({"exc": {"Iw_slow_exc": 4e-12}, "inh": {}})
    odd.placement = netlist.placement
    report = check(odd, odd.placement, dynapse2)
    assert report.kinds() == {"weight_resolution"}
    assert "not a whole multiple of the core's unit weight 4e-12 A" in \
        report.violations[0].detail
    assert [v.where for v in report.violations] == [{"parameter_set": "exc"}] * 2
    with pytest.raises(hc.NotDeployable, match="weight_resolution"):
        hc.to_config(odd, dynapse2)
    # 5 pA units: sub_inh at 40 pA is 8 units, multiplicity 2 would be 16 (> 15)
    heavy = small_netlist({"exc": {"Iw_sub_inh": 40e-12}, "inh": {}})
    found = check(heavy, netlist.placement, dynapse2).violations
    assert "sub_inh multiplicity 2 is 16 units of 5e-12 A: no mask" in found[0].detail


def test_cli_exports_and_checks_back_a_dynapse2_netlist(tmp_path, netlist, capsys):
    net = tmp_path / "small.json"
    nl.save(netlist, net)
    out = tmp_path / "board.json"
    assert main(["export-config", "--netlist", str(net), "--profile", "dynapse2",
                 "--format", "json", "--out", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["cam_entries"] == len(_connections(netlist))
    assert report["cores"] == 2 and report["worst_bias_rounding"] < 0.06
    assert main(["check", "--config", str(out), "--profile", "dynapse2", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ok"] is True
