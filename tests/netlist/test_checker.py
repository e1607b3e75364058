"""The chip-constraint checker and the placer: each violation kind, alone."""
import json

import pytest

from relnet.chip.profiles import load_profile, profiles_dir
from relnet.cli.main import main
from relnet.errors import NetlistError, PlacementError
from relnet.netlist import netlist as nl
from relnet.netlist.checker import KINDS, check
from relnet.netlist.placement import place
from relnet.network.relational import relational_netlist


def pop(name, size, params="default", kind="excitatory"):
    return {"name": name, "size": size, "kind": kind, "params": params}


def proj(pre, post, pairs, mult=None, synapse="fast_exc"):
    return {"pre": pre, "post": post, "synapse": synapse, "pairs": pairs,
            "multiplicity": mult if mult is not None else [1] * len(pairs)}


def at(chip, core, offset, count):
    return [{"chip": chip, "core": core, "offset": offset, "count": count}]


def net(pops, projs, placement, sets=("default",)):
    return nl.from_dict({"parameter_sets": {s: {} for s in sets}, "populations": pops,
                         "projections": projs, "placement": placement})


CASES = {
    "chips": net([pop("X", 4)], [], {"X": at(4, 0, 0, 4)}),
    "cores": net([pop("X", 4)], [], {"X": at(0, 4, 0, 4)}),
    "neurons_per_core": net([pop("X", 300)], [], {"X": at(0, 0, 0, 300)}),
    "fan_in": net([pop("X", 2), pop("Y", 1)], [proj("X", "Y", [[0, 0], [1, 0]], [33, 33])],
                  {"X": at(0, 0, 0, 2), "Y": at(0, 1, 0, 1)}),
    "fan_out": net([pop("S", 1)] + [pop(f"T{c}", 1) for c in range(4)],
                   [proj("S", f"T{c}", [[0, 0]]) for c in range(4)],
                   {"S": at(0, 0, 0, 1), **{f"T{c}": at(c, 1, 0, 1) for c in range(4)}}),
    "aliasing": net([pop("S1", 1), pop("S2", 1), pop("T", 1)],
                    [proj("S1", "T", [[0, 0]]), proj("S2", "T", [[0, 0]])],
                    {"S1": at(0, 0, 0, 1), "S2": at(1, 0, 0, 1), "T": at(2, 0, 0, 1)}),
    "parameter_sharing": net([pop("X", 2, "p"), pop("Y", 2, "q")], [],
                             {"X": at(0, 0, 0, 2), "Y": at(0, 0, 2, 2)}, sets=("p", "q")),
    "weight_resolution": net([pop("X", 1), pop("Y", 1)], [proj("X", "Y", [[0, 0]], [2.5])],
                             {"X": at(0, 0, 0, 1), "Y": at(0, 0, 1, 1)}),
    "input_generators": net([pop("G", 1025, kind="input"), pop("Y", 1)],
                            [proj("G", "Y", [[0, 0]])],
                            {"G": at(0, 0, 0, 1025), "Y": at(0, 0, 0, 1)}),
    "bias": nl.from_dict({"parameter_sets": {"slow": {"Itau_fast_exc": "0.05 pA"}},
                          "populations": [pop("X", 2, "slow")], "projections": [],
                          "placement": {"X": at(0, 2, 0, 2)}}),
}


def test_every_kind_has_a_case():
    assert set(CASES) == set(KINDS)


@pytest.mark.parametrize("kind", sorted(CASES))
def test_each_violation_kind_alone(dynapse1, kind):
    netlist = CASES[kind]
    report = check(netlist, netlist.placement, dynapse1)
    assert not report.ok
    assert report.kinds() == {kind}, [v.detail for v in report.violations]
    v = report.violations[0]
    assert v.where and v.detail
    assert json.dumps(report.to_json())


