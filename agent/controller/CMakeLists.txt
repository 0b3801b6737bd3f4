# The controllers (thesis, fleet, orca, bug2, dwa): pure code, no LCM, no clock.
add_library(fleet_controller STATIC
  bug2_controller.cc
  control_math.cc
  controller.cc
  controller_params.cc
  speed_profile.cc
  dwa_controller.cc
  fleet_controller.cc
  goal_geometry.cc
  grid_path.cc
  hull_guard.cc
  local_points.cc
  obstacle_map.cc
  orca_controller.cc
  orca_math.cc
  range_rate.cc
  ray_activation.cc
  rule_table.cc
  thesis_controller.cc
  thresholds.cc
  very_close.cc
  way_arcs.cc
)
fleet_part_include(fleet_controller agent)
target_link_libraries(fleet_controller PUBLIC fleet_protocol_types PkgConfig::EIGEN)
fleet_warnings(fleet_controller)
