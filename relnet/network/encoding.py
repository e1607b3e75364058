"""Encoding values into Poisson rates (paper Eq. 1) and decoding C (Eqs. 2-3).

The encoder sets the rates of a population's generators from a value in [0, 1]; the
decoder keeps one exponentially decaying trace per C neuron, fed only by C's spikes,
and reads their centre of mass.
"""

from __future__ import annotations

from typing import Any, TYPE_CHECKING
import numpy as np

from relnet.errors import UsageError

if TYPE_CHECKING:  # the names of annotations only
    from relnet.network.builder import Built

#: Paper values.
RATE_MAX_HZ = 250.0
SIGMA = 1.0


def gaussian_rates(value: float, n: int, rate_max: float = RATE_MAX_HZ,
                   sigma: float = SIGMA) -> np.ndarray:
    """Rates (Hz) of ``n`` generators encoding ``value`` in [0, 1] (paper Eq. 1).

    ``rate_i = rate_max * exp(-(i - mu)^2 / (2 sigma^2))`` with ``mu = value * (n - 1)``.
    """
    if not (0.0 <= value <= 1.0) or not np.isfinite(value):
        raise UsageError(f"encoded value {value!r} outside [0, 1]")
    mu = value * (n - 1)
    i = np.arange(n)
    return rate_max * np.exp(-((i - mu) ** 2) / (2 * sigma ** 2))


class Encoder:
    """Sets the generators of A_in and B_in from the current (a, b), at each call."""

    def __init__(self, built: Built, n: int, rate_max_hz: float) -> None:
        self.inputs = built.inputs
        self.a_slice, self.b_slice = built.input_slices["A_in"], built.input_slices["B_in"]
        self.rates = np.zeros(len(built.inputs))
        self.n, self.rate_max = n, rate_max_hz
        self.a: float | None = None
        self.b: float | None = None

    def set(self, a: float | None, b: float | None) -> None:
        """Encode ``a`` and ``b`` (each in [0, 1], or None for silent generators)."""
        self.a, self.b = a, b
        self.rates[self.a_slice] = 0 if a is None else gaussian_rates(a, self.n, self.rate_max)
        self.rates[self.b_slice] = 0 if b is None else gaussian_rates(b, self.n, self.rate_max)

    def apply(self) -> None:
        # rates_ skips the unit check: this runs every 20 ms of simulated time
        self.inputs.rates_ = self.rates


# The compiled loop's twins of the two above (relnet.control.compiled): the generators
# as Brian2 code, their rates set by Eq. 1 every 20 ms.
#: The generators: Poisson spike sources whose rate the encoder sets every 20 ms.
GENERATOR_MODEL = """
rate : Hz
k_in : 1 (constant)          # index of the generator in its population, 0..n-1
reads_plant : 1 (constant)   # 1: encodes the plant's position (B_in); 0: the target (A_in)
encodes : 1 (constant)       # 0 for a generator outside A_in and B_in (kept silent)
theta_plant : 1 (linked)     # the plant's angle (rad)
rate_max : Hz (shared, constant)
holds_b : 1 (shared, constant)  # 1: B_in encodes the held schedule (open loop), not the plant
"""
GENERATOR_THRESHOLD = "rand() < rate * dt"

#: Paper Eq. 1, with the plant's angle read as the encoder does (normalised, within the
#: joint's range) and the target from the schedule's TimedArray; in the open loop B
#: encodes its own held schedule instead of the plant.
ENCODE = """
b_value = holds_b * held_b(t) + (1 - holds_b) * clip((theta_plant * 180 / pi + limit_deg) / (2 * limit_deg), 0, 1)
value = reads_plant * b_value + (1 - reads_plant) * target_schedule(t)
rate = encodes * rate_max * exp(-(k_in - value * (n_in - 1))**2 / (2 * sigma**2))
"""


def check_trace_rule(rule: str) -> None:
    """Raise a UsageError unless ``rule`` is one of :data:`TRACE_RULES`."""
    if rule not in TRACE_RULES:
        raise UsageError(f"--trace-rule {rule!r}: one of {', '.join(TRACE_RULES)}")


def centre_of_mass(traces: np.ndarray) -> float:
    """Decoded error ``c = 2 x_c - 1`` from the traces of the 2n-1 C neurons (Eq. 3).

    ``x_c`` is the traces' centre of mass over neuron index 0..2n-2, normalised to [0, 1]
    (so the middle neuron, index n-1, is c = 0). Returns ``nan`` when C is silent.
    """
    traces = np.asarray(traces, dtype=float)
    total = traces.sum()
    if total <= 0:
        return float("nan")
    x_c = (traces * np.arange(len(traces))).sum() / total / (len(traces) - 1)
    return 2.0 * x_c - 1.0


def neuron_value(k: Any, n: int) -> Any:
    """The error value ``c`` that C neuron ``k`` (0..2n-2) stands for."""
    return 2.0 * k / (2 * n - 2) - 1.0


