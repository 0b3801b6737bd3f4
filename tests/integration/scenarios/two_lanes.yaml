# Test: two robots in parallel lanes 20 m apart, never in each other's way.
name: two_lanes
description: Test scene, two robots in separate lanes
arena: {size_m: [60, 60], walls: false}
robots:
  - {start_m: [-12, -10], yaw_deg: 0, goal_m: [12, -10]}
  - {start_m: [-12, 10], yaw_deg: 0, goal_m: [12, 10]}
stepping: {max_time_s: 60}
