"""A user's equations: loaded from a file, a string or a module, refused when broken,
and run in place of the shipped ones."""
import numpy as np
import pytest

from relnet.chip.characterise import fi_curve
from relnet.chip.model import DEFAULT_MODEL, load_model
from relnet.cli.main import main
from relnet.errors import UsageError

LEAK = ("B_leak = 1 + (Iahp - Ia) / Itau_mem : 1", "B_leak = 1 + Iahp / Itau_mem : 1")


def _file(tmp_path, body):
    path = tmp_path / "my_neuron.py"
    path.write_text(body)
    return path


def test_a_model_file_replaces_only_what_it_sets(tmp_path):
    path = _file(tmp_path, "from relnet.chip.equations import NEURON_EQUATIONS\n"
                           f"NEURON_EQUATIONS = NEURON_EQUATIONS.replace({LEAK[0]!r}, "
                           f"{LEAK[1]!r})\n")
    model = load_model(str(path))
    assert LEAK[1] in model.equations and LEAK[0] not in model.equations
    assert model.threshold == DEFAULT_MODEL.threshold and model.reset == DEFAULT_MODEL.reset
    assert model.source == str(path) and model.digest != DEFAULT_MODEL.digest
    assert load_model(None) is DEFAULT_MODEL and DEFAULT_MODEL.is_default


@pytest.mark.parametrize("body,words", [
    ("NEURON_EQUATIONS = 3\n", ["NEURON_EQUATIONS", "must be a str", "int"]),
    ("DERIVED = {'rate_mem': 1}\n", ["DERIVED", "expression strings"]),
    ("NEURON_EQUATIONS = 'dImem/dt = = 1 : amp'\n", ["do not parse"]),
    ("raise RuntimeError('boom')\n", ["running it failed", "boom"]),
    ("def f(:\n", ["line 1"]),
])
def test_a_broken_model_file_is_refused_naming_file_and_name(tmp_path, body, words):
    path = _file(tmp_path, body)
    with pytest.raises(UsageError) as err:
        load_model(str(path))
    assert str(path) in str(err.value)
    for word in words:
        assert word in str(err.value)


def test_a_missing_model_file_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["neuron", "--model", str(tmp_path / "nope.py")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nope.py" in err and "no such file" in err


@pytest.mark.slow
def test_a_model_changes_what_the_neuron_does(dynapse1):
    currents = np.array([50e-12, 200e-12, 1e-9])
    shipped = fi_curve(dynapse1, currents=currents, duration_s=0.5)
    # no positive feedback at all: the upswing is slower, so the neuron fires less
    flat = DEFAULT_MODEL.equations.replace(
        "Ia = Iagain / (1 + exp(-(Imem - Iath) / Ianorm)) : amp", "Ia = 0 * amp : amp")
    mine = fi_curve(dynapse1, currents=currents, duration_s=0.5, model=flat)
    assert shipped[-1] > 0
    assert np.all(mine <= shipped) and mine[-1] < 0.9 * shipped[-1]


@pytest.mark.slow
def test_relnet_neuron_runs_the_shipped_rockpool_model(capsys):
    import json
    assert main(["neuron", "--model", "rockpool", "--profile", "ideal", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["model"] == "rockpool" and data["fi"][-1][1] > 0
