"""The netlist loader's refusals, each message whole (the culprit, its place, the rule),
and what a valid netlist keeps."""
import copy

import pytest

from relnet.errors import NetlistError
from relnet.netlist import netlist as nl

VALID = {"name": "n", "parameter_sets": {"default": {}, "p": {"Itau_mem": "2 pA"}},
         "populations": [{"name": "G", "size": 2, "kind": "input"},
                         {"name": "X", "size": 2, "kind": "excitatory"},
                         {"name": "Y", "size": 1, "kind": "inhibitory", "params": "p"}],
         "projections": [{"pre": "G", "post": "X", "synapse": "fast_exc",
                          "pairs": [[0, 0], [1, 1]], "multiplicity": [2, 3]},
                         {"pre": "X", "post": "Y", "synapse": "sub_inh",
                          "pairs": [[0, 0], [1, 0]]}],
         "placement": {"G": [{"chip": 0, "core": 0, "offset": 0, "count": 2}],
                       "X": [{"chip": 0, "core": 0, "offset": 0, "count": 2}],
                       "Y": [{"chip": 0, "core": 1, "offset": 0, "count": 1}]}}


def broken(change):
    data = copy.deepcopy(VALID)
    change(data)
    return data


def test_a_valid_netlist_keeps_everything():
    net = nl.from_dict(copy.deepcopy(VALID), where="w")
    assert net.name == "n" and [p.name for p in net.populations] == ["G", "X", "Y"]
    assert net.parameter_sets["p"] == {"Itau_mem": 2e-12}
    first, second = net.projections
    assert first.pre_idx.tolist() == [0, 1] and first.post_idx.tolist() == [0, 1]
    assert first.multiplicity.tolist() == [2.0, 3.0]
    assert second.multiplicity.tolist() == [1.0, 1.0]          # default: one entry each
    assert net.placement["Y"][0].core == 1 and net.neurons == 3 and net.inputs == 2
    again = nl.from_dict(net.to_dict(), where="w")
    assert again.to_dict() == net.to_dict()


