# Test: three obstacles sweep back and forth across the robot's line; the
# neighbour sensor's tracker (--track-moving) tells where they go.
name: lane_crossers
description: Test scene, three obstacles crossing a robot's line
arena: {size_m: [60, 40], walls: false}
moving:
  - {pattern: back_and_forth, waypoints_m: [[-4, -8], [-4, 8]], speed_mps: 1.0, half_extents_m: [0.6, 0.6, 1]}
  - {pattern: back_and_forth, waypoints_m: [[2, 8], [2, -8]], speed_mps: 1.2, half_extents_m: [0.6, 0.6, 1]}
  - {pattern: back_and_forth, waypoints_m: [[8, -6], [8, 6]], speed_mps: 0.8, half_extents_m: [0.6, 0.6, 1]}
robots:
  - {start_m: [-14, 0], yaw_deg: 0, goal_m: [16, 0]}
stepping: {max_time_s: 60}
