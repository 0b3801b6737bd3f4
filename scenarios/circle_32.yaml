# Antipodal swap: 32 robots evenly on a circle of radius 50 m, each bound for
# the opposite point, so every path crosses the centre.
name: circle_32
description: 32 robots on a 50 m circle swapping to the antipodal point
seed: 1
arena:
  size_m: [130, 130]
robots:
  - {start_m: [50, 0], goal_m: [-50, 0]}
  - {start_m: [49.039, 9.755], goal_m: [-49.039, -9.755]}
  - {start_m: [46.194, 19.134], goal_m: [-46.194, -19.134]}
  - {start_m: [41.573, 27.779], goal_m: [-41.573, -27.779]}
  - {start_m: [35.355, 35.355], goal_m: [-35.355, -35.355]}
  - {start_m: [27.779, 41.573], goal_m: [-27.779, -41.573]}
  - {start_m: [19.134, 46.194], goal_m: [-19.134, -46.194]}
  - {start_m: [9.755, 49.039], goal_m: [-9.755, -49.039]}
  - {start_m: [0, 50], goal_m: [0, -50]}
  - {start_m: [-9.755, 49.039], goal_m: [9.755, -49.039]}
  - {start_m: [-19.134, 46.194], goal_m: [19.134, -46.194]}
  - {start_m: [-27.779, 41.573], goal_m: [27.779, -41.573]}
  - {start_m: [-35.355, 35.355], goal_m: [35.355, -35.355]}
  - {start_m: [-41.573, 27.779], goal_m: [41.573, -27.779]}
  - {start_m: [-46.194, 19.134], goal_m: [46.194, -19.134]}
  - {start_m: [-49.039, 9.755], goal_m: [49.039, -9.755]}
  - {start_m: [-50, 0], goal_m: [50, 0]}
  - {start_m: [-49.039, -9.755], goal_m: [49.039, 9.755]}
  - {start_m: [-46.194, -19.134], goal_m: [46.194, 19.134]}
  - {start_m: [-41.573, -27.779], goal_m: [41.573, 27.779]}
  - {start_m: [-35.355, -35.355], goal_m: [35.355, 35.355]}
  - {start_m: [-27.779, -41.573], goal_m: [27.779, 41.573]}
  - {start_m: [-19.134, -46.194], goal_m: [19.134, 46.194]}
  - {start_m: [-9.755, -49.039], goal_m: [9.755, 49.039]}
  - {start_m: [0, -50], goal_m: [0, 50]}
  - {start_m: [9.755, -49.039], goal_m: [-9.755, 49.039]}
  - {start_m: [19.134, -46.194], goal_m: [-19.134, 46.194]}
  - {start_m: [27.779, -41.573], goal_m: [-27.779, 41.573]}
  - {start_m: [35.355, -35.355], goal_m: [-35.355, 35.355]}
  - {start_m: [41.573, -27.779], goal_m: [-41.573, 27.779]}
  - {start_m: [46.194, -19.134], goal_m: [-46.194, 19.134]}
  - {start_m: [49.039, -9.755], goal_m: [-49.039, 9.755]}
stepping:
  max_time_s: 300
