# fleet-sim --inproc: the agents' code called inside the world process.
# inproc_bus and replay_bus are pure (the bus interface and RobotAgent); inproc_run adds LCM,
# replay_log reads a recorded run (tools/fleet resim).
add_library(fleet_inproc STATIC inproc_bus.cc inproc_run.cc replay_bus.cc replay_log.cc)
fleet_part_include(fleet_inproc inproc)
target_link_libraries(fleet_inproc PUBLIC fleet_runner fleet_robot_agent PRIVATE fleet_logreader)
fleet_warnings(fleet_inproc)

# The controller's view of a robot straight from the closed loop (fleet-sim --bench, the
# controller tests): no LCM, no message.
add_library(fleet_direct_observation STATIC direct_observation.cc)
fleet_part_include(fleet_direct_observation inproc)
target_link_libraries(fleet_direct_observation PUBLIC fleet_run_core fleet_controller)
fleet_warnings(fleet_direct_observation)
