"""The plant: the yaw joint of an iCub head, as a pymunk rotor.

The loop only talks to a :class:`Plant`: read the normalised position, command a
velocity, advance time. Another plant (a real robot over YARP, another joint) slots in
by implementing those three methods.

The iCub simulator drives the joint in velocity mode through an ideal velocity source
(an ODE motor with a torque cap) at a 10 ms physics step; here pymunk's SimpleMotor
plays that part, with the yaw inertia and joint damping of the iCub model and hard
stops at +-55 degrees (iCub simulator's head yaw range).

Normalised position: ``b = (theta + 55 deg) / 110 deg``.
"""
import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

import pymunk
from brian2 import Hz, NeuronGroup, second

from relnet.errors import SimulationError, UsageError


class Plant(ABC):
    """What the closed loop needs from a joint."""

    @abstractmethod
    def position(self):
        """Encoder reading, normalised to [0, 1]."""

    @abstractmethod
    def command(self, velocity_deg_s):
        """Set the commanded joint velocity (deg/s); it holds until the next command."""

    @abstractmethod
    def advance(self, dt_s):
        """Advance the plant by ``dt_s`` seconds under the current command."""

    def state(self):
        """Return a dict of the plant's state for the results (angle, velocity, ...)."""
        return {}


@dataclass(frozen=True)
class YawParameters:
    """The iCub head yaw joint (sources in docs/loop.md)."""

    limit_deg: float = 55.0          # iCub simulator (real robots: 45-50)
    velocity_limit_deg_s: float = 100.0
    inertia_kg_m2: float = 0.0064    # head link about the neck-yaw axis (icub-models URDF)
    damping_n_m_s: float = 0.06      # joint damping (icub-models URDF)
    torque_cap_n_m: float = 1000.0   # ODE motor max force in the iCub simulator
    physics_dt_s: float = 0.01       # the simulator's physics step

    def normalise(self, angle_deg):
        """Angle (deg) -> normalised position in [0, 1]."""
        return (angle_deg + self.limit_deg) / (2 * self.limit_deg)

    def angle(self, position):
        """Normalised position -> angle (deg)."""
        return position * 2 * self.limit_deg - self.limit_deg


class PymunkYaw(Plant):
    """A rotor on a pivot, driven by a velocity motor with a torque cap, between limits.

    Parameters
    ----------
    start : float
        Initial normalised position in [0, 1].
    params : YawParameters, optional
    disturbance_deg_s : float
        Velocity offset (deg/s) added to the (limited) command from
        ``disturbance_from_s`` on; the sum is limited again.
    disturbance_from_s : float, optional
        When the offset starts (s; default: never).
    """

    def __init__(self, start=0.5, params=None, disturbance_deg_s=0.0,
                 disturbance_from_s=None):
        self.params = p = params or YawParameters()
        #: a constant velocity offset added to the commanded velocity from a time on (a
        #: motor offset after the controller: what a P loop on an integrator cannot
        #: remove), the joint's limit still holding
        self.disturbance = float(disturbance_deg_s)
        self.disturbance_from = (math.inf if disturbance_from_s is None
                                 else float(disturbance_from_s))
        if not (0.0 <= start <= 1.0):
            raise UsageError(f"plant start position {start!r} outside [0, 1]")
        self.space = pymunk.Space()
        self.body = pymunk.Body(mass=1.0, moment=p.inertia_kg_m2)
        self.body.angle = math.radians(p.angle(start))
        static = self.space.static_body
        self.motor = pymunk.SimpleMotor(static, self.body, 0.0)
        self.motor.max_force = p.torque_cap_n_m
        self.space.add(self.body, pymunk.PivotJoint(static, self.body, (0, 0), (0, 0)),
                       self.motor)
        self.t = 0.0
        self.commanded = self.applied = 0.0
        self.saturated_steps = 0
        self.steps = 0

    def position(self):
        return self.params.normalise(math.degrees(self.body.angle))

    def command(self, velocity_deg_s):
        if not math.isfinite(velocity_deg_s):
            raise SimulationError(f"at t = {self.t:.3f} s the velocity command is "
                                  f"{velocity_deg_s!r}: the controller's output is not finite")
        self.commanded = float(velocity_deg_s)
        cap = self.params.velocity_limit_deg_s
        # the joint's own velocity limit: the actuator saturates (counted, not hidden)
        self.applied = max(-cap, min(cap, self.commanded))
        self.saturated_steps += self.applied != self.commanded
        self.steps += 1

    def advance(self, dt_s):
        if dt_s < 0:
            raise SimulationError(f"plant asked to go back in time by {-dt_s} s")
        n = max(1, math.ceil(dt_s / self.params.physics_dt_s - 1e-9)) if dt_s > 0 else 0
        for k in range(n):
            self.motor.rate = self._motor_rate(self.t + k * dt_s / n)
            # joint damping; pymunk clears applied torques after every step
            self.body.torque = -self.params.damping_n_m_s * self.body.angular_velocity
            self.space.step(dt_s / n)
            self._hard_stop()
        self.t += dt_s
        if not (math.isfinite(self.body.angle) and math.isfinite(self.body.angular_velocity)):
            raise SimulationError(f"at t = {self.t:.3f} s the plant state is not finite "
                                  f"(angle {self.body.angle}, velocity "
                                  f"{self.body.angular_velocity}): the physics diverged")

    def _hard_stop(self):
        """A hard mechanical stop at +-limit: the head stops there, velocity zero. (A
        pymunk RotaryLimitJoint fighting a 1000 N m motor on a 0.0064 kg m^2 head
        saturates both constraints, and the head then stays stuck at the stop for
        seconds after the command reverses.)"""
        limit = math.radians(self.params.limit_deg)
        if abs(self.body.angle) > limit:
            self.body.angle = math.copysign(limit, self.body.angle)
            self.body.angular_velocity = 0.0

    def _motor_rate(self, t):
        """The motor's rate at time ``t``: the applied velocity (plus the disturbance,
        limited again), or 0 when that would push the joint further into a stop (the
        robot's joint controller stops at its limits)."""
        velocity = self.applied
        if t >= self.disturbance_from - 1e-9:
            cap = self.params.velocity_limit_deg_s
            velocity = max(-cap, min(cap, velocity + self.disturbance))
        angle = math.degrees(self.body.angle)
        limit = self.params.limit_deg
        pushing_out = ((angle >= limit and velocity > 0)
                       or (angle <= -limit and velocity < 0))
        # pymunk's SimpleMotor drives its second body at -rate relative to the first
        return 0.0 if pushing_out else -math.radians(velocity)

    def state(self):
        return {"angle_deg": math.degrees(self.body.angle),
                "velocity_deg_s": math.degrees(self.body.angular_velocity)}


