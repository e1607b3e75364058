"""The iCub's head as a gymnasium environment, ``relnet/iCubHead-v0``: the robot's model
in MuJoCo (:class:`~relnet.plants.icub_model.NeckYaw`), stepped one physics step (1 ms)
per action.

Observation: the neck yaw's angle (rad) and its velocity (rad/s). Action: the commanded
yaw velocity (rad/s), within the iCub simulator's 100 deg/s (the action space), through
the iCub's own velocity servo. Reset options: ``start``, the normalised position the head
starts at (default 0.5); ``target``, a normalised position the reward is the negative
distance to (default: none, reward 0). The model is the environment's argument
(``gymnasium.make(ICUB_ENV_ID, model="iCubGenova04")``; default iCubGazeboV2_7). An
episode never ends by itself. ``--plant gym:relnet/iCubHead-v0``
gives the ``--plant icub`` trial.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from relnet.errors import UsageError
from relnet.plants.head_env import YawEnv
from relnet.plants.icub import VELOCITY_LIMIT_DEG_S
from relnet.plants.icub_model import DEFAULT_MODEL, YAW, NeckYaw, head_model

#: This environment's id in gymnasium's registry.
ICUB_ENV_ID = "relnet/iCubHead-v0"
#: What a reset may set.
_OPTIONS = ("start", "target")
#: MuJoCo's step, as ``--plant icub``'s default.
_STEP_S = 1e-3


class ICubHeadEnv(YawEnv):
    """The iCub's neck yaw in MuJoCo: see the module's docstring."""

    metadata = {"render_modes": []}

    def __init__(self, model: str = DEFAULT_MODEL) -> None:
        self.model_name = model
        #: simulated seconds per step
        self.dt = _STEP_S
        self.model = head_model(model, _STEP_S)
        self.low, self.high = (float(x) for x in self.model.joint(YAW).range)
        speed = math.radians(VELOCITY_LIMIT_DEG_S)
        # the velocity may pass the command's limit for a moment, the servo's push
        self.observation_space = spaces.Box(np.array([self.low, -4 * speed]),
                                            np.array([self.high, 4 * speed]),
                                            dtype=np.float64)
        self.action_space = spaces.Box(-speed, speed, shape=(1,), dtype=np.float64)
        self.head: NeckYaw | None = None
        self.target: float | None = None

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """A new episode: the head at ``options["start"]`` (normalised); returns the
        observation."""
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - set(_OPTIONS)
        if unknown:
            raise UsageError(f"{ICUB_ENV_ID}: no reset option {', '.join(sorted(unknown))} "
                             f"(it takes {', '.join(_OPTIONS)})")
        start = float(options.get("start", 0.5))
        self.target = options.get("target")
        self.head = self.joint = NeckYaw(self.model,
                                         self.low + start * (self.high - self.low))
        return self._observation(), {}

    def _drive(self, rad_s: float) -> None:
        assert self.head is not None, "reset() makes the head"
        self.head.set_velocity(rad_s)
        self.head.step(1)

    def _position(self) -> float:
        assert self.head is not None, "reset() makes the head"
        return (self.head.angle() - self.low) / (self.high - self.low)

    def _observation(self) -> np.ndarray:
        assert self.head is not None, "reset() makes the head"
        return np.array([self.head.angle(), self.head.velocity()], dtype=np.float64)


def register_icub_head() -> None:
    """Make ``relnet/iCubHead-v0`` an id :func:`gymnasium.make` knows (once)."""
    if ICUB_ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ICUB_ENV_ID, entry_point=f"{__name__}:ICubHeadEnv")
