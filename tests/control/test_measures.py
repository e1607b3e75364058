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


# -- each measure's edges: which samples count, and what an empty window gives --------

def test_the_rmse_window_includes_its_start_and_excludes_its_end():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    target = np.zeros(4)
    position = np.array([9.0, 1.0, 3.0, 9.0])
    # window [1, 3): the samples at 1 and 2 s
    assert measures.rmse(t, target, position, t0=1.0, window_s=2.0) == pytest.approx(
        math.sqrt((1 + 9) / 2))
    assert math.isnan(measures.rmse(t, target, position, t0=1.5, window_s=0.2))


def test_rise_time_counts_the_onset_sample_and_exactly_90_percent():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    assert measures.rise_time(t, np.array([0.0, 0.9, 1.0, 1.0]), 1.0, 0.0, 1.0) == 0.0
    assert measures.rise_time(t, np.array([0.0, 0.5, 0.9, 1.0]), 1.0, 0.0, 1.0) == 1.0
    assert measures.rise_time(t, np.array([0.9, 0.0, 0.5, 0.95]), 1.0, 0.0, 1.0) == 2.0


def test_overshoot_counts_the_onset_sample_and_nan_without_samples():
    t = np.array([0.0, 1.0, 2.0])
    assert measures.overshoot(t, np.array([0.0, 1.2, 1.0]), 1.0, 0.0, 1.0) == pytest.approx(0.2)
    assert math.isnan(measures.overshoot(t, np.zeros(3), 5.0, 0.0, 1.0))


def test_settling_time_band_edges_and_the_sample_after_the_last_exit():
    t = np.arange(0.0, 6.0)
    end = 1.0
    # exactly on the band's edge counts as inside (a band of 25 %: exact in binary)
    on_edge = np.array([0.0, 0.75, 1.25, 1.0, 1.0, 1.0])
    assert measures.settling_time(t, on_edge, 0.0, 0.0, end, band=0.25) == 1.0
    assert measures.settling_time(t, on_edge, 0.0, 0.0, end, band=0.2) == 3.0
    # last outside at 3 s: settled from the next sample, 4 s
    late = np.array([0.0, 1.0, 1.0, 0.5, 1.0, 1.0])
    assert measures.settling_time(t, late, 0.0, 0.0, end) == 4.0
    # outside at the one-but-last sample: settled at the last
    assert measures.settling_time(t, np.array([0, 1, 1, 1, 0.5, 1.0]), 0.0, 0.0, end) == 5.0
    # the onset sample counts
    assert measures.settling_time(t, np.array([0.0, 0.5, 1, 1, 1, 1]), 1.0, 0.0, end) == 1.0


def test_steady_state_error_takes_the_last_seconds_inclusive():
    t = np.arange(0.0, 11.0)                       # 0..10 s
    err = np.array([9.0] * 5 + [1.0] + [3.0] * 5)   # 1.0 at 5 s, 3.0 from 6 s on
    assert measures.steady_state_error(t, np.zeros(11), err, last_s=5.0) == pytest.approx(
        (1 + 5 * 3) / 6)


def test_zero_crossing_of_a_falling_curve_interpolated_nearest_the_middle():
    x = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    assert measures.zero_crossing(x, np.array([1.0, 0.5, -0.5, -1.0, -2.0])) == 1.5
    assert measures.zero_crossing(x, np.array([3.0, 1.0, 0.0, -1.0, -2.0])) == 2.0
    # rising crossings do not count; none at all is nan
    assert math.isnan(measures.zero_crossing(x, np.array([-1.0, 0.0, 1.0, 2.0, 3.0])))
    # non-finite samples are skipped; of two crossings, the one nearer the middle (2.0)
    y = np.array([1.0, -1.0, np.nan, 1.0, -1.0])
    assert measures.zero_crossing(x, y) == pytest.approx(0.5)
    y2 = np.array([1.0, 1.0, 1.0, 1.0, -1.0, 1.0, -1.0])
    assert measures.zero_crossing(np.arange(7.0), y2) == pytest.approx(3.5)


