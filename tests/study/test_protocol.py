"""Readings of the step protocol: another step or RMSE window is marked in the trial's key
and settings, measured as asked, and kept out of the paper's figures."""
import numpy as np

from relnet.control.measures import measure
from relnet.control.schedules import Step
from relnet.study.experiments import protocol
from relnet.study.specs import Protocol
from relnet.study.trials import PAPERS_STEP, _reading


def test_another_reading_is_marked_in_key_settings_and_schedule():
    paper = protocol(Protocol("step", trials=1))
    other = protocol(Protocol("step", trials=1, step=(0.3, 0.469), rmse_window_s=10.0))
    assert [t.key + "_from0.3_to0.469_rmse10s" for t in paper] == [t.key for t in other]
    assert all(o.settings["rmse_window_s"] == 10.0 and "rmse_window_s" not in p.settings
               for o, p in zip(other, paper))
    assert all(t.schedule == {"start": 0.3, "end": 0.469} for t in other)
    assert all(t.schedule == {} for t in paper)


def test_the_rmse_is_taken_over_the_window_asked():
    # the head sits 0.2 below the target for the first 2 s after the onset, then on it
    t = np.arange(0.0, 20.0, 0.02)
    target = np.full_like(t, 0.85)
    position = np.where(t < 3.0, 0.65, 0.85)
    series = {"t": t, "target": target, "position": position,
              "t_dec": t[::3], "c": np.zeros(len(t[::3]))}
    step = Step(0.3, 0.85, onset_s=1.0)
    assert np.isclose(measure(step, series, rmse_window_s=4.0)["rmse"], 0.2 * np.sqrt(0.5))
    assert np.isclose(measure(step, series, rmse_window_s=2.0)["rmse"], 0.2)


def test_the_figures_draw_the_papers_reading_only():
    base = {"settings": {"kp": 50}, "schedule": {"kind": "step", "start": 0.3, "end": 0.85}}
    assert _reading(base, PAPERS_STEP)
    assert not _reading({**base, "schedule": {**base["schedule"], "end": 0.469}}, PAPERS_STEP)
    assert not _reading({**base, "settings": {"rmse_window_s": 10.0}}, PAPERS_STEP)
    assert _reading({"settings": {}, "schedule": {"kind": "dtp"}}, PAPERS_STEP)
