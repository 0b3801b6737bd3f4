add_subdirectory(geometry)
add_subdirectory(scenario)
add_subdirectory(world)
add_subdirectory(runner)

# fleet-sim's --bench mode lives in bench/ and --inproc in inproc/ (both run the agent's controllers
# in-process): sim/'s libraries never see agent/.
add_executable(fleet-sim main.cc)
target_link_libraries(fleet-sim PRIVATE fleet_runner fleet_inproc fleet_scenario fleet_bench fleet_protocol fleet_common
                      nlohmann_json::nlohmann_json)
fleet_warnings(fleet-sim)
