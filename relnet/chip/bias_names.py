"""The chip's own names for the model's bias currents, per chip family.

A DYNAP-SE1 core has 25 biases (a DYNAP-SE2 core 52 parameters), each a coarse/fine
code of the bias generator (:class:`relnet.chip.biases.Generator`), shared by its 256
neurons. This module says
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
from dataclasses import dataclass, field
from typing import Dict, Mapping, Optional, Tuple

from relnet.chip.equations import SYNAPSE_TYPES

#: DYNAP-SE1, per synapse type (:data:`relnet.chip.equations.SYNAPSE_TYPES`): the biases
#: of its DPI's time constant, its weight and its gain (threshold).
DYNAPSE1_SYNAPSES = {
    "fast_exc": ("NPDPIE_TAU_F_P", "PS_WEIGHT_EXC_F_N", "NPDPIE_THR_F_P"),
    "slow_exc": ("NPDPIE_TAU_S_P", "PS_WEIGHT_EXC_S_N", "NPDPIE_THR_S_P"),
    "shunt_inh": ("NPDPII_TAU_F_P", "PS_WEIGHT_INH_F_N", "NPDPII_THR_F_P"),
    "sub_inh": ("NPDPII_TAU_S_P", "PS_WEIGHT_INH_S_N", "NPDPII_THR_S_P"),
}


#: A synapse type's biases: its time constant's, its weight's (None: shared) and its gain's.
SynapseBiases = Mapping[str, Tuple[str, Optional[str], str]]


def _sets(neuron: Dict[str, str], synapses: SynapseBiases) -> Dict[str, str]:
    """The model's current -> the bias that sets it: the neuron's, then each synapse
    type's time constant and (where it has its own) weight."""
    missing = set(SYNAPSE_TYPES) ^ set(synapses)
    if missing:
        raise ValueError(f"bias tables without, or beyond, the synapse types: {missing}")
    out = dict(neuron)
    for kind, (tau, weight, _) in synapses.items():
        out[f"Itau_{kind}"] = tau
        if weight is not None:
            out[f"Iw_{kind}"] = weight
    return out


def _follows(neuron: Dict[str, Optional[str]],
             synapses: SynapseBiases) -> Dict[str, Optional[str]]:
    """Bias -> the current it is written from: the neuron's, then each synapse type's
    gain, which equals its time constant's current (see below)."""
    out: Dict[str, Optional[str]] = dict(neuron)
    out.update({gain: f"Itau_{kind}" for kind, (_, _, gain) in synapses.items()})
    return out


#: DYNAP-SE1: the model's current -> the bias that sets it.
DYNAPSE1 = _sets({
    "Itau_mem": "IF_TAU1_N",
    "Ith_mem": "IF_THR_N",
    "I_refr": "IF_RFR_N",
    "Itau_ahp": "IF_AHTAU_N",
    "Iw_ahp": "IF_AHW_P",
    "Inmda_thr": "IF_NMDA_N",
}, DYNAPSE1_SYNAPSES)

#: DYNAP-SE1 biases written from another current of the model. A DPI's output jumps by
#: ``Iw * Igain / Itau`` per spike; the model's synapses and adaptation jump by ``Iw``,
#: that is, their gain equals their time-constant current. The DC injection is 0: the
#: model's ``Idc`` is a state a user sets in an experiment, not a core bias.
DYNAPSE1_FOLLOWS = _follows({"IF_AHTHR_N": "Itau_ahp", "IF_DC_P": None}, DYNAPSE1_SYNAPSES)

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

#: DYNAP-SE2, per synapse type: its time constant's and its gain's parameters (the
#: weights are the core's four, shared by every type: :data:`DYNAPSE2_WEIGHTS`).
DYNAPSE2_SYNAPSES = {
    "fast_exc": ("DEAM_ETAU_P", None, "DEAM_EGAIN_P"),
    "slow_exc": ("DENM_ETAU_P", None, "DENM_EGAIN_P"),
    "sub_inh": ("DEGA_ITAU_P", None, "DEGA_IGAIN_P"),
    "shunt_inh": ("DESC_ITAU_P", None, "DESC_IGAIN_P"),
}

#: DYNAP-SE2: the model's current -> the parameter that sets it. Sources: samna 0.7.1's
#: ``Dynapse2Core.parameters`` and Rockpool 3.1.0's ``sim2device_se2``
#: (``rockpool/devices/dynapse/lookup/parameter_name.py``). Unlike DYNAP-SE1, the spike
#: threshold is a bias here.
DYNAPSE2 = _sets({
    "Itau_mem": "SOIF_LEAK_N",
    "Ith_mem": "SOIF_GAIN_N",
    "I_refr": "SOIF_REFR_N",
    "Ispkthr": "SOIF_SPKTHR_P",
    "Itau_ahp": "SOAD_TAU_P",
    "Iw_ahp": "SOAD_W_N",
    "Inmda_thr": "DENM_NMREV_N",
}, DYNAPSE2_SYNAPSES)

