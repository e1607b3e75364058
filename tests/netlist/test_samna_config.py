"""The configuration as samna's own objects (relnet.netlist.samna_config): needs samna
0.7.1 (Python 3.10; ``pip install ".[test,samna]"``), skipped elsewhere."""
import json

import numpy as np
import pytest
from conftest import optional_package

samna = optional_package("samna")

from relnet.cli.main import main                                    # noqa: E402
from relnet.netlist import hardware_config as hc                    # noqa: E402
from relnet.netlist import samna_config                             # noqa: E402
from relnet.network.run_chip import placed_netlist                   # noqa: E402


@pytest.fixture(scope="module")
def written(dynapse1, tmp_path_factory):
    config = hc.to_config(placed_netlist(dynapse1), dynapse1)
    path = tmp_path_factory.mktemp("board") / "board.samna.json"
    samna_config.write(config, path)
    return config, path


def test_samnas_from_json_takes_it_back_entry_by_entry(written):
    """samna itself parses the file; every CAM entry, SRAM entry and bias in its objects
    is the placement's."""
    import samna.dynapse1 as d1
    config, path = written
    board = d1.Dynapse1Configuration()
    board.from_json(path.read_text())
    for core in config.cores:
        params = board.chips[core["chip"]].cores[core["core"]].parameter_group.param_map
        for name, (coarse, fine) in core["biases"].items():
            assert (params[name].coarse_value, params[name].fine_value) == (coarse, fine)
    for entry in config.neurons:
        neuron = board.chips[entry["chip"]].cores[entry["core"]].neurons[entry["neuron"]]
        cam = [[s.listen_core_id, s.listen_neuron_id, s.syn_type.name]
               for s in list(neuron.synapses)[:len(entry["cam"])]]
        assert cam == entry["cam"]
        used = [d for d in neuron.destinations if d.in_use]
        assert [[d.target_chip_id, d.core_mask] for d in used] == entry["sram"]
        assert all(d.virtual_core_id == entry["core"] for d in used)


def test_the_samna_file_reads_back_to_the_same_configuration(written, dynapse1):
    config, path = written
    back = samna_config.read(path)
    assert back.cores == config.cores and back.neurons == config.neurons
    assert back.inputs == config.inputs and back.layout == config.layout
    net = hc.to_netlist(back, dynapse1)
    want = hc.to_netlist(config, dynapse1)
    assert len(net.projections) == len(want.projections) > 0     # zip stops at the shorter
    for a, b in zip(net.projections, want.projections):
        assert (a.pre, a.post, a.synapse) == (b.pre, b.post, b.synapse)
        assert np.array_equal(a.pre_idx, b.pre_idx) and np.array_equal(a.multiplicity,
                                                                       b.multiplicity)


@pytest.mark.parametrize("chip", ["dynapse1", "dynapse2"])
def test_cli_writes_samna_by_default_and_checks_it_back(chip, tmp_path, capsys):
    """The relational network on DYNAP-SE1 (the default chip's family), the small
    two-core network on DYNAP-SE2."""
    given = []
    if chip == "dynapse2":
        from relnet.netlist import netlist as nl
        from test_hardware_config_se2 import small_netlist
        nl.save(small_netlist(), tmp_path / "small.json")
        given = ["--netlist", str(tmp_path / "small.json"), "--profile", "dynapse2"]
    out = tmp_path / "board.json"
    assert main(["export-config", "--out", str(out), "--json", *given]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["format"] == "samna" and out.is_file()
    assert samna_config.layout_path(out).is_file()
    assert main(["check", "--config", str(out), "--json", *given[2:]]) == 0
    assert json.loads(capsys.readouterr().out)["ok"]


@pytest.fixture(scope="module")
def written_se2(tmp_path_factory):
    from relnet.chip.profiles import load_profile
    from relnet.netlist.placement import place
    from test_hardware_config_se2 import small_netlist
    profile = load_profile("dynapse2")
    netlist = small_netlist()
    netlist.placement = place(netlist, profile)
    config = hc.to_config(netlist, profile)
    path = tmp_path_factory.mktemp("board") / "se2.samna.json"
    samna_config.write(config, path)
    return config, path, profile


def test_dynapse2_samnas_from_json_takes_it_back_entry_by_entry(written_se2):
    """Each CAM entry is the source's tag, dendrite and mask; each neuron's first
    destination reaches the FPGA, the next its target cores on the chip."""
    import samna.dynapse2 as d2
    config, path, _ = written_se2
    board = d2.Dynapse2Configuration()
    board.from_json(path.read_text())
    for core in config.cores:
        params = board.chips[core["chip"]].cores[core["core"]].parameters
        for name, (coarse, fine) in core["biases"].items():
            assert (params[name].coarse_value, params[name].fine_value) == (coarse, fine)
    for entry in config.neurons:
        neuron = board.chips[entry["chip"]].cores[entry["core"]].neurons[entry["neuron"]]
        used = [s for s in neuron.synapses if s.dendrite != d2.Dendrite.none]
        assert [[s.tag // 256, s.tag % 256, s.dendrite.name.upper(),
                 sum(b << j for j, b in enumerate(s.weight))] for s in used] == entry["cam"]
        monitor, *routes = [d for d in neuron.destinations if any(d.core)]
        tag = entry["core"] * 256 + entry["neuron"]
        assert (monitor.x_hop, monitor.y_hop, monitor.tag) == (-7, -7, tag)
        assert [[0, sum(b << k for k, b in enumerate(d.core))] for d in routes] == entry["sram"]
        assert all(d.tag == tag and (d.x_hop, d.y_hop) == (0, 0) for d in routes)


def test_dynapse2_samna_file_reads_back_to_the_same_network(written_se2):
    config, path, profile = written_se2
    back = samna_config.read(path)
    assert back.cores == config.cores and back.neurons == config.neurons
    assert back.inputs == config.inputs and back.layout == config.layout
    net, want = hc.to_netlist(back, profile), hc.to_netlist(config, profile)
    assert net.parameter_sets == want.parameter_sets
    for a, b in zip(net.projections, want.projections):
        assert (a.pre, a.post, a.synapse) == (b.pre, b.post, b.synapse)
        assert np.array_equal(a.pre_idx, b.pre_idx) and np.array_equal(a.multiplicity,
                                                                       b.multiplicity)
