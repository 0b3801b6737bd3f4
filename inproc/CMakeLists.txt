# fleet-sim --inproc: the agents' code called inside the world process.
# inproc_bus is pure (the bus interface and RobotAgent); inproc_run adds LCM.
add_library(fleet_inproc STATIC inproc_bus.cc inproc_run.cc)
fleet_part_include(fleet_inproc inproc)
target_link_libraries(fleet_inproc PUBLIC fleet_runner fleet_robot_agent)
fleet_warnings(fleet_inproc)
