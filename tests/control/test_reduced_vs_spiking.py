"""The reduced loop, given the lag measured from a spiking trial's own decoded error,
predicts that trial's rise time and overshoot (ideal chip, a short trace)."""
import numpy as np
import pytest

from relnet.control.closed_loop import run_closed_loop
from relnet.control.reduced import ReducedLoop, simulate
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.study.latency import best_lag

STEP = Step(0.3, 0.85, onset_s=1.0)


@pytest.mark.slow
@pytest.mark.parametrize("kp", [50.0, 150.0])
def test_the_reduced_loop_with_the_measured_lag_predicts_the_spiking_one(ideal, kp):
    settings = LoopSettings(kp=kp, tau_s=0.005, duration_s=6.0, profile="ideal")
    spiking = run_closed_loop(STEP, settings, ideal, progress=False)
    s = spiking.series
    lag, _ = best_lag(s["t_dec"], s["c"], s["t"], s["target"] - s["position"], 1.0, 6.0,
                      lags=np.arange(0.0, 0.5, 0.01))
    assert 0.08 <= lag <= 0.25                  # the network's own delay, about 0.1 s
    _, reduced = simulate(STEP, ReducedLoop(kp=kp, lag_s=lag), 6.0)
    measured = spiking.measures
    assert reduced["rise_time_s"] == pytest.approx(measured["rise_time_s"], rel=0.15)
    assert abs(reduced["overshoot"] - measured["overshoot"]) <= 0.05
