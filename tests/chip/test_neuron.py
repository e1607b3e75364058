"""The silicon neuron model: f-I curve, synaptic kernels, inhibition, adaptation, dt."""
import numpy as np
import pytest
from brian2 import Network, SpikeMonitor, amp, ms, second

from relnet.chip.characterise import characterise, expected_tau, fi_curve
from relnet.chip.equations import SYNAPSE_TYPES
from relnet.chip.groups import make_neuron_group

#: every test here simulates for seconds or compiles
pytestmark = [pytest.mark.slow]

CURRENTS = np.linspace(0.0, 300e-12, 31)


@pytest.fixture(scope="module")
def result(dynapse1):
    return characterise(dynapse1, currents=CURRENTS)


@pytest.fixture(scope="module")
def control(dynapse1):
    return fi_curve(dynapse1, currents=CURRENTS)


def test_fi_zero_below_rheobase_then_increasing_and_refractory_limited(result):
    fi = np.asarray(result.fi)
    rates = fi[:, 1]
    firing = np.flatnonzero(rates > 0)
    assert firing.size > 10, "the neuron must fire over most of the range"
    rheobase = firing[0]
    assert rheobase > 0, "no rheobase: the neuron fires without input"
    assert np.all(rates[:rheobase] == 0)
    assert np.all(np.diff(rates[rheobase:]) >= 0), rates
    assert rates[-1] > rates[rheobase] + 50
    limit = 1.0 / result.refractory_s
    assert rates.max() <= limit
    # far above rheobase the rate approaches, but never exceeds, 1/refractory
    assert 0.8 * limit <= result.max_rate_hz <= limit


@pytest.mark.parametrize("syn_type", SYNAPSE_TYPES)
def test_synaptic_decay_matches_C_Ut_over_kappa_Itau(result, dynapse1, syn_type):
    r = result.synapses[syn_type]
    tau = dynapse1.neuron[f"C_{syn_type}"] * dynapse1.constants["Ut"] / (
        dynapse1.constants["kappa"] * dynapse1.neuron[f"Itau_{syn_type}"])
    assert r["tau_expected_s"] == pytest.approx(tau)
    assert abs(r["tau_measured_s"] - tau) <= 0.10 * tau
    assert r["peak_amp"] == pytest.approx(dynapse1.neuron[f"Iw_{syn_type}"], rel=0.05)


def test_changing_a_bias_changes_the_measured_tau(dynapse1):
    """The time constant follows the current, so it is derived, not typed in."""
    slow = characterise(dynapse1, {"Itau_fast_exc": 2.5e-12}, currents=CURRENTS[:3])
    assert slow.synapses["fast_exc"]["tau_measured_s"] == pytest.approx(
        2 * expected_tau(dynapse1.neuron, dynapse1.constants, "fast_exc"), rel=0.1)


def _current_for_rate(rates, target):
    """Current (A) at which the f-I curve first reaches ``target`` Hz (interpolated)."""
    k = int(np.flatnonzero(rates >= target)[0])
    return np.interp(target, rates[k - 1:k + 1], CURRENTS[k - 1:k + 1])


def _gain_span(rates):
    """Current needed to go from 20 Hz to 60 Hz: large span = low slope."""
    return _current_for_rate(rates, 60) - _current_for_rate(rates, 20)


def test_subtractive_inhibition_shifts_fi_right_keeping_slope(dynapse1, control):
    inhibited = fi_curve(dynapse1, currents=CURRENTS, inhibition=("sub_inh", 200.0, 2))
    shift = _current_for_rate(inhibited, 20) - _current_for_rate(control, 20)
    assert shift > 40e-12
    assert 0.8 < _gain_span(inhibited) / _gain_span(control) < 1.25


def test_shunting_inhibition_lowers_fi_slope(dynapse1, control):
    inhibited = fi_curve(dynapse1, currents=CURRENTS, inhibition=("shunt_inh", 50.0, 1))
    assert _gain_span(inhibited) / _gain_span(control) > 1.6
    assert inhibited[-1] < 0.8 * control[-1]


def _isis(profile, overrides):
    group = make_neuron_group(1, profile, overrides, name="step")
    group.Idc = 150e-12 * amp
    spikes = SpikeMonitor(group)
    Network(group, spikes).run(400 * ms)
    return np.diff(np.asarray(spikes.t / second))


def test_adaptation_lengthens_interspike_intervals(dynapse1):
    plain = _isis(dynapse1, {"Iw_ahp": 0.0})
    adapted = _isis(dynapse1, {"Iw_ahp": 20e-12})
    assert len(plain) > 5 and len(adapted) > 3
    assert adapted[-1] > 1.3 * adapted[0]
    # without AHP the step response is regular: the lengthening comes from the AHP
    assert plain[-1] == pytest.approx(plain[1], rel=0.1)


def test_fi_at_the_default_dt_converges_against_0p05_ms(dynapse1, control):
    # control runs at DEFAULT_DT_MS (0.1 ms)
    fine = fi_curve(dynapse1, currents=CURRENTS, dt_ms=0.05)
    firing = fine > 0
    assert firing.sum() > 10
    # 1 Hz: one spike in the 1 s count window
    assert np.all(np.abs(control - fine)[firing] <= 0.05 * fine[firing] + 1.0)
    assert np.array_equal(control > 0, firing) or abs(int((control > 0).sum()) - int(firing.sum())) <= 1


@pytest.mark.parametrize("call", ["neuron_parameters", "make_neuron_group", "characterise"])
def test_the_python_api_refuses_a_bias_the_chip_cannot_make(dynapse1, call):
    """0.1 pA is below the leakage floor (0.5 pA): refused as the profiles, --set and the
    checker refuse it, naming the parameter; a weight may sit below it (0: off)."""
    from relnet.chip.groups import neuron_parameters
    from relnet.errors import UsageError
    make = {"neuron_parameters": lambda p: neuron_parameters(4, dynapse1, p),
            "make_neuron_group": lambda p: make_neuron_group(4, dynapse1, p),
            "characterise": lambda p: characterise(dynapse1, overrides=p)}[call]
    with pytest.raises(UsageError, match=r"Itau_mem = 0\.1 pA: at or below the leakage floor"):
        make({"Itau_mem": 0.1e-12})
    with pytest.raises(UsageError, match="Cmem .* capacitance must be positive"):
        make({"Cmem": 0.0})
    if call == "neuron_parameters":
        assert neuron_parameters(4, dynapse1, {"Iw_fast_exc": 0.0})["Iw_fast_exc"][0] == 0.0