CASES = [
    (lambda d: d.update(extra=1),
     "w: unknown key 'extra' (allowed: meta, name, parameter_sets, placement, populations, "
     "projections)"),
    (lambda d: d.update(populations={}), "w: 'populations' must be a list"),
    (lambda d: d.update(projections=None), "w: 'projections' must be a list"),
    (lambda d: d.update(parameter_sets=[]), "w: 'parameter_sets' must be an object of named sets"),
    (lambda d: d.update(parameter_sets=["p"]),
     "w: 'parameter_sets' must be an object of named sets"),
    (lambda d: d["parameter_sets"].update(q=3), "w: parameter set 'q' must be an object"),
    (lambda d: d["parameter_sets"]["p"].update(bogus="1 pA"),
     "w: parameter set 'p': unknown parameter 'bogus'"),
    (lambda d: d["parameter_sets"]["p"].update(Itau_mem=-1e-12),
     "w: parameter set 'p' Itau_mem = -1e-12: must not be negative"),
    (lambda d: d["populations"].append(3), "w: populations[3] must be an object"),
    (lambda d: d["populations"][1].pop("size"), "w: populations[1] has no 'size'"),
    (lambda d: d["populations"][1].update(name=5), "w: populations[1] name 5 must be a string"),
    (lambda d: d["populations"][1].update(size=0),
     "w: population 'X': size 0 must be a whole number >= 1"),
    (lambda d: d["populations"][1].update(size=True),
     "w: population 'X': size True must be a whole number >= 1"),
    (lambda d: d["populations"][1].update(kind="glia"),
     "w: population 'X': kind 'glia' must be one of excitatory, inhibitory, input"),
    (lambda d: d["populations"][1].update(params="q"),
     "w: population 'X': unknown parameter set 'q' (defined: default, p)"),
    (lambda d: d["populations"].append({"name": "X", "size": 1, "kind": "input"}),
     "w: population name(s) used twice: X"),
    (lambda d: d["projections"].append([]), "w: projections[2] must be an object"),
    (lambda d: d["projections"][0].pop("synapse"), "w: projections[0] has no 'synapse'"),
    (lambda d: d["projections"][0].update(pre="Q"),
     "w: projections[0] Q->X: unknown population 'Q' as pre"),
    (lambda d: d["projections"][0].update(post="G"),
     "w: projections[0] G->G: an input population cannot receive synapses"),
    (lambda d: d["projections"][0].update(synapse="gaba"),
     "w: projections[0] G->X: unknown synapse type 'gaba' (known: fast_exc, slow_exc, "
     "sub_inh, shunt_inh)"),
    (lambda d: d["projections"][0].update(pairs=[["a", 0]]),
     "w: projections[0] G->X: 'pairs' must be a list of [i, j]"),
    (lambda d: d["projections"][0].update(pairs=[[0.5, 0], [1, 1]]),
     "w: projections[0] G->X: 'pairs' must be a list of [i, j] integers"),
    (lambda d: d["projections"][0].update(pairs=[[0, 0], [2, 1]]),
     "w: projections[0] G->X: pairs[1] = [2, 1]: pre index 2 out of range 0-1"),
    (lambda d: d["projections"][0].update(pairs=[[0, -1], [1, 1]]),
     "w: projections[0] G->X: pairs[0] = [0, -1]: post index -1 out of range 0-1"),
    (lambda d: d["projections"][0].update(multiplicity="many"),
     "w: projections[0] G->X: 'multiplicity' must be a list of numbers"),
    (lambda d: d["projections"][0].update(multiplicity=[1]),
     "w: projections[0] G->X: 'multiplicity' has 1 entries for 2 pairs (one per pair)"),
    (lambda d: d["projections"][0].update(multiplicity=[1, float("nan")]),
     "w: projections[0] G->X: multiplicity[1] = nan: must be from 0 to 1e+06 (a count of "
     "CAM entries)"),
    (lambda d: d["projections"][0].update(multiplicity=[1e6, 1e6 + 1]),
     "w: projections[0] G->X: multiplicity[1] = 1e+06: must be from 0 to 1e+06 (a count "
     "of CAM entries)"),
    (lambda d: d.update(placement=[]), "w: 'placement' must be an object"),
    (lambda d: d["placement"].update(Q=[]), "w: placement of unknown population 'Q'"),
    (lambda d: d["placement"].update(X=[]), "w: placement of 'X' must be a non-empty list"),
    (lambda d: d["placement"]["X"][0].update(count=0),
     "w: placement of 'X'[0] = {'chip': 0, 'core': 0, 'offset': 0, 'count': 0}: expected "
     "{chip, core, offset, count} whole numbers >= 0, count >= 1"),
    (lambda d: d["placement"]["X"][0].update(chip=-1),
     "w: placement of 'X'[0] = {'chip': -1, 'core': 0, 'offset': 0, 'count': 2}: expected "
     "{chip, core, offset, count} whole numbers >= 0, count >= 1"),
    (lambda d: d["placement"]["X"][0].update(count=1),
     "w: placement of 'X' holds 1 neurons, the population has 2"),
    (lambda d: d["placement"].pop("Y"), "w: placement leaves out population(s) Y"),
]


@pytest.mark.parametrize("change,message", CASES)
def test_each_refusal_is_its_message(change, message):
    with pytest.raises(NetlistError) as err:
        nl.from_dict(broken(change), where="w")
    assert str(err.value) == message


def test_files(tmp_path):
    with pytest.raises(NetlistError) as err:
        nl.load(tmp_path / "none.json")
    assert str(err.value) == f"netlist file {tmp_path / 'none.json'} does not exist"
    (tmp_path / "x.json").write_text("[1, 2]")
    with pytest.raises(NetlistError) as err:
        nl.load(tmp_path / "x.json")
    assert str(err.value) == f"{tmp_path / 'x.json'}: top level must be an object"
    (tmp_path / "y.json").write_text("{")
    with pytest.raises(NetlistError, match="y.json: not valid JSON"):
        nl.load(tmp_path / "y.json")
    net = nl.from_dict(copy.deepcopy(VALID))
    assert net.population("Y").params == "p"
    with pytest.raises(NetlistError) as err:
        net.population("Q")
    assert str(err.value) == "no population 'Q'"
    # chip neurons and generators are numbered apart
    assert net.offsets() == {"G": 0, "X": 0, "Y": 2}


def test_a_parameter_set_overrides_the_profile_and_keeps_the_rest(dynapse1):
    net = nl.from_dict(copy.deepcopy(VALID))
    values = net.parameter_values("p", dynapse1)
    assert values["Itau_mem"] == 2e-12
    assert {k: v for k, v in values.items() if k != "Itau_mem"} == {
        k: v for k, v in dynapse1.neuron.items() if k != "Itau_mem"}
    assert net.parameter_values("default", dynapse1) == dict(dynapse1.neuron)


