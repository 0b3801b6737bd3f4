add_subdirectory(controller)

add_executable(fleet-agent main.cc agent_process.cc)
target_link_libraries(fleet-agent PRIVATE fleet_controller fleet_transport fleet_lcmtypes)
fleet_warnings(fleet-agent)
