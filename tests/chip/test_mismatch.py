"""Device mismatch: per neuron and circuit, sigma/mu from the profile, seeded."""
import numpy as np
import pytest
from brian2 import amp, farad, volt

from relnet.chip.equations import PARAMETERS, all_parameters
from relnet.chip.groups import make_neuron_group
from relnet.chip.mismatch import draw_factors

N = 1024


@pytest.mark.parametrize("family", ["currents", "capacitances"])
def test_measured_sigma_over_mu_matches_profile(dynapse1, family):
    group = make_neuron_group(N, dynapse1, seed=7, name=f"chip_{family}")
    unit = amp if family == "currents" else farad
    expected = dynapse1.mismatch[family]
    for name in PARAMETERS[family]:
        values = np.asarray(getattr(group, name) / unit)
        nominal = dynapse1.neuron[name]
        if nominal == 0:   # a disabled circuit (Iw_ahp = 0) stays disabled
            assert np.all(values == 0)
            continue
        cv = values.std() / values.mean()
        assert abs(cv - expected) <= 0.2 * expected, (name, cv)
        assert abs(values.mean() / nominal - 1) < 0.05
        assert values.min() > 0


def test_constants_are_never_mismatched(dynapse1):
    group = make_neuron_group(8, dynapse1, seed=3, name="consts")
    ns = group.namespace
    assert float(ns["Ut"] / volt) == dynapse1.constants["Ut"]
    assert ns["kappa"] == dynapse1.constants["kappa"]
    assert float(ns["I0"] / amp) == dynapse1.constants["I0"]
    for name in ("Ut", "kappa", "I0"):
        assert name not in all_parameters()


def test_same_seed_same_chip_other_seed_other_chip(dynapse1):
    a, b, c = (draw_factors(dynapse1, 256, s) for s in (11, 11, 12))
    for name in all_parameters():
        assert np.array_equal(a[name], b[name])
    assert not np.allclose(a["Itau_mem"], c["Itau_mem"])
    ga = make_neuron_group(16, dynapse1, seed=11, name="ga")
    gb = make_neuron_group(16, dynapse1, seed=11, name="gb")
    gc = make_neuron_group(16, dynapse1, seed=12, name="gc")
    assert np.array_equal(ga.Cmem[:], gb.Cmem[:])
    assert not np.array_equal(ga.Cmem[:], gc.Cmem[:])


def test_factors_differ_between_circuits_of_one_neuron(dynapse1):
    f = draw_factors(dynapse1, 512, 1)
    assert not np.allclose(f["Itau_mem"], f["Itau_fast_exc"])
    assert abs(np.corrcoef(f["Itau_mem"], f["Itau_fast_exc"])[0, 1]) < 0.2


def test_ideal_profile_has_no_mismatch(ideal):
    group = make_neuron_group(64, ideal, seed=5, name="ideal_chip")
    for name in all_parameters():
        values = np.asarray(getattr(group, name)[:])
        assert np.all(values == values[0])


def test_appended_blocks_leave_the_first_neurons_mismatch_as_it_was():
    """The I and D neurons are drawn apart: the relational network's chip (and so its
    calibration) is the same with or without them."""
    import numpy as np
    from relnet.chip.mismatch import draw_factors
    from relnet.chip.profiles import load_profile
    profile = load_profile("dynapse1_mm10")
    alone = draw_factors(profile, 1106, seed=4)
    grown = draw_factors(profile, 1138, seed=4, blocks=[1106, 32])
    for name, values in alone.items():
        assert np.array_equal(grown[name][:1106], values)
        assert not np.array_equal(grown[name][1106:], alone[name][:32])
    assert draw_factors(profile, 10, seed=4, blocks=[10])["Cmem"].tolist() == \
        draw_factors(profile, 10, seed=4)["Cmem"].tolist()
