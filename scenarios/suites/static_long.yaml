# The standard suite's static families with every scene given 600 s: what max time a complete
# but slow controller (bug2: boundary following at 1.5 m/s) needs (docs/controller.md, "bug2").
name: static_long
description: The static families of the standard suite (thesis, clutter, rooms) with a max time of 600 s (bug2's completeness)
seeds: 10
families:
  - name: thesis
    scenes:
      - {scene: thesis_arena, max_time_s: 600}
      - {scene: u_shape, seeded: false, max_time_s: 600}
      - {scene: l_shape, seeded: false, max_time_s: 600}
      - {scene: converse_l_shape, seeded: false, max_time_s: 600}
      - {scene: four_cubes, seeded: false, max_time_s: 600}
  - name: clutter
    scenes:
      - {scene: clutter_05, max_time_s: 600}
      - {scene: clutter_10, max_time_s: 600}
      - {scene: clutter_15, max_time_s: 600}
  - name: rooms
    scenes:
      - {scene: rooms_2, max_time_s: 600}
      - {scene: rooms_4, max_time_s: 600}
