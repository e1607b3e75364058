"""The reduced loop: an integrator with the speed limit, a lag and noise, and the floor
of the RMSE, against answers known by hand."""
import math

import numpy as np
import pytest

from relnet.control.reduced import ReducedLoop, fit_lag, fit_scale, rmse_floor, simulate
from relnet.control.schedules import Step
from relnet.errors import UsageError

STEP = Step(0.3, 0.85, onset_s=1.0)
V_MAX = 100.0 / 110.0                  # normalised positions per second


def test_without_lag_the_head_never_overshoots_and_never_beats_the_speed_limit():
    series, m = simulate(STEP, ReducedLoop(kp=150, lag_s=0.0), 10.0)
    assert m["overshoot"] == 0.0 and m["steady_state_error"] < 1e-3
    speed = np.abs(np.diff(series["position"])) / 0.02
    assert speed.max() <= V_MAX + 1e-9 and speed.max() > 0.99 * V_MAX


def test_rise_time_falls_with_kp_and_a_longer_lag_overshoots_more():
    rises = [simulate(STEP, ReducedLoop(kp=kp, lag_s=0.1), 8.0)[1]["rise_time_s"]
             for kp in (50, 100, 150)]
    assert rises[0] > rises[1] > rises[2]
    short = simulate(STEP, ReducedLoop(kp=150, lag_s=0.1), 8.0)[1]["overshoot"]
    long = simulate(STEP, ReducedLoop(kp=150, lag_s=0.3), 8.0)[1]["overshoot"]
    assert long > short + 0.1


def test_the_fitted_scale_gives_the_rise_time_asked():
    scale = fit_scale(STEP, ReducedLoop(kp=50, lag_s=0.1), 1.92)
    rise = simulate(STEP, ReducedLoop(kp=50, lag_s=0.1, scale_deg_s=scale), 8.0)[1]
    assert abs(rise["rise_time_s"] - 1.92) <= 0.03


def test_the_lag_fitted_to_rise_times_made_with_a_known_lag_is_that_lag():
    made = {kp: simulate(STEP, ReducedLoop(kp=kp, lag_s=0.24, scale_deg_s=2.0), 8.0)[1][
        "rise_time_s"] for kp in (50, 100, 150)}
    lag, scale, model, miss = fit_lag(STEP, made, ReducedLoop(),
                                      lags=np.arange(0.12, 0.37, 0.06))
    assert lag == pytest.approx(0.24, abs=1e-9) and miss < 0.03


def test_the_rmse_floor_is_the_integral_worked_out_by_hand():
    step, rise, window = 0.55, 1.92, 40.0
    tail = 0.1 * step
    squares = ((step ** 3 - tail ** 3) / (3 * V_MAX)          # at the speed limit to 90 %
               + tail ** 2 * (rise - 0.9 * step / V_MAX)      # held just below 90 %
               + tail ** 3 / (3 * V_MAX))                     # the last 10 % at the limit
    assert rmse_floor(0.3, 0.85, rise, window) == pytest.approx(
        math.sqrt(squares / window), rel=2e-3)
    # a smaller step has a smaller floor; the paper's 0.0228 needs one of about 0.2
    assert rmse_floor(0.3, 0.5, rise, window) < 0.0228 < rmse_floor(0.3, 0.85, rise, window)


def test_decode_noise_is_seeded():
    a = simulate(STEP, ReducedLoop(kp=100, noise=0.05, seed=3), 4.0)[0]["position"]
    b = simulate(STEP, ReducedLoop(kp=100, noise=0.05, seed=3), 4.0)[0]["position"]
    c = simulate(STEP, ReducedLoop(kp=100, noise=0.05, seed=4), 4.0)[0]["position"]
    assert np.array_equal(a, b) and not np.array_equal(a, c)


@pytest.mark.parametrize("field,value", [("lag_s", -0.1), ("noise", float("nan")),
                                         ("kp", 0.0)])
def test_bad_values_are_refused(field, value):
    with pytest.raises(UsageError):
        ReducedLoop(**{field: value})
