# Four robots from north, east, south and west to the opposite side: they all
# meet at the centre.
name: crossing_4
description: Four robots from N, E, S and W to the opposite side, meeting at the centre
seed: 1
arena:
  size_m: [60, 60]
robots:
  - {start_m: [0, 20], goal_m: [0, -20]}
  - {start_m: [20, 0], goal_m: [-20, 0]}
  - {start_m: [0, -20], goal_m: [0, 20]}
  - {start_m: [-20, 0], goal_m: [20, 0]}
stepping:
  max_time_s: 120
