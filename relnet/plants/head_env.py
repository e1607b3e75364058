"""The head as a gymnasium environment, ``relnet/HeadYaw-v0``: the rotor
(:class:`~relnet.control.rotor.PymunkYaw`) stepped one physics step (10 ms) per action.

Observation: the yaw angle (rad) and its velocity (rad/s). Action: the commanded yaw
velocity (rad/s), limited by the joint (the action space). The rotor's disturbances are
reset options (``disturbance_deg_s``, ``disturbance_from_s``, ``load_torque_n_m``,
``friction_n_m``, as :class:`~relnet.control.rotor.Rotor` declares them; a disturbance
acts from the episode's start unless ``disturbance_from_s`` says), with
``start``, the normalised position the head starts at (default 0.5), and ``target``, a
normalised position the reward is the negative distance to (default: none, reward 0).
An episode never ends by itself: a trial is as long as its loop runs it.
"""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from relnet.control.rotor import PymunkYaw, Rotor
from relnet.control.yaw import YawParameters
from relnet.errors import UsageError
from relnet.plants.gym_plant import ENV_ID

#: What a reset may set beyond the rotor's disturbances.
_OWN_OPTIONS = ("start", "target")
#: A disturbance without ``disturbance_from_s`` acts from the episode's start.
_FROM_THE_START = SimpleNamespace(onset_s=0.0)


class YawEnv(gymnasium.Env):
    """A head's yaw as an environment: an action commands its velocity (rad/s) for one
    ``dt``; the reward is minus the normalised distance from the reset's ``target``. A
    subclass makes its joint in ``reset`` (``self.joint``) and says how to drive and read
    it."""

    joint: Any = None
    target: float | None = None

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Command the yaw's velocity ``action[0]`` (rad/s) and advance one ``dt``.

        Returns
        -------
        tuple
            The observation (angle, angular velocity), the reward (minus the distance
            from the target, 0 without one), and never terminated nor truncated.
        """
        if self.joint is None:
            raise gymnasium.error.ResetNeeded("call reset() before step()")
        self._drive(float(np.asarray(action, dtype=float).reshape(-1)[0]))
        reward = 0.0 if self.target is None else -abs(self._position() - self.target)
        return self._observation(), reward, False, False, {}

    def _drive(self, rad_s: float) -> None:
        """Command ``rad_s`` and advance the joint one ``dt``."""
        raise NotImplementedError

    def _position(self) -> float:
        """The joint's normalised position."""
        raise NotImplementedError

    def _observation(self) -> np.ndarray:
        """The joint's angle (rad) and velocity (rad/s)."""
        raise NotImplementedError


class HeadYawEnv(YawEnv):
    """The iCub head's yaw joint: see the module's docstring."""

    metadata = {"render_modes": []}

    def __init__(self, params: YawParameters | None = None) -> None:
        self.params = p = params or YawParameters()
        #: simulated seconds per step
        self.dt = p.physics_dt_s
        limit, speed = math.radians(p.limit_deg), math.radians(p.velocity_limit_deg_s)
        # the observed velocity may exceed the command's limit by a disturbance's push
        self.observation_space = spaces.Box(np.array([-limit, -4 * speed]),
                                            np.array([limit, 4 * speed]), dtype=np.float64)
        self.action_space = spaces.Box(-speed, speed, shape=(1,), dtype=np.float64)
        self.rotor: PymunkYaw | None = None
        self.target: float | None = None

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """A new episode: the head at ``options["start"]`` (normalised), with the
        rotor's disturbances the other options name; returns the observation."""
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - set(_OWN_OPTIONS) - {f for f in Rotor.__dataclass_fields__
                                                      if f != "name"}
        if unknown:
            raise UsageError(f"{ENV_ID}: no reset option {', '.join(sorted(unknown))} (it "
                             f"takes {', '.join(_OWN_OPTIONS)} and the rotor's "
                             f"disturbances)")
        start = float(options.pop("start", 0.5))
        self.target = options.pop("target", None)
        rotor = Rotor(**options)
        self.rotor = self.joint = PymunkYaw(start=start, params=self.params,
                                            disturbance_deg_s=rotor.disturbance_deg_s,
                                            disturbance_from_s=rotor.onset(_FROM_THE_START),
                                            load_torque_n_m=rotor.load_torque_n_m,
                                            friction_n_m=rotor.friction_n_m)
        return self._observation(), {}

    def _drive(self, rad_s: float) -> None:
        assert self.rotor is not None, "reset() makes the rotor"
        self.rotor.command(math.degrees(rad_s))
        self.rotor.advance(self.dt)

    def _position(self) -> float:
        assert self.rotor is not None, "reset() makes the rotor"
        return self.rotor.position()

    def _observation(self) -> np.ndarray:
        assert self.rotor is not None, "reset() makes the rotor"
        body = self.rotor.body
        return np.array([body.angle, body.angular_velocity], dtype=np.float64)


def register_head() -> None:
    """Make ``relnet/HeadYaw-v0`` an id :func:`gymnasium.make` knows (once)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point=f"{__name__}:HeadYawEnv")
