"""The one check of a bias: the floor, the generator's range, and a code within tolerance."""
import pytest

from relnet.chip.biases import TOLERANCE, Generator, problem
from relnet.chip.quantities import format_current

DYNAPSE1 = Generator(0.5e-12, (15e-12, 105e-12, 820e-12, 6.5e-9, 50e-9, 400e-9, 3.2e-6,
                               24e-6), 256)


@pytest.mark.parametrize("key, value, words", [
    ("Itau_fast_exc", 0.0589e-12, "leakage floor"),
    ("Itau_fast_exc", 0.5e-12, "leakage floor"),     # at the floor is not above it
    ("Ith_mem", 0.3e-12, "leakage floor"),
    ("Iw_fast_exc", -1e-12, "negative"),
    ("Itau_mem", 2e-6, "above what"),
    ("Iw_fast_exc", 0.1e-12, "coarse 0, fine 2"),   # 0.118 pA is 18 % off
    ("Iw_fast_exc", 0.01e-12, "coarse 0, fine 0"),
    ("Itau_mem", float("nan"), "not a number"),
])
def test_what_the_chip_cannot_make(key, value, words):
    assert words in problem(key, value, DYNAPSE1)


@pytest.mark.parametrize("key, value", [
    ("Itau_fast_exc", 0.53e-12), ("Itau_mem", 5e-12), ("Iw_fast_exc", 0.0),
    ("Iw_fast_exc", 0.5e-12), ("Ireset", 0.1765e-12), ("Ispkthr", 1e-9),
    ("Iw_ahp", 0.0589e-12)])
def test_what_it_can(key, value):
    assert problem(key, value, DYNAPSE1) is None


def test_every_current_above_the_floor_has_a_code_within_tolerance():
    for k in range(1, 4000):
        value = 0.5e-12 * 1.002 ** k
        coarse, fine, code = DYNAPSE1.nearest(value)
        assert abs(code - value) <= TOLERANCE * value, (value, coarse, fine)


def test_a_profile_without_a_generator_checks_the_floor_and_the_top_only():
    ideal = Generator(0.5e-12)
    assert problem("Iw_fast_exc", 0.01e-12, ideal) is None
    assert "leakage floor" in problem("Itau_mem", 0.4e-12, ideal)


def test_currents_are_shown_as_people_write_them():
    assert [format_current(x) for x in (5.89e-14, 5e-13, 15e-12, 1e-6, 0.0)] == [
        "0.0589 pA", "0.5 pA", "15 pA", "1 uA", "0 A"]


def test_dynapse2_parameters_make_their_codes_times_their_transistors_scale():
    """SOAD_TAU_P (Itau_ahp) is P-type with scale 0.2: its top is 0.2 x 2.24 uA and its
    finest step 0.2 x 66.9 pA / 255; SOIF_GAIN_N (Ith_mem) N-type, scale 1.05."""
    from relnet.chip.profiles import load_profile
    se2 = load_profile("dynapse2")
    gen = se2.generator
    assert gen.of("Itau_ahp") == (0.2, "P") and gen.of("Ith_mem") == (1.05, "N")
    assert gen.allowed("Itau_ahp")[1] == pytest.approx(0.2 * 2.24e-6)
    assert "above what the bias generator" in se2.bias_problem("Itau_ahp", 0.5e-6)
    assert se2.bias_problem("Ith_mem", 0.5e-6) is None
    coarse, fine, code = se2.nearest_bias(1.4e-12, "SOAD_TAU_P")
    assert (coarse, fine) == (0, 27)
    assert code == pytest.approx(0.2 * 66.9e-12 * 27 / 255)
    assert se2.bias_current(0, 27, "SOAD_TAU_P") == code
    # a current the circuit fixes asks no code of the generator
    assert se2.bias_problem("Ireset", 1e-12) is None
    assert "no bias code" in se2.bias_problem("Inmda_thr", 0.53e-12)
