"""The relational network: its netlist, its Brian2 build, encoding and decoding."""
import json

import numpy as np
import pytest
from brian2 import NeuronGroup, PoissonGroup, Synapses, amp

from relnet.cli.main import main
from relnet.control.openloop import run_openloop
from relnet.control.settings import OpenLoopSettings
from relnet.errors import UsageError
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.encoding import TraceDecoder, centre_of_mass, gaussian_rates, neuron_value
from relnet.network.relational import COUNTER_MEASURES, RelationalConfig, relational_netlist


def test_base_network_has_the_papers_1090_neurons():
    net = relational_netlist(RelationalConfig(without=("direction",)))
    sizes = {p.name: p.size for p in net.populations if p.kind != "input"}
    assert sizes == {"A": 16, "B": 16, "A_inh": 1, "B_inh": 1, "H": 256, "Hp": 256,
                     "H2": 256, "H2p": 256, "C": 31, "C_inh": 1}
    assert net.neurons == 1090 and net.inputs == 32
    assert relational_netlist().neurons == 1090 + 16


def test_n_is_a_parameter():
    net = relational_netlist(RelationalConfig(n=8, without=("direction",)))
    assert net.population("H").size == 64 and net.population("C").size == 15


@pytest.mark.parametrize("measure", COUNTER_MEASURES)
def test_each_counter_measure_can_be_switched_off(measure):
    full, ablated = relational_netlist(), relational_netlist(RelationalConfig(without=(measure,)))
    labels = lambda n: {p.label for p in n.projections}
    pops = lambda n: {p.name for p in n.populations}
    gone = {"twin": "H2", "hprime": "Hp", "direction": "D_pp"}
    if measure in gone:
        assert gone[measure] in pops(full) and gone[measure] not in pops(ablated)
    else:   # lateral excitation: fewer recurrent pairs, same populations
        label = "H self+lateral" if measure == "lateral_h" else "C self+lateral"
        size = lambda n: next(len(p.pre_idx) for p in n.projections if p.label == label)
        assert size(ablated) < size(full) and pops(ablated) == pops(full)
    assert labels(ablated) <= labels(full)


