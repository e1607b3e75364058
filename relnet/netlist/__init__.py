"""The netlist: the one hardware-independent description of a network (populations,
projections, parameter sets), the checker that says whether it fits a chip, and the
placement that puts it on one.

Second room of the data flow (chip -> netlist -> network -> control -> study): it
imports from :mod:`relnet.chip` only.

- :mod:`~relnet.netlist.netlist`: the netlist, read and written as JSON
- :mod:`~relnet.netlist.checker`: every violation of a chip's limits, collected
- :mod:`~relnet.netlist.placement`: neurons onto chips and cores
"""
from relnet.netlist.checker import Report, Violation, check
from relnet.netlist.netlist import Netlist, PlacementEntry, Population, Projection, load, save
from relnet.netlist.placement import place

__all__ = ["Report", "Violation", "check", "Netlist", "PlacementEntry", "Population",
           "Projection", "load", "save", "place"]
