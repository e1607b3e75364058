"""The PID study's protocol and its reading of stored trials (no simulation)."""
import numpy as np
import pytest

from relnet.control.settings import LoopSettings
from relnet.pid.terms import TERM_PARAMETER_SETS
from relnet.pid.study import (DISTURBANCES, GAINS, KD_PD, KP_PD, _made_with, drift,
                                    protocol, rows)


def test_the_protocol_covers_every_controller_disturbance_and_chip_once():
    specs = protocol(chips=3, trials=1)
    keys = [spec.key for spec in specs]
    assert len(keys) == len(set(keys)) == 3 * (7 * 4 + 3 + 2)
    for key, kind, settings, schedule in ((s.key, s.kind, s.settings, s.schedule)
                                          for s in specs):
        LoopSettings.from_json(settings)                      # every trial's settings are valid
        name, terms = settings["controller"], settings["terms"]
        for gain in ("ki", "kd"):
            if gain[1] in name:
                # the spiking D at Kp 150 has its own Kd
                at_kp_pd = gain == "kd" and terms == "spiking" and settings["kp"] == KP_PD
                assert settings[gain] == (KD_PD if at_kp_pd else GAINS[terms][gain])
            else:
                assert gain not in settings
        if kind == "hold":
            assert schedule == {"level": 0.5} and name in ("p", "pi")
    offsets = [s.settings for s in specs if s.settings.get("disturbance_deg_s")]
    assert len(offsets) == 3 * 7 and all(s["disturbance_deg_s"] == 10.0 for s in offsets)


def test_a_spiking_terms_trial_records_the_populations_it_was_made_with(monkeypatch):
    pd = {"terms": "spiking", "controller": "pd"}
    first = _made_with(pd)["made_with"]["terms"]
    assert _made_with({"terms": "spiking", "controller": "p"}) == {}
    assert _made_with({"terms": "reference", "controller": "pd"}) == {}
    monkeypatch.setitem(TERM_PARAMETER_SETS["lagged"], "Iw_fast_exc", "5 pA")
    assert _made_with(pd)["made_with"]["terms"] != first


def test_drift_is_the_largest_excursion_after_the_settling_second(tmp_path):
    (tmp_path / "pid").mkdir()
    t = np.arange(0, 31, 0.02)
    position = 0.5 + 0.01 * (t > 1.0) * np.sin(t) + 0.2 * (t < 0.5)
    np.savez(tmp_path / "pid" / "hold_x.npz", t=t, position=position, t_dec=t,
             i=0.1 * np.cos(t))
    moved, shift, i_range = drift(tmp_path / "pid", "hold_x")
    after = position[t >= 1.0]
    assert moved == pytest.approx(np.max(np.abs(after - after[0])))
    first, last = position[(t >= 1.0) & (t < 6.0)].mean(), position[t >= t[-1] - 5].mean()
    assert shift == pytest.approx(abs(last - first)) and shift < moved
    assert 0.0099 < moved <= 0.01 and i_range == pytest.approx(0.2, abs=1e-3)


def test_rows_group_trials_by_controller_disturbance_and_chip(tmp_path):
    (tmp_path / "pid").mkdir()
    t = np.linspace(0, 20, 2001)
    for key, rest in (("a", 0.80), ("b", 0.83), ("c", 0.87)):
        position = np.where(t < 14, 0.3, rest)       # at rest from 14 s, in the last 5 s
        np.savez(tmp_path / "pid" / f"{key}.npz", t=t, target=np.full_like(t, 0.85),
                 position=position)
    base = {"controller": "pi", "terms": "spiking", "kp": 100.0, "chip_seed": 2}
    results = {
        "a": {"experiment": "step", "settings": {**base, "disturbance_deg_s": 10.0},
              "steady_state_error": 0.01, "overshoot": 0.1, "rise_time_s": 0.9, "rmse": 0.1},
        "b": {"experiment": "step", "settings": {**base, "disturbance_deg_s": 10.0},
              "steady_state_error": 0.03, "overshoot": None, "rise_time_s": 0.8, "rmse": 0.2},
        "c": {"experiment": "step", "settings": dict(base),
              "steady_state_error": 0.02, "overshoot": 0.2, "rise_time_s": 1.0, "rmse": 0.3}}
    got = rows(results, tmp_path)
    assert got[("step", "pi", "spiking", "offset", 100.0, 2)] == pytest.approx(
        {"sse": 0.02, "overshoot": 0.1, "rise": 0.85, "rmse": 0.15, "signed": 0.035})
    assert got[("step", "pi", "spiking", "none", 100.0, 2)]["signed"] == pytest.approx(-0.02)
    assert got[("step", "pi", "spiking", "none", 100.0, 2)]["sse"] == 0.02
    assert set(DISTURBANCES) == {"none", "offset", "load", "friction"}
