"""Netlist + profile -> a Brian2 network with as few objects as possible.

Cost in Brian2 is per object and time step, not per neuron, so the whole chip is one
NeuronGroup (populations are subgroups, i.e. views), all input generators one
PoissonGroup, and there is one Synapses object per (source group, synapse type).
Each neuron takes the parameter set of its population's core, then its own mismatch.
"""
from dataclasses import dataclass, field

import numpy as np
from brian2 import Clock, Hz, Network, PoissonGroup, SpikeMonitor, ms

from relnet import equations
from relnet.neuron import make_neuron_group, make_synapses

#: Re-exported: the time step lives beside the integration method it goes with.
DEFAULT_DT_MS = equations.DEFAULT_DT_MS


@dataclass
class Built:
    """A built network and the handles the encoder, decoder and monitors need."""

    network: Network
    neurons: object
    inputs: object
    spikes: object
    netlist: object
    profile: object
    views: dict = field(default_factory=dict)        # population -> Brian2 subgroup
    input_slices: dict = field(default_factory=dict)  # input population -> slice
    neuron_slices: dict = field(default_factory=dict)  # chip population -> slice

    def brian_objects(self):
        """Number of Brian2 objects that cost time every step (groups, synapses,
        monitors, network operations), i.e. what the network schedules."""
        return len(self.network.objects)


def core_parameters(netlist, profile):
    """Return ``{name: array}`` of each chip neuron's parameters before mismatch: the
    parameter set of its population's core."""
    offsets = netlist.offsets()
    values = {name: np.empty(netlist.neurons) for name in equations.all_parameters()}
    for pop in netlist.populations:
        if pop.kind == "input":
            continue
        sl = slice(offsets[pop.name], offsets[pop.name] + pop.size)
        for key, value in netlist.parameter_values(pop.params, profile).items():
            values[key][sl] = value
    return values


def build(netlist, profile, seed=None, dt_ms=DEFAULT_DT_MS, name="relnet", inputs=None):
    """Build the Brian2 network of ``netlist`` on ``profile``.

    Parameters
    ----------
    netlist : Netlist
    profile : Profile
    seed : int, optional
        Chip seed of the device mismatch (``None``: no mismatch, as on ``ideal``).
    dt_ms : float
        Time step in ms.
    inputs : brian2 group, optional
        The input generators, one row per input neuron (default: a PoissonGroup whose
        rates the encoder sets; the compiled loop brings its own).

    Returns
    -------
    Built
        With a SpikeMonitor on every chip neuron (the decoder reads C from it).
    """
    # one clock for the chip, its generators and its synapses: each extra clock costs
    # the scheduler a little at every step
    clock = Clock(dt=dt_ms * ms, name=f"{name}_clock")
    offsets = netlist.offsets()
    chip_pops = [p for p in netlist.populations if p.kind != "input"]
    input_pops = [p for p in netlist.populations if p.kind == "input"]
    n_neurons, n_inputs = netlist.neurons, netlist.inputs

    neuron_slices = {p.name: slice(offsets[p.name], offsets[p.name] + p.size)
                     for p in chip_pops}
    neurons = make_neuron_group(n_neurons, profile, core_parameters(netlist, profile),
                                seed=seed, name=f"{name}_chip", clock=clock)
    if inputs is None:
        inputs = PoissonGroup(max(n_inputs, 1), rates=0 * Hz, name=f"{name}_generators",
                              clock=clock)
    elif len(inputs) != max(n_inputs, 1):
        raise ValueError(f"{len(inputs)} generators given for {n_inputs} inputs")
    input_slices = {p.name: slice(offsets[p.name], offsets[p.name] + p.size)
                    for p in input_pops}
    kinds = {p.name: p.kind for p in netlist.populations}

    grouped = {}
    for proj in netlist.projections:
        from_inputs = kinds[proj.pre] == "input"
        key = ("generators" if from_inputs else "chip", proj.synapse)
        pre = proj.pre_idx + offsets[proj.pre]
        post = proj.post_idx + offsets[proj.post]
        grouped.setdefault(key, []).append((pre, post, proj.multiplicity))
    synapses = []
    for (source, syn_type), parts in sorted(grouped.items()):
        pre = np.concatenate([p[0] for p in parts])
        post = np.concatenate([p[1] for p in parts])
        mult = np.concatenate([p[2] for p in parts])
        synapses.append(make_synapses(inputs if source == "generators" else neurons, neurons,
                                      syn_type, pre, post, mult,
                                      name=f"{name}_{source}_{syn_type}", clock=clock))
    spikes = SpikeMonitor(neurons, name=f"{name}_spikes")
    network = Network(neurons, inputs, spikes, *synapses, name=f"{name}_network")
    views = {p.name: neurons[neuron_slices[p.name]] for p in chip_pops}
    return Built(network=network, neurons=neurons, inputs=inputs, spikes=spikes,
                 netlist=netlist, profile=profile, views=views, input_slices=input_slices,
                 neuron_slices=neuron_slices)
