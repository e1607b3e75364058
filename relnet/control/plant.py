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

import pymunk
from brian2 import Hz, NeuronGroup, second

from relnet.control.settings import LoopSettings
from relnet.control.yaw import YawParameters
from relnet.errors import SimulationError, UsageError
from relnet.params import declaration, default_of

#: The joint's Coulomb friction when none is given: the run's default (``--friction``).
NO_FRICTION = default_of(LoopSettings, "friction_n_m")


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
        When the offset and the load torque start (s; default: never).
    load_torque_n_m : float
        A constant torque (N m, positive towards +yaw) on the head from
        ``disturbance_from_s`` on.
    friction_n_m : float
        Coulomb friction (N m): the joint holds still until the servo's torque exceeds
        it, and loses it while moving.

    With a load torque or friction the motor is the finite velocity loop of
    ``params.servo_gain_n_m_s`` (a kinematic body the head is damped to, pymunk's way of
    a velocity servo), and the friction a pymunk motor of rate 0 whose force is capped
    at ``friction_n_m`` (pymunk's way of Coulomb friction); without them, the
    simulator's ideal motor.
    """

    def __init__(self, start=0.5, params=None, disturbance_deg_s=0.0,
                 disturbance_from_s=None, load_torque_n_m=0.0, friction_n_m=NO_FRICTION):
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
        self.space.add(self.body, pymunk.PivotJoint(static, self.body, (0, 0), (0, 0)))
        # checked as the run's --friction is, by its declaration
        self.load = float(load_torque_n_m)
        self.friction = declaration(LoopSettings, "friction_n_m").check(friction_n_m)
        #: with a load or friction: the velocity loop's step (:func:`servo_values`)
        self.servo = (servo_values(self.load, self.friction, p, units=False)
                      if self.load or self.friction else None)
        self.space.add(self.motor)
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
            t = self.t + k * dt_s / n
            self.motor.rate = self._motor_rate(t)
            if self.servo is not None:
                self.motor.rate = -self._servo_velocity(-self.motor.rate, t)
            # joint damping; pymunk clears applied torques after every step
            self.body.torque = -self.params.damping_n_m_s * self.body.angular_velocity
            self.space.step(dt_s / n)
            self._hard_stop()
        self.t += dt_s
        if not (math.isfinite(self.body.angle) and math.isfinite(self.body.angular_velocity)):
            raise SimulationError(f"at t = {self.t:.3f} s the plant state is not finite "
                                  f"(angle {self.body.angle}, velocity "
                                  f"{self.body.angular_velocity}): the physics diverged")

    def _servo_velocity(self, target_rad_s, t):
        """The head's velocity after one physics step of the velocity loop towards
        ``target_rad_s``, under the load (from its onset) and the friction."""
        v = self.servo
        load = v["load_step"] if t >= self.disturbance_from - 1e-9 else 0.0
        driven = (v["servo_keep"] * self.body.angular_velocity
                  + v["servo_take"] * target_rad_s + load)
        if abs(driven) <= v["friction_step"]:
            return 0.0
        return driven - math.copysign(v["friction_step"], driven)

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
servo : 1 (shared, constant)            # 1: the finite velocity loop (load, friction)
servo_keep : 1 (shared, constant)       # I / (I + dt (K_v + B))
servo_take : 1 (shared, constant)       # dt K_v / (I + dt (K_v + B))
load_step : Hz (shared, constant)       # dt load / (I + dt (K_v + B)), from t_disturbance
friction_step : Hz (shared, constant)   # dt friction / (I + dt (K_v + B))
position = (theta * 180 / pi + limit_deg) / (2 * limit_deg) : 1
"""
PLANT_STEP = """
applied = clip(clip(command, -omega_max, omega_max) + disturbance * int(t >= t_disturbance - 1e-9*second), -omega_max, omega_max)
pushing = int(theta >= theta_max and applied > 0*Hz) + int(theta <= -theta_max and applied < 0*Hz)
theta = theta + omega * physics_dt
driven = servo_keep * omega + servo_take * applied * (1 - pushing) + load_step * int(t >= t_disturbance - 1e-9*second)
held = (driven - sign(driven) * friction_step) * int(abs(driven) > friction_step)
omega = servo * held + (1 - servo) * applied * (1 - pushing)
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


def servo_values(load_torque_n_m=0.0, friction_n_m=NO_FRICTION, params=None, units=True):
    """The shared constants of :data:`PLANT_STEP`'s velocity loop: one implicit Euler
    step of ``I dω/dt = K_v (ω_cmd - ω) - B ω + load - friction``, the friction held
    to what stops the head (as pymunk's capped motor does)."""
    p = params or YawParameters()
    dt = p.physics_dt_s
    denominator = p.inertia_kg_m2 + dt * (p.servo_gain_n_m_s + p.damping_n_m_s)
    hz = Hz if units else 1.0
    return {"servo": float(bool(load_torque_n_m or friction_n_m)),
            "servo_keep": p.inertia_kg_m2 / denominator,
            "servo_take": dt * p.servo_gain_n_m_s / denominator,
            "load_step": dt * load_torque_n_m / denominator * hz,
            "friction_step": dt * friction_n_m / denominator * hz}


def make_plant_group(start=0.5, params=None, name="plant", load_torque_n_m=0.0,
                     friction_n_m=NO_FRICTION):
    """A one-row NeuronGroup holding the rotor, updated every physics step by
    :data:`PLANT_STEP` (a ``run_regularly`` operation); a load acts from t = 0."""
    p = params or YawParameters()
    if not (0.0 <= start <= 1.0):
        raise UsageError(f"plant start position {start!r} outside [0, 1]")
    group = NeuronGroup(1, PLANT_MODEL, namespace=plant_namespace(p), name=name)
    group.theta = math.radians(p.angle(start))
    for key, value in servo_values(load_torque_n_m, friction_n_m, p).items():
        setattr(group, key, value)
    group.run_regularly(PLANT_STEP, dt=p.physics_dt_s * second, when="start")
    return group
