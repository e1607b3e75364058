"""How the network is scheduled and compiled: faster, and the same numbers.

C division and exception-free helpers in the Cython code (relnet.chip.codegen), one Synapses
object per source carrying several types, and the loop's operations on the network's own
clock; each is checked here against what it replaces.
"""
import numpy as np
import pytest
from brian2 import Network, NeuronGroup, SpikeGeneratorGroup, SpikeMonitor, amp, ms, second

from relnet.chip import codegen
from relnet.chip.equations import SYNAPSE_TYPES
from relnet.chip.groups import make_neuron_group, make_synapses
from relnet.errors import UsageError
from relnet.netlist.placement import place
from relnet.network.builder import build
from relnet.network.relational import RelationalConfig, relational_netlist


def _drive(profile, fast, monkeypatch):
    """20 mismatched neurons under a ramp of DC currents for 0.3 s, compiled with the
    fast code objects or with Brian2's own; their spikes and final currents."""
    monkeypatch.setattr("relnet.chip.groups.code_object_class",
                        codegen.code_object_class if fast else (lambda: None))
    name = "fast" if fast else "brian"
    values = {}
    group = make_neuron_group(20, profile, values, seed=3, name=f"{name}_neurons")
    group.Idc = np.linspace(0, 200e-12, 20) * amp
    spikes = SpikeMonitor(group, name=f"{name}_spikes")
    Network(group, spikes).run(0.3 * second)
    kind = type(group.state_updater.codeobj)
    return kind, np.asarray(spikes.i_), np.asarray(spikes.t_), np.asarray(group.Imem_)


@pytest.mark.slow
def test_fast_cython_gives_brians_spikes(dynapse1, monkeypatch):
    fast = _drive(dynapse1, True, monkeypatch)
    brian = _drive(dynapse1, False, monkeypatch)
    assert fast[0] is codegen.FastCythonCodeObject and brian[0] is not fast[0]
    assert fast[1].size > 20                                # the ramp makes them fire
    assert np.array_equal(fast[1], brian[1]) and np.array_equal(fast[2], brian[2])
    assert np.allclose(fast[3], brian[3], rtol=1e-12, atol=0)


def test_fast_code_leave_floor_division_to_python():
    header = "#cython: language_level=3\n#cython: cdivision=False\n"
    plain = codegen.fast_code(header + "x = a / b\n")
    assert codegen.C_DIVISION in plain and codegen.NO_EXCEPTIONS in plain
    floor = codegen.fast_code(header + "k = i // 2\n")
    assert codegen.PYTHON_DIVISION in floor and codegen.NO_EXCEPTIONS in floor
    # code without Brian2's directive lines is not touched
    assert codegen.fast_code("x = a / b\n") == "x = a / b\n"


def test_fast_code_drops_only_the_namespace_loads_nothing_reads():
    code = ("#cython: language_level=3\n#cython: cdivision=False\n"
            "    _var_v = _namespace[\"_var_v\"]\n"
            "    cdef _numpy.ndarray[double, ndim=1, mode='c'] _buf__array_v = "
            "_namespace['_array_v']\n"
            "    cdef double * _array_v = <double *> _buf__array_v.data\n"
            "    cdef size_t _num_array_v = len(_namespace['_array_v'])\n"
            "    cdef size_t _num_array_w = len(_namespace['_array_w'])\n"
            "    for _idx in range(_num_array_w):\n")
    fast = codegen.fast_code(code)
    assert "_var_v" not in fast and "_num_array_v" not in fast     # never read
    assert "_num_array_w = len(_namespace['_array_w'])" in fast     # read by the loop
    assert "cdef _numpy.ndarray _buf__array_v = _namespace['_array_v']" in fast


def test_fast_cython_divides_by_zero_as_c_does():
    group = NeuronGroup(2, "x : 1\ny : 1", codeobj_class=codegen.code_object_class(),
                        name="division")
    group.y = [0, 2]
    group.run_regularly("x = 1.0 / y", dt=0.1 * ms)
    Network(group).run(0.1 * ms)
    assert np.isinf(group.x[0]) and group.x[1] == 0.5


@pytest.mark.slow
def test_one_synapses_object_adds_to_each_connections_own_type(dynapse1):
    values = {}
    group = make_neuron_group(4, dynapse1, values, seed=None, name="targets")
    source = SpikeGeneratorGroup(1, [0], [1.0] * ms, name="one_spike_source")
    types = list(SYNAPSE_TYPES)                  # neuron k gets type k, multiplicity k+1
    syn = make_synapses(source, group, types, [0, 0, 0, 0], [0, 1, 2, 3], [1, 2, 3, 4],
                        name="mixed")
    before = {t: np.asarray(getattr(group, f"I_{t}_")) for t in types}
    Network(group, source, syn).run(1.2 * ms)
    for k, t in enumerate(types):
        jump = np.asarray(getattr(group, f"I_{t}_")) - before[t]
        iw = np.asarray(getattr(group, f"Iw_{t}_"))
        # its own current jumped by multiplicity * Iw (less a little decay), the others
        # only decayed
        assert jump[k] == pytest.approx((k + 1) * iw[k], rel=0.05)
        assert np.all(np.abs(np.delete(jump, k)) < 1e-3 * iw[k])


def test_make_synapses_names_an_unknown_type(dynapse1):
    group = make_neuron_group(2, dynapse1, {}, seed=None, name="typo_targets")
    with pytest.raises(UsageError, match="'ampa'"):
        make_synapses(group, group, ["fast_exc", "ampa"], [0, 1], [1, 0], [1, 1])


@pytest.mark.slow
def test_every_runs_on_the_networks_clock_at_its_period(dynapse1):
    net = relational_netlist(RelationalConfig(n=4))
    net.placement = place(net, dynapse1)
    built = build(net, dynapse1, name="every")
    seen = []
    op = built.every(0.02, lambda: seen.append(float(built.network.t / second)),
                     when="start", name="every_20ms")
    built.network.add(op)
    built.network.run(0.1 * second)
    assert op.clock is built.neurons.clock
    assert np.allclose(seen, [0.0, 0.02, 0.04, 0.06, 0.08])
    with pytest.raises(UsageError, match="0.00015"):
        built.every(0.00015, lambda: None, when="start", name="bad_period")


@pytest.mark.parametrize("settings", ["loop", "openloop"])
def test_a_dt_that_does_not_divide_the_periods_is_refused_before_building(settings):
    from relnet.control.settings import LoopSettings, OpenLoopSettings
    make = LoopSettings if settings == "loop" else OpenLoopSettings
    with pytest.raises(UsageError, match="--encode-period 0.02 s .* 0.3 ms"):
        make(dt_ms=0.3)
    assert make(dt_ms=0.025).dt_ms == 0.025