#: How a trace decays between reads (``TraceDecoder(rule=...)``):
#: ``exponential`` jumps by 1 at each spike and decays with tau (DESIGN.md; default);
#: ``paper`` is the paper's Eq. 2 read literally: at each read E += new spikes, then
#: E *= exp(-(t - t_s)/tau) with t_s the neuron's last spike, so a neuron that has
#: stopped firing fades faster and faster while one that fires keeps its trace.
TRACE_RULES = ("exponential", "paper")
#: The closed loop's decoder by default (``--tau``, ``--trace-rule``): the paper's
#: trace time constant, and Eq. 2 read literally (its lag is 0.3 s where the
#: exponential trace's is 0.5 s, docs/loop-dynamics.md).
LOOP_TAU_S = 0.75
LOOP_TRACE_RULE = "paper"


class TraceDecoder:
    """Per-C-neuron traces (Eq. 2), updated from new C spikes at each read.

    With ``rule="exponential"``:
    ``E_k <- E_k * exp(-dt/tau) + sum over new spikes of exp(-(t - t_s)/tau)``, i.e. the
    trace that jumps by 1 at each spike and decays with ``tau``, read at time ``t``.
    With ``rule="paper"``: ``E_k <- (E_k + new spikes) * exp(-(t - t_last,k)/tau)``
    at each read, ``t_last,k`` being neuron k's last spike (:data:`TRACE_RULES`).

    Parameters
    ----------
    spikes : brian2.SpikeMonitor
        Monitor of the whole chip; only indices in ``c_slice`` are read.
    c_slice : slice
        Indices of C in the chip group.
    tau_s : float
        Trace time constant (paper: 0.005, 0.75 or 5 s).
    rule : str
        One of :data:`TRACE_RULES`.
    """

    def __init__(self, spikes: Any, c_slice: slice, tau_s: float,
                 rule: str = "exponential") -> None:
        if not (tau_s > 0 and np.isfinite(tau_s)):
            raise UsageError(f"trace tau {tau_s!r} s: must be a finite number > 0")
        check_trace_rule(rule)
        self.spikes, self.tau, self.rule = spikes, float(tau_s), rule
        self.first, self.size = c_slice.start, c_slice.stop - c_slice.start
        self.traces = np.zeros(self.size)
        self.last_spike = np.full(self.size, -np.inf)
        self.read_upto = 0
        self.last_t = 0.0

    def read(self, t: float) -> float:
        """Advance the traces to time ``t`` (s) and return the decoded ``c`` (or nan)."""
        i_all = self.spikes.i_
        n_new = len(i_all)
        idx = np.asarray(i_all[self.read_upto:n_new]) - self.first
        ts = np.asarray(self.spikes.t_[self.read_upto:n_new])
        self.read_upto = n_new
        mine = (idx >= 0) & (idx < self.size)
        if self.rule == "paper":
            np.add.at(self.traces, idx[mine], 1.0)
            np.maximum.at(self.last_spike, idx[mine], ts[mine])
            self.traces *= np.exp(-(t - self.last_spike) / self.tau)
        else:
            self.traces *= np.exp(-(t - self.last_t) / self.tau)
            np.add.at(self.traces, idx[mine], np.exp(-(t - ts[mine]) / self.tau))
        self.last_t = t
        return centre_of_mass(self.traces)

    def reset(self) -> None:
        """Forget all traces (e.g. between independent trials)."""
        self.traces[:] = 0.0
        self.last_spike[:] = -np.inf
        self.read_upto = len(self.spikes.i_)


# The compiled loop's twin of TraceDecoder (relnet.control.compiled).
#: One synapse per C neuron onto the controller: the neuron's trace (Eq. 2), kept as
#: its value ``E`` at its last spike ``tE`` and summed, decayed to now, into the
#: controller's centre-of-mass numerator and denominator (Eq. 3).
TRACE_MODEL = """
k_c : 1 (constant)
E : 1
tE : second
num_post = k_c * E * exp(-(t - tE) / tau_trace_post) : 1 (summed)
den_post = E * exp(-(t - tE) / tau_trace_post) : 1 (summed)
"""
TRACE_ON_PRE = """
E = E * exp(-(t - tE) / tau_trace_post) + 1
tE = t
"""

#: Eq. 2 read literally (``--trace-rule paper``; :data:`relnet.network.encoding.TRACE_RULES`): a
#: spike only counts and marks the time; at each read (:data:`PAPER_TRACE_READ`, every
#: 60 ms, before the sums) the trace takes in the new spikes and decays by the time since
#: the neuron's last spike, and the sums read it as it was left.
PAPER_TRACE_MODEL = """
k_c : 1 (constant)
E : 1
tE : second
n_new : 1
num_post = k_c * E : 1 (summed)
den_post = E : 1 (summed)
"""
PAPER_TRACE_ON_PRE = """
n_new += 1
tE = t
"""
PAPER_TRACE_READ = """
E = (E + n_new) * exp(-(t - tE) / tau_trace_post)
n_new = 0
"""