def test_measure_uses_the_onset_window_and_the_trials_own_length():
    step = Step(0.3, 0.85, onset_s=1.0)
    t = np.arange(0.0, 8.0, DT)
    b = np.where(t < 3.0, 0.3 + 0.55 * np.clip((t - 1.0) / 2.0, 0, 1), 0.84)
    a = np.array([step(x) for x in t])
    t_dec = t[::60]
    c = np.interp(t_dec, t, a - b) + np.where(t_dec > 0.5, 0.1, 5.0)   # off by 0.1 after 0.5 s
    c[3] = np.nan
    m = measures.measure(step, {"t": t, "target": a, "position": b, "t_dec": t_dec, "c": c},
                         rmse_window_s=2.0)
    inside = (t >= 1.0) & (t < 3.0)
    assert m["rmse"] == pytest.approx(np.sqrt(np.mean((a - b)[inside] ** 2)))
    # 8 s long: the last 2 s (a quarter of it, under 5 s)
    assert m["steady_state_error"] == pytest.approx(0.01)
    assert m["final_position"] == b[-1] and m["decode_rmse"] == pytest.approx(0.1)
    assert m["settling_time_s"] == pytest.approx(2.0 * (1 - 0.0425 / 0.55), abs=2 * DT)
    assert m["overshoot"] == 0.0
    assert m["rise_time_s"] == pytest.approx(1.8, abs=2 * DT)


def test_a_dtp_is_measured_on_its_first_switch_only():
    dtp, t = DiscretePursuit(), np.arange(0.0, 26.0, DT)
    # rises 0.3 -> 0.85 after 10 s and is still high (0.95) when the second switch comes
    b = np.where(t < 10.0, 0.3, np.where(t < 15.9, 0.85, 0.95))
    a = np.array([dtp(x) for x in t])
    t_dec = t[::60]
    m = measures.measure(dtp, {"t": t, "target": a, "position": b, "t_dec": t_dec,
                               "c": np.interp(t_dec, t, a - b)})
    assert m["rise_time_s"] == 0.0
    assert m["overshoot"] == pytest.approx(0.1 / 0.55)     # before 16 s: 0.95 at 15.9 s
    assert math.isnan(m["settling_time_s"])       # outside at the window's last sample
    b2 = np.where(t < 10.0, 0.3, np.where(t < 16.0, 0.85, 1.0))   # high only after 16 s
    m2 = measures.measure(dtp, {"t": t, "target": a, "position": b2, "t_dec": t_dec,
                                "c": np.interp(t_dec, t, a - b2)})
    assert m2["overshoot"] == 0.0 and m2["settling_time_s"] == 0.0
    sine = Sine()
    m3 = measures.measure(sine, {"t": t, "target": a, "position": b, "t_dec": t_dec,
                                 "c": np.interp(t_dec, t, a - b)})
    assert all(math.isnan(m3[k]) for k in ("rise_time_s", "overshoot", "settling_time_s"))


def test_zero_crossing_on_plateaus_uneven_spacing_and_shifted_axes():
    # y sits at 0 for a while: the crossing is where it first left the positive side
    assert measures.zero_crossing(np.arange(5.0), [1.0, 0.0, 0.0, 0.0, -1.0]) == 1.0
    # spacing 2: interpolated in x, not in samples
    assert measures.zero_crossing(np.array([0.0, 2.0, 4.0]), [1.0, -1.0, -2.0]) == 1.0
    # the middle of x = 10..14 is 12: of crossings at 10.5 and 13.5, equally near, the
    # first; at 10.5 and 12.5, the second
    x = np.arange(10.0, 15.0)
    assert measures.zero_crossing(x, [1.0, -1.0, -1.0, 1.0, -1.0]) == pytest.approx(10.5)
    assert measures.zero_crossing(x, [1.0, -1.0, 1.0, -1.0, -1.0]) == pytest.approx(12.5)


