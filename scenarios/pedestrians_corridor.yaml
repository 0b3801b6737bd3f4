# A 6 m corridor (40 m long, inside the arena walls) with 24 pedestrians in
# 12 pairs (social force model with the group force) circulating the way
# people keep right in a corridor: +x along its lower half, -x along its
# upper half, round its ends; two robots traverse it in opposite directions,
# each with the flow on its right. (With pedestrians walking both ways in
# every lane, as this scene had before, the fleet controller's robots get
# through only since pedestrians step aside for robots, and slowly:
# docs/scenarios.md "Built-in scenarios".)
name: pedestrians_corridor
description: A 6 m corridor, 12 pairs of pedestrians circulating keep-right, two robots traversing it
seed: 1
arena:
  size_m: [40, 8]        # walls 1 m thick: the floor between them is 6 m wide
  walls: true
# Each pair's first member walks the loop given, the second 0.8 m to its left:
# +x at y = -2.2 and -1.4, -x at y = 1.4 and 2.2; they start staggered along it.
moving:
  - {pattern: loop, waypoints_m: [[-15, -2.2], [16, -2.2], [16, 1.4], [-16, 1.4], [-16, -2.2]],
     motion: social_force, speed_mps: 1.00, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[15, 2.2], [-16, 2.2], [-16, -1.4], [16, -1.4], [16, 2.2]],
     motion: social_force, speed_mps: 1.00, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[-10, -2.2], [16, -2.2], [16, 1.4], [-16, 1.4], [-16, -2.2]],
     motion: social_force, speed_mps: 1.07, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[10, 2.2], [-16, 2.2], [-16, -1.4], [16, -1.4], [16, 2.2]],
     motion: social_force, speed_mps: 1.07, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[-5, -2.2], [16, -2.2], [16, 1.4], [-16, 1.4], [-16, -2.2]],
     motion: social_force, speed_mps: 1.14, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[5, 2.2], [-16, 2.2], [-16, -1.4], [16, -1.4], [16, 2.2]],
     motion: social_force, speed_mps: 1.14, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[0, -2.2], [16, -2.2], [16, 1.4], [-16, 1.4], [-16, -2.2]],
     motion: social_force, speed_mps: 1.21, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[0, 2.2], [-16, 2.2], [-16, -1.4], [16, -1.4], [16, 2.2]],
     motion: social_force, speed_mps: 1.21, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[5, -2.2], [16, -2.2], [16, 1.4], [-16, 1.4], [-16, -2.2]],
     motion: social_force, speed_mps: 1.28, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[-5, 2.2], [-16, 2.2], [-16, -1.4], [16, -1.4], [16, 2.2]],
     motion: social_force, speed_mps: 1.28, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[10, -2.2], [16, -2.2], [16, 1.4], [-16, 1.4], [-16, -2.2]],
     motion: social_force, speed_mps: 1.35, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
  - {pattern: loop, waypoints_m: [[-10, 2.2], [-16, 2.2], [-16, -1.4], [16, -1.4], [16, 2.2]],
     motion: social_force, speed_mps: 1.35, half_extents_m: [0.25, 0.25, 0.9], group: {size: 2, spacing_m: 0.8}}
pedestrians:
  sees_robots: true
  personal_space_m: 0.5
robots:
  - {start_m: [-17.5, -1.5], goal_m: [16.5, -1.5]}
  - {start_m: [17.5, 1.5], goal_m: [-16.5, 1.5]}
stepping:
  max_time_s: 120