#: The same rotor as Brian2 code, so that a loop can run as one compiled program (where
#: ``network_operation`` is not available). It is the discrete update pymunk performs
#: every physics step, in pymunk's order: the position moves with the velocity of the
#: previous step, then the motor sets the new velocity (the 1000 N m cap brings a
#: 0.0064 kg m^2 head to any speed within one 10 ms step), then the hard stop.
#: Angles in radians, velocities in rad/s (Hz); ``command`` is set by the controller.
PLANT_MODEL = """
theta : 1
omega : Hz
command : Hz
disturbance : Hz (shared, constant)     # velocity offset from t_disturbance on
t_disturbance : second (shared, constant)
position = (theta * 180 / pi + limit_deg) / (2 * limit_deg) : 1
"""
PLANT_STEP = """
applied = clip(clip(command, -omega_max, omega_max) + disturbance * int(t >= t_disturbance - 1e-9*second), -omega_max, omega_max)
pushing = int(theta >= theta_max and applied > 0*Hz) + int(theta <= -theta_max and applied < 0*Hz)
theta = theta + omega * physics_dt
omega = applied * (1 - pushing)
stopped = int(abs(theta) > theta_max)
theta = clip(theta, -theta_max, theta_max)
omega = omega * (1 - stopped)
"""


def plant_namespace(params=None):
    """The constants :data:`PLANT_STEP` needs, from :class:`YawParameters`."""
    p = params or YawParameters()
    return {"limit_deg": p.limit_deg, "theta_max": math.radians(p.limit_deg),
            "omega_max": math.radians(p.velocity_limit_deg_s) * Hz,
            "physics_dt": p.physics_dt_s * second}


def make_plant_group(start=0.5, params=None, name="plant"):
    """A one-row NeuronGroup holding the rotor, updated every physics step by
    :data:`PLANT_STEP` (a ``run_regularly`` operation)."""
    p = params or YawParameters()
    if not (0.0 <= start <= 1.0):
        raise UsageError(f"plant start position {start!r} outside [0, 1]")
    group = NeuronGroup(1, PLANT_MODEL, namespace=plant_namespace(p), name=name)
    group.theta = math.radians(p.angle(start))
    group.run_regularly(PLANT_STEP, dt=p.physics_dt_s * second, when="start")
    return group
