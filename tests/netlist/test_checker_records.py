"""Each violation's record, whole: kind, where, detail, value and limit, as ``relnet
check --json`` prints them (an interface), for netlists whose answers are worked out by
hand on dynapse1 (4 chips x 4 cores x 256 neurons, 64 CAM, 3 usable SRAM, 10-bit tags)."""
import pytest

from relnet.chip.profiles import load_profile
from relnet.netlist.checker import check

from test_checker import CASES, at, net, pop, proj

EXPECTED = {
    "aliasing": [{"kind": "aliasing", "where": {"chip": 2, "core": 0, "tag": 0,
                                                "sources": ["S1[0]", "S2[0]"]},
                  "detail": "S1[0], S2[0] carry the same tag 0 into core (2, 0): its CAMs "
                            "cannot tell them apart", "value": 2, "limit": 1}],
    "chips": [{"kind": "chips", "where": {"population": "X", "entry": 0, "chip": 4, "core": 0},
               "detail": "chip 4 does not exist (board has 4)", "value": 5, "limit": 4}],
    "cores": [{"kind": "cores", "where": {"population": "X", "entry": 0, "chip": 0, "core": 4},
               "detail": "core 4 does not exist (chip has 4)", "value": 5, "limit": 4}],
    "fan_in": [{"kind": "fan_in", "where": {"population": "Y", "neuron": 0, "chip": 0,
                                            "core": 1},
                "detail": "needs 66 CAM entries, a neuron has 64", "value": 66, "limit": 64}],
    "fan_out": [{"kind": "fan_out", "where": {"population": "S", "neuron": 0, "chip": 0,
                                              "core": 0},
                 "detail": "reaches 4 chips, a neuron has 3 usable SRAM entries (one per "
                           "destination chip)", "value": 4, "limit": 3}],
    "input_generators": [
        {"kind": "input_generators", "where": {"population": "G", "entry": 0, "chip": 0,
                                               "core": 0},
         "detail": "generator address 1024 needs more than 10 tag bits", "value": 1024,
         "limit": 1023},
        {"kind": "input_generators", "where": {"populations": ["G"]},
         "detail": "1025 input generators needed, the FPGA has 1024", "value": 1025,
         "limit": 1024}],
    "neurons_per_core": [
        {"kind": "neurons_per_core", "where": {"population": "X", "entry": 0, "chip": 0,
                                               "core": 0},
         "detail": "neurons 0-299 do not fit a core of 256", "value": 300, "limit": 256},
        {"kind": "neurons_per_core", "where": {"chip": 0, "core": 0},
         "detail": "300 neurons placed in a core of 256", "value": 300, "limit": 256}],
    "parameter_sharing": [{"kind": "parameter_sharing",
                           "where": {"chip": 0, "core": 0, "populations": ["X", "Y"]},
                           "detail": "parameter sets p, q share core (0, 0), which holds 1",
                           "value": 2, "limit": 1}],
    "weight_resolution": [{"kind": "weight_resolution",
                           "where": {"projection": "X->Y (fast_exc)", "pair": 0,
                                     "population": "Y", "neuron": 0},
                           "detail": "multiplicity 2.5 cannot be expressed with "
                                     "multiplicity weights (max 64)", "value": 2.5,
                           "limit": 64}],
}


@pytest.mark.parametrize("kind", sorted(EXPECTED))
def test_each_violation_record_whole(dynapse1, kind):
    netlist = CASES[kind]
    report = check(netlist, netlist.placement, dynapse1)
    assert [v.to_json() for v in report.violations] == EXPECTED[kind]


def test_two_populations_on_one_neuron_name_it(dynapse1):
    overlap = net([pop("X", 128), pop("Y", 128)], [], {"X": at(0, 0, 0, 128),
                                                        "Y": at(0, 0, 127, 128)})
    report = check(overlap, overlap.placement, dynapse1)
    assert [v.to_json() for v in report.violations] == [
        {"kind": "neurons_per_core", "where": {"population": "Y", "chip": 0, "core": 0},
         "detail": "neurons 127-127 of core (0, 0) are also given to X", "value": 256,
         "limit": 256}]


def test_mask_weights_name_their_mode_and_limit():
    netlist = net([pop("X", 1), pop("Y", 1)], [proj("X", "Y", [[0, 0]], [16])],
                  {"X": at(0, 0, 0, 1), "Y": at(0, 0, 1, 1)})
    report = check(netlist, netlist.placement, load_profile("dynapse2"))
    assert [v.to_json() for v in report.violations] == [
        {"kind": "weight_resolution", "where": {"projection": "X->Y (fast_exc)", "pair": 0,
                                                "population": "Y", "neuron": 0},
         "detail": "multiplicity 16 cannot be expressed with mask weights (max 15)",
         "value": 16, "limit": 15}]


def test_the_report_and_its_table(dynapse1):
    netlist = CASES["fan_in"]
    report = check(netlist, netlist.placement, dynapse1)
    summary = {k: v for k, v in report.to_json().items() if k != "violations"}
    assert summary == {"ok": False, "profile": "dynapse1", "neurons": 3, "inputs": 0,
                       "cores_used": 2, "chips_used": 1, "max_fan_in": 66,
                       "max_fan_out": 1, "neurons_per_core": {"0.0": 2, "0.1": 1}}
    assert report.table(netlist, netlist.placement, "net.json").splitlines() == [
        "netlist net.json on dynapse1: does NOT fit: 1 violation(s)",
        "  3 neurons, 0 input generators, 2 cores on 1 chip(s), max fan-in 66 CAM, "
        "max fan-out 1 SRAM",
        "",
        "  chip.core     used  parameter set  populations",
        "  0.0          2/256  default        X[2]@0",
        "  0.1          1/256  default        Y[1]@0",
        "",
        "  violations by kind:",
        "  fan_in (1):",
        "    - needs 66 CAM entries, a neuron has 64  [population=Y, neuron=0, chip=0, "
        "core=1]"]


