add_subdirectory(controller)

# One robot's protocol side without I/O (used by fleet-agent and fleet-sim --inproc).
add_library(fleet_robot_agent STATIC robot_agent.cc)
fleet_part_include(fleet_robot_agent agent)
target_link_libraries(fleet_robot_agent PUBLIC fleet_controller fleet_protocol_types fleet_lcmtypes)
fleet_warnings(fleet_robot_agent)

# The agent's LCM loop, a library so test agents can drive it with their own controller.
add_library(fleet_agent_process STATIC agent_auth.cc agent_process.cc batch_agent_process.cc hello_backoff.cc
            run_link.cc)
fleet_part_include(fleet_agent_process agent)
target_link_libraries(fleet_agent_process PUBLIC fleet_robot_agent fleet_controller fleet_protocol fleet_common fleet_lcmtypes)
fleet_warnings(fleet_agent_process)

add_executable(fleet-agent main.cc)
target_link_libraries(fleet-agent PRIVATE fleet_agent_process)
fleet_warnings(fleet-agent)
