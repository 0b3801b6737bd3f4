# Test: two robots facing each other 10 m apart.
name: head_on
description: Test scene, two robots facing each other
arena: {size_m: [60, 60], walls: false}
robots:
  - {start_m: [-5, 0], yaw_deg: 0, goal_m: [25, 0]}
  - {start_m: [5, 0], yaw_deg: 180, goal_m: [-25, 0]}
stepping: {max_time_s: 8}
