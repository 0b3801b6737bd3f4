"""What `step()` returns: a velocity for the world's motor model, or thesis-style forces."""

import math
from dataclasses import dataclass


class CommandError(ValueError):
    """A command the world would reject (not finite, negative damping, not a command)."""


class Behavior:
    """robot_command_t.BEHAVIOR_*: what the robot is doing, for the log and the renderer."""
    GOAL_SEEKING = 0
    FORWARD_MOVE = 1
    BACKWARD_MOVE = 2
    FOLLOW_WALL = 3
    VERY_CLOSE = 4
    STOP = 5


MODE_FORCE = 0
MODE_VELOCITY = 1


def _finite(kind, **values):
    for name, value in values.items():
        if not isinstance(value, (int, float)) or not math.isfinite(value):
            raise CommandError(f"{kind}: {name} must be a finite number, got {value!r}")


@dataclass(frozen=True)
class Velocity:
    """Forward speed [m/s] and yaw rate [rad/s, CCW positive] in the robot frame. The world
    tracks it with a first-order lag (time constant 0.2 s) within the robot's force limits and
    clamps it to |v| <= 3 m/s, |w| <= 3 rad/s (docs/architecture.md, "Velocity commands")."""
    v_mps: float
    w_radps: float
    behavior: int = Behavior.GOAL_SEEKING
    active_rays_mask: int = 0

    def __post_init__(self):
        _finite("Velocity", v_mps=self.v_mps, w_radps=self.w_radps)


@dataclass(frozen=True)
class Force:
    """Forces in the robot frame [N]: forward at the centre, turn (lateral, +left) at the front
    lever; linear damping [1/s] the world applies (force = -damping * mass * velocity). The
    world clamps each force to +-400 N and the damping to [0, 20]."""
    forward_n: float
    turn_n: float
    damping: float = 1.0
    behavior: int = Behavior.GOAL_SEEKING
    active_rays_mask: int = 0

    def __post_init__(self):
        _finite("Force", forward_n=self.forward_n, turn_n=self.turn_n, damping=self.damping)
        if self.damping < 0:
            raise CommandError(f"Force: damping must be >= 0, got {self.damping!r}")


def to_message(command, command_type, sensors_msg):
    """The robot_command_t answering `sensors_msg` (a robot_sensors_t) with `command`."""
    msg = command_type()
    msg.utime, msg.run_id, msg.tick, msg.robot_id = (sensors_msg.utime, sensors_msg.run_id,
                                                    sensors_msg.tick, sensors_msg.robot_id)
    if isinstance(command, Velocity):
        msg.mode = MODE_VELOCITY
        msg.v_mps, msg.w_radps = float(command.v_mps), float(command.w_radps)
        msg.forward_force_n, msg.turn_force_n, msg.linear_damping = 0.0, 0.0, 0.0
    elif isinstance(command, Force):
        msg.mode, msg.v_mps, msg.w_radps = MODE_FORCE, 0.0, 0.0
        msg.forward_force_n, msg.turn_force_n = float(command.forward_n), float(command.turn_n)
        msg.linear_damping = float(command.damping)
    else:
        raise CommandError(f"step() must return a Velocity or a Force, got {command!r}")
    msg.behavior, msg.active_rays_mask = int(command.behavior), int(command.active_rays_mask)
    return msg
