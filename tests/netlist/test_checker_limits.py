"""The checker at each of the chip's limits and one past it (DYNAP-SE1 and the
mask-weight DYNAP-SE2; tags with and without the chip id)."""
import dataclasses

import pytest

from relnet.chip.profiles import load_profile
from relnet.netlist.checker import check

from test_checker import at, net, pop, proj


def kinds(netlist, profile):
    report = check(netlist, netlist.placement, profile)
    return report.kinds(), report


def one_target(mults):
    """Sources X[0..k) each joined once to Y[0], with the given multiplicities."""
    k = len(mults)
    return net([pop("X", k), pop("Y", 1)], [proj("X", "Y", [[i, 0] for i in range(k)],
                                                 list(mults))],
               {"X": at(0, 0, 0, k), "Y": at(0, 1, 0, 1)})


@pytest.fixture(scope="module")
def dynapse2():
    return load_profile("dynapse2")


def test_cam_entries_64_fit_and_65_do_not(dynapse1):
    assert kinds(one_target([32, 32]), dynapse1)[0] == set()
    found, report = kinds(one_target([32, 33]), dynapse1)
    assert found == {"fan_in"} and report.violations[0].value == 65
    assert report.violations[0].limit == 64 and report.max_fan_in == 65


def test_with_mask_weights_a_connection_is_one_cam_entry_whatever_its_weight(dynapse2):
    assert kinds(one_target([15] * 64), dynapse2)[0] == set()
    found, report = kinds(one_target([15] * 65), dynapse2)
    assert found == {"fan_in"} and report.violations[0].value == 65


def test_weights_at_and_past_the_resolution(dynapse1, dynapse2):
    assert kinds(one_target([64]), dynapse1)[0] == set()
    assert "weight_resolution" in kinds(one_target([65]), dynapse1)[0]
    assert kinds(one_target([1, 2]), dynapse1)[0] == set()
    assert kinds(one_target([1.5]), dynapse1)[0] == {"weight_resolution"}
    # a 4-bit mask over base weights 1, 2, 4, 8: every whole number 0..15, not 16
    assert kinds(one_target([15, 7, 1]), dynapse2)[0] == set()
    found, report = kinds(one_target([16]), dynapse2)
    assert found == {"weight_resolution"} and report.violations[0].value == 16


def _fan_out(chips):
    return net([pop("S", 1)] + [pop(f"T{c}", 1) for c in range(chips)],
               [proj("S", f"T{c}", [[0, 0]]) for c in range(chips)],
               {"S": at(0, 0, 0, 1), **{f"T{c}": at(c, 1, 0, 1) for c in range(chips)}})


def test_sram_three_destination_chips_fit_and_four_do_not(dynapse1, dynapse2):
    # DYNAP-SE1 keeps one of its 4 SRAM entries for monitoring
    assert kinds(_fan_out(3), dynapse1)[0] == set()
    found, report = kinds(_fan_out(4), dynapse1)
    assert found == {"fan_out"} and (report.violations[0].value,
                                     report.violations[0].limit) == (4, 3)
    # two targets on one chip are one destination
    same_chip = net([pop("S", 1), pop("T", 2)], [proj("S", "T", [[0, 0], [0, 1]])],
                    {"S": at(0, 0, 0, 1), "T": at(0, 1, 0, 2)})
    assert check(same_chip, same_chip.placement, dynapse1).max_fan_out == 1


def test_neurons_per_core_256_fit_and_257_do_not(dynapse1):
    assert kinds(net([pop("X", 256)], [], {"X": at(0, 0, 0, 256)}), dynapse1)[0] == set()
    found, report = kinds(net([pop("X", 257)], [], {"X": at(0, 0, 0, 257)}), dynapse1)
    assert found == {"neurons_per_core"} and report.violations[0].limit == 256
    # two populations side by side fill a core exactly; one neuron more overlaps
    side = net([pop("X", 128), pop("Y", 128)], [], {"X": at(0, 0, 0, 128),
                                                     "Y": at(0, 0, 128, 128)})
    assert kinds(side, dynapse1)[0] == set()
    overlap = net([pop("X", 128), pop("Y", 128)], [], {"X": at(0, 0, 0, 129 - 1),
                                                        "Y": at(0, 0, 127, 128)})
    assert "neurons_per_core" in kinds(overlap, dynapse1)[0]


def test_the_last_chip_and_core_exist_and_the_next_do_not(dynapse1):
    assert kinds(net([pop("X", 4)], [], {"X": at(3, 3, 0, 4)}), dynapse1)[0] == set()
    assert kinds(net([pop("X", 4)], [], {"X": at(4, 3, 0, 4)}), dynapse1)[0] == {"chips"}
    assert kinds(net([pop("X", 4)], [], {"X": at(3, 4, 0, 4)}), dynapse1)[0] == {"cores"}


def _generators(count, core=0, offset=0):
    return net([pop("G", count, kind="input"), pop("Y", 1)], [proj("G", "Y", [[0, 0]])],
               {"G": at(0, core, offset, count), "Y": at(0, 1, 0, 1)})


def test_generators_1024_fit_and_1025_do_not(dynapse1):
    assert kinds(_generators(1024), dynapse1)[0] == set()
    assert kinds(_generators(1025), dynapse1)[0] == {"input_generators"}


def test_generator_addresses_fit_the_tag_space_to_its_last_address(dynapse1):
    # 10 tag bits: addresses 0..1023; core 3, slot 255 is the last
    assert kinds(_generators(1, core=3, offset=255), dynapse1)[0] == set()
    found, report = kinds(_generators(2, core=3, offset=255), dynapse1)
    assert found == {"input_generators"} and report.violations[0].value == 1024


