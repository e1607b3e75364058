"""One closed-loop trial, on the engine its settings name."""
import time

from relnet.control.compiled.runner import run_compiled
from relnet.control.measures import measure
from relnet.control.results import LoopResult
from relnet.control.runtime_loop import run_runtime
from relnet.errors import UsageError
from relnet.network.kept_calibration import with_kept
from relnet.storage import fields_json


def run_closed_loop(schedule: "Step | DiscretePursuit | Sine", settings: "LoopSettings",
                    profile: "Profile | None" = None, plant: "Plant | None" = None,
                    progress: bool = True, built: "Built | None" = None) -> "LoopResult":
    """Run one closed-loop trial.

    Parameters
    ----------
    schedule : Step, DiscretePursuit or Sine
        The target a(t) (:mod:`relnet.control.schedules`).
    settings : LoopSettings
    profile : Profile, optional
        The chip (default: ``settings.profile``, loaded).
    plant : Plant, optional
        Default: a :class:`~relnet.control.plant.PymunkYaw` starting at ``settings.start``
        (or at the first target). Runtime engine only.
    progress : bool
        Show a progress bar.
    built : Built, optional
        A network from :func:`relnet.network.prepare.prepare`, used fresh (it must
        not have run yet). Runtime engine only.

    With ``settings.engine == "standalone"`` the loop runs as a compiled program
    (:func:`relnet.control.compiled.runner.run_compiled`), which brings its own plant and
    network; the process's Brian2 device is the runtime one again afterwards.
    A mismatched chip with no calibration asked for is calibrated on first use and kept
    with what its controller keeps beside the calibration
    (:func:`~relnet.network.kept_calibration.with_kept`), when
    ``settings.calibration`` is ``auto``; the result's settings name the files.

    Returns
    -------
    LoopResult

    Raises
    ------
    SimulationError
        The plant state or the command became non-finite (says when).
    """
    profile = profile or settings.chip()
    compiled = settings.engine == "standalone"
    if compiled and (plant is not None or built is not None):
        raise UsageError("the standalone engine compiles its own plant and network; "
                         "a Python plant or a prebuilt network needs --engine runtime")
    if built is None:
        settings = with_kept(settings, profile, fresh_process=compiled, progress=progress)
    wall0 = time.perf_counter()
    if compiled:
        series, own, run_wall = run_compiled(schedule, settings, profile, progress=progress)
    else:
        series, own, run_wall = run_runtime(schedule, settings, profile, plant=plant,
                                            progress=progress, built=built)
    # the same measures of the same series, whichever engine made them
    measures = {**measure(schedule, series, settings.rmse_window_s), **own}
    return LoopResult(settings=settings.to_json(), schedule=fields_json(schedule),
                      measures=measures, series=series, wall_s=time.perf_counter() - wall0,
                      run_wall_s=run_wall)
