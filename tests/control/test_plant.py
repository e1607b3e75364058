"""The pymunk yaw rotor: velocity tracking, limits, velocity cap, integration."""
import math

import pytest

from relnet.control.rotor import PLANT_MODEL, PLANT_STEP, PymunkYaw, plant_namespace, servo_values
from relnet.control.yaw import YawParameters
from relnet.errors import SimulationError, UsageError


def test_reaches_the_commanded_velocity_and_integrates_position():
    plant = PymunkYaw(start=0.5)
    plant.command(40.0)
    plant.advance(0.5)
    assert plant.state()["velocity_deg_s"] == pytest.approx(40.0, rel=0.01)
    # 40 deg/s for 0.5 s, less the first 10 ms physics step in which pymunk integrates
    # the position before the motor has brought the rotor up to speed
    assert plant.position() == pytest.approx(0.5 + 40 * (0.5 - 0.01) / 110, abs=1e-4)
    plant.command(-20.0)
    plant.advance(1.0)
    assert plant.state()["angle_deg"] == pytest.approx(0.0, abs=0.3)


def test_stops_at_the_limits():
    plant = PymunkYaw(start=0.9)
    plant.command(80.0)
    plant.advance(3.0)
    assert plant.state()["angle_deg"] == pytest.approx(55.0, abs=0.2)
    assert plant.position() == pytest.approx(1.0, abs=2e-3)
    plant.command(-80.0)
    plant.advance(3.0)
    assert plant.position() == pytest.approx(0.0, abs=2e-3)


@pytest.mark.parametrize("speed", [5.0, 20.0])
def test_leaves_a_limit_it_was_pressed_into(speed):
    """Regression: after pressing into the stop at full speed, a slow reversal must move
    the head away (it used to stay stuck at the limit)."""
    plant = PymunkYaw(start=0.9)
    plant.command(100.0)
    plant.advance(1.5)
    plant.command(-speed)
    plant.advance(0.5)
    assert plant.state()["angle_deg"] == pytest.approx(55.0 - speed * 0.5, abs=speed * 0.011)


def test_never_exceeds_the_velocity_cap():
    plant = PymunkYaw(start=0.0)
    plant.command(500.0)
    peak = 0.0
    for _ in range(50):
        plant.advance(0.02)
        peak = max(peak, abs(plant.state()["velocity_deg_s"]))
    assert peak <= YawParameters().velocity_limit_deg_s * 1.001
    assert plant.saturated_steps == 1


def test_substeps_are_at_most_10_ms():
    plant = PymunkYaw(start=0.5)
    calls = []
    step = plant.space.step
    plant.space.step = lambda dt: (calls.append(dt), step(dt))
    plant.advance(0.06)
    assert len(calls) == 6 and max(calls) <= 0.01 + 1e-12


def test_bad_values_are_errors():
    with pytest.raises(UsageError):
        PymunkYaw(start=1.5)
    plant = PymunkYaw()
    with pytest.raises(SimulationError, match="not finite"):
        plant.command(math.nan)


def make_plant_group(start, name, load_torque_n_m, friction_n_m):
    """A one-row NeuronGroup holding the rotor, updated every physics step by
    PLANT_STEP (as the compiled loop's controller is); a load acts from t = 0."""
    from brian2 import NeuronGroup, second
    p = YawParameters()
    group = NeuronGroup(1, PLANT_MODEL, namespace=plant_namespace(p), name=name)
    group.theta = math.radians(p.angle(start))
    for key, value in servo_values(load_torque_n_m, friction_n_m, p).items():
        setattr(group, key, value)
    group.run_regularly(PLANT_STEP, dt=p.physics_dt_s * second, when="start")
    return group