def test_a_bias_below_the_floor_names_core_set_parameter_value_and_range(dynapse1):
    report = check(CASES["bias"], CASES["bias"].placement, dynapse1)
    (v,) = report.violations
    assert v.where == {"chip": 0, "core": 2, "parameter_set": "slow",
                       "parameter": "Itau_fast_exc"}
    assert v.value == pytest.approx(0.05e-12)
    assert v.limit == [dynapse1.constants["I0"], 1e-6]
    assert "0.05 pA" in v.detail and "leakage floor" in v.detail and "0.5 pA" in v.detail


def test_a_bias_without_a_code_names_the_nearest_one(dynapse1):
    netlist = nl.from_dict({"parameter_sets": {"w": {"Iw_fast_exc": "0.1 pA"}},
                            "populations": [pop("X", 1, "w")], "projections": [],
                            "placement": {"X": at(0, 0, 0, 1)}})
    (v,) = check(netlist, netlist.placement, dynapse1).violations
    assert v.kind == "bias" and "coarse 0, fine 2" in v.detail


def test_the_builder_refuses_a_bias_the_chip_cannot_make(dynapse1):
    from relnet.network.builder import build
    with pytest.raises(NetlistError, match="Itau_fast_exc = 0.05 pA"):
        build(CASES["bias"], dynapse1)


def test_violation_details_carry_numbers_and_place(dynapse1):
    netlist = CASES["fan_in"]
    (v,) = check(netlist, netlist.placement, dynapse1).violations
    assert (v.value, v.limit) == (66, 64)
    assert v.where == {"population": "Y", "neuron": 0, "chip": 0, "core": 1}


def test_every_violation_is_reported_not_just_the_first(dynapse1):
    netlist = net([pop("X", 300), pop("Y", 2, "q"), pop("Z", 1)],
                  [proj("X", "Z", [[i, 0] for i in range(65)])],
                  {"X": at(0, 0, 0, 300), "Y": at(0, 0, 0, 2), "Z": at(9, 0, 0, 1)},
                  sets=("default", "q"))
    report = check(netlist, netlist.placement, dynapse1)
    assert {"neurons_per_core", "parameter_sharing", "fan_in", "chips"} <= report.kinds()


def test_the_relational_network_fits_dynapse1_and_placement_is_stable(dynapse1):
    netlist = relational_netlist()
    first, second = place(netlist, dynapse1), place(relational_netlist(), dynapse1)
    assert first == second
    report = check(netlist, first, dynapse1)
    assert report.ok
    assert report.max_fan_in <= 64 and report.max_fan_out <= 3
    assert report.chips_used >= 2       # so fan-out and aliasing are really exercised


def test_placer_moves_a_population_to_avoid_aliasing(tmp_path):
    text = (profiles_dir() / "dynapse1.toml").read_text()
    text = text.replace("chips = 4", "chips = 2").replace("cores_per_chip = 4",
                                                           "cores_per_chip = 2")
    text = text.replace("neurons_per_core = 256", "neurons_per_core = 4")
    path = tmp_path / "tiny.toml"
    path.write_text(text)
    tiny = load_profile(str(path))
    pops = [pop("X", 4, "p"), pop("Z", 4, "r"), pop("Y", 4, "q")]
    projs = [proj("X", "Y", [[i, i] for i in range(4)]),
             proj("Y", "Y", [[i, (i + 1) % 4] for i in range(4)])]
    netlist = net(pops, projs, {}, sets=("p", "q", "r"))
    placement = place(netlist, tiny)
    assert [(e.chip, e.core) for e in placement["Y"]] == [(1, 1)]
    naive = dict(placement, Y=[nl.PlacementEntry(1, 0, 0, 4)])
    assert check(netlist, naive, tiny).kinds() == {"aliasing"}


def test_no_placement_says_why(dynapse1):
    dynapse2 = load_profile("dynapse2")
    with pytest.raises(PlacementError) as err:
        place(relational_netlist(), dynapse2)
    assert "1106 neurons exceed the board's 1024" in str(err.value)
    assert err.value.violations[0].kind == "neurons_per_core"


