"""The closed loop's Brian2 objects for the compiled program.

The runtime loop (:mod:`relnet.control.runtime_loop`) runs plant, encoder and decoder as
Python ``network_operation`` callbacks, which cpp_standalone cannot run. Here each is a
Brian2 object built from the model string that stands beside its Python twin:

* the plant: a one-row controller group (:data:`relnet.control.controller.CONTROLLER_MODEL`
  holds :data:`relnet.control.rotor.PLANT_MODEL`), stepped every 10 ms by
  :data:`relnet.control.rotor.PLANT_STEP`, the update pymunk performs;
* the generators (:data:`relnet.network.encoding.GENERATOR_MODEL`): a NeuronGroup that
  fires with probability ``rate * dt`` per step, as a PoissonGroup does; every 20 ms
  :data:`~relnet.network.encoding.ENCODE` sets their rates by Eq. 1 from the target (a
  TimedArray of the schedule) and from the plant's angle (a linked variable), or, in
  the open loop, from a second TimedArray that holds b pair by pair;
* the traces (:data:`~relnet.network.encoding.TRACE_MODEL`): one synapse per C neuron onto
  the controller, which sums them (Eq. 3) and every 60 ms commands the plant
  (:data:`~relnet.control.controller.DECODE`, with the controller's terms).

Within a time step the order is the runtime loop's: at ``start`` the encoder reads the
plant (advanced to this time) and sets the rates; at ``end`` the decoder reads C and
commands the plant, which then moves for the next 10 ms. (The traces are summed in
Brian2's ``groups`` slot, so a read misses the C spikes of its own 0.1 ms step, which
the runtime decoder sees; they count at the next read.)
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any
from collections.abc import Sequence
import numpy as np
from brian2 import NeuronGroup, StateMonitor, Synapses, TimedArray, linked_var, ms, second

from relnet.control.controller import controller_model, decode
from relnet.control.rotor import PLANT_STEP, plant_namespace
from relnet.control.yaw import YawParameters
from relnet.network.encoding import (ENCODE, GENERATOR_MODEL, GENERATOR_THRESHOLD,
                                     PAPER_TRACE_MODEL, PAPER_TRACE_ON_PRE, PAPER_TRACE_READ, SIGMA,
                                     TRACE_MODEL, TRACE_ON_PRE)

if TYPE_CHECKING:  # the names of annotations only
    from relnet.control.compiled.cache import Structure
    from relnet.netlist.netlist import Netlist


def make_controller(structure: Structure, terms: Sequence[str],
                    yaw: YawParameters | None = None) -> NeuronGroup:
    """The plant, the decoder's sums and the ``terms`` (names) in one row, stepped every
    physics step."""
    yaw = yaw or YawParameters()
    controller = NeuronGroup(1, controller_model(terms), dt=yaw.physics_dt_s * second,
                             namespace={**plant_namespace(yaw), "c_span": 2 * structure.n - 2},
                             name="controller")
    controller.run_regularly(decode(terms), dt=structure.decode_period_s * second, when="end",
                             order=0, name="decoder")
    controller.run_regularly(PLANT_STEP, dt=yaw.physics_dt_s * second, when="end",
                             order=2, name="plant_step")
    return controller


def make_schedule(structure: Structure, name: str) -> TimedArray:
    """A value per encoder period, given as a run-time argument: the target a(t)
    (``target_schedule``) or the open loop's held b(t) (``held_b``)."""
    steps = int(round(structure.capacity_s / structure.encode_period_s)) + 1
    return TimedArray(np.zeros(steps), dt=structure.encode_period_s * second, name=name)


def make_generators(structure: Structure, netlist: Netlist, controller: NeuronGroup,
                    schedules: tuple[TimedArray, TimedArray],
                    yaw: YawParameters | None = None) -> NeuronGroup:
    """The input generators of ``netlist``: A_in encodes the target, B_in the plant's
    angle (read through a linked variable) or, with ``holds_b``, the held b; every other
    one is silent. ``schedules``: the two TimedArrays of :func:`make_schedule`."""
    yaw = yaw or YawParameters()
    target_schedule, held_b = schedules
    n, offsets = structure.n, netlist.offsets()
    size = max(netlist.inputs, 1)
    generators = NeuronGroup(size, GENERATOR_MODEL, threshold=GENERATOR_THRESHOLD,
                             dt=structure.dt_ms * ms, name="generators",
                             namespace={"limit_deg": yaw.limit_deg, "n_in": n,
                                        "sigma": SIGMA, "target_schedule": target_schedule,
                                        "held_b": held_b})
    k_in, reads, encodes = (np.zeros(size) for _ in range(3))
    for name, is_b in (("A_in", 0), ("B_in", 1)):
        sl = slice(offsets[name], offsets[name] + n)
        k_in[sl], reads[sl], encodes[sl] = np.arange(n), is_b, 1
    generators.k_in, generators.reads_plant, generators.encodes = k_in, reads, encodes
    generators.theta_plant = linked_var(controller, "theta", index=np.zeros(size, dtype=int))
    generators.run_regularly(ENCODE, dt=structure.encode_period_s * second, when="start",
                             name="encoder")
    return generators


def make_traces(structure: Structure, c_view: Any, controller: NeuronGroup) -> Synapses:
    """One synapse per C neuron onto the controller, holding that neuron's trace under
    the structure's trace rule."""
    literal = structure.trace_rule == "paper"
    traces = Synapses(c_view, controller,
                      model=PAPER_TRACE_MODEL if literal else TRACE_MODEL,
                      on_pre=PAPER_TRACE_ON_PRE if literal else TRACE_ON_PRE,
                      dt=structure.dt_ms * ms, name="traces")
    traces.connect(j="0")
    traces.k_c = "i"
    if literal:
        # before Brian2 sums the traces into the controller (groups slot, order -1)
        traces.run_regularly(PAPER_TRACE_READ, dt=structure.decode_period_s * second,
                             when="groups", order=-2, name="trace_read")
    return traces


def make_monitors(structure: Structure, controller: NeuronGroup,
                  terms: Sequence[str]) -> tuple[StateMonitor, StateMonitor]:
    """What the runtime loop records, sampled as it samples: the plant before the
    encoder reads it, the decoder (and each of ``terms``) right after it decides."""
    sensed = StateMonitor(controller, "theta", record=0,
                          dt=structure.encode_period_s * second, when="start", order=-5,
                          name="sensed")
    acted = StateMonitor(controller, ["c", "silent", "command",
                                      *(f"{term}_term" for term in terms)], record=0,
                         dt=structure.decode_period_s * second, when="end", order=1,
                         name="acted")
    return sensed, acted
