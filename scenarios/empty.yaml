# An open arena and one robot: goal seeking only.
name: empty
description: Open 60 m arena, one robot, goal 20 m away (goal seeking only)
seed: 1
arena:
  size_m: [60, 60]
  walls: true
robots:
  - start_m: [-10, 0]
    yaw_deg: 90           # not facing the goal: it turns on the spot first
    goal_m: [10, 0]
stepping:
  max_time_s: 60
