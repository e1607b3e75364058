"""The relational network of the paper, and how it runs on a chip: its netlist, the
Brian2 network built from a netlist and a profile, the encoding of values into spikes
and back, and the calibration of a mismatched chip from its spikes.

Third room of the data flow (chip -> netlist -> network -> control -> study): it
imports from :mod:`relnet.chip` and :mod:`relnet.netlist`.

- :mod:`~relnet.network.relational`: the relational network's netlist (Sec. II-C)
- :mod:`~relnet.network.builder`: netlist + profile -> a Brian2 network
- :mod:`~relnet.network.encoding`: Eq. 1 (values -> rates) and Eqs. 2-3 (C -> c)
- :mod:`~relnet.network.calibration`, :mod:`~relnet.network.calibration_record`: a
  chip trimmed from its spikes, and the trim kept in a file
- :mod:`~relnet.network.chip_settings`: what every run on a chip shares, and
  :func:`prepare`, which builds it
"""
from relnet.network.builder import Built, build
from relnet.network.calibration import CalibrationSettings, calibrate, calibrated
from relnet.network.calibration_record import Calibration
from relnet.network.chip_settings import ChipSettings, placed_netlist, prepare
from relnet.network.encoding import Encoder, TraceDecoder, gaussian_rates
from relnet.network.relational import RelationalConfig, Weights, relational_netlist

__all__ = ["Built", "build", "CalibrationSettings", "calibrate", "calibrated",
           "Calibration", "ChipSettings", "placed_netlist", "prepare", "Encoder",
           "TraceDecoder", "gaussian_rates", "RelationalConfig", "Weights",
           "relational_netlist"]
