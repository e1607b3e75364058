"""Eq. 1 (the encoder's rates) and Eqs. 2-3 (the decoder) on numbers worked out by hand."""
import math

import numpy as np
import pytest

from relnet.errors import UsageError
from relnet.network.encoding import (RATE_MAX_HZ, TRACE_RULES, TraceDecoder, centre_of_mass,
                                     check_trace_rule, gaussian_rates, neuron_value)


def test_eq1_peaks_at_the_value_with_unit_width():
    rates = gaussian_rates(0.5, 5)                 # mu = 2
    assert rates[2] == RATE_MAX_HZ
    assert rates[1] == pytest.approx(RATE_MAX_HZ * math.exp(-0.5))
    assert rates[0] == pytest.approx(RATE_MAX_HZ * math.exp(-2.0))
    assert np.allclose(rates, rates[::-1])
    assert gaussian_rates(0.0, 16)[0] == RATE_MAX_HZ
    assert gaussian_rates(1.0, 16)[15] == RATE_MAX_HZ
    assert gaussian_rates(0.25, 5, rate_max=100, sigma=2)[1] == 100
    for bad in (-0.01, 1.01, float("nan")):
        with pytest.raises(UsageError, match="outside"):
            gaussian_rates(bad, 16)


def test_eq3_centre_of_mass_maps_the_middle_neuron_to_zero():
    n = 16
    one_hot = np.zeros(2 * n - 1)
    one_hot[n - 1] = 1
    assert centre_of_mass(one_hot) == 0.0
    one_hot[:] = 0
    one_hot[0] = 1
    assert centre_of_mass(one_hot) == -1.0
    one_hot[:] = 0
    one_hot[-1] = 2.0
    assert centre_of_mass(one_hot) == 1.0
    # weights 1 and 3 at neurons 0 and 4 of 5: x = 12 / 4 / 4 = 0.75, c = 0.5
    assert centre_of_mass([1, 0, 0, 0, 3]) == pytest.approx(0.5)
    assert math.isnan(centre_of_mass(np.zeros(31)))
    assert [neuron_value(k, 4) for k in (0, 3, 6)] == [-1.0, 0.0, 1.0]
    assert neuron_value(4, 4) == pytest.approx(1 / 3)


class Spikes:
    """A SpikeMonitor stand-in: indices ``i_`` and times ``t_`` (s), appended to."""

    def __init__(self):
        self._i, self._t = [], []

    def add(self, i, t):
        self._i.append(i)
        self._t.append(t)

    @property
    def i_(self):
        return np.asarray(self._i, dtype=np.int32)

    @property
    def t_(self):
        return np.asarray(self._t, dtype=float)


def test_the_exponential_trace_jumps_by_one_and_decays_with_tau():
    spikes, tau = Spikes(), 0.1
    decoder = TraceDecoder(spikes, slice(10, 13), tau, rule="exponential")
    spikes.add(11, 0.01)                  # neuron 1 of C
    spikes.add(99, 0.02)                  # not a C neuron: ignored
    assert decoder.read(0.06) == pytest.approx(0.0)
    assert decoder.traces[1] == pytest.approx(math.exp(-0.05 / tau))
    spikes.add(12, 0.10)
    decoder.read(0.12)
    assert decoder.traces[1] == pytest.approx(math.exp(-0.11 / tau))
    assert decoder.traces[2] == pytest.approx(math.exp(-0.02 / tau))
    want = 2 * (decoder.traces[1] + 2 * decoder.traces[2]) / decoder.traces.sum() / 2 - 1
    assert decoder.read(0.12) == pytest.approx(want)


def test_the_literal_trace_decays_by_the_time_since_the_last_spike_at_each_read():
    spikes, tau = Spikes(), 0.5
    decoder = TraceDecoder(spikes, slice(0, 3), tau, rule="paper")
    spikes.add(0, 0.01)
    spikes.add(0, 0.04)
    decoder.read(0.06)                    # E = (0 + 2) * exp(-(0.06 - 0.04) / tau)
    first = 2 * math.exp(-0.02 / tau)
    assert decoder.traces[0] == pytest.approx(first)
    decoder.read(0.12)                    # no spike: decays by 0.08 s, not by 0.06 s
    second = first * math.exp(-0.08 / tau)
    assert decoder.traces[0] == pytest.approx(second)
    decoder.read(0.18)                    # and by 0.14 s next: faster and faster
    assert decoder.traces[0] == pytest.approx(second * math.exp(-0.14 / tau))
    decoder.reset()
    assert decoder.traces.sum() == 0 and math.isnan(decoder.read(0.24))


def test_trace_rules_and_time_constants_are_checked():
    assert set(TRACE_RULES) == {"exponential", "paper"}
    check_trace_rule("paper")
    with pytest.raises(UsageError, match="--trace-rule 'last'"):
        check_trace_rule("last")
    for tau in (0, -1, float("nan"), float("inf")):
        with pytest.raises(UsageError, match="trace tau"):
            TraceDecoder(Spikes(), slice(0, 3), tau)


class _Built:
    """What the Encoder reads of a built network: its generators and their slices."""

    class _Inputs:
        rates_ = None

        def __len__(self):
            return 12

    def __init__(self):
        self.inputs = self._Inputs()
        self.input_slices = {"A_in": slice(2, 7), "B_in": slice(7, 12)}


def test_the_encoder_writes_eq1_into_each_populations_generators():
    from relnet.network.encoding import Encoder
    built = _Built()
    encoder = Encoder(built, 5, 100.0)
    assert encoder.a is None and encoder.b is None and encoder.n == 5
    encoder.set(0.25, 1.0)
    encoder.apply()
    rates = np.asarray(built.inputs.rates_)
    assert rates.shape == (12,) and np.all(rates[:2] == 0)
    assert np.allclose(rates[2:7], gaussian_rates(0.25, 5, 100.0))
    assert np.allclose(rates[7:12], gaussian_rates(1.0, 5, 100.0))
    assert (encoder.a, encoder.b) == (0.25, 1.0)
    encoder.set(None, 0.5)                          # silent A
    encoder.apply()
    rates = np.asarray(built.inputs.rates_)
    assert np.all(rates[2:7] == 0) and rates[9] == 100.0
    encoder.set(0.5, None)
    assert np.all(encoder.rates[7:12] == 0) and encoder.rates[4] == 100.0


def test_eq1_width_and_the_decoders_edges():
    rates = gaussian_rates(0.25, 5, rate_max=100.0, sigma=2.0)        # mu = 1
    assert rates[3] == pytest.approx(100.0 * math.exp(-4 / 8))
    spikes = Spikes()
    decoder = TraceDecoder(spikes, slice(10, 13), 0.5, rule="paper")
    spikes.add(13, 0.01)                 # the neuron just past C: not read
    spikes.add(9, 0.01)                  # and the one just before
    assert math.isnan(decoder.read(0.06))
    spikes.add(12, 0.07)
    assert decoder.read(0.12) == 1.0
    decoder.reset()
    spikes.add(10, 0.13)                 # after a reset, a new spike counts from nothing
    decoder.read(0.18)
    assert decoder.traces.tolist() == pytest.approx([math.exp(-0.05 / 0.5), 0.0, 0.0])


def test_the_trace_rule_message_lists_the_rules():
    with pytest.raises(UsageError) as err:
        check_trace_rule("x")
    assert str(err.value) == "--trace-rule 'x': one of exponential, paper"


def test_the_decoders_default_rule_is_the_exponential_trace():
    assert TraceDecoder(Spikes(), slice(0, 3), 0.1).rule == "exponential"
