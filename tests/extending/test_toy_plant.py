"""A plant added from outside relnet: a first-order lag on the commanded velocity,
declared here and registered as its package's entry point would, runs through the
Python API, ``relnet run``, stored trials and a figure, with nothing in ``relnet/``
knowing it."""
import json
import math
from dataclasses import dataclass, replace
from importlib.metadata import EntryPoint
from typing import Any, Dict

import numpy as np
import pytest

from relnet.cli.main import main
from relnet.control import plant as plants
from relnet.control.closed_loop import run_closed_loop
from relnet.control.plant import Plant, PlantSettings, plant_names, register_plant
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.errors import UsageError
from relnet.params import param

#: degrees of yaw over the normalised range, as the rotor's
RANGE_DEG = 110.0


class LagPlant(Plant):
    """The head's velocity follows the command with a first-order lag ``lag_s``."""

    def __init__(self, start: float, lag_s: float) -> None:
        self.x, self.v, self.u, self.lag_s = start, 0.0, 0.0, lag_s

    def position(self) -> float:
        return self.x

    def command(self, velocity_deg_s: float) -> None:
        self.u = velocity_deg_s

    def advance(self, dt_s: float) -> None:
        # exact over dt for a held command: v relaxes to u, x integrates v
        decay = math.exp(-dt_s / self.lag_s)
        moved = self.u * dt_s + (self.v - self.u) * self.lag_s * (1 - decay)
        self.v = self.u + (self.v - self.u) * decay
        self.x = min(1.0, max(0.0, self.x + moved / RANGE_DEG))


@dataclass(frozen=True)
class Lag(PlantSettings):
    """A first-order lag: the toy plant's run parameters."""

    name = "lag"
    lag_s: float = param(0.3, "--lag", "the velocity's time constant", unit="s",
                         low=0.0, low_open=True, high=10.0, metavar="S")

    def make(self, start: float, schedule: Any) -> Plant:
        return LagPlant(start, self.lag_s)

    def notes(self) -> list:
        return [f"velocity lag {self.lag_s:g} s"]


@pytest.fixture
def lag():
    """The lag, registered for one test only."""
    register_plant(Lag)
    yield Lag
    plants._REGISTERED.pop(Lag.name, None)


def _rise(result: Any, level: float = 0.5) -> float:
    """When the head first covers ``level`` of the 0.3 -> 0.85 step after its onset."""
    t, b = result.series["t"], result.series["position"]
    return float(t[np.argmax(b >= 0.3 + level * 0.55)])


def test_the_lag_drives_the_loop_through_the_python_api(lag, ideal):
    """From its trajectory: the lagged head reaches the target and rises later than the
    rotor's by about its lag, and the run records the plant and its parameter."""
    step = Step(0.3, 0.85, onset_s=0.5)
    runs = {}
    for name, plant in (("rotor", "rotor"), ("lag", Lag(lag_s=0.4))):
        settings = LoopSettings(kp=100, duration_s=6.0, profile="ideal", seed=2, plant=plant)
        runs[name] = run_closed_loop(step, settings, ideal, progress=False)
    lagged = runs["lag"]
    assert lagged.settings["plant"] == "lag" and lagged.settings["lag_s"] == 0.4
    assert "friction_n_m" not in lagged.settings
    t, b = lagged.series["t"], lagged.series["position"]
    assert abs(np.mean(b[t >= 5.0]) - 0.85) < 0.03
    delay = _rise(lagged) - _rise(runs["rotor"])
    assert 0.15 < delay < 0.8, delay


