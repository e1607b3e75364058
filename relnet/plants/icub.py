"""The iCub itself as the loop's plant: ``--plant icub``.

The robot's official model (icub-models) in MuJoCo, its base fixed, its body held at home
and its neck's yaw commanded in velocity (deg/s) through the iCub's own servo
(:mod:`relnet.plants.icub_model`). The normalised position is the yaw's angle over the
joint's range (-50 to +50 deg in the simulator's models), as the rotor's is over its own;
the command is limited at the iCub simulator's 100 deg/s, as the rotor's. MuJoCo steps
the model at ``--icub-step`` (1 ms) in lockstep with the loop, which advances it 20 ms at
a time. ``--video FILE`` (``.mp4``, ``.gif``) films the head from the front, the target
marked in the scene and the two plotted beside it (:mod:`relnet.plants.icub_video`).

The plant has no Brian2 equations: it runs on the runtime engine.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List

from relnet.control.plant import Plant, PlantSettings
from relnet.control.yaw import YawParameters
from relnet.errors import SimulationError, UsageError
from relnet.network.chip_settings import ChipSettings
from relnet.params import PLANT, default_of, param
from relnet.plants import icub_model
from relnet.plants.icub_model import DEFAULT_MODEL, NeckYaw, describe, head_model
from relnet.plants.icub_video import Film, renderer_backend, write_video

#: The commanded velocity's limit (deg/s): the iCub simulator's, as the rotor's.
VELOCITY_LIMIT_DEG_S = YawParameters().velocity_limit_deg_s
#: How often the loop reads the plant by default (s): a whole number of steps.
ENCODE_PERIOD_S = default_of(ChipSettings, "encode_period_s")
#: The video's frames per simulated second: it plays in real time.
FPS = 25
#: What ``--video`` may write.
VIDEO_SUFFIXES = (".mp4", ".gif")
#: How close the loop's advance must come to whole physics steps (s).
_STEP_SLACK = 1e-9


@dataclass(frozen=True)
class ICub(PlantSettings):
    """The iCub's model in MuJoCo and how the loop drives it."""

    name = "icub"
    limited = f"velocity commands at the {VELOCITY_LIMIT_DEG_S:g} deg/s limit"

    icub_model: str = param(DEFAULT_MODEL, "--icub-model", "the iCub model icub-models "
                            "ships (the simulator's iCubGazeboV2_5-2_7, a real robot's)",
                            kind=str, metavar="NAME", stage=PLANT)
    icub_step_s: float = param(1e-3, "--icub-step", "MuJoCo's physics step", unit="s",
                               low=0.0, low_open=True, high=1e-3, metavar="S", stage=PLANT)
    video: str = param("", "--video", "film the head as it turns into FILE (.mp4 or .gif, "
                       "25 frames a simulated second)", kind=str, metavar="FILE",
                       stage=PLANT)

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.video and Path(self.video).suffix.lower() not in VIDEO_SUFFIXES:
            raise UsageError(f"{self.flag('video')} {self.video!r}: a .mp4 or .gif file")
        for period, what in ((ENCODE_PERIOD_S, "the loop's reads"), (1 / FPS, "frames")):
            steps = period / self.icub_step_s
            if abs(steps - round(steps)) > 1e-6:
                raise UsageError(f"{self.flag('icub_step_s')} {self.icub_step_s:g}: {what} "
                                 f"{period * 1e3:g} ms apart must be a whole number of "
                                 f"steps")
        # an unknown name (refused with the list), a model without a neck or with a head
        # MuJoCo cannot move: said now, before any work
        head_model(self.icub_model, self.icub_step_s)

    def make(self, start: float, schedule: Any) -> ICubHead:
        if self.video:
            renderer_backend()              # nothing to film with: said before the trial
        return ICubHead(self, start, schedule)

    def notes(self) -> List[str]:
        d = describe(head_model(self.icub_model, self.icub_step_s))
        return [f"iCub model {self.icub_model} in MuJoCo (runtime engine), neck yaw "
                f"{d['yaw_low_deg']:g} to {d['yaw_high_deg']:+g} deg onto [0, 1], head "
                f"{d['head_mass_kg']:.3f} kg, {d['yaw_inertia_kg_m2']:.4f} kg m^2 about "
                f"the yaw, damping {d['yaw_damping_n_m_s']:g} N m s/rad, servo torque "
                f"limit {d['torque_limit_n_m']:.2f} N m, step {self.icub_step_s * 1e3:g} ms"]


class ICubHead(Plant):
    """One trial of the iCub's head: see the module's docstring.

    Parameters
    ----------
    settings : ICub
    start : float
        The normalised position the head starts at.
    schedule : Schedule
        The target a(t), for the video's marker and plot.
    """

    def __init__(self, settings: ICub, start: float, schedule: Any) -> None:
        self.settings, self.schedule = settings, schedule
        model = head_model(settings.icub_model, settings.icub_step_s)
        self.low, self.high = (float(x) for x in model.joint(icub_model.YAW).range)
        self.head = NeckYaw(model, self.angle_of(start))
        self.limit = math.radians(VELOCITY_LIMIT_DEG_S)
        self.steps = 0
        self.commands = self.limited = 0
        self.frame_steps = round(1.0 / FPS / settings.icub_step_s)
        #: (t, angle, target angle) of each frame filmed (rad), with --video
        self.frames: List[tuple[float, float, float]] = []
        self._film()

    def angle_of(self, position: float) -> float:
        """The yaw's angle (rad) of a normalised position."""
        return self.low + position * (self.high - self.low)

    def position(self) -> float:
        return (self.head.angle() - self.low) / (self.high - self.low)

    def command(self, velocity_deg_s: float) -> None:
        wanted = math.radians(velocity_deg_s)
        limited = min(self.limit, max(-self.limit, wanted))
        self.commands += 1
        self.limited += limited != wanted
        self.head.set_velocity(limited)

    def advance(self, dt_s: float) -> None:
        steps = round(dt_s / self.settings.icub_step_s)
        if steps < 0 or abs(steps * self.settings.icub_step_s - dt_s) > _STEP_SLACK:
            raise SimulationError(f"--plant icub: the loop advances {dt_s:g} s, not a whole "
                                  f"number of its {self.settings.icub_step_s:g} s steps")
        while steps:
            # with a video, a frame is filmed at each of its times on the way
            chunk = steps if not self.settings.video else min(
                steps, self.frame_steps - self.steps % self.frame_steps)
            self.head.step(chunk)
            self.steps += chunk
            steps -= chunk
            self._film()

    def _film(self) -> None:
        if self.settings.video and self.steps % self.frame_steps == 0:
            t = self.steps * self.settings.icub_step_s
            self.frames.append((t, self.head.angle(), self.angle_of(self.schedule(t))))

    def saturated_fraction(self) -> float:
        return self.limited / self.commands if self.commands else 0.0

    def state(self) -> Dict[str, float]:
        return {"angle_deg": math.degrees(self.head.angle()),
                "velocity_deg_s": math.degrees(self.head.velocity()),
                "torque_n_m": self.head.torque()}

    def close(self) -> None:
        """With ``--video``, film what was simulated (all of it, or until a trial that
        had to stop stopped). A video that fails is said on stderr: the trial's results,
        which the caller has still to keep, are not lost to it."""
        if self.settings.video and len(self.frames) > 1:
            try:
                write_video(Film(model=self.settings.icub_model, frames=self.frames,
                                 low=self.low, high=self.high), Path(self.settings.video))
            except SimulationError as err:
                print(f"relnet: {err}; the trial's results are kept", file=sys.stderr)
