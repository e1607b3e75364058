"""The memory the chip offers the terms: the slowest leak a bias can set, and the DPIs'
decay at it, measured from their recorded currents."""
import pytest

from relnet.chip.profiles import available_profiles, load_profile
from relnet.pid.memory import dpi_memory, slowest_leak
from relnet.pid.terms import TERM_PARAMETER_SETS
from relnet.network.relational import si_parameters


def test_the_slowest_leak_is_the_first_code_above_the_floor(dynapse1):
    leak = slowest_leak(dynapse1)
    step = dynapse1.coarse_max[0] / (dynapse1.fine_steps - 1)
    assert dynapse1.bias_problem("Itau_fast_exc", leak) is None
    assert "leakage floor" in dynapse1.bias_problem("Itau_fast_exc", leak - step)
    assert leak - step <= dynapse1.constants["I0"] < leak


@pytest.mark.parametrize("name", [n for n in available_profiles() if n != "dynapse2"])
def test_every_term_bias_is_one_the_chip_makes(name):
    profile = load_profile(name)
    for set_name, values in TERM_PARAMETER_SETS.items():
        for key, value in si_parameters(values).items():
            assert profile.bias_problem(key, value) is None, (name, set_name, key)


def test_on_dynapse2_the_lagged_gate_has_no_code():
    """The terms are set on DYNAP-SE1's generator. DYNAP-SE2's leaks (P-type, scale 0.2)
    reach 0.53 pA, but its NMDA gate (DENM_NMREV_N, N-type, scale 1.05) steps by
    0.30 pA: the nearest code to 0.53 pA is 0.59 pA, 11 % away."""
    profile = load_profile("dynapse2")
    refused = [(s, k) for s, values in TERM_PARAMETER_SETS.items()
               for k, v in si_parameters(values).items() if profile.bias_problem(k, v)]
    assert refused == [("lagged", "Inmda_thr")]
    assert "0.591 pA" in profile.bias_problem("Inmda_thr", 0.53e-12)


def test_each_dpi_decays_at_the_slowest_leak_as_its_capacitance_says(dynapse1):
    leak, c = slowest_leak(dynapse1), dynapse1.constants
    measured = dpi_memory(dynapse1)
    for kind, tau in measured.items():
        expected = dynapse1.neuron[f"C_{kind}"] * c["Ut"] / (c["kappa"] * leak)
        assert tau == pytest.approx(expected, rel=0.02), kind
    assert measured["slow_exc"] > measured["sub_inh"] > measured["fast_exc"]
