"""The chip: the DYNAP-SE neuron and synapse circuits as Brian2 equations, the hardware
profiles that give their parameters and limits, device mismatch, and the Brian2 groups
built from them.

The first room of the data flow (chip -> netlist -> network -> control -> study): it
imports nothing else of relnet but :mod:`relnet.errors`.

- :mod:`~relnet.chip.equations`: the model, as editable strings with units
- :mod:`~relnet.chip.model`: a run's equations, the shipped ones or a user's (``--model``)
- :mod:`~relnet.chip.profiles`: hardware profiles (one TOML file per chip)
- :mod:`~relnet.chip.biases`: what a bias can be on the chip (the floor, the generator)
- :mod:`~relnet.chip.quantities`: values with units, read and checked
- :mod:`~relnet.chip.mismatch`: per-neuron device mismatch
- :mod:`~relnet.chip.groups`: NeuronGroups and Synapses of chip neurons
- :mod:`~relnet.chip.codegen`: Brian2's Cython code objects without per-call overhead
- :mod:`~relnet.chip.device`: the Brian2 device a job runs on, handed back after it
- :mod:`~relnet.chip.characterise`: one neuron measured (``relnet neuron``)
"""
from relnet.lazy import exports

_EXPORTS = {
    "Characterisation": "relnet.chip.characterise",
    "fi_curve": "relnet.chip.characterise",
    "require_runtime": "relnet.chip.device",
    "standalone_device": "relnet.chip.device",
    "DEFAULT_DT_MS": "relnet.chip.equations",
    "PARAMETERS": "relnet.chip.equations",
    "SYNAPSE_TYPES": "relnet.chip.equations",
    "make_neuron_group": "relnet.chip.groups",
    "make_synapses": "relnet.chip.groups",
    "parse_overrides": "relnet.chip.groups",
    "DEFAULT_MODEL": "relnet.chip.model",
    "NeuronModel": "relnet.chip.model",
    "load_model": "relnet.chip.model",
    "DEFAULT_PROFILE": "relnet.chip.profiles",
    "Profile": "relnet.chip.profiles",
    "available_profiles": "relnet.chip.profiles",
    "load_profile": "relnet.chip.profiles",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
