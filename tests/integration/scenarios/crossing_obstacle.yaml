# Test: a moving obstacle sweeps across a parked robot.
name: crossing_obstacle
description: Test scene, a moving obstacle crossing a parked robot
arena: {size_m: [60, 60], walls: false}
moving:
  - pattern: back_and_forth
    waypoints_m: [[0, -12], [0, 12]]
    speed_mps: 2
    half_extents_m: [1, 1, 1]
robots:
  - {start_m: [0, 0], yaw_deg: 0, goal_m: [25, 0]}
stepping: {max_time_s: 8}
