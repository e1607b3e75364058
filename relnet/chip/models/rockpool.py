"""The DPI membrane as Rockpool's DynapSim integrates it (rockpool 3.1.0,
``rockpool/devices/dynapse/simulation/dynapsim.py``), written into relnet's equations:
the worked example of a user's model (``relnet neuron --model rockpool``,
docs/validation.md).

Three things differ from relnet's shipped membrane (:mod:`relnet.chip.equations`), and
only these are changed here; synapses, adaptation, threshold and reset stay as shipped:

- the positive feedback is an exponential of the membrane voltage,
  ``I0 * exp(kappa' * Vmem / Ut)`` with ``kappa' = kappa**2 / (kappa + 1)`` and
  ``Vmem = Ut / kappa * log(Imem / I0)``, i.e. the power law
  ``I0 * (Imem / I0) ** (kappa / (kappa + 1))``, entering as ``Ifb / Ileak * (Imem +
  Igain)``; relnet's is a sigmoid of ``Imem`` (Rockpool's docstring describes one, its
  code does not);
- the leak ``Ileak = Itau_mem + Iahp`` is subtracted twice: once from the input current
  (``Iin = Isyn - Ileak + Idc``, kept above ``I0``) and once more in the steady state
  ``Igain / Itau * (Iin - Ileak)``;
- the membrane's time constant follows ``Ileak``, not ``Itau_mem`` alone.
"""
from relnet.chip.equations import NEURON_EQUATIONS as SHIPPED

#: The membrane, as DynapSim integrates it; everything after it is relnet's, unchanged.
MEMBRANE = """
# ---- membrane (DPI), as Rockpool's DynapSim ----
dImem/dt = (Imem / (Imem + Ith_mem) * (gain_mem * (I_in - Ileak) + Ifb / Ileak * (Imem + Ith_mem) - Imem * (1 + Iahp / Itau_mem)) * kappa * Ileak / (Cmem * Ut) + I_floor * rate_mem) : amp (unless refractory)
I_floor = clip(I0 - Imem, 0*amp, I0) : amp
Ileak = Itau_mem + Iahp : amp
# the leak leaves the input current first (and the input never falls below I0)
I_in = clip(I_sh - Ileak, I0, inf*amp) : amp
I_sh = clip(I_exc, 0*amp, inf*amp) * Itau_mem / (Itau_mem + I_shunt_inh) : amp
I_exc = Idc + I_fast_exc + I_slow_exc / (1 + Inmda_thr / Imem) - I_sub_inh : amp
# positive feedback: the exponential of Vmem = Ut/kappa log(Imem/I0)
Ifb = I0 * (Imem / I0) ** (kappa / (kappa + 1)) : amp
"""

NEURON_EQUATIONS = MEMBRANE + SHIPPED[SHIPPED.index("# ---- adaptation"):]
