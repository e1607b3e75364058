"""Mask weights (:mod:`relnet.netlist.mask_weights`): what each parameter set receives,
its unit weight, the sums a mask makes and why a core cannot weigh what it receives."""
import pytest

from relnet.netlist import mask_weights as mw

from test_checker import at, net, pop, proj

BASE = (1, 2, 4, 8)


def test_a_sets_demands_are_the_live_multiplicities_it_receives():
    netlist = net([pop("X", 3), pop("Y", 2, params="p"), pop("Z", 1, params="q")],
                  [proj("X", "Y", [[0, 0], [1, 0], [2, 1]], [1, 0, 3]),
                   proj("X", "Y", [[0, 1]], [2], synapse="slow_exc"),
                   proj("Y", "Z", [[0, 0]], [1], synapse="sub_inh")],
                  {"X": at(0, 0, 0, 3), "Y": at(0, 1, 0, 2), "Z": at(0, 2, 0, 1)},
                  sets=("default", "p", "q"))
    assert mw.set_demands(netlist) == {"p": {"fast_exc": {1.0, 3.0}, "slow_exc": {2.0}},
                                       "q": {"sub_inh": {1.0}}}


def test_the_unit_is_the_smallest_live_iw_and_a_silent_type_has_none():
    assert mw.unit_of({"Iw_a": 0.0, "Iw_b": 2e-12, "Iw_c": 6e-12}, ["a", "b", "c"]) == (
        2e-12, {"a": 0.0, "b": 1.0, "c": 3.0})
    assert mw.unit_of({"Iw_a": 0.0, "Iw_b": 0.0}, ["a", "b"]) == (None, {"a": 0.0, "b": 0.0})


def test_every_sum_of_the_base_weights_has_its_smallest_mask():
    made = mw.sums(BASE)
    assert sorted(made) == list(range(16)) and made[0] == 0 and made[5] == 0b0101
    assert mw.sums((1, 1, 2)) == {0: 0, 1: 0b001, 2: 0b011, 3: 0b101,
                                  4: 0b111}


def test_a_mask_weighs_back_to_its_multiplicity():
    for m in range(8):
        assert mw.weight_of(mw.mask_of(m, 2.0, BASE), 2.0, BASE) == m
    assert mw.weight_of(0b0111, 0.0, BASE) == 0.0          # a type of no weight


def test_a_core_names_an_iw_off_its_unit_and_a_weight_no_mask_makes():
    values = {"Iw_fast_exc": 3e-12, "Iw_slow_exc": 2e-12}
    (why,) = mw.problems(values, {"fast_exc": {1}, "slow_exc": {1}}, BASE)
    assert why == ("Iw_fast_exc = 3e-12 A is not a whole multiple of the core's unit "
                   "weight 2e-12 A (the smallest Iw of its synapse types fast_exc, "
                   "slow_exc, which share its base weights)")
    values = {"Iw_fast_exc": 16e-12, "Iw_slow_exc": 1e-12}
    assert mw.problems(values, {"fast_exc": {1}, "slow_exc": {1, 15}}, BASE) == [
        "fast_exc multiplicity 1 is 16 units of 1e-12 A: no mask of the base weights "
        "(1, 2, 4, 8) sums to it"]
    # a multiplicity no mask makes on its own is the connection's problem, not the core's
    assert mw.problems({"Iw_fast_exc": 1e-12}, {"fast_exc": {16}}, BASE) == []
    assert mw.problems({"Iw_fast_exc": 0.0}, {"fast_exc": {3}}, BASE) == []


@pytest.mark.parametrize("k", [2.0 + 1e-10, 2.0 - 1e-10])
def test_a_ratio_within_rounding_of_a_whole_number_is_whole(k):
    assert mw.problems({"Iw_a": k * 1e-12, "Iw_b": 1e-12}, {"a": {1}, "b": {1}}, BASE) == []
