import math

import pytest

from fleet_agent import Behavior, CommandError, Force, Velocity
from fleet_agent.commands import MODE_FORCE, MODE_VELOCITY, to_message


def answered(types, command):
    sensors = types["robot_sensors_t"]()
    sensors.utime, sensors.run_id, sensors.tick, sensors.robot_id = 1000, "run", 42, 3
    command_t = types["robot_command_t"]
    return command_t.decode(to_message(command, command_t, sensors).encode())


def test_velocity_command_on_the_wire(types):
    msg = answered(types, Velocity(1.5, -0.25))
    assert (msg.utime, msg.run_id, msg.tick, msg.robot_id) == (1000, "run", 42, 3)
    assert msg.mode == MODE_VELOCITY == types["robot_command_t"].MODE_VELOCITY
    assert (msg.v_mps, msg.w_radps) == (1.5, -0.25)
    assert msg.behavior == Behavior.GOAL_SEEKING


def test_force_command_on_the_wire(types):
    msg = answered(types, Force(20.0, -5.0, 2.0, Behavior.FOLLOW_WALL, active_rays_mask=0b101))
    assert msg.mode == MODE_FORCE == types["robot_command_t"].MODE_FORCE
    assert (msg.forward_force_n, msg.turn_force_n, msg.linear_damping) == (20.0, -5.0, 2.0)
    assert msg.behavior == types["robot_command_t"].BEHAVIOR_FOLLOW_WALL
    assert msg.active_rays_mask == 5


def test_behavior_numbers_are_the_wires(types):
    t = types["robot_command_t"]
    assert (Behavior.GOAL_SEEKING, Behavior.STOP) == (t.BEHAVIOR_GOAL_SEEKING, t.BEHAVIOR_STOP)


@pytest.mark.parametrize("make", [lambda: Velocity(math.nan, 0.0), lambda: Velocity(0.0, math.inf),
                                  lambda: Force(1.0, math.nan), lambda: Force(1.0, 0.0, -1.0),
                                  lambda: Velocity("fast", 0.0)])
def test_bad_values_are_refused_with_a_clear_error(make):
    with pytest.raises(CommandError, match="must be"):
        make()


def test_something_else_than_a_command_is_refused(types):
    with pytest.raises(CommandError, match="must return a Velocity or a Force, got"):
        answered(types, (1.0, 0.0))
