# Test: one robot, one 3 m box on the straight line to its goal.
name: box_in_the_way
description: Test scene, a box between a robot and its goal
arena: {size_m: [60, 60], walls: true}
boxes:
  - {center_m: [0, 0], half_extents_m: [1.5, 1.5, 1.5]}
robots:
  - {start_m: [-10, 0], yaw_deg: 0, goal_m: [10, 0]}
stepping: {max_time_s: 60}
