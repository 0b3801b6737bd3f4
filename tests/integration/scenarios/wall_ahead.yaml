# Test: a robot facing a wall 10 m ahead, its goal behind the wall.
name: wall_ahead
description: Test scene, a robot facing a wall
arena: {size_m: [60, 60], walls: false}
boxes:
  - {center_m: [10, 0], half_extents_m: [1, 8, 1.5]}
robots:
  - {start_m: [0, 0], yaw_deg: 0, goal_m: [25, 0]}
stepping: {max_time_s: 8}
