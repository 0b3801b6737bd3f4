# The ODE world and the pure pieces it is made of.
add_library(fleet_world STATIC
  body_grid.cc
  cell_table.cc
  contact_fault.cc
  contact_tracker.cc
  moving_path.cc
  pedestrian_neighbours.cc
  neighbour_sensor.cc
  robot_metrics.cc
  sensor_noise.cc
  social_force.cc
  velocity_motor.cc
  personal_space.cc
  world.cc
)
fleet_part_include(fleet_world sim)
target_link_libraries(fleet_world PUBLIC fleet_thread_pool fleet_geometry fleet_scenario fleet_protocol_types PkgConfig::EIGEN PkgConfig::ODE)
fleet_warnings(fleet_world)
