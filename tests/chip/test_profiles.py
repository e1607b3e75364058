"""Hardware profiles: every shipped one loads; every kind of bad one is rejected by name."""
import math

import pytest

from relnet.chip.profiles import available_profiles, load_profile, profiles_dir
from relnet.errors import ProfileError

SHIPPED = ("dynapse1", "dynapse2", "ideal")


def test_the_three_profiles_ship_with_the_package():
    assert set(SHIPPED) <= set(available_profiles())


@pytest.mark.parametrize("name", SHIPPED)
def test_every_profile_loads(name):
    p = load_profile(name)
    assert p.name == name
    assert set(p.synapse_names) == {"fast_exc", "slow_exc", "sub_inh", "shunt_inh"}
    assert all(v >= 0 for v in p.neuron.values())


def test_dynapse1_numbers():
    t = load_profile("dynapse1").topology
    assert (t.chips, t.cores_per_chip, t.neurons_per_core) == (4, 4, 256)
    assert (t.cam_per_neuron, t.sram_usable, t.tag_bits) == (64, 3, 10)
    assert not t.tag_includes_chip


def test_ideal_has_no_limits_and_no_mismatch():
    p = load_profile("ideal")
    assert p.topology.neurons_per_core == math.inf
    assert not p.has_mismatch


def test_bias_generator_round_trip():
    p = load_profile("dynapse1")
    coarse, fine, current = p.nearest_bias(5e-12)
    assert coarse == 0 and abs(current - 5e-12) < p.coarse_max[0] / 255
    assert p.bias_current(coarse, fine) == current


def test_a_user_file_is_accepted(tmp_path):
    text = (profiles_dir() / "dynapse1.toml").read_text().replace(
        'name = "dynapse1"', 'name = "mychip"')
    path = tmp_path / "mychip.toml"
    path.write_text(text)
    assert load_profile(str(path)).name == "mychip"


def _bad(tmp_path, old, new):
    text = (profiles_dir() / "dynapse1.toml").read_text()
    assert old in text, old
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(ProfileError) as err:
        load_profile(str(path))
    assert "bad.toml" in str(err.value)
    return str(err.value)


@pytest.mark.parametrize("old,new,words", [
    ('Itau_mem = "5 pA"', 'Itau_mem = "5 pA"\nItau_typo = "5 pA"', ["unknown key", "Itau_typo"]),
    ('Cmem = "2 pF"\n', '', ["missing key", "Cmem"]),
    ('Itau_mem = "5 pA"', 'Itau_mem = "5 pF"', ["Itau_mem", "expected amp"]),
    ('Iw_fast_exc = "10 pA"', 'Iw_fast_exc = "-10 pA"', ["Iw_fast_exc", "negative"]),
    ('Itau_mem = "5 pA"', 'Itau_mem = "0.1 pA"', ["Itau_mem", "leakage floor"]),
    ('Iw_slow_exc = "5 pA"', 'Iw_slow_exc = "0.1 pA"', ["Iw_slow_exc", "nearest is coarse 0"]),
    ('Ispkthr = "1 nA"', 'Ispkthr = "30 uA"', ["Ispkthr", "up to 1 uA"]),
    ('kappa = 0.7', 'kappa = 7', ["kappa", "physical range"]),
    ('Cmem = "2 pF"', 'Cmem = "2 F"', ["Cmem", "physical range"]),
    ('currents = 0.2', 'currents = 0.9', ["currents", "physical range"]),
    ('chips = 4', 'chips = -4', ["chips", "whole number"]),
    ('mode = "multiplicity"', 'mode = "analog"', ["mode", "analog"]),
    ('Itau_mem = "5 pA"', 'Itau_mem = "five"', ["Itau_mem", "five"]),
    ('[neuron]', '[neuron\n', ["not valid TOML"]),
    ('family = "dynapse1"', 'family = "dynapse3"', ["family", "dynapse3", "dynapse1, dynapse2"]),
    ('fine_steps = 256', 'fine_steps = 256\ncoarse_max_p = ["1 pA"]', ["coarse_max_p", "1 ranges"]),
])
def test_bad_profiles_are_rejected_naming_the_key(tmp_path, old, new, words):
    message = _bad(tmp_path, old, new)
    for word in words:
        assert word in message, message


def test_unknown_profile_name_lists_the_choices():
    with pytest.raises(ProfileError) as err:
        load_profile("dynapse9")
    assert "dynapse9" in str(err.value) and "dynapse1" in str(err.value)


def test_missing_profile_file():
    with pytest.raises(ProfileError, match="does not exist"):
        load_profile("/nonexistent/chip.toml")
