"""The chip's own names for the model's bias currents, per chip family.

A DYNAP-SE1 core has 25 biases, each a coarse/fine code of the bias generator
(:class:`relnet.chip.biases.Generator`), shared by its 256 neurons. This module says
which of them each current of :data:`relnet.chip.equations.PARAMETERS` sets, which are
written from another current because the model folds them into it, and which the model
does not describe (they are left at samna's defaults).

Sources: the bias list of SynSense's DYNAP-SE1 documentation and of samna 0.7.1's
``Dynapse1ParameterGroup``; the simulator-to-device table of Rockpool
(``rockpool/devices/dynapse/lookup/param_name.py``, its SE1 column); the synapse types
of the profiles (``[synapse_types]``: fast_exc = AMPA, slow_exc = NMDA, sub_inh =
GABA_B, shunt_inh = GABA_A). Where Rockpool and the circuit's names disagree the circuit
wins: ``NPDPII_*_F`` is the fast inhibitory DPI (GABA_A, shunting), ``*_S`` the slow one
(GABA_B, subtractive).
"""
from typing import Dict, Optional, Tuple

#: DYNAP-SE1: the model's current -> the bias that sets it.
DYNAPSE1 = {
    "Itau_mem": "IF_TAU1_N",
    "Ith_mem": "IF_THR_N",
    "I_refr": "IF_RFR_N",
    "Itau_ahp": "IF_AHTAU_N",
    "Iw_ahp": "IF_AHW_P",
    "Inmda_thr": "IF_NMDA_N",
    "Itau_fast_exc": "NPDPIE_TAU_F_P",
    "Itau_slow_exc": "NPDPIE_TAU_S_P",
    "Itau_shunt_inh": "NPDPII_TAU_F_P",
    "Itau_sub_inh": "NPDPII_TAU_S_P",
    "Iw_fast_exc": "PS_WEIGHT_EXC_F_N",
    "Iw_slow_exc": "PS_WEIGHT_EXC_S_N",
    "Iw_shunt_inh": "PS_WEIGHT_INH_F_N",
    "Iw_sub_inh": "PS_WEIGHT_INH_S_N",
}

#: DYNAP-SE1 biases written from another current of the model. A DPI's output jumps by
#: ``Iw * Igain / Itau`` per spike; the model's synapses and adaptation jump by ``Iw``,
#: that is, their gain equals their time-constant current. The DC injection is 0: the
#: model's ``Idc`` is a state a user sets in an experiment, not a core bias.
DYNAPSE1_FOLLOWS = {
    "IF_AHTHR_N": "Itau_ahp",
    "NPDPIE_THR_F_P": "Itau_fast_exc",
    "NPDPIE_THR_S_P": "Itau_slow_exc",
    "NPDPII_THR_F_P": "Itau_shunt_inh",
    "NPDPII_THR_S_P": "Itau_sub_inh",
    "IF_DC_P": None,
}

#: DYNAP-SE1 biases of circuits the model does not describe: the membrane's buffer and
#: cascode, its second leak, the synaptic pulse extender's width and the R2R buffer.
#: They keep samna 0.7.1's defaults (coarse, fine), as a board starts.
DYNAPSE1_UNMODELLED = {
    "IF_BUF_P": (4, 80),
    "IF_CASC_N": (0, 0),
    "IF_TAU2_N": (0, 100),
    "PULSE_PWLK_P": (4, 106),
    "R2R_P": (3, 85),
}

#: The model's currents no DYNAP-SE1 bias sets: the circuit fixes them (the positive
#: feedback, the spike threshold, the reset). A parameter set that changes one cannot be
#: deployed as it is simulated.
DYNAPSE1_FIXED = ("Iagain", "Iath", "Ianorm", "Ispkthr", "Ireset")

#: The families a configuration can be exported for, by the profile's ``family``.
FAMILIES = {"dynapse1": (DYNAPSE1, DYNAPSE1_FOLLOWS, DYNAPSE1_UNMODELLED, DYNAPSE1_FIXED)}


def family_tables(family: Optional[str]) -> Tuple[Dict, Dict, Dict, tuple]:
    """``(sets, follows, unmodelled, fixed)`` of chip family ``family``; KeyError if no
    configuration can be exported for it."""
    return FAMILIES[family]
