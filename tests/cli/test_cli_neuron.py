"""``relnet neuron``: JSON fields, the table, the plot, and bad --set values."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from relnet.chip.profiles import DEFAULT_PROFILE
from relnet.cli.main import main


@pytest.fixture(scope="module")
def neuron_json(tmp_path_factory):
    # the console script sits beside the interpreter of the environment under test
    beside = Path(sys.executable).with_name("relnet")
    exe = str(beside) if beside.exists() else shutil.which("relnet")
    assert exe, "the relnet console command is not installed"
    plot = tmp_path_factory.mktemp("plot") / "neuron.png"
    out = subprocess.run([exe, "neuron", "--json", "--plot", str(plot)], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out), plot


@pytest.mark.slow
def test_neuron_json_has_the_documented_fields(neuron_json):
    data, _ = neuron_json
    for key in ("profile", "fi", "refractory_s", "max_rate_hz", "synapses"):
        assert key in data
    assert data["profile"] == DEFAULT_PROFILE and data["model"] == "relnet.chip.equations"
    assert all(len(pair) == 2 for pair in data["fi"])
    assert set(data["synapses"]) == {"fast_exc", "slow_exc", "sub_inh", "shunt_inh"}
    for r in data["synapses"].values():
        assert {"tau_expected_s", "tau_measured_s", "peak_amp"} <= set(r)
        assert r["tau_measured_s"] > 0


@pytest.mark.slow
def test_neuron_plot_is_written(neuron_json):
    _, plot = neuron_json
    assert plot.stat().st_size > 10_000
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("args,words", [
    (["--set", "Itau_nope=10pA"], ["unknown parameter", "Itau_nope"]),
    (["--set", "Itau_mem=10pF"], ["Itau_mem", "expected amp"]),
    (["--set", "Itau_mem"], ["NAME=VALUE"]),
    (["--set", "Iw_fast_exc=-3pA"], ["negative"]),
    (["--set", "Itau_slow_exc=0.3pA"], ["Itau_slow_exc", "leakage floor", "0.5 pA"]),
    (["--set", "Iw_fast_exc=0.02pA"], ["Iw_fast_exc", "no bias code", "fine 0"]),
    (["--dt", "0"], ["--dt"]),
    (["--profile", "nochip"], ["nochip"]),
])
def test_bad_input_exits_2_with_a_message_naming_it(capsys, args, words):
    assert main(["neuron", *args]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    for word in words:
        assert word in err
