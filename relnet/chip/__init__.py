"""The chip: the DYNAP-SE neuron and synapse circuits as Brian2 equations, the hardware
profiles that give their parameters and limits, device mismatch, and the Brian2 groups
built from them.

The first room of the data flow (chip -> netlist -> network -> control -> study): it
imports nothing else of relnet but :mod:`relnet.errors`.

- :mod:`~relnet.chip.equations`: the model, as editable strings with units
- :mod:`~relnet.chip.model`: a run's equations, the shipped ones or a user's (``--model``)
- :mod:`~relnet.chip.profiles`: hardware profiles (one TOML file per chip)
- :mod:`~relnet.chip.quantities`: values with units, read and checked
- :mod:`~relnet.chip.mismatch`: per-neuron device mismatch
- :mod:`~relnet.chip.groups`: NeuronGroups and Synapses of chip neurons
- :mod:`~relnet.chip.codegen`: Brian2's Cython code objects without per-call overhead
- :mod:`~relnet.chip.device`: the Brian2 device a job runs on, handed back after it
- :mod:`~relnet.chip.characterise`: one neuron measured (``relnet neuron``)
"""
from relnet.chip.characterise import Characterisation, characterise, fi_curve
from relnet.chip.device import require_runtime, standalone_device
from relnet.chip.equations import DEFAULT_DT_MS, PARAMETERS, SYNAPSE_TYPES
from relnet.chip.groups import make_neuron_group, make_synapses, parse_overrides
from relnet.chip.model import DEFAULT_MODEL, NeuronModel, load_model
from relnet.chip.profiles import DEFAULT_PROFILE, Profile, available_profiles, load_profile

__all__ = ["Characterisation", "characterise", "fi_curve", "require_runtime",
           "standalone_device", "DEFAULT_DT_MS", "PARAMETERS", "SYNAPSE_TYPES",
           "make_neuron_group", "make_synapses", "parse_overrides", "DEFAULT_MODEL",
           "NeuronModel", "load_model", "DEFAULT_PROFILE", "Profile", "available_profiles",
           "load_profile"]
