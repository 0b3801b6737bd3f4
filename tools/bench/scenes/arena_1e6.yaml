# tools/fleet bench: the world alone in a 1000000 m arena with walls, the thesis
# arena's 120 random cubes in its middle and 10 robots crossing them
# (arena_240.yaml: the same scene in a 240 m arena; arena_1e6_rss_mb and arena_1e6_vs_240 in bench.json).
name: arena_1e6
seed: 1
arena:
  size_m: 1000000
  walls: true
generators:
  - type: quadrant_cubes
    count_per_quadrant: 30
    coordinate_limit: 90
    half_extent_m: 3
    center_z_m: 0
    keep_out_m: 4
robots:
  - {start_m: [-100, -100], goal_m: [100, 100]}
  - {start_m: [100, 100], goal_m: [-100, -100]}
  - {start_m: [100, -100], goal_m: [-100, 100]}
  - {start_m: [-100, 100], goal_m: [100, -100]}
  - {start_m: [-100, 0], goal_m: [100, 0]}
  - {start_m: [100, 0], goal_m: [-100, 0]}
  - {start_m: [0, -100], goal_m: [0, 100]}
  - {start_m: [0, 100], goal_m: [0, -100]}
  - {start_m: [-50, -100], goal_m: [50, 100]}
  - {start_m: [50, -100], goal_m: [-50, 100]}
goal_radius_m: 3