def test_defaults_and_zero_values_a_netlist_may_hold():
    data = broken(lambda d: (d.pop("name"), d["projections"][1].update(multiplicity=[0, 1]),
                             d["parameter_sets"]["p"].update(Itau_mem=0)))
    net = nl.from_dict(data)
    assert net.name == "network" and net.meta == {}
    assert net.projections[1].multiplicity.tolist() == [0.0, 1.0]
    assert net.parameter_sets["p"]["Itau_mem"] == 0.0
    empty = nl.from_dict(broken(lambda d: d["projections"][1].update(pairs=[], multiplicity=[])))
    assert empty.projections[1].pre_idx.shape == (0,)
    with pytest.raises(NetlistError, match="placement of 'X'\\[0\\]"):
        nl.from_dict(broken(lambda d: d["placement"]["X"][0].update(extra=1)))
    with pytest.raises(NetlistError) as err:
        nl.from_dict(broken(lambda d: d["parameter_sets"]["p"].update(Cmem="1 pA")),
                     where="w")
    assert str(err.value).startswith("w: parameter set 'p' Cmem")
    assert "farad" in str(err.value)


def test_lists_in_messages_are_comma_separated():
    two = broken(lambda d: d["populations"].extend([{"name": "X", "size": 1, "kind": "input"},
                                                    {"name": "Y", "size": 1, "kind": "input"}]))
    with pytest.raises(NetlistError) as err:
        nl.from_dict(two, where="w")
    assert str(err.value) == "w: population name(s) used twice: X, Y"
    with pytest.raises(NetlistError) as err:
        nl.from_dict(broken(lambda d: (d["placement"].pop("Y"), d["placement"].pop("G"))),
                     where="w")
    assert str(err.value) == "w: placement leaves out population(s) G, Y"


def test_messages_name_the_netlist_by_default():
    with pytest.raises(NetlistError) as err:
        nl.from_dict([])
    assert str(err.value) == "netlist: top level must be an object"
    with pytest.raises(NetlistError) as err:
        nl.parse_placement([], {})
    assert str(err.value) == "placement: 'placement' must be an object"


def test_a_netlist_without_parameter_sets_has_the_default_one():
    data = broken(lambda d: (d.pop("parameter_sets"), d["populations"][2].pop("params")))
    net = nl.from_dict(data)
    assert net.parameter_sets == {"default": {}}
    assert {p.params for p in net.populations} == {"default"}
    with pytest.raises(NetlistError) as err:
        nl.from_dict(broken(lambda d: d["projections"][0].update(post="Q")), where="w")
    assert str(err.value) == "w: projections[0] G->Q: unknown population 'Q' as post"


def test_generators_and_neurons_are_numbered_apart_over_several_populations():
    data = broken(lambda d: d["populations"].extend([
        {"name": "G2", "size": 3, "kind": "input"},
        {"name": "Z", "size": 4, "kind": "excitatory"}]))
    data.pop("placement")
    net = nl.from_dict(data)
    assert net.offsets() == {"G": 0, "X": 0, "Y": 2, "G2": 2, "Z": 3}


def test_capacitances_in_a_parameter_set_are_read_in_farad():
    net = nl.from_dict(broken(lambda d: d["parameter_sets"]["p"].update(Cmem="2 pF")))
    assert net.parameter_sets["p"]["Cmem"] == pytest.approx(2e-12)


def test_labels_are_written_only_where_there_is_one():
    data = broken(lambda d: d["projections"][0].update(label="drive"))
    written = nl.from_dict(data).to_dict()["projections"]
    assert written[0]["label"] == "drive" and "label" not in written[1]


def _blocked(blocks, sizes=(3, 2)):
    from relnet.netlist import netlist as nl
    data = {"parameter_sets": {"default": {}},
            "populations": [{"name": f"P{k}", "size": n, "kind": "excitatory",
                             "params": "default"} for k, n in enumerate(sizes)],
            "projections": []}
    if blocks != "absent":
        data["meta"] = {"mismatch_blocks": blocks}
    return nl.from_dict(data)


def test_mismatch_blocks_are_whole_positive_sizes_that_cover_the_neurons():
    from relnet.errors import NetlistError
    assert _blocked("absent").mismatch_blocks() is None
    assert _blocked([3, 2]).mismatch_blocks() == [3, 2]
    assert _blocked([5]).mismatch_blocks() == [5]
    assert _blocked([4, 1]).mismatch_blocks() == [4, 1]
    for bad in ([3, 1], [3, 3], [5, 0], [6, -1], [2.5, 2.5], "5", 5, [True, 4]):
        with pytest.raises(NetlistError) as err:
            _blocked(bad).mismatch_blocks()
        assert str(err.value) == (f"meta.mismatch_blocks {bad!r}: positive whole numbers "
                                  f"that add up to the netlist's 5 neurons")