#: DYNAP-SE2 parameters written from another current (gains equal to their time
#: constant's current, as on DYNAP-SE1; no DC injection).
DYNAPSE2_FOLLOWS = _follows({"SOAD_GAIN_P": "Itau_ahp", "SOIF_DC_P": None}, DYNAPSE2_SYNAPSES)

#: DYNAP-SE2's four base weights of a core, shared by all its synapse types; a CAM
#: entry's 4-bit mask sums them (:mod:`relnet.netlist.mask_weights`).
DYNAPSE2_WEIGHTS = ("SYAM_W0_P", "SYAM_W1_P", "SYAM_W2_P", "SYAM_W3_P")

#: DYNAP-SE2 pulse widths the model does not describe, written as Rockpool 3.1.0's
#: DynapSim defaults make them (``lookup/defaults.py``: Vth C_pulse / t_pulse): the
#: synaptic pulse extender 35 nA (10 us) and the adaptation pulse 350 nA (1 us), as
#: (coarse, fine) codes. Every other parameter keeps samna's default (0, 0).
DYNAPSE2_UNMODELLED = {
    "SYPD_EXT_N": (4, 33),
    "SOAD_PWTAU_N": (5, 43),
}

#: The current each DYNAP-SE2 parameter makes per unit of its nominal code, by
#: transistor: SynSense's DYNAP-SE2 documentation, as tabled by Rockpool 3.1.0
#: (``lookup/scaling.py``, ``scale_factor_se2``).
DYNAPSE2_SCALE = {
    "SOIF_LEAK_N": 0.61, "SOIF_GAIN_N": 1.05, "SOIF_REFR_N": 1.05, "SOIF_SPKTHR_P": 0.38,
    "SOIF_DC_P": 0.38, "SOAD_TAU_P": 0.2, "SOAD_W_N": 0.92, "SOAD_GAIN_P": 0.68,
    "SOAD_PWTAU_N": 0.92, "DENM_NMREV_N": 1.05, "DEAM_ETAU_P": 0.2, "DEAM_EGAIN_P": 0.68,
    "DENM_ETAU_P": 0.2, "DENM_EGAIN_P": 0.68, "DEGA_ITAU_P": 0.2, "DEGA_IGAIN_P": 0.68,
    "DESC_ITAU_P": 0.2, "DESC_IGAIN_P": 0.68, "SYPD_EXT_N": 0.92, "SYAM_W0_P": 0.22,
    "SYAM_W1_P": 0.22, "SYAM_W2_P": 0.22, "SYAM_W3_P": 0.22,
}

#: The model's currents no DYNAP-SE2 parameter sets.
DYNAPSE2_FIXED = ("Iagain", "Iath", "Ianorm", "Ireset")


@dataclass(frozen=True)
class Family:
    """What a configuration of one chip family writes for each core.

    ``sets``: the model's current -> the bias that sets it; ``follows``: bias -> the
    current it is written from (``None``: 0); ``unmodelled``: bias -> its (coarse,
    fine) code; ``fixed``: the currents the circuit fixes; ``scale``: bias -> its
    transistor's scale (1 where absent); ``weights``: the core's base-weight biases of
    mask weights (empty where each synapse type has its own weight bias).
    """

    sets: Dict[str, str]
    follows: Dict[str, Optional[str]]
    unmodelled: Dict[str, Tuple[int, int]]
    fixed: Tuple[str, ...]
    scale: Dict[str, float] = field(default_factory=dict)
    weights: Tuple[str, ...] = ()

    def transistor(self, bias: str) -> Tuple[float, str]:
        """``(scale, kind)`` of the transistor of ``bias``: kind from the name's last
        letter where the family has scales (N or P), N otherwise."""
        if bias not in self.scale:
            return 1.0, "N"
        return self.scale[bias], bias[-1]


#: The families a configuration can be exported for, by the profile's ``family``.
FAMILIES = {
    "dynapse1": Family(DYNAPSE1, DYNAPSE1_FOLLOWS, DYNAPSE1_UNMODELLED, DYNAPSE1_FIXED),
    "dynapse2": Family(DYNAPSE2, DYNAPSE2_FOLLOWS, DYNAPSE2_UNMODELLED, DYNAPSE2_FIXED,
                       DYNAPSE2_SCALE, DYNAPSE2_WEIGHTS),
}


def family_tables(family: Optional[str]) -> Family:
    """The tables of chip family ``family``; KeyError if no configuration can be
    exported for it."""
    if family is None:
        raise KeyError("a profile without a chip family has no bias tables")
    return FAMILIES[family]


def transistors(family: Optional[str]) -> Tuple[tuple, tuple]:
    """``((current, scale, kind), ...)`` of the model's currents a bias of ``family``
    sets, and the currents its circuit fixes (both empty for a family without tables),
    for :class:`relnet.chip.biases.Generator`."""
    if family not in FAMILIES:
        return (), ()
    tables = FAMILIES[family]
    return (tuple((key, *tables.transistor(bias)) for key, bias in sorted(tables.sets.items())),
            tuple(tables.fixed))