def test_relnet_run_names_the_plant_and_takes_its_option(lag, capsys):
    assert main(["run", "step", "--profile", "ideal", "--duration", "3", "--quiet",
                 "--json", "--plant", "lag", "--lag", "0.2"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["settings"]["plant"] == "lag" and data["settings"]["lag_s"] == 0.2
    assert main(["run", "step", "--profile", "ideal", "--duration", "3", "--quiet",
                 "--plant", "lag"]) == 0
    assert "velocity lag 0.3 s" in capsys.readouterr().out


@pytest.mark.parametrize("argv, said", [
    (["--plant", "lag", "--friction", "0.1"], "--friction is an option of --plant rotor"),
    (["--lag", "0.2"], "--lag is an option of --plant lag, not of --plant rotor"),
    (["--plant", "lag", "--engine", "standalone"], "give --engine runtime"),
    (["--plant", "lag", "--lag", "0"], "--lag 0.0: a number above 0"),
    (["--plant", "arm"], "--plant 'arm': one of rotor, "),
])
def test_bad_plant_options_are_one_line_and_exit_2(lag, capsys, argv, said):
    assert main(["run", "step", "--profile", "ideal", "--duration", "1", "--quiet",
                 *argv]) == 2
    assert said in capsys.readouterr().err


def test_auto_runs_a_plant_without_equations_on_the_runtime_engine(lag):
    assert LoopSettings(plant="lag", engine="auto").resolved().engine == "runtime"
    assert LoopSettings(plant=Lag(), engine="auto", calibration="raw").plant.name == "lag"
    with pytest.raises(UsageError, match="give --engine runtime"):
        LoopSettings(plant="lag", engine="standalone")


def test_trials_of_the_lag_are_stored_resumed_and_drawn(lag, tmp_path):
    """The step protocol's Kp sweep on the lag: stored with the plant in their
    settings, not run again, and drawn by the step figure."""
    from relnet.study.experiments import protocol, task
    from relnet.study.figures import fig_step_kp
    from relnet.study.specs import Protocol
    from relnet.study.sweep import run_trials
    from relnet.study.trials import Selection
    specs = protocol(Protocol("step", trials=1, profile="ideal", tau_values=(),
                              duration_s=4.0, calibrate=False))
    specs = [replace(s, key=s.key + "_lag", settings={**s.settings, "plant": "lag",
                                                      "lag_s": 0.2}) for s in specs]
    results = tmp_path / "results"
    tasks = [task(s, results / "step") for s in specs]
    first = run_trials(tasks, results / "step", progress=False)
    stored = json.loads((results / "step" / f"{specs[0].key}.json").read_text())
    assert stored["settings"]["plant"] == "lag" and stored["settings"]["lag_s"] == 0.2
    again = run_trials(tasks, results / "step", progress=False)
    assert {k: r["wall_s"] for k, r in again.items()} == \
        {k: r["wall_s"] for k, r in first.items()}
    made = fig_step_kp(results, tmp_path / "figures", Selection("ideal"))
    assert made.exists() and made.stat().st_size > 10_000
    drawn = json.loads(made.with_suffix(".sources.json").read_text())
    assert len(drawn["results"]) == 3
    assert all(s.endswith("_lag.json") for s in drawn["results"])


def test_an_installed_package_declares_a_plant_by_entry_point(monkeypatch):
    """What a package's ``relnet.plants`` entry point names is a plant by that name,
    imported only when a run names it."""
    found = [EntryPoint("lagged", f"{__name__}:Lag", plants.GROUP)]
    monkeypatch.setattr(plants, "entry_points", lambda group: found if group == plants.GROUP
                        else [])
    plants._declared.cache_clear()
    try:
        assert plant_names()[0] == "rotor" and "lagged" in plant_names()
        assert plants.plant_class("lagged") is Lag
    finally:
        plants._REGISTERED.pop("lagged", None)
        plants._declared.cache_clear()


@dataclass(frozen=True)
class _NeverMade(PlantSettings):
    """A plant refused before it is made."""

    def make(self, start: float, schedule: Any) -> Plant:
        raise AssertionError("a refused plant was made")


def test_a_plant_may_not_take_a_flag_or_a_field_another_has():
    @dataclass(frozen=True)
    class Slippery(_NeverMade):
        name = "slippery"
        friction_n_m: float = param(0.0, "--slip", "friction again")

    with pytest.raises(TypeError, match="--slip already belong"):
        register_plant(Slippery)

    @dataclass(frozen=True)
    class Hiding(_NeverMade):
        name = "hiding"
        kp: float = param(1.0, "--hiding-kp", "a gain of its own")

    with pytest.raises(TypeError, match="its kp would hide the run's"):
        LoopSettings(plant=Hiding())


def _values(settings: LoopSettings) -> Dict[str, Any]:
    return settings.plant.values()


def test_the_rotors_parameters_are_its_own_and_read_back_from_a_record():
    """A run's JSON keeps the rotor's keys beside the run's, and reads back into the
    rotor; the PID study's flat settings still name them."""
    settings = LoopSettings.from_json({"friction_n_m": 0.05, "kp": 50.0})
    assert settings.plant.name == "rotor" and _values(settings)["friction_n_m"] == 0.05
    record = settings.to_json()
    assert record["plant"] == "rotor" and record["friction_n_m"] == 0.05
    assert LoopSettings.from_json(record).plant == settings.plant
    with pytest.raises(TypeError):
        LoopSettings(friction_n_m=0.05)


def test_two_plants_declaring_one_parameter_are_refused_naming_both(monkeypatch):
    """Every installed plant's parameters are its own (a field named as another plant's
    once took that plant's default), and a plant that repeats one is named."""
    from dataclasses import dataclass

    from relnet.control import plant as seam
    from relnet.params import PLANT, param
    seam.check_plants_apart()

    @dataclass(frozen=True)
    class Twin(PlantSettings):
        name = "twin"
        step_s: float = param(0.01, "--twin-step", "a step", unit="s", low=0.0,
                              low_open=True, high=1.0, stage=PLANT)

        def make(self, start, schedule):
            raise AssertionError("never made")
    monkeypatch.setitem(seam._REGISTERED, "twin", Twin)
    with pytest.raises(TypeError, match="plants 'gym' and 'twin' both declare step_s"):
        seam.check_plants_apart()