def test_wiring_follows_the_paper():
    net = relational_netlist()
    by = {p.label: p for p in net.projections}
    a_h = by["A->H (columns)"]
    # A neuron i drives column i: H index j*n + i
    assert set(a_h.post_idx[a_h.pre_idx == 3] % 16) == {3}
    h_c = by["H->C (diagonals)"]
    i, j = h_c.pre_idx % 16, h_c.pre_idx // 16
    assert np.array_equal(h_c.post_idx, i - j + 15)
    hp = by["Hp->H (row, column, anti-diagonal)"]
    src, dst = hp.pre_idx, hp.post_idx
    same_row = src // 16 == dst // 16
    same_col = src % 16 == dst % 16
    anti = (src // 16 + src % 16) == (dst // 16 + dst % 16)
    assert np.all(same_row | same_col | anti) and not np.any(src == dst)
    lat = by["H self+lateral"]
    off = lat.pre_idx != lat.post_idx
    step = lat.post_idx[off] - lat.pre_idx[off]
    assert np.all(np.isin(step, [1, -1, 16, -16]))                   # 4 nearest neighbours
    sideways = np.abs(step) == 1
    assert np.all(lat.pre_idx[off][sideways] // 16 == lat.post_idx[off][sideways] // 16)
    assert np.all(lat.multiplicity[off] == 3 * lat.multiplicity[~off][0])   # 1 : 3


def test_build_is_a_handful_of_brian_objects(dynapse1):
    net = relational_netlist()
    net.placement = place(net, dynapse1)
    built = build(net, dynapse1, seed=4)
    kinds = [type(o) for o in built.network.objects]
    assert kinds.count(NeuronGroup) == 1 and kinds.count(PoissonGroup) == 1
    assert kinds.count(Synapses) == 2              # one per source: chip, generators
    assert built.brian_objects() == 5
    # each core's parameter set reaches its neurons (with mismatch around it)
    h = np.asarray(built.views["H"].Iw_fast_exc / amp)
    c = np.asarray(built.views["C"].Iw_fast_exc / amp)
    hidden = net.parameter_sets["hidden"]["Iw_fast_exc"]
    output = net.parameter_sets["output"]["Iw_fast_exc"]
    assert abs(h.mean() / hidden - 1) < 0.05 and abs(c.mean() / output - 1) < 0.15
    assert h.std() > 0
    total = sum(len(s) for s in built.network.objects if isinstance(s, Synapses))
    assert total == sum(len(p.pre_idx) for p in net.projections)


def test_gaussian_rates_follow_eq1():
    rates = gaussian_rates(0.3, 16)
    assert rates.argmax() == 4 or rates.argmax() == 5
    assert rates.max() <= 250 and np.isclose(gaussian_rates(1.0, 16)[15], 250)
    assert np.isclose(gaussian_rates(0.0, 16)[1], 250 * np.exp(-0.5))
    with pytest.raises(UsageError):
        gaussian_rates(1.2, 16)


def test_centre_of_mass_eq3():
    traces = np.zeros(31)
    traces[15] = 1
    assert centre_of_mass(traces) == 0
    traces[:] = 0
    traces[23], traces[24] = 1, 1
    assert np.isclose(centre_of_mass(traces), neuron_value(23.5, 16))
    assert np.isnan(centre_of_mass(np.zeros(31)))


class _FakeMonitor:
    def __init__(self):
        self.i_, self.t_ = np.array([], int), np.array([])


def test_trace_decoder_is_eq2_from_spikes_only():
    mon = _FakeMonitor()
    dec = TraceDecoder(mon, slice(100, 131), tau_s=0.5)
    mon.i_ = np.array([115, 3, 115, 120])     # neuron 3 is not in C: ignored
    mon.t_ = np.array([0.01, 0.02, 0.03, 0.05])
    dec.read(0.06)
    expected15 = np.exp(-0.05 / 0.5) + np.exp(-0.03 / 0.5)
    assert np.isclose(dec.traces[15], expected15)
    assert np.isclose(dec.traces[20], np.exp(-0.01 / 0.5))
    dec.read(0.12)
    assert np.isclose(dec.traces[15], expected15 * np.exp(-0.06 / 0.5))
    assert dec.traces.sum() == pytest.approx((expected15 + np.exp(-0.01 / 0.5)) * np.exp(-0.12))


def test_paper_trace_rule_decays_by_the_time_since_each_neurons_last_spike():
    """Eq. 2 read literally: E += spikes, then E *= exp(-(t - t_last)/tau) at every read,
    so a neuron that stopped firing fades faster than the exponential trace lets it."""
    mon = _FakeMonitor()
    paper = TraceDecoder(mon, slice(100, 131), tau_s=0.1, rule="paper")
    plain = TraceDecoder(mon, slice(100, 131), tau_s=0.1)
    mon.i_ = np.array([115, 115, 120])
    mon.t_ = np.array([0.01, 0.02, 0.05])
    paper.read(0.06)
    plain.read(0.06)
    assert np.isclose(paper.traces[15], 2 * np.exp(-0.4))       # last spike at 0.02
    assert np.isclose(paper.traces[20], np.exp(-0.1))
    paper.read(0.12)
    plain.read(0.12)
    assert np.isclose(paper.traces[15], 2 * np.exp(-0.4) * np.exp(-1.0))
    assert np.isclose(paper.traces[20], np.exp(-0.1) * np.exp(-0.7))
    assert np.isclose(plain.traces[15], np.exp(-1.1) + np.exp(-1.0))
    assert paper.traces[15] < plain.traces[15]
    with pytest.raises(UsageError, match="trace-rule"):
        TraceDecoder(mon, slice(100, 131), tau_s=0.1, rule="literal")


@pytest.fixture(scope="module")
def ideal_run(ideal):
    settings = OpenLoopSettings(profile="ideal", seed=3, hold_s=1.0)
    points = [(None, None), (0.3, 0.3), (0.85, 0.3), (0.3, 0.85)]
    return run_openloop(points, settings, ideal, progress=False)


def test_without_input_c_stays_silent(ideal_run):
    built = ideal_run.series["built"]
    c = built.neuron_slices["C"]
    t, i = np.asarray(built.spikes.t_), np.asarray(built.spikes.i_)
    in_c = (i >= c.start) & (i < c.stop)
    assert not np.any(in_c & (t < 1.0)), "C fired with every generator silent"
    assert not np.any(t < 1.0), "the chip fired with every generator silent"
    assert np.sum(in_c & (t > 1.0)) > 100, "C must answer once the inputs are on"


def test_decoded_c_is_a_minus_b_on_the_ideal_chip(ideal_run):
    for a, b, c in ideal_run.points[1:]:
        assert abs(c - (a - b)) <= 0.05, (a, b, c)


def test_c_winner_sits_on_the_a_minus_b_neuron(ideal_run):
    """Checked on the spikes of C, not on the decoder."""
    built = ideal_run.series["built"]
    c = built.neuron_slices["C"]
    t, i = np.asarray(built.spikes.t_), np.asarray(built.spikes.i_)
    for k, (a, b, _) in enumerate(ideal_run.points[1:], start=1):
        late = (t > k + 0.5) & (t <= k + 1.0) & (i >= c.start) & (i < c.stop)
        counts = np.bincount(i[late] - c.start, minlength=31)
        expected = (a - b) * 15 + 15
        assert abs(counts.argmax() - expected) <= 1.0, (a, b, counts)


def test_cli_openloop_json_and_bad_input(capsys, tmp_path):
    assert main(["run", "openloop", "--a", "0.5", "--b", "0.5", "--profile", "ideal",
                 "--hold", "0.5", "--quiet", "--json", "--save", str(tmp_path)]) == 0
    data = json.loads(capsys.readouterr().out)
    for key in ("rmse", "max_abs_err", "latency_s", "points"):
        assert key in data
    assert len(data["points"]) == 1 and len(data["points"][0]) == 3
    spikes = np.load(tmp_path / "spikes.npz")
    assert {"t_s", "index", "population", "population_names"} <= set(spikes.files)
    assert len(spikes["t_s"]) == len(spikes["population"]) > 0
    assert (tmp_path / "decoded.npz").exists()
    saved = json.loads((tmp_path / "openloop.json").read_text())
    assert saved["settings"]["profile"] == "ideal"
    for bad in (["--a", "1.5", "--b", "0.2"], ["--a", "0.5"], ["--grid", "1"],
                ["--a", "0.5", "--b", "0.5", "--hold", "-1"],
                ["--a", "0.5", "--b", "0.5", "--without", "magic"]):
        assert main(["run", "openloop", "--quiet", *bad]) == 2
        assert "error" in capsys.readouterr().err
