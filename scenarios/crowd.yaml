# A 70 m corridor (the arena walls) whose middle 40 m is crossed by 40 moving
# obstacles sweeping back and forth across it; two robots traverse it in
# opposite directions.
name: crowd
description: A corridor crossed by 40 moving obstacles, two robots traversing it
seed: 1
arena:
  size_m: [70, 20]
  walls: true
moving:
  - pattern: crowd
    count: 40
    region: {min_m: [-20, -9], max_m: [20, 9]}   # the corridor floor inside the walls
    motion: back_and_forth
    axis: y                                       # lanes across the corridor
    speed_mps: [0.5, 1.5]
    half_extent_m: [0.4, 0.7]
    half_height_m: 1
    keep_out_m: 3
robots:
  - {start_m: [-30, 3], goal_m: [30, 3]}
  - {start_m: [30, -3], goal_m: [-30, -3]}
stepping:
  max_time_s: 180
