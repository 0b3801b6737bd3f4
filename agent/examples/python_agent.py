#!/usr/bin/env python3
"""A Fleet agent in Python on the fleet_agent SDK (agent/python): velocity commands to the goal,
turning away from what is close ahead. `tools/fleet run empty --external 0` waits for it:

    build/pyenv/bin/python agent/examples/python_agent.py --id 0 --lcm-url URL
"""
import sys

from fleet_agent import Behavior, Velocity, run_from_command_line


def step(s):
    if s.goal_distance_m < 0.4:
        return Velocity(0.0, 0.0, Behavior.STOP)
    left, right = s.rays.front_left_short, s.rays.front_right_short
    if min(s.rays.front.range_m, left.range_m, right.range_m) < 2.5:  # something close: turn away
        return Velocity(0.3, 1.0 if right.range_m < left.range_m else -1.0, Behavior.BACKWARD_MOVE)
    w = max(-1.5, min(1.5, 2.0 * s.goal_bearing_rad))
    v = min(2.0, s.goal_distance_m) if abs(s.goal_bearing_rad) < 0.5 else 0.0  # turn first
    return Velocity(v, w)


if __name__ == "__main__":
    sys.exit(run_from_command_line(step))
