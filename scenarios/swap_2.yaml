# Two robots head-on: each must pass the other, which it sees as a dynamic
# obstacle (doubled thresholds), to reach the other's start.
name: swap_2
description: Two robots head-on, swapping ends of a 30 m line
seed: 1
arena:
  size_m: [60, 40]
robots:
  - {start_m: [-15, 0], goal_m: [15, 0]}
  - {start_m: [15, 0], goal_m: [-15, 0]}
stepping:
  max_time_s: 90
