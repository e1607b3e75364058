"""The latency budget's readings, on spike trains whose answers are known by hand."""
import numpy as np
import pytest

from relnet.study.latency import best_lag, crossing_time, decode_offline, stage_values

N = 16


def _switching_train(first, second, switch_s=1.0, end_s=2.0, rate_hz=1000.0):
    """One neuron firing regularly until ``switch_s``, another after it."""
    t = np.arange(0.0, end_s, 1.0 / rate_hz)
    return t, np.where(t < switch_s, first, second)


def test_a_stage_value_crosses_half_its_change_half_a_window_after_the_switch():
    t, i = _switching_train(3, 12)
    slices = {s: slice(0, N) if s == "A" else slice(100, 100 + N) for s in ("A", "B", "H", "C")}
    times = np.arange(0.0, 2.0, 0.001)
    a = stage_values(t, i, slices, N, times, window_s=0.05)["A"]
    assert a[500] == pytest.approx(3 / 15) and a[1900] == pytest.approx(12 / 15)
    half = crossing_time(times, a, 1.0, 3 / 15, 12 / 15, 0.5)
    assert half == pytest.approx(0.025, abs=0.002)


def test_an_exponential_trace_crosses_half_way_after_tau_ln2_at_the_next_read():
    # C neuron 10 until 1 s, neuron 20 after; tau 0.1 s: the centre of mass is half way
    # after 0.1 * ln 2 = 0.069 s, seen at the first read after it (reads every 60 ms)
    t, i = _switching_train(10, 20)
    reads = np.arange(0.06, 2.0, 0.06)
    c = decode_offline(t, i, slice(0, 2 * N - 1), 0.1, "exponential", reads)
    old, new = 2 * 10 / 30 - 1, 2 * 20 / 30 - 1
    assert c[10] == pytest.approx(old, abs=1e-3) and c[-1] == pytest.approx(new, abs=1e-3)
    assert crossing_time(reads, c, 1.0, old, new, 0.5) == pytest.approx(0.08, abs=1e-6)


def test_the_best_lag_of_a_delayed_copy_is_its_delay():
    t = np.arange(0.0, 5.0, 0.01)
    e = np.exp(-np.maximum(t - 1.0, 0.0)) * (t >= 1.0)
    delayed = np.interp(t - 0.3, t, e)
    lag, miss = best_lag(t, delayed, t, e, 1.0, 5.0)
    assert lag == pytest.approx(0.3, abs=1e-9) and miss < 1e-9
