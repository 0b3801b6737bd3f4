# The run's protocol without I/O: the closed loop, command checks, the run
# coordinator and the summary's text. Its tests drive it with a fake bus and clock.
add_library(fleet_run_core STATIC closed_loop.cc command_check.cc fault_bus.cc run_coordinator.cc run_summary.cc)
fleet_part_include(fleet_run_core sim)
target_link_libraries(fleet_run_core PUBLIC fleet_world fleet_protocol fleet_lcmtypes
                      PRIVATE nlohmann_json::nlohmann_json)
fleet_warnings(fleet_run_core)

# fleet-sim's process side: the LCM bus, the wall clock, stdout and summary.json.
add_library(fleet_runner STATIC fault_signals.cc lcm_run_bus.cc summary_file.cc world_process.cc)
fleet_part_include(fleet_runner sim)
target_link_libraries(fleet_runner PUBLIC fleet_run_core fleet_protocol fleet_common fleet_lcmtypes)
fleet_warnings(fleet_runner)
