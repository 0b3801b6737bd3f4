# Two robots head-on in a 6 m door (a wall across x = 0, open for |y| < 3),
# each bound for the far side's other half: nose to nose at the doubled
# thresholds neither gets by, until the fleet controller's knot breaker draws
# which one stands (tests/integration/controller_test.cc, Knot).
name: door_head_on
description: Two robots head-on in a 6 m door
arena:
  size_m: [30, 30]
  walls: true
boxes:
  - {center_m: [0, 9], half_extents_m: [0.25, 6, 1.25]}     # y from 3 to 15
  - {center_m: [0, -9], half_extents_m: [0.25, 6, 1.25]}    # y from -15 to -3
robots:
  - {start_m: [-6, 0], goal_m: [8, 4]}
  - {start_m: [6, 0], goal_m: [-8, -4]}
stepping:
  max_time_s: 120
