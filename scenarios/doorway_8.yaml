# Benchmark: eight robots through one door. A wall 0.5 m thick and 2.5 m high
# crosses the 38 x 38 m floor at x = 0, open only for |y| < 3 (a 6 m door).
# Four robots start spread out on the west side and four on the east side,
# each bound for the point 24 m across the wall at the same y. Every start is moved
# by up to 1.5 m in x and y by the seed: the eight arrive at the door in another
# order each seed, and a benchmark of ten seeds is not one knife-edge run.
# max_time_s: 180, about 5 x the time of the longest way through the door at 2 m/s.
name: doorway_8
description: Benchmark - eight robots, four each way, crossing a wall through one 6 m door
seed: 1
arena:
  size_m: [40, 40]     # free floor 38 x 38 inside 1 m walls
  walls: true
boxes:
  - {center_m: [0, 11], half_extents_m: [0.25, 8, 1.25]}     # y from 3 to 19
  - {center_m: [0, -11], half_extents_m: [0.25, 8, 1.25]}    # y from -19 to -3
robots:
  - {start_m: [-15, -12], goal_m: [9, -12]}
  - {start_m: [-15, -4], goal_m: [9, -4]}
  - {start_m: [-15, 4], goal_m: [9, 4]}
  - {start_m: [-15, 12], goal_m: [9, 12]}
  - {start_m: [15, -12], goal_m: [-9, -12]}
  - {start_m: [15, -4], goal_m: [-9, -4]}
  - {start_m: [15, 4], goal_m: [-9, 4]}
  - {start_m: [15, 12], goal_m: [-9, 12]}
start_jitter_m: 1.5
stepping:
  max_time_s: 180
