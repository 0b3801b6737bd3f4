# Scenario files: parser, validation, generators (pure), plus the file I/O.
add_library(fleet_scenario STATIC
  default_sensors.cc
  fault_spec.cc
  fleet_resize.cc
  footprint.cc
  generators.cc
  layout_check.cc
  reachability.cc
  moving_overrides.cc
  pedestrian_groups.cc
  scenario_error.cc
  scenario_files.cc
  scenario_parser.cc
  seeded_random.cc
  static_clearance.cc
  text_format.cc
  yaml_fields.cc
)
fleet_part_include(fleet_scenario sim)
target_link_libraries(fleet_scenario PUBLIC fleet_geometry fleet_protocol_types PkgConfig::YAMLCPP PkgConfig::EIGEN)
fleet_warnings(fleet_scenario)
