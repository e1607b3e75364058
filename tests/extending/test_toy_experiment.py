"""An experiment added from outside relnet: a ramp target, declared here and registered,
runs through ``relnet run``, the Python API, the protocol's stored trials and a
figure, with nothing in ``relnet/`` knowing it."""
import json
from dataclasses import dataclass

import numpy as np
import pytest

from relnet.cli.main import main
from relnet.control import schedules
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Experiment, make_schedule, register_experiment
from relnet.control.settings import LoopSettings
from relnet.errors import UsageError
from relnet.params import param


@dataclass
class Ramp:
    """0.3 until ``onset_s``, then rising at ``slope`` per second up to 0.8."""

    slope: float = param(0.1, "--slope", "how fast the target rises", unit="1/s",
                         low=0.0, low_open=True, high=10.0)
    onset_s: float = 0.5
    kind: str = "ramp"

    def __call__(self, t: float) -> float:
        return min(0.8, 0.3 + self.slope * max(0.0, t - self.onset_s))


@pytest.fixture
def ramp():
    """The ramp, registered for one test only."""
    register_experiment(Experiment("ramp", Ramp, 6.0, "a ramp target", script="ramp"))
    yield Ramp
    schedules.EXPERIMENTS.pop("ramp", None)


def test_the_loop_follows_the_ramp_commanding_its_velocity(ramp, ideal):
    """From the trajectories: while the target rises the head trails it, moving at the
    ramp's speed, and the mean command is the ramp's velocity (slope x 110 deg of
    range); then it rests on 0.8."""
    settings = LoopSettings(kp=100, duration_s=12.0, profile="ideal", seed=2)
    result = run_closed_loop(make_schedule("ramp", slope=0.1), settings, ideal,
                             progress=False)
    t, a, b = (result.series[k] for k in ("t", "target", "position"))
    rising = (t > 2.0) & (t < 4.5)
    assert 0.005 < float(np.mean(a[rising] - b[rising])) < 0.06
    t_dec, command = result.series["t_dec"], result.series["command"]
    during = (t_dec > 2.0) & (t_dec < 4.5)
    assert float(np.mean(command[during])) == pytest.approx(0.1 * 110.0, rel=0.2)
    slope = np.polyfit(t[rising], b[rising], 1)[0]        # the head's own speed
    assert slope == pytest.approx(0.1, rel=0.2)
    assert abs(np.mean(b[t > 10.0]) - 0.8) < 0.02
    assert np.isnan(result.measures["rise_time_s"])    # no step to rise on


def test_relnet_run_offers_it_with_its_schedules_option(ramp, capsys):
    assert main(["run", "ramp", "--profile", "ideal", "--quiet", "--json",
                 "--slope", "0.2", "--duration", "3"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["experiment"] == "ramp" and data["schedule"]["slope"] == 0.2
    assert data["settings"]["duration_s"] == 3.0
    assert main(["run", "ramp", "--profile", "ideal", "--quiet", "--slope", "0"]) == 2
    assert "--slope 0.0: a number above 0" in capsys.readouterr().err
    with pytest.raises(UsageError, match="unknown experiment 'ramp'"):
        schedules.EXPERIMENTS.pop("ramp")
        make_schedule("ramp")


def test_its_protocol_stores_resumes_and_draws_its_trials(ramp, tmp_path):
    from relnet.study.experiments import run_experiment
    from relnet.study.figures import fig_kp_sweep
    from relnet.study.specs import Protocol
    from relnet.study.trials import Selection
    p = Protocol("ramp", trials=1, profile="ideal", duration_s=4.0, calibrate=False)
    first = run_experiment(p, tmp_path, progress=False)
    # the Kp sweep and the tau sweep at Kp 150, as the step's
    assert len(first) == 5 and all(key.startswith("ramp_ideal_") for key in first)
    assert all((tmp_path / "ramp" / f"{key}.npz").exists() for key in first)
    again = run_experiment(p, tmp_path, progress=False)
    assert {k: r["wall_s"] for k, r in again.items()} == \
        {k: r["wall_s"] for k, r in first.items()}
    made = fig_kp_sweep(tmp_path, tmp_path / "figures", Selection("ideal"), "ramp")
    assert made.name == "ramp_kp.png" and made.stat().st_size > 10_000
