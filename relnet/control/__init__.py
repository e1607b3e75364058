"""The loop around the network: the plant (the head's yaw), the target schedules, the
controller, and the runs: open and closed loop, on the runtime device or compiled into
one program.

Fourth room of the data flow (chip -> netlist -> network -> control -> study).

A closed-loop trial is a contract between three parts, as in Cleo: the network
(:func:`loop_network`), a :class:`~relnet.control.plant.Plant` (``advance``,
``command``, ``position``) and the controller (decoded error -> velocity command).
:func:`run_closed_loop` runs one trial on the engine its :class:`LoopSettings` name.

- :mod:`~relnet.control.plant`: the plant interface and the plants a run can name
  (``--plant``; others by the ``relnet.plants`` entry point)
- :mod:`~relnet.control.rotor`: the default plant, the pymunk yaw joint, its run
  parameters and its Brian2 twin
- :mod:`~relnet.control.schedules`: step, discrete target pursuit, sine; the open
  loop's held pairs
- :mod:`~relnet.control.settings`: open- and closed-loop settings
- :mod:`~relnet.control.controller`: the command ``scale (Kp c + Ki i + Kd d)``; the
  I and D terms come from an extension (:mod:`relnet.pid`)
- :mod:`~relnet.control.measures`: rise time, overshoot, RMSE, ... from trajectories
- :mod:`~relnet.control.reduced`: the loop with the network replaced by a lag and noise
- :mod:`~relnet.control.openloop`, :mod:`~relnet.control.runtime_loop`,
  :mod:`~relnet.control.compiled`, :mod:`~relnet.control.closed_loop`: the runs
"""
from relnet.lazy import exports

_EXPORTS = {
    "loop_network": "relnet.control.closed_loop",
    "run_closed_loop": "relnet.control.closed_loop",
    "OpenLoopResult": "relnet.control.openloop",
    "grid_points": "relnet.control.openloop",
    "random_points": "relnet.control.openloop",
    "run_openloop": "relnet.control.openloop",
    "Plant": "relnet.control.plant",
    "PlantSettings": "relnet.control.plant",
    "register_plant": "relnet.control.plant",
    "PymunkYaw": "relnet.control.rotor",
    "Rotor": "relnet.control.rotor",
    "YawParameters": "relnet.control.yaw",
    "LoopResult": "relnet.control.results",
    "DiscretePursuit": "relnet.control.schedules",
    "Sine": "relnet.control.schedules",
    "Step": "relnet.control.schedules",
    "make_schedule": "relnet.control.schedules",
    "ENGINES": "relnet.control.settings",
    "SCALE_DEG_S": "relnet.control.settings",
    "LoopSettings": "relnet.control.settings",
    "OpenLoopSettings": "relnet.control.settings",
}
__all__ = list(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
