"""The iCub's official model (icub-models) in MuJoCo, its body held at home and its neck's
yaw driven as the robot's own velocity control drives it.

The model is the robot's URDF as icub-models ships it (the simulator's
``iCubGazeboV2_5``–``2_7`` and the real robots), read by MuJoCo with its base fixed to
the world and with its own inertias, joint damping, limits and gravity. Every joint but
the neck's yaw is welded at the iCub's home posture (:data:`HOME`), as the robot's
position control holds it while the head turns. Collisions are off: the joint's limits
stop it, and the head's convex hull would touch the neck's.

The yaw's servo is the robot's: in velocity mode the iCub's firmware integrates the
commanded velocity into a reference position and drives the motor by its position
controller (a proportional gain on the error), its output limited by the motor's current
(:data:`YAW_SERVO`, sources in docs/icub.md). In MuJoCo this is an ``intvelocity``
actuator: its activation integrates the command, within the joint's range, and its force
is the gain times (activation - angle), limited to the motor's torque at the joint.

The physics needs no mesh: :func:`head_model` compiles the model without its geoms (the
inertias are the URDF's own), and :func:`scene_model` with its visual meshes and a
marker at the target, for the video (:mod:`relnet.plants.icub_video`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Dict, Tuple

import numpy as np

from relnet.errors import SimulationError, UsageError

#: The model a run drives when it names none: the iCub simulator's current one.
DEFAULT_MODEL = "iCubGazeboV2_7"
#: The joint the loop turns.
YAW = "neck_yaw"
#: The iCub's home posture (deg) of the joints that are not 0 there: its arms' home
#: (robots-configuration, iCubGenova04/calibrators/left_arm-calib.xml, positionHome,
#: the right arm's the same); the torso, legs and neck are at 0.
HOME = {f"{side}_{joint}": angle for side in ("l", "r")
        for joint, angle in (("shoulder_pitch", -30.0), ("shoulder_roll", 30.0),
                             ("elbow", 45.0))}
#: How icub-models' URDFs name the folder of their meshes (``share/iCub``).
_PACKAGE = "package://iCub/"


@dataclass(frozen=True)
class Servo:
    """The iCub's velocity control of one joint: a reference integrated from the
    command, a proportional position loop, its output limited by the motor's current.

    Attributes
    ----------
    motor_torque_n_m : float
        The motor's rated torque.
    gear_ratio : float
        Motor turns per joint turn.
    peak_over_nominal : float
        The firmware's peak current over its nominal one: the torque it allows for a
        moment, above the rated one.
    kp_pwm_per_deg : float
        The firmware's position gain (PWM counts per degree of error).
    full_pwm : float
        The PWM count of full drive.
    """

    motor_torque_n_m: float
    gear_ratio: float
    peak_over_nominal: float
    kp_pwm_per_deg: float
    full_pwm: float

    @property
    def torque_limit_n_m(self) -> float:
        """The largest torque at the joint: the rated torque at the peak current,
        through the gear."""
        return self.motor_torque_n_m * self.peak_over_nominal * self.gear_ratio

    @property
    def gain_n_m_per_rad(self) -> float:
        """The position loop's gain at the joint: full drive (the torque limit) at the
        error where the PWM reaches full scale."""
        return self.torque_limit_n_m / math.radians(self.full_pwm / self.kp_pwm_per_deg)


#: The neck yaw's servo (docs/icub.md): a Faulhaber 2224 SR DC motor (6.8 mN m rated)
#: through a 100:1 Harmonic Drive; iCubGenova04's firmware: peak 1500 mA over nominal
#: 700 mA, position gain 1100 PWM/deg of 3360 full scale.
YAW_SERVO = Servo(motor_torque_n_m=6.8e-3, gear_ratio=100.0, peak_over_nominal=1500 / 700,
                  kp_pwm_per_deg=1100.0, full_pwm=3360.0)


def _mujoco() -> Any:
    """mujoco (an extra), or a UsageError saying how to install it."""
    try:
        import mujoco
    except ImportError:
        raise UsageError("--plant icub needs MuJoCo and icub-models: pip install "
                         "'relnet[icub]'") from None
    return mujoco


def model_names() -> Tuple[str, ...]:
    """The models icub-models ships, by name (the simulator's and the real robots')."""
    try:
        import icub_models
    except ImportError:
        raise UsageError("--plant icub needs MuJoCo and icub-models: pip install "
                         "'relnet[icub]'") from None
    return tuple(sorted(icub_models.get_robot_names()))


def urdf_of(name: str) -> Path:
    """The URDF of model ``name``, or a UsageError naming the models there are."""
    names = model_names()
    if name not in names:
        raise UsageError(f"--icub-model {name!r}: one of {', '.join(names)}")
    import icub_models
    return Path(icub_models.get_model_file(name))


def _spec(name: str) -> Any:
    """The URDF of model ``name`` as a MuJoCo spec, its meshes found in icub-models."""
    mujoco, urdf = _mujoco(), urdf_of(name)
    # share/iCub/robots/NAME/model.urdf: its meshes are under share/iCub/meshes
    text = urdf.read_text().replace(_PACKAGE, f"{urdf.parents[2]}/")
    head = text.index(">", text.index("<robot")) + 1
    compiler = '<mujoco><compiler discardvisual="false"/></mujoco>'
    try:
        spec = mujoco.MjSpec.from_string(text[:head] + compiler + text[head:])
    except ValueError as err:
        raise UsageError(f"--icub-model {name}: MuJoCo cannot read {urdf}: {err}") from None
    if YAW not in {j.name for j in spec.joints}:
        raise UsageError(f"--icub-model {name}: it has no joint {YAW} (a part, not a "
                         f"robot with a head)")
    return spec


def _weld_at_home(spec: Any, mujoco: Any, name: str) -> None:
    """Every joint of ``spec`` but the yaw removed, its body fixed where the home
    posture puts it in its parent's frame."""
    _held_inertia(spec, name)
    posed = _compile(spec, "the model")
    data = mujoco.MjData(posed)
    for joint, angle in HOME.items():
        if joint in {posed.joint(j).name for j in range(posed.njnt)}:
            data.qpos[posed.joint(joint).qposadr[0]] = math.radians(angle)
    mujoco.mj_kinematics(posed, data)
    for body in spec.bodies:
        if body.name == "world":
            continue
        child = posed.body(body.name).id
        parent = posed.body_parentid[child]
        rotation = data.xmat[parent].reshape(3, 3)
        inverse, relative = np.zeros(4), np.zeros(4)
        mujoco.mju_negQuat(inverse, data.xquat[parent])
        mujoco.mju_mulQuat(relative, inverse, data.xquat[child])
        body.pos = rotation.T @ (data.xpos[child] - data.xpos[parent])
        body.quat = relative
    for joint in [j for j in spec.joints if j.name != YAW]:
        spec.delete(joint)


