"""The relational network of the paper, and how it runs on a chip: its netlist, the
Brian2 network built from a netlist and a profile, the encoding of values into spikes
and back, and the calibration of a mismatched chip from its spikes.

Third room of the data flow (chip -> netlist -> network -> control -> study): it
imports from :mod:`relnet.chip` and :mod:`relnet.netlist`.

- :mod:`~relnet.network.relational`: the relational network's netlist (Sec. II-C)
- :mod:`~relnet.network.builder`: netlist + profile -> a Brian2 network
- :mod:`~relnet.network.encoding`: Eq. 1 (values -> rates) and Eqs. 2-3 (C -> c)
- :mod:`~relnet.network.calibration`, :mod:`~relnet.network.calibration_record`: a
  chip trimmed from its spikes, and the trim kept in a file;
  :mod:`~relnet.network.calibration_rest`, :mod:`~relnet.network.rest_trim`: where the
  loop rests, and the host's trim that puts it on target
- :mod:`~relnet.network.extensions`: controllers beyond P, found by name in the
  packages that provide them (the PID terms: :mod:`relnet.pid`)
- :mod:`~relnet.network.chip_settings`: what every run on a chip shares, each a
  declared parameter
- :mod:`~relnet.network.run_chip`, :mod:`~relnet.network.prepare`: those settings
  resolved into a run's chip, then built
- :mod:`~relnet.network.kept_calibration`: a chip's calibration measured on first use
  and kept
"""
from relnet.lazy import exports

_EXPORTS = {
    "Built": "relnet.network.builder",
    "build": "relnet.network.builder",
    "CalibrationSettings": "relnet.network.calibration_record",
    "calibrate": "relnet.network.calibration",
    "calibrated": "relnet.network.calibration",
    "Calibration": "relnet.network.calibration_record",
    "RestTrim": "relnet.network.rest_trim",
    "ChipSettings": "relnet.network.chip_settings",
    "RunChip": "relnet.network.run_chip",
    "build_chip": "relnet.network.prepare",
    "placed_netlist": "relnet.network.run_chip",
    "resolve_chip": "relnet.network.prepare",
    "Encoder": "relnet.network.encoding",
    "TraceDecoder": "relnet.network.encoding",
    "gaussian_rates": "relnet.network.encoding",
    "RelationalConfig": "relnet.network.relational",
    "Weights": "relnet.network.relational",
    "relational_netlist": "relnet.network.relational",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
