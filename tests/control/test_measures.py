"""The closed-loop measures against trajectories whose answers are worked out by hand."""
import math

import numpy as np
import pytest

from relnet.control import measures
from relnet.control.schedules import DiscretePursuit, Sine, Step

DT = 0.001
T = np.arange(0.0, 10.0, DT)


def ramp(t0=1.0, start=0.3, end=0.85, duration=2.0):
    """start until t0, then a straight line to end over ``duration``, then end."""
    return start + (end - start) * np.clip((T - t0) / duration, 0.0, 1.0)


def test_rise_time_is_the_first_crossing_of_90_percent():
    # 90 % of a 2 s straight ramp is reached 1.8 s after its start; 50 % after 1.0 s
    assert measures.rise_time(T, ramp(), 1.0, 0.3, 0.85) == pytest.approx(1.8, abs=2 * DT)
    assert measures.rise_time(T, ramp(), 1.0, 0.3, 0.85, fraction=0.5) == pytest.approx(
        1.0, abs=2 * DT)
    # a downward step: the same, mirrored
    down = ramp(start=0.85, end=0.3)
    assert measures.rise_time(T, down, 1.0, 0.85, 0.3) == pytest.approx(1.8, abs=2 * DT)
    # never reaching 90 %: nan, not the end of the record
    assert math.isnan(measures.rise_time(T, ramp(end=0.7), 1.0, 0.3, 0.85))


def test_overshoot_is_the_largest_excursion_past_the_target_in_step_units():
    bump = ramp() + 0.11 * np.exp(-((T - 4.0) ** 2) / 0.1)       # peak 0.96 at t = 4 s
    assert measures.overshoot(T, bump, 1.0, 0.3, 0.85) == pytest.approx(0.11 / 0.55, abs=1e-4)
    assert measures.overshoot(T, ramp(), 1.0, 0.3, 0.85) == pytest.approx(0.0, abs=1e-12)
    # an excursion before the step does not count
    early = ramp() + 0.2 * ((T > 0.2) & (T < 0.4))
    assert measures.overshoot(T, early, 1.0, 0.3, 0.85) == pytest.approx(0.0, abs=1e-12)


def test_settling_time_is_when_the_head_enters_the_band_for_good():
    # the band is 5 % of the target value (0.0425 at 0.85): a ramp of 2 s enters it
    # when it is 0.0425 short, at 2 * (1 - 0.0425 / 0.55) = 1.845 s after its start
    want = 2.0 * (1 - 0.05 * 0.85 / 0.55)
    assert measures.settling_time(T, ramp(), 1.0, 0.3, 0.85) == pytest.approx(want, abs=2 * DT)
    # leaving the band again at 6 s and coming back at 6.5 s moves it to 5.5 s after t0
    late = ramp() + 0.1 * ((T >= 6.0) & (T < 6.5))
    assert measures.settling_time(T, late, 1.0, 0.3, 0.85) == pytest.approx(5.5, abs=2 * DT)
    # outside at the last sample: never settled
    assert math.isnan(measures.settling_time(T, ramp() + 0.1 * (T > 9.0), 1.0, 0.3, 0.85))
    # already inside from the start
    assert measures.settling_time(T, np.full_like(T, 0.85), 1.0, 0.3, 0.85) == 0.0


def test_steady_state_error_and_rmse_by_hand():
    target = np.full_like(T, 0.85)
    position = np.where(T >= 5.0, 0.83, 0.3)
    assert measures.steady_state_error(T, target, position, last_s=4.0) == pytest.approx(0.02)
    # RMSE over [1, 9): 4 s at 0.55 off, 4 s at 0.02 off
    want = math.sqrt((4 * 0.55 ** 2 + 4 * 0.02 ** 2) / 8)
    assert measures.rmse(T, target, position, t0=1.0, window_s=8.0) == pytest.approx(want,
                                                                                     rel=1e-3)
    assert math.isnan(measures.rmse(T, target, position, t0=20.0))


def _series(schedule, position, t=T):
    target = np.array([schedule(x) for x in t])
    t_dec = t[::60]
    return {"t": t, "target": target, "position": position, "t_dec": t_dec,
            "c": np.interp(t_dec, t, target - position)}


def test_measure_reads_a_step_a_dtp_and_a_sine_as_their_schedules_ask():
    step = Step(0.3, 0.85, onset_s=1.0)
    m = measures.measure(step, _series(step, ramp()), rmse_window_s=8.0)
    assert m["rise_time_s"] == pytest.approx(1.8, abs=2 * DT)
    assert m["overshoot"] == pytest.approx(0.0, abs=1e-12) and m["decode_rmse"] == pytest.approx(0.0, abs=1e-12)
    assert m["final_position"] == pytest.approx(0.85)
    # a DTP's step measures are those of its first switch, before the second
    dtp, t = DiscretePursuit(), np.arange(0.0, 26.0, DT)
    exact = np.array([dtp(x) for x in t])
    m = measures.measure(dtp, _series(dtp, exact, t))
    assert m["rmse"] == 0.0 and m["steady_state_error"] == 0.0
    # following the first switch (10 s) with a 2 s ramp, the second (16 s) exactly
    ramped = np.where(t < 16.0, 0.3 + 0.55 * np.clip((t - 10.0) / 2.0, 0, 1), exact)
    m = measures.measure(dtp, _series(dtp, ramped, t))
    assert m["rise_time_s"] == pytest.approx(1.8, abs=2 * DT)
    # a sine has no rise time; a head half a period behind has an RMSE of 2A / sqrt(2)
    sine = Sine(period_s=4.0)
    lagging = np.array([sine(t - 2.0) for t in T])
    m = measures.measure(sine, _series(sine, lagging), rmse_window_s=8.0)
    assert math.isnan(m["rise_time_s"])
    assert m["rmse"] == pytest.approx(2 * sine.amplitude / math.sqrt(2), rel=0.02)
