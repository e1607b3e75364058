"""Beyond the paper: PI, PD and PID controllers whose I and D terms are populations on
the chip, and the study that measures them (docs/pid.md). An extension of the core,
which imports none of it: the core finds it through the ``relnet.controllers`` entry
points (:mod:`relnet.network.extensions`) when a run names ``pi``, ``pd`` or ``pid``.

The pipeline, along the data flow:

- :mod:`~relnet.pid.terms`: the I and D populations and their parameter sets, appended
  to the relational netlist (:class:`TermsConfig`, :func:`add_terms`)
- :mod:`~relnet.pid.term_trim`: the D readout trimmed from spikes on held errors
- :mod:`~relnet.pid.kept_trim`: that trim kept beside the chip's calibration
- :mod:`~relnet.pid.readers`: the terms read from spikes (both engines), and the
  reference terms computed from the decoded error
- :mod:`~relnet.pid.extension`: the object the core calls (:data:`EXTENSION`)
- :mod:`~relnet.pid.study`: P, PI, PD and PID under disturbances, on calibrated chips
- :mod:`~relnet.pid.memory`: the memory the chip's biases leave the terms, measured
"""
from relnet.lazy import exports

_EXPORTS = {
    "TermsConfig": "relnet.pid.terms",
    "add_terms": "relnet.pid.terms",
    "TermReader": "relnet.pid.readers",
    "ReferenceTerms": "relnet.pid.readers",
    "EXTENSION": "relnet.pid.extension",
    "run_study": "relnet.pid.study",
}

__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
