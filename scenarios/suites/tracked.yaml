# The standard suite's moving family with the neighbour sensor's tracker on
# (`track_moving: true`, fleet-sim --track-moving): every robot is told each
# moving obstacle's position, velocity and size within 15 m, as a tracker on
# the robot would. Compare it with the standard suite's moving family (the
# rays alone) to see what a controller makes of that knowledge
# (docs/controller.md, "With a tracker").
name: tracked
description: The moving family with the neighbour sensor reporting the moving obstacles
seeds: 10
families:
  - name: moving
    scenes:
      - {scene: crowd, label: crowd_10, moving: 10, track_moving: true}
      - {scene: crowd, label: crowd_20, moving: 20, track_moving: true}
      - {scene: crowd, label: crowd_40, moving: 40, track_moving: true}
      - {scene: fast_crossers, track_moving: true}
