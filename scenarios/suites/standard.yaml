# The standard navigation benchmark of `tools/fleet compare` (docs/scenarios.md, "Benchmark
# suites"): seven families of scenes, every one solvable (checked at load). Seeded scenes run
# seeds 1..N (--seeds, default 10); a scene with nothing random runs once (seeded: false), since
# a lockstep run does not depend on the seed then.
name: standard
description: Thesis scenes, clutter, rooms, corridors, a doorway, fleets and moving obstacles
seeds: 10
families:
  - name: thesis
    scenes:
      - thesis_arena                              # 120 seeded random cubes
      - {scene: u_shape, seeded: false}
      - {scene: l_shape, seeded: false}
      - {scene: converse_l_shape, seeded: false}
      - {scene: four_cubes, seeded: false}
  - name: clutter
    scenes: [clutter_05, clutter_10, clutter_15]  # random 2 m cubes at 5, 10, 15 % cover
  - name: rooms
    scenes: [rooms_2, rooms_4]                    # offices joined by doors off the straight line
  - name: corridors
    scenes:
      - {scene: corridor_2, seeded: false}        # a 6 m corridor, two robots head-on
      - {scene: corridor_4, seeded: false}        # and four
  - name: doorway
    scenes:
      - doorway_8                                 # eight robots through one 6 m door, starts by the seed
  - name: fleets
    scenes:
      - {scene: swap_2, seeded: false}
      - {scene: crossing_4, seeded: false}
      - {scene: circle_8, seeded: false}
      - {scene: circle_32, seeded: false}
  - name: moving
    scenes:
      - {scene: crowd, label: crowd_10, moving: 10}
      - {scene: crowd, label: crowd_20, moving: 20}
      - {scene: crowd, label: crowd_40, moving: 40}
      - fast_crossers                             # ten obstacles crossing at 2 V(max)