def _held_inertia(spec: Any, name: str) -> None:
    """A plain inertia for each body the yaw does not carry: welded to the world, it
    moves nothing, and some of the real robots' URDFs give such a body one MuJoCo
    refuses (not positive definite)."""
    yaw_body = next(b for b in spec.bodies if any(j.name == YAW for j in b.joints))
    carried, stack = set(), [yaw_body]
    while stack:
        body = stack.pop()
        carried.add(body.name)
        stack.extend(body.bodies)
        xx, yy, zz, xy, xz, yz = body.fullinertia
        tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        if body.explicitinertial and np.all(np.isfinite(tensor)) and \
                np.linalg.eigvalsh(tensor).min() <= 0:
            raise UsageError(f"--icub-model {name}: its URDF gives {body.name}, which "
                             f"{YAW} turns, no inertia a body can have ({body.fullinertia})")
    for body in spec.bodies:
        if body.name not in carried and body.name != "world":
            body.fullinertia = [math.nan] * 6
            body.inertia, body.iquat = [1e-4] * 3, [1, 0, 0, 0]


def _compile(spec: Any, what: str) -> Any:
    """``spec`` compiled, or a UsageError naming what is missing (a mesh file)."""
    try:
        return spec.compile()
    except ValueError as err:
        raise UsageError(f"--plant icub: MuJoCo cannot compile {what}: "
                         f"{str(err).splitlines()[0]}") from None


def _add_servo(spec: Any, mujoco: Any) -> None:
    """The yaw's velocity servo (:data:`YAW_SERVO`) as an ``intvelocity`` actuator."""
    joint = spec.joint(YAW)
    servo = spec.add_actuator(name=f"{YAW}_servo", target=YAW,
                              trntype=mujoco.mjtTrn.mjTRN_JOINT)
    servo.set_to_intvelocity(kp=YAW_SERVO.gain_n_m_per_rad)
    # the reference stops at the joint's limits, as the firmware's does
    servo.actlimited, servo.actrange = True, joint.range
    limit = YAW_SERVO.torque_limit_n_m
    servo.forcelimited, servo.forcerange = True, [-limit, limit]


