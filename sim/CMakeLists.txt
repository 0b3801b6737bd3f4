add_subdirectory(scenario)
add_subdirectory(world)

add_executable(fleet-sim main.cc)
target_link_libraries(fleet-sim PRIVATE fleet_world fleet_scenario fleet_transport fleet_lcmtypes)
fleet_warnings(fleet-sim)
