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
    r, bearing = s.rays, s.goal_bearing_rad
    ahead = min(r.front.range_m, r.front_left_short.range_m, r.front_right_short.range_m)
    if ahead < 3.0:  # something close ahead: turn away from its nearer side
        away = -1.0 if r.front_left_short.range_m < r.front_right_short.range_m else 1.0
        return Velocity(0.0 if ahead < 2.0 else 0.5, away, Behavior.BACKWARD_MOVE)
    if (r.left.range_m if bearing > 0 else r.right.range_m) < 2.5:  # it is between us and the goal
        return Velocity(1.0, 0.0, Behavior.FOLLOW_WALL)
    v = min(2.0, s.goal_distance_m) if abs(bearing) < 0.5 else 0.0  # turn to the goal first
    return Velocity(v, max(-1.5, min(1.5, 2.0 * bearing)))


if __name__ == "__main__":
    sys.exit(run_from_command_line(step))
