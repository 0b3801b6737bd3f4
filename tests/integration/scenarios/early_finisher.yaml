# Test: robot 0's goal is 4 m ahead, robot 1's is 24 m ahead: robot 0's agent
# must wait for the run's end without sensor messages to answer.
name: early_finisher
description: Test scene, one robot finishes long before the other
arena: {size_m: [60, 60], walls: false}
robots:
  - {start_m: [-12, -10], yaw_deg: 0, goal_m: [-6, -10]}
  - {start_m: [-12, 10], yaw_deg: 0, goal_m: [12, 10]}
stepping: {max_time_s: 60}
