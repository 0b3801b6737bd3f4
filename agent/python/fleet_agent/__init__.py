"""fleet_agent: write a Fleet robot's agent in Python.

An `Agent` does the protocol fleet-agent speaks (docs/architecture.md): it learns the run
from FLEET_CONTROL ANNOUNCE, says hello until WELCOME, joins the robot's lane, answers every
tick of FLEET_SENSORS_<id> by calling your `step(sensors) -> command` once (a re-sent tick
gets the same answer), and returns on STOP or when the world falls silent.

    from fleet_agent import Velocity, run_from_command_line

    def step(sensors):
        return Velocity(1.0, 0.5 * sensors.goal_bearing_rad)

    raise SystemExit(run_from_command_line(step))

`sensors` is a `Sensors` (plain values: pose, velocity, goal, rays by name, neighbours);
a command is a `Velocity(v_mps, w_radps)` (tracked by the world's motor model) or a
`Force(forward_n, turn_n, damping)` (the thesis-style force interface).

Needs the PyPI package `lcm` and Fleet's generated message types (the Python package `fleet`
that lcm-gen writes into <build>/lcmtypes/python): see README.md next to this package.
"""

from .agent import (DEFAULT_LCM_URL, EXIT_BAD_COMMAND, EXIT_DONE, EXIT_FAILURE, EXIT_REFUSED,
                    EXIT_SILENT, Agent, run_from_command_line)
from .commands import Behavior, CommandError, Force, Velocity
from .sensors import RAY_NAMES, Neighbour, Physics, Ray, Rays, Sensors

__all__ = [
    "Agent", "run_from_command_line", "DEFAULT_LCM_URL",
    "EXIT_DONE", "EXIT_SILENT", "EXIT_BAD_COMMAND", "EXIT_REFUSED", "EXIT_FAILURE",
    "Velocity", "Force", "Behavior", "CommandError",
    "Sensors", "Ray", "Rays", "Neighbour", "Physics", "RAY_NAMES",
]