def test_records_name_chip_and_core_apart(dynapse1):
    full = net([pop("X", 300)], [], {"X": at(1, 2, 0, 300)})
    wheres = [v.where for v in check(full, full.placement, dynapse1).violations]
    assert {"chip": 1, "core": 2} in wheres
    shared = net([pop("X", 2, "p"), pop("Y", 2, "q")], [],
                 {"X": at(1, 2, 0, 2), "Y": at(1, 2, 2, 2)}, sets=("p", "q"))
    (v,) = check(shared, shared.placement, dynapse1).violations
    assert v.where == {"chip": 1, "core": 2, "populations": ["X", "Y"]}
    overlap = net([pop("X", 3), pop("Y", 3)], [], {"X": at(1, 3, 0, 3), "Y": at(1, 3, 2, 3)})
    (v,) = check(overlap, overlap.placement, dynapse1).violations
    assert v.where == {"population": "Y", "chip": 1, "core": 3}


def test_aliased_sources_are_named_whatever_the_populations_order(dynapse1):
    """Sources not at index 0, in populations not in alphabetical order."""
    netlist = net([pop("Z", 3), pop("A", 3), pop("T", 1)],
                  [proj("Z", "T", [[2, 0]]), proj("A", "T", [[1, 0]])],
                  {"Z": at(0, 0, 0, 3), "A": at(1, 0, 1, 3), "T": at(2, 0, 0, 1)})
    (v,) = check(netlist, netlist.placement, dynapse1).violations
    assert v.kind == "aliasing" and v.where["sources"] == ["Z[2]", "A[1]"]
    assert (v.where["chip"], v.where["core"], v.where["tag"]) == (2, 0, 2)
    assert "into core (2, 0)" in v.detail


def test_every_projections_weight_violations_are_kept(dynapse1):
    netlist = net([pop("X", 1), pop("Y", 1), pop("W", 1)],
                  [proj("X", "Y", [[0, 0]], [1.5]), proj("X", "W", [[0, 0]], [2.5])],
                  {"X": at(0, 0, 0, 1), "Y": at(0, 0, 1, 1), "W": at(0, 0, 2, 1)})
    report = check(netlist, netlist.placement, dynapse1)
    assert [v.value for v in report.violations] == [1.5, 2.5]


def test_exactly_five_violations_of_a_kind_are_all_listed(dynapse1):
    five = net([pop("X", 5), pop("Y", 5)],
               [proj("X", "Y", [[i, i] for i in range(5)], [65] * 5)],
               {"X": at(0, 0, 0, 5), "Y": at(0, 1, 0, 5)})
    text = check(five, five.placement, dynapse1).table(five, five.placement, "f.json")
    assert text.count("needs 65 CAM entries") == 5 and "more (see --json)" not in text


def test_limits_are_checked_on_neurons_listed_after_the_generators(dynapse1):
    netlist = net([pop("G", 2, kind="input"), pop("X", 2), pop("Y", 1)],
                  [proj("G", "X", [[0, 0]]), proj("X", "Y", [[0, 0], [1, 0]], [33, 32])],
                  {"G": at(0, 0, 0, 2), "X": at(0, 0, 0, 2), "Y": at(0, 1, 0, 1)})
    report = check(netlist, netlist.placement, dynapse1)
    assert [(v.kind, v.value) for v in report.violations] == [("fan_in", 65)]
    lines = report.table(netlist, netlist.placement, "g.json").splitlines()
    assert "  0.0          2/256  default        X[2]@0" in lines
    assert "  0.1          1/256  default        Y[1]@0" in lines


def test_bias_records_name_their_core_when_placed_and_only_then(dynapse1):
    """Two cores with one bad parameter set each, in core order; unplaced, the set once
    without a core; a generator's parameter set is no core's and is not checked."""
    from relnet.netlist.checker import bias_violations
    netlist = net([pop("G", 2, params="slow", kind="input"), pop("X", 1, params="low"),
                   pop("Y", 1, params="low2")], [],
                  {"G": at(0, 0, 0, 2), "X": at(0, 1, 0, 1), "Y": at(0, 0, 0, 1)},
                  sets=("slow", "low", "low2"))
    netlist.parameter_sets["low"] = {"Itau_mem": 0.3e-12}
    netlist.parameter_sets["low2"] = {"Itau_mem": 0.2e-12}
    netlist.parameter_sets["slow"] = {"Itau_mem": 0.1e-12}
    report = check(netlist, netlist.placement, dynapse1)
    assert [(v.where.get("core"), v.where["parameter_set"]) for v in report.violations] == [
        (0, "low2"), (1, "low")]
    assert report.violations[0].detail.startswith("core (0, 0) parameter set 'low2': "
                                                  "Itau_mem = 0.2 pA: at or below")
    unplaced = bias_violations(netlist, dynapse1)
    assert [v.where for v in unplaced] == [
        {"parameter_set": "low", "parameter": "Itau_mem"},
        {"parameter_set": "low2", "parameter": "Itau_mem"}]
    assert unplaced[0].detail.startswith("parameter set 'low': Itau_mem = 0.3 pA")


def test_a_netlist_without_connections_reports_no_fan_in_or_out(dynapse1):
    netlist = net([pop("X", 3)], [], {"X": at(0, 2, 0, 3)})
    report = check(netlist, netlist.placement, dynapse1)
    assert (report.max_fan_in, report.max_fan_out, report.cores_used) == (0, 0, 1)
    assert report.ok