def _same_tag_sources():
    return net([pop("S1", 1), pop("S2", 1), pop("T", 1)],
               [proj("S1", "T", [[0, 0]]), proj("S2", "T", [[0, 0]])],
               {"S1": at(0, 0, 0, 1), "S2": at(1, 0, 0, 1), "T": at(2, 0, 0, 1)})


def test_tags_alias_across_chips_only_where_the_tag_lacks_the_chip(dynapse1):
    assert kinds(_same_tag_sources(), dynapse1)[0] == {"aliasing"}
    with_chip = dataclasses.replace(dynapse1, topology=dataclasses.replace(
        dynapse1.topology, tag_includes_chip=True))
    assert kinds(_same_tag_sources(), with_chip)[0] == set()
    # one slot apart: distinct tags, no aliasing even without the chip id
    apart = net([pop("S1", 1), pop("S2", 1), pop("T", 1)],
                [proj("S1", "T", [[0, 0]]), proj("S2", "T", [[0, 0]])],
                {"S1": at(0, 0, 0, 1), "S2": at(1, 0, 1, 1), "T": at(2, 0, 0, 1)})
    assert kinds(apart, dynapse1)[0] == set()


def test_one_parameter_set_per_core(dynapse1):
    one = net([pop("X", 2, "p"), pop("Y", 2, "p")], [], {"X": at(0, 0, 0, 2),
                                                          "Y": at(0, 0, 2, 2)}, sets=("p",))
    assert kinds(one, dynapse1)[0] == set()
    two = net([pop("X", 2, "p"), pop("Y", 2, "q")], [], {"X": at(0, 0, 0, 2),
                                                          "Y": at(0, 0, 2, 2)}, sets=("p", "q"))
    found, report = kinds(two, dynapse1)
    assert found == {"parameter_sharing"} and report.violations[0].value == 2


def test_mask_weights_take_one_cam_entry_per_live_connection(dynapse2):
    found, report = kinds(one_target([1] * 64 + [0] * 10), dynapse2)
    assert found == set() and report.max_fan_in == 64
    assert kinds(one_target([1] * 65), dynapse2)[0] == {"fan_in"}


def test_weights_a_profile_cannot_sum_to_and_free_weights(dynapse2):
    from relnet.netlist.checker import expressible
    sparse = dataclasses.replace(dynapse2, base_weights=(1, 4))
    assert expressible(sparse, [0, 1, 4, 5, 2, 3, 6]).tolist() == [True, True, True, True,
                                                                   False, False, False]
    assert expressible(dynapse2, [0]).tolist() == [True]
    free = dataclasses.replace(dynapse2, weight_mode="free")
    assert expressible(free, [[0.3, 99.5]]).tolist() == [[True, True]]


def test_a_population_split_over_two_cores_is_located_entry_by_entry(dynapse1):
    from relnet.netlist.checker import locate
    split = net([pop("X", 4), pop("Y", 1)], [proj("X", "Y", [[i, 0] for i in range(4)])],
                {"X": at(0, 0, 0, 2) + at(1, 2, 10, 2), "Y": at(0, 1, 0, 1)})
    chip, core, slot = locate(split, split.placement)["X"]
    assert chip.tolist() == [0, 0, 1, 1] and core.tolist() == [0, 0, 2, 2]
    assert slot.tolist() == [0, 1, 10, 11]
    assert check(split, split.placement, dynapse1).max_fan_out == 1


def test_a_fitting_report_and_a_long_list_of_one_kind(dynapse1):
    fits = net([pop("X", 2)], [], {"X": at(0, 0, 0, 2)})
    report = check(fits, fits.placement, dynapse1)
    assert report.table(fits, fits.placement, "f.json").splitlines()[0] == \
        "netlist f.json on dynapse1: fits"
    many = net([pop("X", 7), pop("Y", 7)],
               [proj("X", "Y", [[i, i] for i in range(7)], [65] * 7)],
               {"X": at(0, 0, 0, 7), "Y": at(0, 1, 0, 7)})
    text = check(many, many.placement, dynapse1).table(many, many.placement, "m.json")
    assert "fan_in (7):" in text and text.count("needs 65 CAM entries") == 5
    assert "    ... and 2 more (see --json)" in text.splitlines()
    six = net([pop("X", 6), pop("Y", 6)],
              [proj("X", "Y", [[i, i] for i in range(6)], [65] * 6)],
              {"X": at(0, 0, 0, 6), "Y": at(0, 1, 0, 6)})
    text = check(six, six.placement, dynapse1).table(six, six.placement, "s.json")
    assert text.count("needs 65 CAM entries") == 5 and "... and 1 more" in text


def test_tags_with_the_chip_id_never_collide_across_chips_and_slots(dynapse1):
    """With the chip in the tag (DYNAP-SE2-like), two sources on different chips never
    alias, whatever their slots: chip 0 slot 120 and chip 1 slot 0 included."""
    with_chip = dataclasses.replace(dynapse1, topology=dataclasses.replace(
        dynapse1.topology, tag_includes_chip=True))
    for slots in ((120, 0), (0, 120), (255, 0), (1, 0)):
        netlist = net([pop("S1", 1), pop("S2", 1), pop("T", 1)],
                      [proj("S1", "T", [[0, 0]]), proj("S2", "T", [[0, 0]])],
                      {"S1": at(0, 0, slots[0], 1), "S2": at(1, 0, slots[1], 1),
                       "T": at(2, 1, 0, 1)})
        assert kinds(netlist, with_chip)[0] == set(), slots