def _built(name: str, step_s: float, visual: bool) -> Any:
    """Model ``name`` welded at home with the yaw's servo; with its visual meshes and
    a target marker (``visual``), or without a geom."""
    mujoco = _mujoco()
    spec = _spec(name)
    for geom in list(spec.geoms):
        if visual and geom.group == VISUAL_GROUP:
            geom.contype = geom.conaffinity = 0
        else:
            spec.delete(geom)
    if not visual:
        for mesh in list(spec.meshes):
            spec.delete(mesh)
    _weld_at_home(spec, mujoco, name)
    _add_servo(spec, mujoco)
    spec.option.timestep = step_s
    if visual:
        marker = spec.worldbody.add_body(name=MARKER, mocap=True)
        marker.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.015, 0, 0],
                        rgba=[0.9, 0.15, 0.1, 1], contype=0, conaffinity=0,
                        group=VISUAL_GROUP)
        # no shadow: a software renderer pays most of a frame for its map
        spec.worldbody.add_light(pos=[-1.5, 0, 1.5], dir=[1, 0, -1], diffuse=[0.8] * 3,
                                 castshadow=False)
    return _compile(spec, f"--icub-model {name}")


#: The group icub-models' visual geoms are in, as MuJoCo reads the URDF.
VISUAL_GROUP = 1
#: The body of the target's marker in the scene.
MARKER = "target_marker"


@lru_cache(maxsize=4)
def head_model(name: str = DEFAULT_MODEL, step_s: float = 1e-3) -> Any:
    """The physics of model ``name`` at step ``step_s``: no geom, the yaw alone free."""
    return _built(name, step_s, visual=False)


def scene_model(name: str = DEFAULT_MODEL) -> Any:
    """Model ``name`` as it is seen: its visual meshes and the target's marker."""
    return _built(name, 1e-3, visual=True)


def describe(model: Any) -> Dict[str, float]:
    """What a run says of a head model: its yaw's range (deg), the head's mass (kg) and
    inertia about the yaw's axis (kg m^2), the servo's torque limit (N m)."""
    mujoco = _mujoco()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    joint = model.joint(YAW)
    dof = int(joint.dofadr[0])
    inertia = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, inertia)
    low, high = np.degrees(joint.range)
    return {"yaw_low_deg": float(low), "yaw_high_deg": float(high),
            "head_mass_kg": float(model.body_subtreemass[model.jnt_bodyid[joint.id]]),
            "yaw_inertia_kg_m2": float(inertia[dof, dof]),
            "yaw_damping_n_m_s": float(model.dof_damping[dof]),
            "torque_limit_n_m": YAW_SERVO.torque_limit_n_m}


class NeckYaw:
    """One head in MuJoCo: its yaw set to a velocity (rad/s), stepped, read.

    Parameters
    ----------
    model : mujoco.MjModel
        From :func:`head_model`.
    angle_rad : float
        Where the head starts, its servo's reference there.
    """

    def __init__(self, model: Any, angle_rad: float) -> None:
        self.mujoco = _mujoco()
        self.model, self.data = model, self.mujoco.MjData(model)
        joint = model.joint(YAW)
        self.qpos, self.dof = int(joint.qposadr[0]), int(joint.dofadr[0])
        self.data.qpos[self.qpos] = angle_rad
        self.data.act[0] = angle_rad
        self.mujoco.mj_forward(model, self.data)

    def set_velocity(self, rad_s: float) -> None:
        """Command the yaw's velocity; it holds until the next command."""
        self.data.ctrl[0] = rad_s

    def step(self, steps: int) -> None:
        """Advance ``steps`` physics steps; a non-finite state or a warning of MuJoCo's
        stops the trial, naming the time and the joint. MuJoCo's own warning handler,
        which prints and writes MUJOCO_LOG.TXT where the user stands, is replaced while
        it steps (and restored): its message goes into the error instead."""
        warnings: list = []
        before = self.data.warning.number.copy()
        # a warning resets MuJoCo's data, its time too: the end of the advance is said
        end = self.data.time + steps * self.model.opt.timestep
        handler = self.mujoco.get_mju_user_warning()
        self.mujoco.set_mju_user_warning(warnings.append)
        try:
            self.mujoco.mj_step(self.model, self.data, nstep=steps)
        finally:
            self.mujoco.set_mju_user_warning(handler)
        state = (self.data.qpos[self.qpos], self.data.qvel[self.dof])
        warned = np.flatnonzero(self.data.warning.number > before)
        if warnings or len(warned) or not np.all(np.isfinite(state)):
            what = (f"{self.mujoco.mjtWarning(int(warned[0])).name}"
                    f"{': ' + warnings[0] if warnings else ''}" if len(warned)
                    else f"a non-finite state (angle {state[0]}, velocity {state[1]})")
            raise SimulationError(f"at t = {end:.3f} s MuJoCo stopped the "
                                  f"iCub's {YAW}: {what}")

    def angle(self) -> float:
        """The yaw's angle (rad)."""
        return float(self.data.qpos[self.qpos])

    def velocity(self) -> float:
        """The yaw's angular velocity (rad/s)."""
        return float(self.data.qvel[self.dof])

    def torque(self) -> float:
        """The servo's torque now (N m)."""
        return float(self.data.actuator_force[0])
