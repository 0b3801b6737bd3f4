# Everything that draws from a seeded stream at once, for --inproc against agent
# processes: noisy, lossy rays, a noisy neighbour sensor, and crowd obstacles.
name: inproc_mix
description: circle of 6 with ray and neighbour noise among 10 moving obstacles
seed: 4
arena:
  size_m: [60, 60]
robots:
  - {start_m: [18, 0], goal_m: [-18, 0]}
  - {start_m: [9, 15.6], goal_m: [-9, -15.6]}
  - {start_m: [-9, 15.6], goal_m: [9, -15.6]}
  - {start_m: [-18, 0], goal_m: [18, 0]}
  - {start_m: [-9, -15.6], goal_m: [9, 15.6]}
  - {start_m: [9, -15.6], goal_m: [-9, 15.6]}
moving:
  - pattern: crowd
    count: 10
    region: {min_m: [-12, -12], max_m: [12, 12]}
    motion: random_walk
    speed_mps: [0.5, 1.0]
    half_extent_m: [0.4, 0.6]
    half_height_m: 1
    keep_out_m: 3
stepping:
  max_time_s: 25
sensors:
  noise_sigma_m: 0.02
  dropout_prob: 0.02
  neighbours: {radius_m: 15, position_noise_sigma_m: 0.05, velocity_noise_sigma_mps: 0.05, dropout_prob: 0.05}