@pytest.mark.parametrize("change,words", [
    (lambda d: d["projections"][0].update(pre="Nope"), ["projections[0]", "Nope"]),
    (lambda d: d["projections"][0]["pairs"].append([0, 99]), ["pairs[1]", "99", "out of range"]),
    (lambda d: d["projections"][0].update(synapse="gaba"), ["unknown synapse type", "gaba"]),
    (lambda d: d["projections"][0].update(multiplicity=[-1]), ["multiplicity[0]", "from 0"]),
    (lambda d: d["projections"][0].update(multiplicity=[1e300]), ["multiplicity[0]", "1e+300"]),
    (lambda d: d["projections"][0]["pairs"].append([1e300, 0]), ["pairs[1]", "1e+300",
                                                               "out of range"]),
    (lambda d: d["projections"][0].update(multiplicity=[1, 1]), ["one per pair"]),
    (lambda d: d["populations"][0].update(kind="glia"), ["glia"]),
    (lambda d: d["populations"][0].update(params="fast"), ["unknown parameter set", "fast"]),
    (lambda d: d.update(placement={"X": at(0, 0, 0, 3)}), ["holds 3 neurons"]),
])
def test_malformed_netlists_name_the_culprit(tmp_path, change, words):
    data = {"parameter_sets": {"default": {}}, "populations": [pop("X", 2), pop("Y", 1)],
            "projections": [proj("X", "Y", [[0, 0]])]}
    change(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(NetlistError) as err:
        nl.load(path)
    for word in words:
        assert word in str(err.value), str(err.value)


def test_netlist_round_trips_through_json(tmp_path, dynapse1):
    netlist = relational_netlist()
    netlist.placement = place(netlist, dynapse1)
    path = tmp_path / "net.json"
    nl.save(netlist, path)
    again = nl.load(path)
    assert again.to_dict() == netlist.to_dict()


def test_cli_check_exit_codes(tmp_path, capsys):
    assert main(["check", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for key in ("ok", "profile", "neurons", "cores_used", "chips_used", "max_fan_in",
                "max_fan_out", "violations"):
        assert key in data
    assert data["ok"] and data["neurons"] == 1106
    bad = tmp_path / "alias.json"
    nl.save(CASES["aliasing"], bad)
    assert main(["check", "--netlist", str(bad), "--json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert [v["kind"] for v in data["violations"]] == ["aliasing"]
    assert main(["check", "--netlist", str(bad)]) == 1
    assert "aliasing (1)" in capsys.readouterr().out
    broken = tmp_path / "broken.json"
    broken.write_text("{nope")
    assert main(["check", "--netlist", str(broken)]) == 2
    assert "not valid JSON" in capsys.readouterr().err
    assert main(["check", "--profile", "dynapse2"]) == 1
    capsys.readouterr()
    slow = tmp_path / "slow.json"
    nl.save(CASES["bias"], slow)
    assert main(["check", "--netlist", str(slow), "--json"]) == 1
    (v,) = json.loads(capsys.readouterr().out)["violations"]
    assert (v["kind"], v["where"]["core"], v["where"]["parameter_set"],
            v["where"]["parameter"], v["limit"]) == ("bias", 2, "slow", "Itau_fast_exc",
                                                     [5e-13, 1e-6])


def test_cli_export_netlist(tmp_path, capsys):
    out = tmp_path / "relational.json"
    assert main(["export-netlist", "--out", str(out)]) == 0
    netlist = nl.load(out)
    assert netlist.placement and netlist.neurons == 1106
    assert main(["export-netlist", "--out", str(out), "--without", "direction"]) == 0
    assert nl.load(out).neurons == 1090
    assert main(["export-netlist", "--out", str(out), "--without", "nonsense"]) == 2
