# Antipodal swap: 8 robots evenly on a circle of radius 20 m, each bound for
# the opposite point, so every path crosses the centre.
name: circle_8
description: Eight robots on a 20 m circle swapping to the antipodal point
seed: 1
arena:
  size_m: [60, 60]
robots:
  - {start_m: [20, 0], goal_m: [-20, 0]}
  - {start_m: [14.142, 14.142], goal_m: [-14.142, -14.142]}
  - {start_m: [0, 20], goal_m: [0, -20]}
  - {start_m: [-14.142, 14.142], goal_m: [14.142, -14.142]}
  - {start_m: [-20, 0], goal_m: [20, 0]}
  - {start_m: [-14.142, -14.142], goal_m: [14.142, 14.142]}
  - {start_m: [0, -20], goal_m: [0, 20]}
  - {start_m: [14.142, -14.142], goal_m: [-14.142, 14.142]}
stepping:
  max_time_s: 150