@pytest.mark.parametrize("load, friction", [(0.0, 0.0), (0.1, 0.0), (-0.05, 0.08)])
def test_equation_plant_matches_pymunk_at_every_control_step(load, friction):
    """The Brian2 rotor (for a compiled loop) and the pymunk one, fed the same commands
    (changing every 60 ms, into and out of both stops), agree within 1e-3 every 20 ms,
    with and without a load torque and Coulomb friction."""
    import numpy as np
    from brian2 import Hz, Network, StateMonitor, TimedArray, ms

    rng = np.random.default_rng(5)
    commands = np.concatenate([rng.uniform(-150, 150, 40), [120] * 20, [-30] * 10,
                               [-150] * 30, [40] * 10])
    group = make_plant_group(start=0.6, name="checked_plant", load_torque_n_m=load,
                             friction_n_m=friction)
    group.namespace["command_table"] = TimedArray(np.radians(commands) * Hz, dt=60 * ms)
    group.run_regularly("command = command_table(t)", dt=60 * ms, when="start", order=-1)
    # sampled before the updates of its time step: the state after all earlier steps,
    # which is what pymunk holds after advance() to that time
    monitor = StateMonitor(group, "position", record=0, dt=20 * ms, when="start", order=-2)
    Network(group, monitor).run(len(commands) * 60 * ms + 20 * ms)
    ref = PymunkYaw(start=0.6, load_torque_n_m=load, friction_n_m=friction,
                    disturbance_from_s=0.0)
    expected = []
    for k in range(len(commands) * 3):
        if k % 3 == 0:
            ref.command(float(commands[k // 3]))
        ref.advance(0.02)
        expected.append(ref.position())
    got = np.asarray(monitor.position[0])[1:len(expected) + 1]
    assert len(got) == len(expected)
    assert np.max(np.abs(got - np.asarray(expected))) <= 1e-3
    assert np.isclose(min(expected), 0.0) and np.isclose(max(expected), 1.0)   # both stops


def test_a_velocity_offset_moves_the_joint_from_its_onset_and_keeps_the_limit():
    plant = PymunkYaw(start=0.5, disturbance_deg_s=10.0, disturbance_from_s=0.5)
    plant.command(0.0)
    plant.advance(0.5)
    assert plant.state()["angle_deg"] == pytest.approx(0.0, abs=1e-9)   # not yet
    plant.advance(1.0)
    assert plant.state()["angle_deg"] == pytest.approx(10.0, abs=0.2)   # 10 deg/s for 1 s
    plant.command(100.0)                                                 # at the cap
    plant.advance(0.2)
    assert plant.state()["velocity_deg_s"] == pytest.approx(100.0, abs=1e-6)
    plant.command(-30.0)                                                 # offset adds: -20
    plant.advance(0.2)
    assert plant.state()["velocity_deg_s"] == pytest.approx(-20.0, abs=1e-6)


def _velocity_after(plant, command, seconds=0.5):
    plant.command(command)
    plant.advance(seconds)
    return plant.state()["velocity_deg_s"]


def test_a_load_torque_droops_the_velocity_loop_by_load_over_gain():
    """Steady state of K_v (w_cmd - w) - B w + load = 0, worked out by hand: K_v 1,
    B 0.06 N m s/rad, 0.1 N m -> w = (K_v w_cmd + 0.1) / 1.06."""
    plant = PymunkYaw(start=0.5, load_torque_n_m=0.1, disturbance_from_s=0.3)
    assert _velocity_after(plant, 0.0, 0.3) == pytest.approx(0.0, abs=1e-9)   # not yet
    assert _velocity_after(plant, 0.0) == pytest.approx(math.degrees(0.1 / 1.06), rel=1e-3)
    expected = math.degrees((math.radians(20.0) + 0.1) / 1.06)
    assert _velocity_after(plant, 20.0) == pytest.approx(expected, rel=1e-3)


def test_coulomb_friction_holds_the_joint_until_the_servo_exceeds_it():
    plant = PymunkYaw(start=0.5, friction_n_m=0.05)
    # K_v w_cmd = 0.0349 N m < 0.05 N m: the head sticks
    assert _velocity_after(plant, 2.0) == 0.0
    assert plant.state()["angle_deg"] == 0.0
    expected = math.degrees((math.radians(10.0) - 0.05) / 1.06)     # 6.73 deg/s
    assert _velocity_after(plant, 10.0) == pytest.approx(expected, rel=1e-3)
    assert _velocity_after(plant, -10.0) == pytest.approx(-expected, rel=1e-3)


def test_negative_friction_is_refused():
    with pytest.raises(UsageError, match="friction"):
        PymunkYaw(friction_n_m=-0.1)


def test_the_rotor_checks_its_friction_as_the_run_declares_it():
    """One range for the joint's friction, the declaration's: below 0 and above the
    torque cap (which the rotor's own check let through) are refused alike."""
    for bad in (-0.1, 1e4):
        with pytest.raises(UsageError, match=r"--friction .*: a number from 0 to 1000 N m"):
            PymunkYaw(friction_n_m=bad)
    assert PymunkYaw().friction == 0.0
