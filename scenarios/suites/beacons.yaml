# The standard suite's robot families (corridors, doorway, fleets) with the
# neighbour sensor on (`neighbours: true`, fleet-sim --neighbours): every robot
# hears the others' beacons, position and velocity within 15 m. Compare it with
# the standard suite's rows (the rays alone) to see what the beacons give
# (docs/controller.md, "With the beacons").
name: beacons
description: Corridors, the doorway and the fleets with the robots' neighbour sensor
seeds: 10
families:
  - name: corridors
    scenes:
      - {scene: corridor_2, seeded: false, neighbours: true}
      - {scene: corridor_4, seeded: false, neighbours: true}
  - name: doorway
    scenes:
      - {scene: doorway_8, neighbours: true}
  - name: fleets
    scenes:
      - {scene: swap_2, seeded: false, neighbours: true}
      - {scene: crossing_4, seeded: false, neighbours: true}
      - {scene: circle_8, seeded: false, neighbours: true}
      - {scene: circle_32, seeded: false, neighbours: true}
