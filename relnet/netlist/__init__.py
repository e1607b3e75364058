"""The netlist: the one hardware-independent description of a network (populations,
projections, parameter sets), the checker that says whether it fits a chip, and the
placement that puts it on one.

Second room of the data flow (chip -> netlist -> network -> control -> study): it
imports from :mod:`relnet.chip` only.

- :mod:`~relnet.netlist.netlist`: the netlist, read and written as JSON
- :mod:`~relnet.netlist.checker`: every violation of a chip's limits, collected
- :mod:`~relnet.netlist.placement`: neurons onto chips and cores
- :mod:`~relnet.netlist.mask_weights`: DYNAP-SE2's weight masks over a core's shared
  base weights
- :mod:`~relnet.netlist.hardware_config`: a placed netlist as the board's configuration
  (CAMs, SRAMs, bias codes) and back; :mod:`~relnet.netlist.samna_config`: the same as
  samna's objects
"""
from relnet.lazy import exports

_EXPORTS = {
    "Report": "relnet.netlist.checker",
    "Violation": "relnet.netlist.checker",
    "check": "relnet.netlist.checker",
    "Netlist": "relnet.netlist.netlist",
    "PlacementEntry": "relnet.netlist.netlist",
    "Population": "relnet.netlist.netlist",
    "Projection": "relnet.netlist.netlist",
    "load": "relnet.netlist.netlist",
    "save": "relnet.netlist.netlist",
    "place": "relnet.netlist.placement",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
