"""Reading quantities and checking numbers at the front door (relnet.chip.quantities)."""
import numpy as np
import pytest

from relnet.chip.quantities import (SEED_RANGE, parse_quantity, require_positive,
                                    require_seed, require_unit_interval,
                                    require_whole_steps)
from relnet.errors import UsageError


@pytest.mark.parametrize("text,dimension,value", [
    ("7 pA", "amp", 7e-12), ("2pF", "farad", 2e-12), ("0.75 s", "second", 0.75),
    ("10 ms", "second", 0.01), ("250 Hz", "hertz", 250.0), ("25 mV", "volt", 0.025),
    ("1.5 nA", "amp", 1.5e-9), ("3 uA", "amp", 3e-6), ("3 µA", "amp", 3e-6),
    ("4 fF", "farad", 4e-15), ("2 kHz", "hertz", 2000.0), ("-5 mV", "volt", -0.005),
    ("1e-3 s", "second", 1e-3), (" 7 pA ", "amp", 7e-12), ("0.5", "1", 0.5), (3, "1", 3.0)])
def test_each_unit_and_prefix_has_its_si_value(text, dimension, value):
    assert parse_quantity(text, dimension, "x") == pytest.approx(value, rel=1e-12)


@pytest.mark.parametrize("text,dimension,words", [
    ("7 pF", "amp", ["is in farad", "expected amp"]), ("7", "amp", ["cannot read"]),
    (7.0, "amp", ["expected a quantity"]), ("7 qA", "amp", ["cannot read"]),
    ("nan", "1", ["not finite"]), ("inf", "1", ["not finite"]), ("1e999 pA", "amp",
                                                                ["not finite"]),
    ("x", "1", ["dimensionless"]), (True, "1", ["expected a number"]),
    (None, "1", ["expected a number"])])
def test_a_wrong_quantity_names_itself(text, dimension, words):
    with pytest.raises(UsageError) as err:
        parse_quantity(text, dimension, "profile.toml: neuron.Itau")
    assert str(err.value).startswith("profile.toml: neuron.Itau")
    for word in words:
        assert word in str(err.value)


def test_positive_numbers():
    assert require_positive("2.5", "--kp") == 2.5 and require_positive(1e-300, "x") == 1e-300
    for bad in (0, -1, 0.0, float("nan"), float("inf"), "abc", None, True):
        with pytest.raises(UsageError, match="--kp"):
            require_positive(bad, "--kp")


def test_seeds_are_whole_numbers_in_the_generators_range():
    low, high = SEED_RANGE
    assert (low, high) == (0, 2 ** 32 - 1)
    assert require_seed(low, "--seed") == 0 and require_seed(high, "--seed") == high
    assert require_seed(np.int64(7), "--seed") == 7
    for bad in (low - 1, high + 1, 1.0, "1", True, None):
        with pytest.raises(UsageError, match="--seed"):
            require_seed(bad, "--seed")
    np.random.default_rng(high)              # the bound is what numpy accepts


def test_unit_interval_includes_its_ends():
    assert require_unit_interval(0, "a") == 0.0 and require_unit_interval(1, "a") == 1.0
    for bad in (-1e-9, 1 + 1e-9, float("nan"), "0.5", True):
        with pytest.raises(UsageError, match="a ="):
            require_unit_interval(bad, "a")


def test_whole_steps():
    assert require_whole_steps(0.06, 0.1, "decode") == 600
    assert require_whole_steps(0.02, 0.05, "encode") == 400
    assert require_whole_steps(0.0001, 0.1, "x") == 1
    for period, dt in ((0.00005, 0.1), (0.06, 0.07), (0.0, 0.1)):
        with pytest.raises(UsageError, match="whole number of time steps"):
            require_whole_steps(period, dt, "decode_period_s")


@pytest.mark.parametrize("dimension,example", [
    ("amp", "7 pA"), ("farad", "2 pF"), ("volt", "25 mV"), ("second", "10 ms"),
    ("hertz", "250 Hz")])
def test_each_message_shows_an_example_of_its_dimension(dimension, example):
    with pytest.raises(UsageError) as err:
        parse_quantity("oops", dimension, "key")
    assert str(err.value) == f"key: cannot read 'oops' as a quantity (e.g. '{example}')"
    with pytest.raises(UsageError) as err:
        parse_quantity(1.0, dimension, "key")
    assert str(err.value) == (f"key: expected a quantity with a unit of {dimension} "
                              f"(e.g. '{example}'), got 1.0")
    other = "7 pF" if dimension != "farad" else "7 pA"
    with pytest.raises(UsageError) as err:
        parse_quantity(other, dimension, "key")
    unit = "farad" if dimension != "farad" else "amp"
    assert str(err.value) == (f"key: '{other}' is in {unit}, expected {dimension} "
                              f"(e.g. '{example}')")


def test_exact_messages_of_the_range_checks():
    with pytest.raises(UsageError) as err:
        require_positive(-2, "--kp")
    assert str(err.value) == "--kp -2: must be a finite number > 0"
    with pytest.raises(UsageError) as err:
        require_positive("x", "--kp")
    assert str(err.value) == "--kp 'x': expected a number"
    with pytest.raises(UsageError) as err:
        require_seed(-1, "--seed")
    assert str(err.value) == "--seed -1: a seed is a whole number from 0 to 4294967295"
    with pytest.raises(UsageError) as err:
        require_unit_interval(2, "start")
    assert str(err.value) == "start = 2: must be in [0, 1]"
    with pytest.raises(UsageError) as err:
        require_whole_steps(0.06, 0.07, "decode_period_s")
    assert str(err.value) == ("decode_period_s 0.06 s is not a whole number of time steps "
                              "of 0.07 ms: choose a --dt that divides it")
    with pytest.raises(UsageError) as err:
        parse_quantity("nan", "1", "x")
    assert str(err.value) == "x: 'nan' is not finite"
    with pytest.raises(UsageError) as err:
        parse_quantity("abc", "1", "x")
    assert str(err.value) == "x: expected a dimensionless number, got 'abc'"
    with pytest.raises(UsageError) as err:
        parse_quantity([1], "1", "x")
    assert str(err.value) == "x: expected a number, got [1]"


@pytest.mark.parametrize("ampere, text", [
    (5.89e-14, "0.0589 pA"), (0.5e-12, "0.5 pA"), (999e-12, "999 pA"), (999.6e-12, "1 nA"),
    (2.5e-9, "2.5 nA"), (1e-6, "1 uA"), (-3e-6, "-3 uA"), (7e-3, "7 mA"), (2.0, "2 A"),
    (0.0, "0 A"), (float("nan"), "nan A"), (1.0, "1 A")])
def test_a_current_is_written_with_the_prefix_that_keeps_it_under_1000(ampere, text):
    from relnet.chip.quantities import format_current
    assert format_current(ampere) == text