def test_measure_reads_the_last_samples_and_the_decoder_after_half_a_second():
    step = Step(0.3, 0.85, onset_s=1.0)
    t = np.arange(0.0, 8.0, 0.5)                   # 16 samples
    b = np.full_like(t, 0.85)
    b[-1] = 0.80                                   # only the last sample is off
    b[-4:-1] = 0.83                                # 6.5-7.5 s
    a = np.array([step(x) for x in t])
    t_dec = np.array([0.0, 0.5, 1.0, 2.0, 3.0])
    c = np.array([9.0, 9.0, 0.0, 0.3, 0.3]) + np.interp(t_dec, t, a - b)
    m = measures.measure(step, {"t": t, "target": a, "position": b, "t_dec": t_dec, "c": c})
    assert m["final_position"] == 0.80
    # the last quarter of 7.5 s (1.875 s): the samples at 6.0, 6.5, 7.0 (0.83) and 7.5
    assert m["steady_state_error"] == pytest.approx((0.02 + 0.02 + 0.02 + 0.05) / 4)
    # decoded from after 0.5 s: the reads at 1, 2 and 3 s
    assert m["decode_rmse"] == pytest.approx(np.sqrt((0 + 0.09 + 0.09) / 3))


def test_the_defaults_are_the_papers_windows():
    t = np.arange(0.0, 50.0, 0.5)
    target = np.zeros_like(t)
    position = np.where(t < 40.0, 0.1, 0.3)        # 0.1 for the first 40 s, then 0.3
    assert measures.rmse(t, target, position) == pytest.approx(0.1)   # from 0, for 40 s
    assert measures.steady_state_error(t, target, position) == pytest.approx(0.3)  # last 5 s
    # the last 5 s of a record ending at 49.5 s start at 44.5 s: 0.1 before is not read
    tail = np.where(t < 44.5, 0.1, 0.3)
    assert measures.steady_state_error(t, target, tail) == pytest.approx(0.3)
    step = Step(0.3, 0.85, onset_s=1.0)
    a = np.array([step(x) for x in t])
    b = np.where(t < 41.0, a - 0.1, a - 0.5)
    m = measures.measure(step, {"t": t, "target": a, "position": b, "t_dec": t[::2],
                                "c": np.interp(t[::2], t, a - b)})
    assert m["rmse"] == pytest.approx(0.1)          # 1 s to 41 s, not beyond


def test_measure_with_no_finite_decoded_value_and_a_long_trial():
    step = Step(0.3, 0.85, onset_s=1.0)
    t = np.arange(0.0, 30.0, 0.5)                 # 29.5 s long: the last 5 s, not t/4
    a = np.array([step(x) for x in t])
    b = np.where(t >= 24.0, a - 0.3, a)           # off from 24.0 s: inside 6 s, not 5 s
    b[-1] = a[-1] - 0.1
    t_dec = t[::4]
    m = measures.measure(step, {"t": t, "target": a, "position": b, "t_dec": t_dec,
                                "c": np.full(len(t_dec), np.nan)})
    assert math.isnan(m["decode_rmse"])
    # the last 5 s of a 29.5 s record: 24.5 .. 29.5, eleven samples
    assert m["steady_state_error"] == pytest.approx((10 * 0.3 + 0.1) / 11)
    short = np.arange(0.0, 8.0, 0.1)              # 7.9 s long: the last quarter, 1.975 s
    a2 = np.array([step(x) for x in short])
    b2 = np.where(short >= 6.45, a2 - 0.2, a2)    # off from 6.5 s: 15 of the 20 samples
    m2 = measures.measure(step, {"t": short, "target": a2, "position": b2,
                                 "t_dec": short[::6], "c": np.zeros(len(short[::6]))})
    inside = short >= short[-1] - short[-1] / 4
    assert m2["steady_state_error"] == pytest.approx(np.mean(np.abs(a2 - b2)[inside]))
    assert m2["steady_state_error"] == pytest.approx(15 * 0.2 / 20)
