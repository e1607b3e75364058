"""The I and D populations: their netlist, their place on the chip, and what they compute
from C's spikes (an integral and a change of the error), measured open loop."""
import json

import numpy as np
import pytest
from brian2 import second, seed

from relnet.cli.main import main
from relnet.control.closed_loop import loop_network
from relnet.control.settings import LoopSettings
from relnet.errors import UsageError
from relnet.network.encoding import Encoder
from relnet.network.run_chip import placed_netlist
from relnet.network.relational import relational_netlist
from relnet.pid.extension import with_terms
from relnet.pid.readers import TERM_UNIT_HZ
from relnet.pid.terms import TermsConfig, add_terms, side_drive
from relnet.chip.profiles import load_profile


def test_each_side_reads_c_push_pull_with_a_baseline_and_a_cap():
    # n = 16: C neuron k is d = k - 15; + side: d + 2 entries, at most 5, |d| <= 9
    k, entries = side_drive(16, +1, 2, 5, 9)
    assert list(k - 15) == list(range(-1, 10))
    assert list(entries) == [1, 2, 3, 4] + [5] * 7
    k, entries = side_drive(16, -1, 2, 5, 9)
    assert list(k - 15) == list(range(-9, 2))
    assert list(entries) == [5] * 7 + [4, 3, 2, 1]
    # the difference of the sides is 2 d across the bump's centre
    pos = dict(zip(*side_drive(16, +1, 2, 5, 9)))
    neg = dict(zip(*side_drive(16, -1, 2, 5, 9)))
    for d in (-1, 0, 1):
        assert pos[15 + d] - neg[15 + d] == 2 * d


D_POPS = ["E_pos", "E_neg", "L_pos", "L_neg"]


@pytest.mark.parametrize("controller, added", [
    ("p", []), ("pi", ["I_pos", "I_neg"]), ("pd", D_POPS),
    ("pid", ["I_pos", "I_neg", *D_POPS])])
def test_a_controller_adds_its_populations_and_keeps_the_netlist_name(controller, added):
    base = relational_netlist()
    net = add_terms(relational_netlist(), 16, TermsConfig(controller=controller))
    names = [p.name for p in net.populations]
    assert names[:len(base.populations)] == [p.name for p in base.populations]
    assert names[len(base.populations):] == added
    assert net.name == base.name                  # a calibration of it still applies
    for name in added:
        assert net.population(name).size == (8 if name.startswith("I") else TermsConfig().e_size)


def test_the_relational_network_keeps_its_cores_with_the_terms():
    profile = load_profile("dynapse1_mm10")
    p = placed_netlist(profile)
    pid = with_terms(placed_netlist(profile), profile, TermsConfig(controller="pid"))
    for name, entries in p.placement.items():
        assert pid.placement[name] == entries
    cores = {(e.chip, e.core) for name in ("I_pos", "I_neg", *D_POPS)
             for e in pid.placement[name]}
    used = {(e.chip, e.core) for entries in p.placement.values() for e in entries}
    assert cores and not cores & used             # biases of their own


def test_relnet_check_places_and_reports_the_pid_populations(capsys):
    assert main(["check", "--controller", "pid", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["ok"] and report["violations"] == []
    assert report["neurons"] == 1106 + 2 * 8 + 4 * TermsConfig().e_size
    assert report["max_fan_in"] <= 64


def test_an_unknown_controller_is_refused():
    with pytest.raises(UsageError, match="one of p, pi, pd, pid"):
        TermsConfig(controller="pdq")
    assert main(["check", "--controller", "pdq"]) == 2


def test_the_e_layer_is_a_thermometer_of_c():
    net = add_terms(relational_netlist(), 16, TermsConfig(controller="pd"))
    proj = next(p for p in net.projections if p.post == "E_pos")
    # E_pos neuron m reads every C neuron at d = k - 15 >= m, 3 entries each
    for m in range(5):
        assert sorted(proj.pre_idx[proj.post_idx == m] - 15) == list(range(m, 16))
    assert set(proj.multiplicity) == {3.0}
    assert sorted(set(proj.post_idx)) == list(range(TermsConfig().e_size))
    copy = next(p for p in net.projections if p.post == "L_neg")
    assert copy.pre == "E_neg" and list(copy.pre_idx) == list(copy.post_idx) == list(
        range(TermsConfig().e_size))


def _rates(built, names, seconds):
    n0 = len(built.spikes.i_)
    built.network.run(seconds * second)
    i = np.asarray(built.spikes.i_[n0:])
    return {nm: ((i >= built.neuron_slices[nm].start) & (i < built.neuron_slices[nm].stop)).sum()
            / seconds / (built.neuron_slices[nm].stop - built.neuron_slices[nm].start)
            for nm in names}


@pytest.mark.slow
def test_the_populations_integrate_the_error_and_see_it_change():
    """Open loop on the ideal chip, from spikes: a positive error held for 2 s moves the
    I sides' rate difference up and keeps it there after the error is gone; a negative
    one brings it down; while the error grows, E (C read as a rate) leads its lagged
    copy L, and once it is held they agree."""
    built = loop_network(LoopSettings(profile="ideal", calibration="raw", controller="pid"))
    seed(3)
    encoder = Encoder(built, 16, 250.0)
    names = ["I_pos", "I_neg", *D_POPS]

    def hold(e, seconds):
        encoder.set(0.5 + e / 2, 0.5 - e / 2)
        encoder.apply()
        return _rates(built, names, seconds)

    hold(0.0, 1.0)
    rest = hold(0.0, 0.5)
    ramp = [hold(e, 0.06) for e in np.linspace(0.02, 0.3, 10)]
    # the second half of the ramp: L has fallen behind E by then
    rising = {k: np.mean([r[k] for r in ramp[5:]]) for k in names}
    # "up" is the held error's D term: read after four of L's lags (0.4 s), so that the
    # step's own transient, which is the D response and is read as "rising", is not in it
    hold(0.3, 0.4)
    up = hold(0.3, 1.0)
    held = hold(0.0, 0.5)
    hold(-0.3, 1.5)
    down = hold(-0.3, 0.5)
    diff = {k: v["I_pos"] - v["I_neg"] for k, v in
            (("rest", rest), ("up", up), ("held", held), ("down", down))}
    assert diff["up"] > diff["rest"] + 30
    assert diff["held"] > diff["rest"] + 30       # it remembers
    assert diff["down"] < diff["rest"] - 30
    # the D term in its units (each population's mean rate over the unit): E leads L
    # by the ramp times L's lag, so the ramp of 0.47/s reads as a clear positive D, and
    # the held error as one under half of it
    d = {k: (v["E_pos"] - v["E_neg"] - v["L_pos"] + v["L_neg"]) / TERM_UNIT_HZ["d"]
         for k, v in (("rising", rising), ("up", up))}
    # measured 0.24 units (9.6 Hz at TERM_UNIT_HZ 40). The former 40 Hz bound was the
    # 94 ms lag's, whose D read 2 units; the 0.19 s lag halves the unit's rate per
    # error rate. 0.15 units keeps a margin of 1.6 and fails a D population that does
    # not see the ramp (0 units)
    assert d["rising"] > 0.15, rising
    assert abs(d["up"]) < d["rising"] / 2, up
