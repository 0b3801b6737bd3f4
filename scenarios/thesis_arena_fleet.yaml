# The thesis arena (appendix InitNx, see thesis_arena.yaml) as a fleet test: 8 robots
# on a 105 m ring bound for the antipodal point (N, E, S, W first, so --agents 4
# is a 4-way crossing) and 20 obstacles on random walks.
# NB = 30, SIZE = 4, MAXSIZE = 240.
# Thesis (x, z) is our (x, y); PhysX box dimensions are half-extents.
name: thesis_arena_fleet
description: The thesis arena with 8 robots crossing it and 20 random-walking obstacles
seed: 1
arena:
  size_m: [250, 250]   # the cube walls are the boundary (their outer faces at +-124 m)
  walls: false
generators:
  # CreateCube(((i / (NB - 1)) * MAXSIZE - MAXSIZE / 2, SIZE, +-MAXSIZE / 2), SIZE), then x = +-MAXSIZE / 2
  - {type: wall_of_cubes, from_m: [-120, 120], to_m: [120, 120], count: 30, half_extent_m: 4, center_z_m: 4}
  - {type: wall_of_cubes, from_m: [-120, -120], to_m: [120, -120], count: 30, half_extent_m: 4, center_z_m: 4}
  - {type: wall_of_cubes, from_m: [-120, -120], to_m: [-120, 120], count: 30, half_extent_m: 4, center_z_m: 4}
  - {type: wall_of_cubes, from_m: [120, -120], to_m: [120, 120], count: 30, half_extent_m: 4, center_z_m: 4}
  # for i < NB: CreateCube((+-rand() % 90, 0, +-rand() % 90), 3) in the four quadrants
  - type: quadrant_cubes
    count_per_quadrant: 30
    coordinate_limit: 90
    half_extent_m: 3
    center_z_m: 0
    keep_out_m: 6
moving:
  - pattern: crowd
    count: 20
    region: {min_m: [-90, -90], max_m: [90, 90]}
    motion: random_walk
    speed_mps: [0.5, 1.5]
    half_extent_m: 1
    half_height_m: 1
    keep_out_m: 8
robots:
  - {start_m: [105, 0], goal_m: [-105, 0]}
  - {start_m: [0, 105], goal_m: [0, -105]}
  - {start_m: [-105, 0], goal_m: [105, 0]}
  - {start_m: [0, -105], goal_m: [0, 105]}
  - {start_m: [74.246, 74.246], goal_m: [-74.246, -74.246]}
  - {start_m: [-74.246, 74.246], goal_m: [74.246, -74.246]}
  - {start_m: [-74.246, -74.246], goal_m: [74.246, 74.246]}
  - {start_m: [74.246, -74.246], goal_m: [-74.246, 74.246]}
stepping:
  max_time_s: 900
