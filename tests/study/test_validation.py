"""relnet's neuron beside Rockpool's DynapSim: the Rockpool-form equations (``--model
rockpool``) reproduce it; the shipped ones differ where docs/validation.md says."""
import numpy as np
import pytest

from relnet.study import validation as v

rockpool = pytest.importorskip("rockpool", reason="rockpool is not installed: pip install "
                               "'relnet[validate]' (the README's test command does)")

LEVELS = np.array([30e-12, 100e-12, 1e-9, 1e-8, 1e-7])


@pytest.mark.slow
def test_the_rockpool_form_equations_reproduce_dynapsim():
    theirs = v.rockpool_fi(LEVELS)
    mine = v.relnet_fi(LEVELS, model="rockpool")
    assert np.all(theirs > 0)
    assert np.all(np.abs(mine / theirs - 1) <= 0.10), (mine, theirs)
    assert v.rheobase(lambda I: v.relnet_fi(I, model="rockpool")) == pytest.approx(
        v.rheobase(v.rockpool_fi), rel=0.10)
    assert v.relnet_synapse_decay(model="rockpool") == pytest.approx(
        v.rockpool_synapse_decay(), rel=0.02)
    assert v.relnet_membrane_decay(model="rockpool") == pytest.approx(
        v.rockpool_membrane_decay(), rel=0.10)


@pytest.mark.slow
def test_the_shipped_equations_differ_where_documented():
    # a sigmoid feedback: a rheobase several times DynapSim's, a faster membrane decay
    assert v.rheobase(v.relnet_fi) > 2 * v.rheobase(v.rockpool_fi)
    assert v.relnet_membrane_decay() < 0.7 * v.rockpool_membrane_decay()
    # the synapse is the same DPI in both
    assert v.relnet_synapse_decay() == pytest.approx(v.rockpool_synapse_decay(), rel=0.02)
