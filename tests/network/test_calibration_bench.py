"""The calibration's bench measures many configurations side by side: each copy is the
chip (its neurons' parameters, mismatch included), with its configuration's weights
and drive, and answers as the chip measured alone does."""
import numpy as np
import pytest
from tqdm import tqdm

from relnet.chip.model import load_model
from relnet.network.builder import build
from relnet.network.calibration import CalibrationSettings
from relnet.network.calibration_bench import Bench
from relnet.network.calibration_record import hidden_projections
from relnet.network.relational import RelationalConfig
from relnet.network.run_chip import placed_netlist

CHIP = 2


@pytest.fixture(scope="module")
def bench(dynapse1):
    netlist = placed_netlist(dynapse1, RelationalConfig(n=8))
    cfg = CalibrationSettings(duration_s=0.4, settle_s=0.1)
    return Bench(netlist, dynapse1, CHIP, cfg, 0.1, load_model(None), tqdm(disable=True))


def weights(bench, ma, mb):
    return [(r[role], m) for r in hidden_projections(bench.netlist).values()
            for role, m in (("a", ma), ("b", mb))]


def test_every_copy_has_the_chips_parameters_and_its_own_weights(bench, dynapse1):
    configs = [(weights(bench, 1, 3), "AB"), (weights(bench, 4, 0), "A")]
    copies = bench.copies(configs)
    chip = build(bench.netlist, dynapse1, seed=CHIP)
    size = copies.layout.neurons
    for pop, (full, start, n) in copies.layout.chip.items():
        for k in range(len(configs)):
            rows = slice(k * size + start, k * size + start + n)
            for key in ("Itau_mem", "Iw_fast_exc", "Cmem"):
                assert np.array_equal(getattr(copies.neurons, key)[rows],
                                      getattr(chip.neurons, key)[full:full + n]), (pop, key)
    assert set(copies.layout.chip) == {"A", "B", "H", "H2"}   # only what the configs touch
    inputs = next(s for s in copies.synapses if s.source is copies.generators)
    assert set(np.unique(inputs.multiplicity[:])) != {0.0}
    hidden = next(s for s in copies.synapses if s.source is copies.neurons)
    first = hidden.j[:] < size
    # copy 0 sets 1 and 3 CAM entries, copy 1 sets 4 and none
    assert sorted(set(hidden.multiplicity[:][first])) == [1.0, 3.0]
    assert sorted(set(hidden.multiplicity[:][~first])) == [0.0, 4.0]


def test_a_copy_answers_as_the_chip_measured_alone(bench):
    both = (weights(bench, 3, 3), "AB")
    alone = bench.count([both])[0]
    side_by_side = bench.count([(weights(bench, 0, 0), "AB"), both, (weights(bench, 4, 0), "B")])
    hidden = lambda hz: np.concatenate([bench.rates_of(p, hz) for p in ("H", "H2")])
    assert hidden(side_by_side[0]).max() == 0            # no weight: silent
    assert hidden(side_by_side[2]).max() == 0            # A's weight, B driven: silent
    assert bench.rates_of("B", side_by_side[2]).mean() > 10
    assert bench.rates_of("A", side_by_side[2]).max() == 0
    # the same configuration alone and beside others: other Poisson draws, same rates
    a, b = hidden(alone), hidden(side_by_side[1])
    assert a.mean() > 5
    assert abs(a.mean() - b.mean()) < 0.15 * a.mean()
    assert np.corrcoef(a, b)[0, 1] > 0.8                 # each neuron its own mismatch


def test_the_same_seed_gives_the_same_rates_with_or_without_a_second_process(bench,
                                                                             monkeypatch):
    from relnet.network import calibration_bench
    configs = [(weights(bench, m, 4 - m), "AB") for m in (1, 2, 3)]
    bench.calls = 0
    # side by side in a second process even on one core, where it would not fork
    monkeypatch.setattr(calibration_bench, "_can_fork", lambda: True)
    forked = bench.count(configs)
    monkeypatch.setattr(calibration_bench, "_can_fork", lambda: False)
    bench.calls = 0
    alone = bench.count(configs)
    assert all(np.array_equal(a, b) for a, b in zip(forked, alone))
    assert len({float(np.sum(r)) for r in alone}) == 3      # three settings, three answers


def test_a_failure_in_the_second_process_is_said(bench):
    from relnet.errors import SimulationError
    from relnet.network.calibration_bench import side_by_side

    def fails_in_a_child(k):
        if k:
            raise ValueError("no such weight")
        return k
    with pytest.raises(SimulationError, match="ValueError: no such weight"):
        side_by_side(fails_in_a_child, [(0,), (1,)])
