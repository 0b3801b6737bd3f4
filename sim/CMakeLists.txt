add_subdirectory(scenario)
add_subdirectory(world)
add_subdirectory(runner)

add_executable(fleet-sim main.cc)
target_link_libraries(fleet-sim PRIVATE fleet_runner fleet_scenario)
fleet_warnings(fleet-sim)
