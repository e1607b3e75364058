"""The loop around the network: the plant (the head's yaw), the target schedules, the P
controller, and the runs: open loop, closed loop on the runtime device, and the closed
loop compiled into one program.

Fourth room of the data flow (chip -> netlist -> network -> control -> study).

A closed-loop trial is a contract between three parts, as in Cleo: the network
(:func:`relnet.network.prepare`), a :class:`~relnet.control.plant.Plant` (``advance``,
``command``, ``position``) and the controller (decoded error -> velocity command).
:func:`run_closed_loop` runs one trial on the engine its :class:`LoopSettings` name.

- :mod:`~relnet.control.plant`: the plant interface, the pymunk yaw joint and its
  Brian2 twin
- :mod:`~relnet.control.schedules`: step, discrete target pursuit, sine
- :mod:`~relnet.control.settings`: open- and closed-loop settings
- :mod:`~relnet.control.controller`: the P command
- :mod:`~relnet.control.measures`: rise time, overshoot, RMSE, ... from trajectories
- :mod:`~relnet.control.openloop`, :mod:`~relnet.control.runtime_loop`,
  :mod:`~relnet.control.compiled`, :mod:`~relnet.control.closed_loop`: the runs
"""
from relnet.control.closed_loop import run_closed_loop
from relnet.control.openloop import OpenLoopResult, grid_points, random_points, run_openloop
from relnet.control.plant import Plant, PymunkYaw, YawParameters
from relnet.control.results import LoopResult
from relnet.control.schedules import DiscretePursuit, Sine, Step, make_schedule
from relnet.control.settings import ENGINES, SCALE_DEG_S, LoopSettings, OpenLoopSettings

__all__ = ["run_closed_loop", "OpenLoopResult", "grid_points", "random_points",
           "run_openloop", "Plant", "PymunkYaw", "YawParameters", "LoopResult",
           "DiscretePursuit", "Sine", "Step", "make_schedule", "ENGINES", "SCALE_DEG_S",
           "LoopSettings", "OpenLoopSettings"]
