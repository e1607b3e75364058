"""Studies built on the runs: the paper's experiments as resumable sweeps of trials, the
open-loop ablation and fixed points, comparisons between sets of trials, the figures
and tables, and the speed benchmark.

Last room of the data flow (chip -> netlist -> network -> control -> study); only the
command line (:mod:`relnet.cli`) sits above it.

- :mod:`~relnet.study.sweep`: trials in parallel processes or on a dask cluster, resumable
- :mod:`~relnet.study.experiments`: the closed-loop protocols of the paper's Sec. III
- :mod:`~relnet.study.openloop_studies`: the counter-measure ablation, fixed points
- :mod:`~relnet.study.compare`: two sets of trials side by side
- :mod:`~relnet.study.latency`: how long each stage takes to follow a step, from spikes
- :mod:`~relnet.study.figures`: every figure and table, traced to its results
- :mod:`~relnet.study.bench`: ``relnet bench``
"""
from relnet.lazy import exports

_EXPORTS = {
    "protocol": "relnet.study.experiments",
    "run_experiment": "relnet.study.experiments",
    "summarise": "relnet.study.experiments",
    "run_ablation": "relnet.study.openloop_studies",
    "run_trials": "relnet.study.sweep",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
