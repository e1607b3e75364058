"""A controller term added from outside relnet: a constant bias term ``b = 1`` with its
gain ``--bias``, declared here and registered as its package's entry point would, runs
through the Python API, ``relnet run``, stored trials and a figure; the core's command
``scale (Kp c + sum of gain * term)`` adds it without naming it."""
import json
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import pytest

from relnet.cli.main import main
from relnet.control.closed_loop import run_closed_loop
from relnet.control.schedules import Step
from relnet.control.settings import LoopSettings
from relnet.network import extensions
from relnet.network.extensions import ControllerSettings, register_controller
from relnet.params import param


class ConstantTerm:
    """The term's reader on the runtime engine: 1 at every read."""

    def read(self, t: float, c: float) -> Dict[str, float]:
        return {"b": 1.0}


class BiasExtension:
    """What the core asks of the extension: no populations, nothing kept, one term."""

    def populations(self, netlist: Any, profile: Any, controller: str,
                    control: Optional[ControllerSettings] = None) -> Any:
        return netlist

    def kept(self, settings: Any, profile: Any, say: Any, fresh_process: bool,
             progress: bool) -> Any:
        return settings

    def runtime_terms(self, settings: Any, built: Any) -> Any:
        return ConstantTerm()


@dataclass(frozen=True)
class Bias(ControllerSettings):
    """The bias controller's one parameter: the gain of the constant term."""

    extension = f"{__name__}:EXTENSION"
    bias_gain: float = param(0.0, "--bias", "the constant term's gain", low=-100.0,
                             high=100.0)

    def term_names(self, controller: str) -> Tuple[str, ...]:
        return ("b",)

    def gains(self, controller: str) -> Dict[str, float]:
        return {"b": self.bias_gain}

    def runtime_only(self) -> bool:
        return True                     # the compiled engine has no reader for it

    def notes(self, controller: str) -> List[str]:
        return [f"a constant term, gain {self.bias_gain:g}"]

    def suffix(self, controller: str) -> str:
        return f"_b{self.bias_gain:g}"


EXTENSION = BiasExtension()


@pytest.fixture
def bias():
    """The bias controller, registered for one test only."""
    register_controller("bias", Bias)
    yield Bias
    extensions._REGISTERED.pop("bias", None)


def test_the_term_moves_the_p_loops_rest_by_its_gain_over_kp(bias, ideal):
    """From the trajectory: the command is scale (Kp c + kb), so the loop rests where
    c = -kb / Kp, kb / Kp above the target, and the run records the term."""
    step = Step(0.3, 0.6, onset_s=0.5)
    rests = {}
    for kb in (0.0, 5.0):
        settings = LoopSettings(kp=100, duration_s=8.0, profile="ideal", seed=3,
                                controller="bias", control=Bias(bias_gain=kb))
        result = run_closed_loop(step, settings, ideal, progress=False)
        t, b = result.series["t"], result.series["position"]
        rests[kb] = float(np.mean(b[t >= 5.0]))
        assert result.settings["controller"] == "bias"
        assert result.settings["bias_gain"] == kb
        assert np.all(result.series["b"] == 1.0)
    assert rests[5.0] - rests[0.0] == pytest.approx(5.0 / 100, abs=0.015)


def test_relnet_run_takes_the_terms_option_and_says_it(bias, capsys):
    assert main(["run", "step", "--profile", "ideal", "--duration", "2", "--quiet",
                 "--json", "--controller", "bias", "--bias", "3"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["settings"]["controller"] == "bias" and data["settings"]["bias_gain"] == 3.0
    assert main(["run", "step", "--profile", "ideal", "--duration", "2", "--quiet",
                 "--controller", "bias", "--bias", "3"]) == 0
    assert "a constant term, gain 3" in capsys.readouterr().out
    assert main(["run", "step", "--profile", "ideal", "--duration", "1", "--quiet",
                 "--bias", "3"]) == 2
    assert "--bias is an option of --controller bias, not of --controller p" in \
        capsys.readouterr().err
    assert main(["run", "step", "--profile", "ideal", "--duration", "1", "--quiet",
                 "--controller", "bias", "--ki", "3"]) == 2
    assert "--ki is an option of --controller pd, pi, pid" in capsys.readouterr().err
    assert main(["run", "step", "--profile", "ideal", "--duration", "1", "--quiet",
                 "--controller", "bias", "--engine", "standalone"]) == 2
    assert "give --engine runtime" in capsys.readouterr().err


def test_trials_with_the_term_are_stored_resumed_and_drawn(bias, tmp_path):
    """The step protocol's Kp sweep with the term: its fields in the trials' settings
    and its suffix in their keys, not run again, drawn by the step figure."""
    from relnet.study.experiments import run_experiment
    from relnet.study.figures import fig_step_kp
    from relnet.study.specs import Protocol
    from relnet.study.trials import Selection
    p = Protocol("step", trials=1, profile="ideal", tau_values=(), duration_s=4.0,
                 calibrate=False, controller={"controller": "bias", "bias_gain": 2.0})
    first = run_experiment(p, tmp_path, progress=False)
    assert all(key.endswith("_bias_b2") for key in first)
    stored = json.loads(next((tmp_path / "step").glob("*.json")).read_text())
    assert stored["settings"]["controller"] == "bias"
    assert stored["settings"]["bias_gain"] == 2.0
    again = run_experiment(p, tmp_path, progress=False)
    assert {k: r["wall_s"] for k, r in again.items()} == \
        {k: r["wall_s"] for k, r in first.items()}
    made = fig_step_kp(tmp_path, tmp_path / "figures", Selection("ideal"))
    assert made.exists() and made.stat().st_size > 10_000


def test_a_term_settings_class_must_name_its_extension():
    @dataclass(frozen=True)
    class Nameless(ControllerSettings):
        def term_names(self, controller: str) -> Tuple[str, ...]:
            return ()

        def gains(self, controller: str) -> Dict[str, float]:
            return {}

    with pytest.raises(TypeError, match="names its extension"):
        register_controller("nameless", Nameless)
